//! Range checks shared by the validation: each error names the key, the value and the range.

use super::ScenarioError;

/// `v` checked against `[lo, hi]` (`(lo, hi]` when `lo_open`), the error naming `key` and
/// writing `unit` after the range: for a bound the rest of the file sets (a stop altitude
/// below the start's); a fixed range is a row of [`crate::params`].
pub(super) fn ranged(
    key: &str,
    v: f64,
    lo: f64,
    lo_open: bool,
    hi: f64,
    unit: &str,
) -> Result<f64, ScenarioError> {
    crate::params::check_range(key, v, crate::params::Range { lo, lo_open, hi }, unit)
}

/// A speed `v` (km/s) under `key` that must lie in (0, `start_speed_km_s`]: a stop or target
/// speed, below the start's.
pub(super) fn below_start_speed(
    key: &str,
    v: f64,
    start_speed_km_s: f64,
) -> Result<f64, ScenarioError> {
    ranged(
        key,
        v,
        0.0,
        true,
        start_speed_km_s,
        "km/s (the start speed is the upper bound)",
    )
}

/// The largest scenario file (bytes): 1 MiB. The presets are 1–4 kB; a file over the limit
/// (a 10 MB import, a table of a million rows) is refused before it is parsed, so it never
/// takes the memory or the time its parse would.
pub const MAX_SCENARIO_BYTES: usize = 1 << 20;

/// The most rows of a table inside a scenario file (Mach table, bank schedules, pitch table).
pub const MAX_INLINE_TABLE_ROWS: usize = 10_000;

/// Refuses a scenario file of `bytes` over [`MAX_SCENARIO_BYTES`] (the parse, the command
/// line by the size on disk and the app's imports by the file's size all say it this way).
pub fn check_scenario_size(bytes: u64) -> Result<(), ScenarioError> {
    if bytes <= MAX_SCENARIO_BYTES as u64 {
        return Ok(());
    }
    Err(ScenarioError::new(
        "scenario",
        "file_too_large",
        &[("bytes", &bytes), ("max", &MAX_SCENARIO_BYTES)],
    ))
}

/// Refuses a table of more than [`MAX_INLINE_TABLE_ROWS`] rows at `key`.
pub(super) fn table_rows<T>(key: &str, rows: &[T]) -> Result<(), ScenarioError> {
    if rows.len() <= MAX_INLINE_TABLE_ROWS {
        return Ok(());
    }
    Err(ScenarioError::new(
        key,
        "too_many_rows",
        &[("rows", &rows.len()), ("max", &MAX_INLINE_TABLE_ROWS)],
    ))
}

/// The value `v` of `key`, or the error `missing` (a message id: what is missing, in words).
pub(super) fn required<T: Copy>(
    key: &str,
    v: Option<T>,
    missing: &'static str,
) -> Result<T, ScenarioError> {
    v.ok_or_else(|| ScenarioError::new(key, missing, &[]))
}

pub(super) fn choice<'a>(
    key: &str,
    v: &'a str,
    allowed: &[&str],
) -> Result<&'a str, ScenarioError> {
    if allowed.contains(&v) {
        Ok(v)
    } else {
        Err(ScenarioError::new(
            key,
            "unknown_value",
            &[
                ("value", &format!("{v:?}")),
                ("allowed", &allowed.join(", ")),
            ],
        ))
    }
}

/// A schedule's `[x, y]` points, each column checked against its row of the parameter table.
pub(super) fn schedule(
    key: &str,
    pts: &[[f64; 2]],
    x: &crate::params::Param,
    y: &crate::params::Param,
) -> Result<Vec<(f64, f64)>, ScenarioError> {
    if pts.is_empty() {
        return Err(ScenarioError::new(key, "needs_a_point", &[]));
    }
    table_rows(key, pts)?;
    pts.iter()
        .enumerate()
        .map(|(i, p)| {
            let k = format!("{key}[{i}]");
            Ok((x.check_at(&k, p[0])?, y.check_at(&k, p[1])?))
        })
        .collect()
}

/// Default relative tolerance of DOPRI5: every preset's peaks agree with rtol = 1e-11 runs to
/// 1e-5 relative (`tests/precision.rs`), well inside any model uncertainty. The tightest is
/// Pathfinder's radiative peak: Mars's f(V) grows as V²⁴ near 6.5 km/s, so it magnifies the
/// speed's error 24 times (3e-5 off at 5e-8, 2e-6 at 4e-8).
pub const DEFAULT_RTOL: f64 = 4e-8;

/// The relative tolerances a scenario may ask of DOPRI5, [min, max] (the parameter table's
/// `integrator.rtol` row).
pub const RTOL_RANGE: [f64; 2] = [
    crate::params::INTEGRATOR_RTOL.range.lo,
    crate::params::INTEGRATOR_RTOL.range.hi,
];

/// Default heat-shield emissivity ε: 0.85, typical of ablators and of the Shuttle's tile
/// coating (ε ≈ 0.85–0.9).
pub const DEFAULT_EMISSIVITY: f64 = 0.85;
