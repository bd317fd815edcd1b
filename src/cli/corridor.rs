//! `edla corridor`: the aerocapture corridor of a scenario to a target apoapsis, by bisection
//! on the entry flight-path angle (lift modulation, or drag modulation with a β ratio).

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;

use super::{CliError, ScenarioSource, write};
use crate::sim::aerocapture::{
    Corridor, CorridorError, CorridorLimit, CorridorMode, CorridorSearch, Exit,
};
use crate::sim::units::{deg_to_rad, j_m2_to_j_cm2, km_to_m, m_to_km, rad_to_deg, w_m2_to_w_cm2};

/// `edla corridor`.
#[derive(Debug, Args)]
pub struct CorridorArgs {
    /// The scenario: its entry state (the flight-path angle is what is searched), vehicle and
    /// planet.
    #[command(flatten)]
    pub source: ScenarioSource,
    /// The target apoapsis altitude (km).
    #[arg(long, value_name = "KM", allow_negative_numbers = true)]
    pub apoapsis_km: f64,
    /// The bisection's bracket of entry flight-path angles, steep then shallow (deg).
    #[arg(
        long,
        value_name = "STEEP,SHALLOW",
        value_delimiter = ',',
        allow_hyphen_values = true,
        default_values_t = [-30.0, -2.0]
    )]
    pub bracket_deg: Vec<f64>,
    /// The drag-modulation corridor (L/D = 0): β for the overshoot limit, β × R for the
    /// undershoot limit.
    #[arg(long)]
    pub drag_modulation: bool,
    /// β₂/β₁ of the drag modulation (> 1).
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub beta_ratio: Option<f64>,
    /// Write the corridor as JSON to this file.
    #[arg(long, value_name = "OUT")]
    pub json: Option<PathBuf>,
    /// Draw the corridor's figure into this PNG (1600×900): the exit apoapsis and peak g
    /// against the entry angle for both limits' configurations, the corridor shaded, and the
    /// two limit passes.
    #[cfg(feature = "render")]
    #[arg(long, value_name = "PNG")]
    pub png: Option<PathBuf>,
}

/// The largest target apoapsis (km): the core's.
const MAX_APOAPSIS_KM: f64 = crate::sim::aerocapture::MAX_TARGET_APOAPSIS_M / 1e3;

/// Runs `edla corridor`.
pub fn run(a: &CorridorArgs) -> Result<String, CliError> {
    let sc = a.source.load()?;
    let (c, solve_s, doc) = corridor_of(&sc, a)?;
    if let Some(p) = &a.json {
        write(
            p,
            "--json",
            &serde_json::to_string_pretty(&doc).unwrap_or_default(),
        )?;
    }
    #[allow(unused_mut)]
    let mut text = corridor_text(&sc.name, &c, solve_s, a.json.as_ref());
    #[cfg(feature = "render")]
    if let (Some(p), &[steep, shallow]) = (&a.png, &a.bracket_deg[..]) {
        corridor_png(&sc, &c, (deg_to_rad(steep), deg_to_rad(shallow)), p)?;
        let _ = writeln!(text, "wrote {}", p.display());
    }
    Ok(text)
}

/// The corridor of `sc` as `a` asks (its source, `--json` and `--png` aside): the corridor, the
/// solve time (s) and the JSON document `--json` writes. Errors name the flag at fault.
pub fn corridor_of(
    sc: &crate::sim::Scenario,
    a: &CorridorArgs,
) -> Result<(Corridor, f64, serde_json::Value), CliError> {
    corridor_until(sc, a, &mut || false)?.ok_or_else(|| CliError("cancelled".into()))
}

