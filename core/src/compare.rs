//! Comparisons of one scenario flown several ways: the lecture notes' particular cases
//! (rotating, non-rotating, flat; 1.4) and gliding against ballistic entry (2.8).

use serde::Serialize;

use super::scenario::Scenario;
use super::trajectory::Trajectory;
use super::units::{j_m2_to_j_cm2, m_to_km, w_m2_to_w_cm2};
use super::vehicle::Bank;
use super::world::PlanetModel;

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

/// What a compared run is: one of the particular cases, or the vehicle flown at an L/D with
/// the lift up (0: ballistic). The edges name it (`edla::words::run_label_in`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RunLabel {
    /// The scenario flown with this form of the equations.
    Model(PlanetModel),
    /// The scenario's vehicle flown at this L/D with the lift vector up (σ = 0).
    Lift {
        /// The L/D flown (0: ballistic).
        lift_to_drag: f64,
    },
}

/// Which comparison: the particular cases, or gliding against ballistic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ComparisonKind {
    /// The lecture notes' particular cases (1.4): rotating, non-rotating, flat.
    Models,
    /// Gliding against ballistic entry (2.8): same vehicle, same entry state.
    GlideVsBallistic,
}

/// A comparison: the runs (the first is the reference).
pub struct Comparison {
    /// What is compared.
    pub kind: ComparisonKind,
    /// What each run is and its trajectory; the first is the reference.
    pub runs: Vec<(RunLabel, Trajectory)>,
}

impl Comparison {
    /// The outcomes, in run order, each run named by `name`.
    pub fn outcomes(&self, name: impl Fn(&RunLabel) -> String) -> Vec<Outcome> {
        self.runs
            .iter()
            .map(|(l, t)| Outcome::of(name(l), t))
            .collect()
    }
}

/// The scenario flown with each form of the equations, rotating first (the reference).
pub fn models(sc: &Scenario) -> Comparison {
    Comparison {
        kind: ComparisonKind::Models,
        runs: PlanetModel::ALL
            .into_iter()
            .map(|m| (RunLabel::Model(m), sc.with_model(m).run()))
            .collect(),
    }
}

/// L/D of the gliding counterpart of a ballistic vehicle: 0.3, the hypersonic L/D of the
/// lunar-return capsules (Apollo), the lowest that makes a lifting entry.
pub const COUNTERPART_LIFT_TO_DRAG: f64 = 0.3;

/// The other side of gliding against ballistic for the scenario's own run, to overlay on it: the
/// ballistic version of a lifting vehicle, or a gliding version (L/D 0.3, lift up) of a ballistic
/// one; with the L/D flown.
pub fn glide_counterpart(sc: &Scenario) -> (RunLabel, Trajectory) {
    let ld = if sc.world.vehicle.lift_to_drag != 0.0 {
        0.0
    } else {
        COUNTERPART_LIFT_TO_DRAG
    };
    (RunLabel::Lift { lift_to_drag: ld }, fly_with_lift(sc, ld))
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
    // A glide needs lift: the positive part of the parameter table's L/D range.
    let row = &crate::params::VEHICLE_LIFT_TO_DRAG;
    let glide = crate::params::Range {
        lo: 0.0,
        lo_open: true,
        hi: row.range.hi,
    };
    if !glide.contains(ld) {
        return Err(format!(
            "lift_to_drag: {ld} is out of range for a glide: allowed (0, {}] (the scenario's vehicle.lift_to_drag, or --lift-to-drag)",
            row.range.hi
        ));
    }
    Ok(Comparison {
        kind: ComparisonKind::GlideVsBallistic,
        runs: vec![
            (RunLabel::Lift { lift_to_drag: 0.0 }, fly_with_lift(sc, 0.0)),
            (RunLabel::Lift { lift_to_drag: ld }, fly_with_lift(sc, ld)),
        ],
    })
}
