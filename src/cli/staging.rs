//! `edla staging`: the optimal staging of a multistage rocket (lecture notes 3.5) by a Lagrange
//! multiplier, beside an equal split of the Δv and a single stage.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;

use super::{CliError, write};
use crate::sim::theory::staging::{self, StageSpec, Staging};

/// `edla staging`.
#[derive(Debug, Args)]
pub struct StagingArgs {
    /// The ideal Δv to give the payload (km/s).
    #[arg(long, value_name = "KM_S", allow_negative_numbers = true)]
    pub dv_km_s: f64,
    /// Specific impulse of each stage, bottom first (s), comma-separated.
    #[arg(
        long,
        value_name = "S,S,…",
        value_delimiter = ',',
        allow_negative_numbers = true,
        required = true
    )]
    pub isp_s: Vec<f64>,
    /// Structural ratio ε = m_s/(m_s + m_p) of each stage, bottom first, comma-separated.
    #[arg(
        long,
        value_name = "E,E,…",
        value_delimiter = ',',
        allow_negative_numbers = true,
        required = true
    )]
    pub structural: Vec<f64>,
    /// Payload (kg).
    #[arg(long, value_name = "KG", allow_negative_numbers = true)]
    pub payload_kg: f64,
    /// Write the solution as JSON to this file.
    #[arg(long, value_name = "OUT")]
    pub json: Option<PathBuf>,
}

/// The smallest structural ratio ε a stage may have.
const MIN_STRUCTURAL_RATIO: f64 = 1e-3;

fn check(flag: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<f64, CliError> {
    if v.is_finite() && v > lo && v < hi {
        Ok(v)
    } else {
        Err(CliError(format!(
            "{flag}: {v} is out of range: allowed ({lo}, {hi}){unit}"
        )))
    }
}

/// Runs `edla staging`.
pub fn run(a: &StagingArgs) -> Result<String, CliError> {
    let (doc, text) = solve(a)?;
    if let Some(p) = &a.json {
        let text =
            serde_json::to_string_pretty(&doc).map_err(|e| CliError(format!("--json: {e}")))?;
        write(p, "--json", &text)?;
    }
    Ok(text)
}

/// The staging problem of `a` solved (`a.json` aside): the JSON document `--json` writes and
/// the table for stdout. Errors name the flag at fault.
pub fn solve(a: &StagingArgs) -> Result<(serde_json::Value, String), CliError> {
    let dv = 1000.0 * check("--dv-km-s", a.dv_km_s, 0.0, 100.0, " km/s")?;
    let payload = check("--payload-kg", a.payload_kg, 0.0, 1e9, " kg")?;
    if a.isp_s.len() != a.structural.len() || a.isp_s.is_empty() || a.isp_s.len() > 8 {
        return Err(CliError(format!(
            "--isp-s and --structural: give one value per stage, 1 to 8 stages (got {} and {})",
            a.isp_s.len(),
            a.structural.len()
        )));
    }
    let mut stages = Vec::new();
    for (i, (&isp, &eps)) in a.isp_s.iter().zip(&a.structural).enumerate() {
        let isp = check(&format!("--isp-s (stage {})", i + 1), isp, 0.0, 1e4, " s")?;
        // Below 0.1 % structure a stage is not physical (flown stages have 3–20 %), and the
        // mass ratio 1/ε overflows as ε goes to zero.
        let flag = format!("--structural (stage {})", i + 1);
        if !(eps.is_finite() && (MIN_STRUCTURAL_RATIO..1.0).contains(&eps)) {
            return Err(CliError(format!(
                "{flag}: {eps} is out of range: allowed [{MIN_STRUCTURAL_RATIO}, 1)"
            )));
        }
        stages.push(StageSpec::from_isp(isp, eps));
    }
    let best = staging::optimal(dv, &stages, payload).map_err(|e| CliError(e.to_string()))?;
    let equal = staging::equal_split(dv, &stages, payload);
    let single = staging::optimal(dv, &stages[..1], payload).ok();
    let doc = serde_json::json!({
        "delta_v_m_s": dv,
        "payload_kg": payload,
        "lagrange_multiplier": best.lagrange_multiplier_s_m.map(|x| x * 1000.0),
        "lagrange_multiplier_unit": "s/km",
        "stages": best.stages,
        "liftoff_mass_kg": best.liftoff_mass_kg,
        "payload_fraction": best.payload_fraction,
        "equal_split": equal.as_ref().map(|s| serde_json::json!({
            "stages": s.stages,
            "liftoff_mass_kg": s.liftoff_mass_kg,
            "payload_fraction": s.payload_fraction,
        })),
        "single_stage": single.as_ref().map(|s| serde_json::json!({
            "liftoff_mass_kg": s.liftoff_mass_kg,
            "payload_fraction": s.payload_fraction,
        })),
    });
    Ok((
        doc,
        text(dv, payload, &best, equal.as_ref(), single.as_ref()),
    ))
}

fn table(o: &mut String, s: &Staging) {
    let _ = writeln!(
        o,
        "{:<6} {:>11} {:>14} {:>15} {:>15} {:>12}",
        "stage", "mass ratio", "step (kg)", "propellant (kg)", "structure (kg)", "Δv (m/s)"
    );
    for (i, p) in s.stages.iter().enumerate() {
        let _ = writeln!(
            o,
            "{:<6} {:>11.4} {:>14.1} {:>15.1} {:>15.1} {:>12.1}",
            i + 1,
            p.mass_ratio,
            p.mass_kg,
            p.propellant_kg,
            p.structural_kg,
            p.delta_v_m_s
        );
    }
    let _ = writeln!(
        o,
        "lift-off mass {:.1} kg, payload fraction {:.5}",
        s.liftoff_mass_kg, s.payload_fraction
    );
}

fn text(
    dv: f64,
    payload: f64,
    best: &Staging,
    equal: Option<&Staging>,
    single: Option<&Staging>,
) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "optimal staging for Δv = {:.3} km/s, payload {payload} kg (Lagrange multiplier; Curtis ch. 11)",
        dv / 1000.0
    );
    if let Some(eta) = best.lagrange_multiplier_s_m {
        let _ = writeln!(o, "η = {:.6} s/km\n", eta * 1000.0);
    }
    table(&mut o, best);
    match equal {
        Some(e) => {
            let _ = writeln!(
                o,
                "\nequal Δv split ({:.1} m/s per stage; the optimum when the stages are identical):",
                dv / best.stages.len() as f64
            );
            table(&mut o, e);
            let _ = writeln!(
                o,
                "the optimum saves {:.2} % of the lift-off mass",
                100.0 * (1.0 - best.liftoff_mass_kg / e.liftoff_mass_kg)
            );
        }
        None => {
            let _ = writeln!(o, "\nequal Δv split: out of reach for one of the stages");
        }
    }
    match single {
        Some(s) if best.stages.len() > 1 => {
            let _ = writeln!(
                o,
                "\none stage (the first's Isp and ε): lift-off {:.1} kg, payload fraction {:.5}: staging gains ×{:.2} in payload fraction",
                s.liftoff_mass_kg,
                s.payload_fraction,
                best.payload_fraction / s.payload_fraction
            );
        }
        Some(_) => {}
        None => {
            let _ = writeln!(
                o,
                "\none stage (the first's Isp and ε) cannot reach {:.3} km/s at all",
                dv / 1000.0
            );
        }
    }
    o
}