/// [`corridor_of`], asking `stop` after every pass of the bisection whether to give up (the
/// Python package hears Ctrl-C there); `None` when it did.
pub fn corridor_until(
    sc: &crate::sim::Scenario,
    a: &CorridorArgs,
    stop: &mut dyn FnMut() -> bool,
) -> Result<Option<(Corridor, f64, serde_json::Value)>, CliError> {
    if sc.world.model == crate::sim::world::PlanetModel::Flat {
        return Err(CliError(
            "corridor: an apoapsis needs a sphere: model = \"rotating\" or \"non-rotating\"".into(),
        ));
    }
    if !(a.apoapsis_km.is_finite() && a.apoapsis_km > 0.0 && a.apoapsis_km <= MAX_APOAPSIS_KM) {
        return Err(CliError(format!(
            "--apoapsis-km: {} is out of range: allowed (0, {MAX_APOAPSIS_KM}] km",
            a.apoapsis_km
        )));
    }
    let [steep, shallow] = a.bracket_deg[..] else {
        return Err(CliError(
            "--bracket-deg: give two angles, steep then shallow (e.g. -30,-2)".into(),
        ));
    };
    if !crate::sim::aerocapture::is_bracket((deg_to_rad(steep), deg_to_rad(shallow))) {
        return Err(CliError(format!(
            "--bracket-deg: {steep},{shallow}: give -90 < steep < shallow < 0 (deg)"
        )));
    }
    let mode = match (a.drag_modulation, a.beta_ratio) {
        (false, None) => {
            if sc.world.vehicle.lift_to_drag <= 0.0 {
                return Err(CliError(
                    "corridor: the vehicle has no lift to modulate (vehicle.lift_to_drag <= 0): give it L/D, or ask for --drag-modulation --beta-ratio R".into(),
                ));
            }
            CorridorMode::Lift
        }
        (false, Some(_)) => {
            return Err(CliError(
                "--beta-ratio: applies to --drag-modulation".into(),
            ));
        }
        (true, None) => {
            return Err(CliError(
                "--drag-modulation: needs --beta-ratio R (β₂/β₁ > 1)".into(),
            ));
        }
        (true, Some(r)) if !(r.is_finite() && r > 1.0 && r <= 100.0) => {
            return Err(CliError(format!(
                "--beta-ratio: {r} is out of range: allowed (1, 100]"
            )));
        }
        (true, Some(r)) => CorridorMode::DragModulation { beta_ratio: r },
    };
    let t0 = std::time::Instant::now();
    let mut search = CorridorSearch::new(
        sc,
        km_to_m(a.apoapsis_km),
        (deg_to_rad(steep), deg_to_rad(shallow)),
        mode,
    );
    let found = loop {
        if let Some(found) = search.step() {
            break found;
        }
        if stop() {
            return Ok(None);
        }
    };
    let c = found.map_err(|e| match e {
        CorridorError::NoLimitInBracket { limit, apoapsis_m } => CliError(format!(
            "--bracket-deg: {steep},{shallow} holds no {limit} limit: the exit apoapsis is {} at {steep}° and {} at {shallow}°, both on one side of the target {} km",
            apo_words(apoapsis_m.0),
            apo_words(apoapsis_m.1),
            a.apoapsis_km
        )),
    })?;
    let solve_s = t0.elapsed().as_secs_f64();
    let doc = corridor_json(&c, solve_s);
    Ok(Some((c, solve_s, doc)))
}

/// The corridor's figure, 1600×900, offscreen.
#[cfg(feature = "render")]
fn corridor_png(
    sc: &crate::sim::Scenario,
    c: &Corridor,
    bracket_rad: (f64, f64),
    path: &std::path::Path,
) -> Result<(), CliError> {
    use crate::render::{Figure, Theme, ThemeKind};
    let fig = Figure::corridor(
        sc,
        c,
        bracket_rad,
        Theme::new(ThemeKind::Light),
        crate::i18n::Lang::En,
    );
    super::render::write_figure_png(&fig, (1600, 900), path, "--png")
}

/// An exit apoapsis in words: its altitude, or that it escapes or never leaves.
fn apo_words(m: f64) -> String {
    if m == f64::INFINITY {
        "an escape (hyperbola)".into()
    } else if m == f64::NEG_INFINITY {
        "none (it stays in the atmosphere)".into()
    } else {
        format!("{:.1} km", m_to_km(m))
    }
}

