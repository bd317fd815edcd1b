//! Validation of `[dispersions]`: the number of runs, the seed, and one spread per input.

use super::{ScenarioError, ScenarioFile, SpreadFile};
use crate::dispersion::{Dispersions, MAX_RUNS, Parameter, Spread};

pub use crate::dispersion::DEFAULT_RUNS;

impl ScenarioFile {
    /// The Monte Carlo, if the file has `[dispersions]`.
    pub(super) fn dispersions(&self) -> Result<Option<Dispersions>, ScenarioError> {
        let Some(d) = &self.dispersions else {
            return Ok(None);
        };
        let runs = d.runs.unwrap_or(DEFAULT_RUNS as u64);
        if runs == 0 || runs > MAX_RUNS as u64 {
            return Err(ScenarioError::new(
                "dispersions.runs",
                "out_of_range",
                &[("value", &runs), ("range", &format!("[1, {MAX_RUNS}]"))],
            ));
        }
        let given: [(Parameter, Option<SpreadFile>); 12] = [
            (Parameter::Speed, d.speed_km_s),
            (Parameter::FlightPath, d.flight_path_deg),
            (Parameter::Heading, d.heading_deg),
            (Parameter::Latitude, d.latitude_deg),
            (Parameter::Longitude, d.longitude_deg),
            (Parameter::Mass, d.mass_kg),
            (Parameter::DragCoefficient, d.drag_coefficient_factor),
            (Parameter::LiftToDrag, d.lift_to_drag),
            (Parameter::Bank, d.bank_deg),
            (Parameter::NoseRadius, d.nose_radius_m),
            (Parameter::DensityFactor, d.density_factor),
            (Parameter::DensityGradient, d.density_factor_per_100km),
        ];
        let mut spreads = Vec::new();
        for (p, f) in given {
            let Some(f) = f else { continue };
            let key = format!("dispersions.{}", p.key());
            let spread = match (f.normal, f.uniform) {
                (Some(s), None) => Spread::Normal(check(&format!("{key}.normal"), s, p)?),
                (None, Some(w)) => Spread::Uniform(check(&format!("{key}.uniform"), w, p)?),
                (Some(_), Some(_)) => {
                    return Err(ScenarioError::new(
                        key,
                        "dispersions.two_distributions",
                        &[],
                    ));
                }
                (None, None) => {
                    return Err(ScenarioError::new(
                        key,
                        "dispersions.missing_distribution",
                        &[],
                    ));
                }
            };
            spreads.push((p, spread));
        }
        Ok(Some(Dispersions {
            runs: runs as usize,
            seed: d.seed.unwrap_or(1),
            spreads,
        }))
    }
}

/// A spread's width: finite, ≥ 0, and at most its parameter's spread limit (the parameter
/// table's, a bound that keeps the input meaningful).
fn check(key: &str, v: f64, p: Parameter) -> Result<f64, ScenarioError> {
    let max = p.param().spread_max.unwrap_or(0.0);
    if v.is_finite() && (0.0..=max).contains(&v) {
        Ok(v)
    } else {
        Err(ScenarioError::new(
            key,
            "dispersions.spread_out_of_range",
            &[
                ("value", &crate::params::number(v)),
                ("max", &crate::params::number(max)),
            ],
        ))
    }
}
