//! `edla theory` and `edla compare`: the closed forms beside the numbers, and the scenario flown
//! several ways.

use crate::i18n::Lang;
use crate::words::{self, StopReasonWords, TheoryWords};
use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;

use super::{CliError, ScenarioSource, write};
use crate::sim::compare::{self, Comparison};
use crate::sim::theory::report::TheoryReport;
use crate::sim::units::m_to_km;

/// `edla theory`.
#[derive(Debug, Args)]
pub struct TheoryArgs {
    /// The scenario.
    #[command(flatten)]
    pub source: ScenarioSource,
    /// Write the report as JSON to this file.
    #[arg(long, value_name = "OUT")]
    pub json: Option<PathBuf>,
}

/// `edla compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The scenario.
    #[command(flatten)]
    pub source: ScenarioSource,
    /// The lecture notes' particular cases: rotating, non-rotating and flat.
    #[arg(
        long,
        conflicts_with = "glide_vs_ballistic",
        required_unless_present = "glide_vs_ballistic"
    )]
    pub models: bool,
    /// Ballistic against gliding entry of the same vehicle.
    #[arg(long)]
    pub glide_vs_ballistic: bool,
    /// The glide's L/D (default: the scenario's).
    #[arg(long, value_name = "L/D", requires = "glide_vs_ballistic")]
    pub lift_to_drag: Option<f64>,
    /// Write the comparison as JSON to this file.
    #[arg(long, value_name = "OUT")]
    pub json: Option<PathBuf>,
}

/// Runs `edla theory`.
pub fn run_theory(a: &TheoryArgs) -> Result<String, CliError> {
    let sc = a.source.load()?;
    let traj = sc.run();
    let rep = TheoryReport::of(&traj);
    if let Some(p) = &a.json {
        let text = serde_json::to_string_pretty(&words::TheoryJson::of(&rep))
            .map_err(|e| CliError(format!("--json: {e}")))?;
        write(p, "--json", &text)?;
    }
    Ok(theory_text(&sc.name, &rep, traj.stop_reason.describe()))
}

/// The report as a table.
pub fn theory_text(name: &str, rep: &TheoryReport, stop: String) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{name}: closed form against the numerical solution ({stop})"
    );
    if rep.regime == "none" {
        let _ = writeln!(o, "no closed form applies");
    } else {
        let _ = writeln!(o, "closed form: {} — {}", rep.regime, rep.source);
        let _ = writeln!(o, "assumes: {}", rep.assumptions_in(Lang::En));
        if let Some(f) = &rep.fit {
            let _ = writeln!(
                o,
                "exponential atmosphere: ρ0 = {:.4e} kg/m³, H = {:.3} km ({})",
                f.surface_density_kg_m3,
                m_to_km(f.scale_height_m),
                f.method
            );
        }
        let _ = writeln!(
            o,
            "\n{:<32} {:>14} {:>14} {:>12}",
            "quantity", "closed form", "numerical", "difference"
        );
        for r in &rep.rows {
            let _ = writeln!(
                o,
                "{:<32} {:>14.4} {:>14.4} {:>11.2}%",
                r.quantity, r.closed_form, r.numerical, r.difference_percent
            );
        }
    }
    for n in rep.notes_in(Lang::En) {
        let _ = writeln!(o, "note: {n}");
    }
    o
}

/// Runs `edla compare`.
pub fn run_compare(a: &CompareArgs) -> Result<String, CliError> {
    let sc = a.source.load()?;
    let cmp = if a.glide_vs_ballistic {
        compare::glide_vs_ballistic(&sc, a.lift_to_drag)
            .map_err(|e| CliError(format!("--lift-to-drag: {e}")))?
    } else {
        compare::models(&sc)
    };
    if let Some(p) = &a.json {
        let text = serde_json::to_string_pretty(&words::comparison_json(&cmp))
            .map_err(|e| CliError(format!("--json: {e}")))?;
        write(p, "--json", &text)?;
    }
    Ok(compare_text(&sc.name, &cmp))
}

/// The comparison as a table: outcomes, then differences from the first run.
pub fn compare_text(name: &str, cmp: &Comparison) -> String {
    let o = words::comparison_outcomes(cmp);
    let mut t = String::new();
    let _ = writeln!(t, "{name}: {}", words::comparison_title(cmp.kind));
    let _ = writeln!(
        t,
        "\n{:<28} {:>10} {:>12} {:>12} {:>11} {:>10}  stop",
        "run", "peak (g)", "q (W/cm²)", "Q (J/cm²)", "range (km)", "time (s)"
    );
    for x in &o {
        let _ = writeln!(
            t,
            "{:<28} {:>10.3} {:>12.2} {:>12.1} {:>11.1} {:>10.1}  {}",
            x.label,
            x.peak_deceleration_g,
            x.peak_heat_flux_w_cm2,
            x.heat_load_j_cm2,
            x.range_km,
            x.time_s,
            x.stop_reason
        );
    }
    let _ = writeln!(t, "\ndifference from {} (%)", o[0].label);
    for x in &o[1..] {
        let d = x.differences_percent(&o[0]);
        let _ = writeln!(
            t,
            "{:<28} {:>9.2}% {:>11.2}% {:>11.2}% {:>10.2}% {:>9.2}%",
            x.label, d[0].1, d[1].1, d[2].1, d[3].1, d[4].1
        );
    }
    t
}