fn limit_json(l: &CorridorLimit) -> serde_json::Value {
    let p = &l.pass;
    let exit = match p.exit {
        Exit::Orbit(e) | Exit::Escape(e) => serde_json::json!({
            "captured": matches!(p.exit, Exit::Orbit(_)),
            "apoapsis_km": e.apogee_alt_m.is_finite().then(|| m_to_km(e.apogee_alt_m)),
            "periapsis_km": m_to_km(e.perigee_alt_m),
            "eccentricity": e.eccentricity,
            "energy_j_kg": e.energy_j_kg,
        }),
        Exit::Inside(reason) => serde_json::json!({ "captured": false, "stop_reason": reason }),
    };
    serde_json::json!({
        "flight_path_deg": rad_to_deg(l.flight_path_rad),
        "peak_deceleration_g": p.peak_deceleration_g,
        "peak_heat_flux_w_cm2": w_m2_to_w_cm2(p.peak_heat_flux_w_m2),
        "heat_load_j_cm2": j_m2_to_j_cm2(p.heat_load_j_m2),
        "duration_s": p.duration_s,
        "exit": exit,
        "passes": l.iterations,
    })
}

/// The corridor as the JSON of `edla corridor --json`.
pub fn corridor_json(c: &Corridor, solve_s: f64) -> serde_json::Value {
    let mode = match c.mode {
        CorridorMode::Lift => serde_json::json!({ "kind": "lift" }),
        CorridorMode::DragModulation { beta_ratio } => {
            serde_json::json!({ "kind": "drag-modulation", "beta_ratio": beta_ratio })
        }
    };
    serde_json::json!({
        "target_apoapsis_km": m_to_km(c.target_apoapsis_m),
        "mode": mode,
        "overshoot_flight_path_deg": rad_to_deg(c.overshoot.flight_path_rad),
        "undershoot_flight_path_deg": rad_to_deg(c.undershoot.flight_path_rad),
        "width_deg": rad_to_deg(c.width_rad()),
        "tolerance_deg": 1e-6,
        "overshoot": limit_json(&c.overshoot),
        "undershoot": limit_json(&c.undershoot),
        "solve_time_s": solve_s,
    })
}

fn corridor_text(name: &str, c: &Corridor, solve_s: f64, json: Option<&PathBuf>) -> String {
    let mut o = String::new();
    let how = match c.mode {
        CorridorMode::Lift => "full lift down / full lift up".to_string(),
        CorridorMode::DragModulation { beta_ratio } => {
            format!("drag modulation, β / β × {beta_ratio}")
        }
    };
    let _ = writeln!(
        o,
        "{name}: aerocapture corridor to a {:.1} km apoapsis ({how}), {} passes in {:.3} s",
        m_to_km(c.target_apoapsis_m),
        c.overshoot.iterations + c.undershoot.iterations,
        solve_s
    );
    let _ = writeln!(
        o,
        "\n{:<11} {:>12} {:>10} {:>14} {:>14} {:>13} {:>14}",
        "limit",
        "γ (°)",
        "peak g",
        "peak q (W/cm²)",
        "load (J/cm²)",
        "apoapsis (km)",
        "periapsis (km)"
    );
    for (label, l) in [("overshoot", &c.overshoot), ("undershoot", &c.undershoot)] {
        let p = &l.pass;
        let (apo, peri) = match p.exit {
            Exit::Orbit(e) | Exit::Escape(e) => (
                apo_words(p.exit.apoapsis_m()),
                format!("{:.1}", m_to_km(e.perigee_alt_m)),
            ),
            Exit::Inside(_) => (apo_words(f64::NEG_INFINITY), "—".into()),
        };
        let _ = writeln!(
            o,
            "{label:<11} {:>12.6} {:>10.2} {:>14.1} {:>14.0} {apo:>13} {peri:>14}",
            rad_to_deg(l.flight_path_rad),
            p.peak_deceleration_g,
            w_m2_to_w_cm2(p.peak_heat_flux_w_m2),
            j_m2_to_j_cm2(p.heat_load_j_m2),
        );
    }
    let _ = writeln!(o, "\ncorridor width {:.4}°", rad_to_deg(c.width_rad()));
    if let Some(p) = json {
        let _ = writeln!(o, "wrote {}", p.display());
    }
    o
}
