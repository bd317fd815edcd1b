//! Range checks shared by the validation: each error names the key, the value and the range.

use super::ScenarioError;

pub(super) fn ranged(
    key: &str,
    v: f64,
    lo: f64,
    lo_open: bool,
    hi: f64,
    unit: &str,
) -> Result<f64, ScenarioError> {
    let ok = v.is_finite() && (if lo_open { v > lo } else { v >= lo }) && v <= hi;
    if ok {
        Ok(v)
    } else {
        let range = format!(
            "{}{}, {}]",
            if lo_open { "(" } else { "[" },
            number(lo),
            number(hi)
        );
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        let mut e = ScenarioError::new(
            key,
            format!("{} is out of range: allowed {range}{unit}", number(v)),
        );
        e.out_of_range = Some((number(v), format!("{range}{unit}")));
        Err(e)
    }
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
        format!(
            "{bytes} bytes is too large for a scenario file: allowed [0, {MAX_SCENARIO_BYTES}] \
             bytes (1 MiB)"
        ),
    ))
}

/// Refuses a table of more than [`MAX_INLINE_TABLE_ROWS`] rows at `key`.
pub(super) fn table_rows<T>(key: &str, rows: &[T]) -> Result<(), ScenarioError> {
    if rows.len() <= MAX_INLINE_TABLE_ROWS {
        return Ok(());
    }
    Err(ScenarioError::new(
        key,
        format!(
            "{} rows is too many: allowed [1, {MAX_INLINE_TABLE_ROWS}] rows",
            rows.len()
        ),
    ))
}

/// A number as an error message writes it: plainly, or in exponent form when tiny or huge
/// (1e-308, not three hundred zeros).
pub(super) fn number(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e9).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

pub(super) fn required<T: Copy>(key: &str, v: Option<T>, what: &str) -> Result<T, ScenarioError> {
    v.ok_or_else(|| ScenarioError::new(key, format!("missing: {what}")))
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
            format!("unknown value {v:?} (allowed: {})", allowed.join(", ")),
        ))
    }
}

pub(super) fn schedule(
    key: &str,
    pts: &[[f64; 2]],
    x_unit: (f64, f64, &str),
    y_unit: (f64, f64, &str),
) -> Result<Vec<(f64, f64)>, ScenarioError> {
    if pts.is_empty() {
        return Err(ScenarioError::new(key, "needs at least one [x, y] point"));
    }
    table_rows(key, pts)?;
    pts.iter()
        .enumerate()
        .map(|(i, p)| {
            let k = format!("{key}[{i}]");
            Ok((
                ranged(&k, p[0], x_unit.0, false, x_unit.1, x_unit.2)?,
                ranged(&k, p[1], y_unit.0, false, y_unit.1, y_unit.2)?,
            ))
        })
        .collect()
}

/// Default relative tolerance of DOPRI5: every preset's peaks agree with rtol = 1e-11 runs to
/// 1e-5 relative (`tests/precision.rs`), well inside any model uncertainty. The tightest is
/// Pathfinder's radiative peak: Mars's f(V) grows as V²⁴ near 6.5 km/s, so it magnifies the
/// speed's error 24 times (3e-5 off at 5e-8, 2e-6 at 4e-8).
pub const DEFAULT_RTOL: f64 = 4e-8;

/// The relative tolerances a scenario may ask of DOPRI5, [min, max]: below 1e-14 the error
/// estimate is rounding noise in f64; above 1e-2 the peaks are off by percent.
pub const RTOL_RANGE: [f64; 2] = [1e-14, 1e-2];

/// Default heat-shield emissivity ε: 0.85, typical of ablators and of the Shuttle's tile
/// coating (ε ≈ 0.85–0.9).
pub const DEFAULT_EMISSIVITY: f64 = 0.85;

/// Largest speed, altitude and other limits accepted in scenario files.
pub(super) mod limits {
    pub const ALTITUDE_KM: f64 = 1.0e6;
    /// Above Jupiter's escape speed (59.5 km/s), the fastest entries there are.
    pub const SPEED_KM_S: f64 = 80.0;
    pub const MASS_KG: f64 = 1.0e8;
    /// The lightest vehicle: 1 g, a pebble-sized meteoroid (lighter bodies burn up, and the
    /// continuum aerodynamics of the equations no longer hold).
    pub const MIN_MASS_KG: f64 = 1.0e-3;
    pub const AREA_M2: f64 = 1.0e4;
    /// The smallest reference area: 1 mm² (a diameter of 1.1 mm).
    pub const MIN_AREA_M2: f64 = 1.0e-6;
    /// The smallest diameter: 1 mm.
    pub const MIN_DIAMETER_M: f64 = 1.0e-3;
    /// The smallest ballistic coefficient: 0.01 kg/m², below a ballute's (~0.1 kg/m²).
    pub const MIN_BALLISTIC_KG_M2: f64 = 0.01;
    pub const TIME_S: f64 = 1.0e8;
}
