//! Comparisons of one scenario flown several ways: the lecture notes' particular cases
//! (rotating, non-rotating, flat; 1.4) and gliding against ballistic entry (2.8).

use serde::Serialize;

use super::scenario::Scenario;
use super::trajectory::Trajectory;
use super::units::{j_m2_to_j_cm2, m_to_km, w_m2_to_w_cm2};
use super::vehicle::Bank;
use super::world::PlanetModel;
use crate::i18n::{Lang, model_in, tr, trf};

/// The outcomes compared (edge units).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Outcome {
    /// What was flown (`rotating`, `ballistic`, …).
    pub label: String,
    /// Peak sensed deceleration (g).
    pub peak_deceleration_g: f64,
    /// Peak convective heat flux (W/cm²).
    pub peak_heat_flux_w_cm2: f64,
    /// Convective heat load (J/cm²).
    pub heat_load_j_cm2: f64,
    /// Downrange at the stop (km).
    pub range_km: f64,
    /// Duration (s).
    pub time_s: f64,
    /// Why the run ended.
    pub stop_reason: String,
}

impl Outcome {
    /// The outcome of a run.
    pub fn of(label: impl Into<String>, t: &Trajectory) -> Self {
        let s = &t.summary;
        Self {
            label: label.into(),
            peak_deceleration_g: s.peak_deceleration.value,
            peak_heat_flux_w_cm2: w_m2_to_w_cm2(s.peak_heat_flux.value),
            heat_load_j_cm2: j_m2_to_j_cm2(s.heat_load_j_m2),
            range_km: m_to_km(s.final_sample.downrange_m),
            time_s: s.final_sample.t_s,
            stop_reason: t.stop_reason.id().to_string(),
        }
    }

    /// The five compared values with their names.
    pub fn values(&self) -> [(&'static str, f64); 5] {
        [
            ("peak_deceleration_g", self.peak_deceleration_g),
            ("peak_heat_flux_w_cm2", self.peak_heat_flux_w_cm2),
            ("heat_load_j_cm2", self.heat_load_j_cm2),
            ("range_km", self.range_km),
            ("time_s", self.time_s),
        ]
    }

    /// Percent differences of each value from `reference`'s.
    pub fn differences_percent(&self, reference: &Outcome) -> Vec<(&'static str, f64)> {
        self.values()
            .iter()
            .zip(reference.values())
            .map(|(&(k, v), (_, r))| (k, if r != 0.0 { 100.0 * (v - r) / r } else { 0.0 }))
            .collect()
    }
}

/// A comparison: the runs (the first is the reference) and their outcomes.
pub struct Comparison {
    /// What is compared.
    pub title: String,
    /// Label and trajectory of each run; the first is the reference.
    pub runs: Vec<(String, Trajectory)>,
}

impl Comparison {
    /// The outcomes, in run order.
    pub fn outcomes(&self) -> Vec<Outcome> {
        self.runs.iter().map(|(l, t)| Outcome::of(l, t)).collect()
    }

    /// The comparison as JSON: outcomes and percent differences from the first run.
    pub fn to_json(&self) -> serde_json::Value {
        let o = self.outcomes();
        let reference = o[0].clone();
        serde_json::json!({
            "comparison": self.title,
            "reference": reference.label,
            "runs": o.iter().map(|x| serde_json::json!({
                "label": x.label,
                "outcome": x,
                "difference_percent": x.differences_percent(&reference)
                    .into_iter()
                    .map(|(k, v)| (k.to_string(), serde_json::json!(v)))
                    .collect::<serde_json::Map<_, _>>(),
            })).collect::<Vec<_>>(),
        })
    }
}

/// The scenario flown with each form of the equations, rotating first (the reference).
pub fn models(sc: &Scenario) -> Comparison {
    Comparison {
        title: "the lecture notes' particular cases (1.4): rotating, non-rotating, flat".into(),
        runs: PlanetModel::ALL
            .into_iter()
            .map(|m| (m.id().to_string(), sc.with_model(m).run()))
            .collect(),
    }
}

/// L/D of the gliding counterpart of a ballistic vehicle: 0.3, the hypersonic L/D of the
/// lunar-return capsules (Apollo), the lowest that makes a lifting entry.
pub const COUNTERPART_LIFT_TO_DRAG: f64 = 0.3;

/// The other side of gliding against ballistic for the scenario's own run, to overlay on it: the
/// ballistic version of a lifting vehicle, or a gliding version (L/D 0.3, lift up) of a ballistic
/// one.
pub fn glide_counterpart(sc: &Scenario) -> (String, Trajectory) {
    let ld = if sc.world.vehicle.lift_to_drag != 0.0 {
        0.0
    } else {
        COUNTERPART_LIFT_TO_DRAG
    };
    (counterpart_label(Lang::En, ld), fly_with_lift(sc, ld))
}

/// The name of the run flown at L/D `ld` with the lift up, in `lang`: ballistic at 0, else
/// gliding.
pub fn counterpart_label(lang: Lang, ld: f64) -> String {
    if ld == 0.0 {
        tr(lang, "figure.ballistic_run").to_string()
    } else {
        trf(lang, "figure.gliding_run", &[("ld", &ld)])
    }
}

/// An overlay's label (a model's id, or a counterpart's English label) in `lang`; any other
/// label as it is.
pub fn overlay_label_in(lang: Lang, label: &str) -> String {
    if let Some(m) = crate::sim::world::PlanetModel::by_id(label) {
        return model_in(lang, m.id()).to_string();
    }
    for ld in [0.0, COUNTERPART_LIFT_TO_DRAG] {
        if label == counterpart_label(Lang::En, ld) {
            return counterpart_label(lang, ld);
        }
    }
    label.to_string()
}

/// The scenario flown with L/D `ld` and the lift vector up.
fn fly_with_lift(sc: &Scenario, ld: f64) -> Trajectory {
    let mut s = sc.clone();
    s.world.vehicle.lift_to_drag = ld;
    s.world.vehicle.bank = Bank::Constant(0.0);
    s.run()
}

/// The same vehicle and entry state flown ballistic (L/D = 0) and gliding at `lift_to_drag`
/// with the lift vector up (σ = 0); ballistic first (the reference). `lift_to_drag`: the
/// scenario's when `None`; it must be positive.
pub fn glide_vs_ballistic(sc: &Scenario, lift_to_drag: Option<f64>) -> Result<Comparison, String> {
    let ld = lift_to_drag.unwrap_or(sc.world.vehicle.lift_to_drag);
    if !(ld.is_finite() && ld > 0.0 && ld <= 5.0) {
        return Err(format!(
            "lift_to_drag: {ld} is out of range for a glide: allowed (0, 5] (the scenario's vehicle.lift_to_drag, or --lift-to-drag)"
        ));
    }
    Ok(Comparison {
        title: "gliding against ballistic entry (2.8): same vehicle, same entry state".into(),
        runs: vec![
            (counterpart_label(Lang::En, 0.0), fly_with_lift(sc, 0.0)),
            (counterpart_label(Lang::En, ld), fly_with_lift(sc, ld)),
        ],
    })
}
