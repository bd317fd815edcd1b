//! Validation of `[target]` and of an entry vehicle's `[guidance]` (the closed-loop entry
//! guidance), and the design of its reference trajectory from the nominal flight.

use std::sync::Arc;

use super::checks::{below_start_speed, choice, required};
use super::{Scenario, ScenarioError, ScenarioFile};
use crate::guidance::entry::{
    Aim, EntryGuidance, EntryLaw, PredictedRange, Predictor, RangeControl, Reference, Target,
    TargetSteering, Unreachable,
};
use crate::math::DetMath;
use crate::params::{self as P, Param};
use crate::trajectory::Trajectory;
use crate::units::{m_to_km, rad_to_deg};
use crate::vehicle::Bank;
use crate::world::PlanetModel;

mod aerocapture;
use aerocapture::predictor_model;

/// The `[guidance] kind`s of an entry vehicle.
pub const ENTRY_GUIDANCE_KINDS: [&str; 4] = ["msl", "apollo", "predictor-corrector", "aerocapture"];

/// MSL's defaults (Mendeck & Craig, AIAA 2011-6639): range control from 0.2 g₀ of drag,
/// heading alignment below 1.1 km/s. The bank limits (20°/s, 5°/s²), the 1 s cycle, Apollo's
/// over-control gain 4, the heading alignment's gain 8 (degrees of bank per degree of heading error) within ±30° and the corridor
/// (25 km at entry narrowing to 3 km) are this file's choices, stated in the scenario's
/// guidance section of the JSON.
const DEFAULT_BANK_RATE_DEG_S: f64 = 20.0;
const DEFAULT_BANK_ACCELERATION_DEG_S2: f64 = 5.0;
const DEFAULT_CYCLE_S: f64 = 1.0;
const DEFAULT_OVERCONTROL_GAIN: f64 = 4.0;
const DEFAULT_RANGE_CONTROL_START_G: f64 = 0.2;
const DEFAULT_HEADING_ALIGNMENT_SPEED_KM_S: f64 = 1.1;
/// Apollo's final phase: range control from the 0.05 g discrete (Moseley 1969), no heading
/// alignment.
const APOLLO_RANGE_CONTROL_START_G: f64 = 0.05;
const DEFAULT_HEADING_ALIGNMENT_GAIN: f64 = 8.0;
const HEADING_ALIGNMENT_MAX_BANK_DEG: f64 = 30.0;
const DEFAULT_CORRIDOR_ENTRY_KM: f64 = 25.0;
const DEFAULT_CORRIDOR_FINAL_KM: f64 = 3.0;
/// The numerical laws' defaults, this file's choices: the predictor's 2 s step (the miss it
/// predicts differs from the full propagation's by well under the corrector's tolerance:
/// test `predictor_matches_the_full_propagation`), the predictor-corrector's final bank of
/// 60° at 10 km (a parachute deploy's altitude at Mars), the density filter's gain 0.1 per
/// cycle (a time constant of ten cycles), the aerocapture's plane deadband of 0.5°.
const DEFAULT_PREDICTOR_STEP_S: f64 = 2.0;
const DEFAULT_FINAL_BANK_DEG: f64 = 60.0;
const DEFAULT_FINAL_ALTITUDE_KM: f64 = 10.0;
const DEFAULT_DENSITY_FILTER_GAIN: f64 = 0.1;
const DEFAULT_PLANE_DEADBAND_DEG: f64 = 0.5;

/// The keys only some kinds read, with the kinds that read them.
const KIND_KEYS: [(&str, &[&str]); 12] = [
    ("guidance.overcontrol_gain", &["msl"]),
    (
        "guidance.range_control_start_g",
        &["msl", "predictor-corrector"],
    ),
    (
        "guidance.heading_alignment_speed_km_s",
        &["msl", "predictor-corrector"],
    ),
    (
        "guidance.heading_alignment_gain",
        &["msl", "predictor-corrector"],
    ),
    (
        "guidance.crossrange_corridor_entry_km",
        &["msl", "predictor-corrector"],
    ),
    (
        "guidance.crossrange_corridor_final_km",
        &["msl", "predictor-corrector"],
    ),
    ("guidance.final_bank_deg", &["predictor-corrector"]),
    ("guidance.final_altitude_km", &["predictor-corrector"]),
    (
        "guidance.density_filter_gain",
        &["predictor-corrector", "aerocapture"],
    ),
    ("guidance.target_apoapsis_km", &["aerocapture"]),
    ("guidance.target_periapsis_km", &["aerocapture"]),
    ("guidance.plane_deadband_deg", &["aerocapture"]),
];

/// A row's value in SI: the file's (checked against the row's range) or the default.
fn si(p: &Param, v: Option<f64>, default: f64) -> Result<f64, ScenarioError> {
    Ok(p.conversion.to_si(p.check(v.unwrap_or(default))?))
}

impl ScenarioFile {
    /// Whether `[guidance]` is an entry vehicle's (its kind one of [`ENTRY_GUIDANCE_KINDS`]).
    pub fn has_entry_guidance(&self) -> bool {
        self.stages.is_none()
            && self
                .guidance
                .as_ref()
                .and_then(|g| g.kind.as_deref())
                .is_some_and(|k| ENTRY_GUIDANCE_KINDS.contains(&k))
    }

    /// `[target]` in SI, checked (its speed below the start speed `start_speed_km_s`; a point
    /// on a sphere, so not over the flat model).
    pub(super) fn target(
        &self,
        start_speed_km_s: f64,
        model: PlanetModel,
    ) -> Result<Option<Target>, ScenarioError> {
        let Some(t) = &self.target else {
            return Ok(None);
        };
        if model == PlanetModel::Flat {
            return Err(ScenarioError::new(
                "target",
                "guidance.target_on_flat_model",
                &[],
            ));
        }
        let lat = required(
            "target.latitude_deg",
            t.latitude_deg,
            "guidance.missing_latitude",
        )?;
        let lon = required(
            "target.longitude_deg",
            t.longitude_deg,
            "guidance.missing_longitude",
        )?;
        let speed_m_s = match t.speed_km_s {
            Some(v) => Some(P::TARGET_SPEED.conversion.to_si(below_start_speed(
                P::TARGET_SPEED.key,
                v,
                start_speed_km_s,
            )?)),
            None => None,
        };
        Ok(Some(Target {
            lat_rad: P::TARGET_LATITUDE
                .conversion
                .to_si(P::TARGET_LATITUDE.check(lat)?),
            lon_rad: P::TARGET_LONGITUDE
                .conversion
                .to_si(P::TARGET_LONGITUDE.check(lon)?),
            speed_m_s,
        }))
    }

    /// An entry vehicle's closed-loop guidance for the validated scenario `sc` (its target
    /// set), with the reference designed from its nominal flight, or `reuse`d (a flight
    /// computer's load: designed once for the nominal, flown whatever the day brings). `None`
    /// without one.
    pub(super) fn entry_guidance(
        &self,
        sc: &Scenario,
        reuse: Option<&Reference>,
    ) -> Result<Option<EntryGuidance>, ScenarioError> {
        if !self.has_entry_guidance() {
            return Ok(None);
        }
        let g = self.guidance.as_ref().expect("has_entry_guidance");
        let kind = choice(
            "guidance.kind",
            g.kind.as_deref().unwrap_or_default(),
            &ENTRY_GUIDANCE_KINDS,
        )?;
        let kind_q = format!("{kind:?}");
        for (key, given) in [
            (
                "guidance.pitch_over_altitude_km",
                g.pitch_over_altitude_km.is_some(),
            ),
            ("guidance.pitch_over_time_s", g.pitch_over_time_s.is_some()),
            (
                "guidance.pitch_over_speed_m_s",
                g.pitch_over_speed_m_s.is_some(),
            ),
            (
                "guidance.pitch_over_flight_path_deg",
                g.pitch_over_flight_path_deg.is_some(),
            ),
            ("guidance.pitch_table", g.pitch_table.is_some()),
            ("guidance.upper_stage_law", g.upper_stage_law.is_some()),
            ("guidance.upper_from_stage", g.upper_from_stage.is_some()),
            (
                "guidance.target_altitude_km",
                g.target_altitude_km.is_some(),
            ),
            ("guidance.upper_pitch_deg", g.upper_pitch_deg.is_some()),
        ] {
            if given {
                return Err(ScenarioError::new(
                    key,
                    "guidance.launch_key_on_entry",
                    &[("kind", &kind_q)],
                ));
            }
        }
        let v = &sc.world.vehicle;
        if v.lift_to_drag == 0.0 {
            return Err(ScenarioError::new(
                "guidance.kind",
                "guidance.vehicle_without_lift",
                &[("kind", &kind_q)],
            ));
        }
        let file_vehicle = self.vehicle.clone().unwrap_or_default();
        for (key, given) in [
            ("vehicle.bank_deg", file_vehicle.bank_deg.is_some()),
            (
                "vehicle.bank_schedule_time",
                file_vehicle.bank_schedule_time.is_some(),
            ),
            (
                "vehicle.bank_schedule_speed",
                file_vehicle.bank_schedule_speed.is_some(),
            ),
        ] {
            if given {
                return Err(ScenarioError::new(
                    key,
                    "guidance.bank_flown_by_guidance",
                    &[("kind", &kind_q), ("key", &key)],
                ));
            }
        }
        let given = |key: &str| -> bool {
            match key {
                "guidance.overcontrol_gain" => g.overcontrol_gain.is_some(),
                "guidance.range_control_start_g" => g.range_control_start_g.is_some(),
                "guidance.heading_alignment_speed_km_s" => g.heading_alignment_speed_km_s.is_some(),
                "guidance.heading_alignment_gain" => g.heading_alignment_gain.is_some(),
                "guidance.crossrange_corridor_entry_km" => g.crossrange_corridor_entry_km.is_some(),
                "guidance.crossrange_corridor_final_km" => g.crossrange_corridor_final_km.is_some(),
                "guidance.final_bank_deg" => g.final_bank_deg.is_some(),
                "guidance.final_altitude_km" => g.final_altitude_km.is_some(),
                "guidance.density_filter_gain" => g.density_filter_gain.is_some(),
                "guidance.target_apoapsis_km" => g.target_apoapsis_km.is_some(),
                "guidance.target_periapsis_km" => g.target_periapsis_km.is_some(),
                _ => g.plane_deadband_deg.is_some(),
            }
        };
        for (key, kinds) in KIND_KEYS {
            if given(key) && !kinds.contains(&kind) {
                return Err(other_kind_error(key, kinds, &kind_q));
            }
        }
        let max_deceleration_m_s2 = match g.max_deceleration_g {
            Some(x) => Some(si(&P::GUIDANCE_MAX_DECELERATION, Some(x), x)?),
            None => None,
        };
        let predictor = Predictor {
            step_s: si(
                &P::GUIDANCE_PREDICTOR_STEP,
                g.predictor_step_s,
                DEFAULT_PREDICTOR_STEP_S,
            )?,
            max_time_s: sc.stop.time_s,
        };
        let filter_gain = si(
            &P::GUIDANCE_DENSITY_FILTER_GAIN,
            g.density_filter_gain,
            DEFAULT_DENSITY_FILTER_GAIN,
        )?;
        let law = match kind {
            "aerocapture" => EntryLaw::Aerocapture(self.apoapsis_control(sc, predictor)?),
            _ => {
                let steering = self.steering(sc)?;
                if kind == "msl" || kind == "apollo" {
                    if g.predictor_step_s.is_some() {
                        return Err(other_kind_error(
                            "guidance.predictor_step_s",
                            &["predictor-corrector", "aerocapture"],
                            &kind_q,
                        ));
                    }
                    return self
                        .range_control(sc, steering, reuse, max_deceleration_m_s2)
                        .map(Some);
                }
                EntryLaw::PredictorCorrector(PredictedRange {
                    steering,
                    range_control_start_m_s2: si(
                        &P::GUIDANCE_RANGE_CONTROL_START,
                        g.range_control_start_g,
                        DEFAULT_RANGE_CONTROL_START_G,
                    )?,
                    final_bank_rad: si(
                        &P::GUIDANCE_FINAL_BANK,
                        g.final_bank_deg,
                        DEFAULT_FINAL_BANK_DEG,
                    )?,
                    final_altitude_m: si(
                        &P::GUIDANCE_FINAL_ALTITUDE,
                        g.final_altitude_km,
                        DEFAULT_FINAL_ALTITUDE_KM,
                    )?,
                    predictor,
                    model: predictor_model(sc),
                })
            }
        };
        self.with_limits(
            law,
            max_deceleration_m_s2,
            (filter_gain > 0.0).then_some(filter_gain),
        )
        .map(Some)
    }

    /// The guidance flying `law` with the file's bank limits and cycle, the g-limit
    /// `max_deceleration_m_s2` and the density filter's gain.
    fn with_limits(
        &self,
        law: EntryLaw,
        max_deceleration_m_s2: Option<f64>,
        density_filter_gain: Option<f64>,
    ) -> Result<EntryGuidance, ScenarioError> {
        let g = self.guidance.as_ref().expect("has_entry_guidance");
        Ok(EntryGuidance {
            law,
            max_bank_rate_rad_s: si(
                &P::GUIDANCE_BANK_RATE,
                g.bank_rate_deg_s,
                DEFAULT_BANK_RATE_DEG_S,
            )?,
            max_bank_accel_rad_s2: si(
                &P::GUIDANCE_BANK_ACCELERATION,
                g.bank_acceleration_deg_s2,
                DEFAULT_BANK_ACCELERATION_DEG_S2,
            )?,
            cycle_s: si(&P::GUIDANCE_CYCLE, g.cycle_s, DEFAULT_CYCLE_S)?,
            max_deceleration_m_s2,
            density_filter_gain,
        })
    }

    /// The target steering of a law that flies to `[target]`: the target, its speed, the
    /// corridor and the heading alignment.
    fn steering(&self, sc: &Scenario) -> Result<TargetSteering, ScenarioError> {
        let g = self.guidance.as_ref().expect("has_entry_guidance");
        let kind = g.kind.as_deref().unwrap_or_default();
        let target = sc.world.target.ok_or_else(|| {
            ScenarioError::new(
                "target",
                "guidance.missing_target",
                &[("kind", &format!("{kind:?}"))],
            )
        })?;
        let target_speed_m_s = target.speed_m_s.ok_or_else(|| {
            ScenarioError::new("target.speed_km_s", "guidance.missing_target_speed", &[])
        })?;
        let corridor = (
            si(
                &P::GUIDANCE_CORRIDOR_ENTRY,
                g.crossrange_corridor_entry_km,
                DEFAULT_CORRIDOR_ENTRY_KM,
            )?,
            si(
                &P::GUIDANCE_CORRIDOR_FINAL,
                g.crossrange_corridor_final_km,
                DEFAULT_CORRIDOR_FINAL_KM,
            )?,
        );
        let r = sc.world.planet.radius_m;
        Ok(TargetSteering {
            target,
            target_speed_m_s,
            heading_alignment_speed_m_s: match (kind, g.heading_alignment_speed_km_s) {
                // Apollo flies no heading alignment unless the file asks for one.
                ("apollo", None) => 0.0,
                (_, v) => si(
                    &P::GUIDANCE_HEADING_ALIGNMENT_SPEED,
                    v,
                    DEFAULT_HEADING_ALIGNMENT_SPEED_KM_S,
                )?,
            },
            heading_alignment_gain: si(
                &P::GUIDANCE_HEADING_ALIGNMENT_GAIN,
                g.heading_alignment_gain,
                DEFAULT_HEADING_ALIGNMENT_GAIN,
            )?,
            heading_alignment_max_bank_rad: crate::units::deg_to_rad(
                HEADING_ALIGNMENT_MAX_BANK_DEG,
            ),
            corridor_rad: (corridor.0 / r, corridor.1 / r),
            start_speed_m_s: sc.start.speed_m_s,
        })
    }

    /// MSL's guidance for `sc` with its `steering`: the reference designed from the nominal
    /// flight (one heading-alignment iteration), or `reuse`d.
    fn range_control(
        &self,
        sc: &Scenario,
        steering: TargetSteering,
        reuse: Option<&Reference>,
        max_deceleration_m_s2: Option<f64>,
    ) -> Result<EntryGuidance, ScenarioError> {
        let g = self.guidance.as_ref().expect("has_entry_guidance");
        let TargetSteering {
            target,
            target_speed_m_s,
            heading_alignment_speed_m_s,
            ..
        } = steering;
        let design = |final_cos_bank: f64, hint: Option<f64>| {
            Reference::design(
                &sc.world,
                &sc.start,
                &sc.stop,
                sc.method,
                &Aim {
                    target,
                    target_speed_m_s,
                    final_leg: (heading_alignment_speed_m_s, final_cos_bank),
                    hint,
                },
            )
            .map_err(|u| unreachable_error(&u))
        };
        let mut control = RangeControl {
            steering,
            overcontrol_gain: si(
                &P::GUIDANCE_OVERCONTROL_GAIN,
                g.overcontrol_gain,
                DEFAULT_OVERCONTROL_GAIN,
            )?,
            range_control_start_m_s2: si(
                &P::GUIDANCE_RANGE_CONTROL_START,
                g.range_control_start_g,
                if g.kind.as_deref() == Some("apollo") {
                    APOLLO_RANGE_CONTROL_START_G
                } else {
                    DEFAULT_RANGE_CONTROL_START_G
                },
            )?,
            reference: match reuse {
                Some(r) => r.clone(),
                None => design(1.0, None)?,
            },
        };
        let guidance = |control: RangeControl| -> Result<EntryGuidance, ScenarioError> {
            let law = if g.kind.as_deref() == Some("apollo") {
                EntryLaw::Apollo(control)
            } else {
                EntryLaw::Msl(control)
            };
            self.with_limits(law, max_deceleration_m_s2, None)
        };
        if reuse.is_some() {
            return guidance(control);
        }
        // The heading alignment turns the lift sideways, so it flies less range than lift up:
        // the reference's last leg flies the nominal guided flight's mean cos σ there (one
        // iteration: the nominal flown with the first reference, its heading alignment's
        // time-weighted mean cos σ, the reference designed again).
        if heading_alignment_speed_m_s > target_speed_m_s {
            let mut nominal = sc.clone();
            install(&mut nominal, guidance(control.clone())?);
            let c = mean_cos_bank_below(&nominal.run(), heading_alignment_speed_m_s);
            if let Some(c) = c.filter(|c| *c < 1.0) {
                let hint = control.reference.bank_rad.dcos();
                control.reference = design(c, Some(hint))?;
            }
        }
        guidance(control)
    }
}

/// The time-weighted mean of cos σ flown below `speed_m_s` (trapezoids over the samples);
/// `None` if the flight never gets there.
fn mean_cos_bank_below(t: &Trajectory, speed_m_s: f64) -> Option<f64> {
    let (mut sum, mut span) = (0.0, 0.0);
    for w in t.samples.windows(2) {
        if w[0].speed_m_s < speed_m_s {
            let dt = w[1].t_s - w[0].t_s;
            sum += 0.5 * dt * (w[0].bank_rad.dcos() + w[1].bank_rad.dcos());
            span += dt;
        }
    }
    (span > 0.0).then(|| sum / span)
}

/// The error of key `key` given with a `[guidance]` kind (`kind`, quoted) that does not read
/// it: the kinds that read it.
fn other_kind_error(key: &str, kinds: &[&str], kind: &str) -> ScenarioError {
    let quoted: Vec<String> = kinds.iter().map(|k| format!("{k:?}")).collect();
    match quoted.split_last() {
        Some((last, rest)) if !rest.is_empty() => ScenarioError::new(
            key,
            "guidance.key_of_other_kinds",
            &[
                ("kind_a", &rest.join(" or ")),
                ("kind_b", last),
                ("kind", &kind),
            ],
        ),
        _ => ScenarioError::new(
            key,
            "guidance.key_of_other_kind",
            &[("kind_a", &quoted.join(" or ")), ("kind", &kind)],
        ),
    }
}

/// The messages of a target beyond the reachable footprint, by the shortest range the flight
/// reaches (full lift down, banked short of it, none) and the longest (full lift up, none: it
/// stops).
const BEYOND_FOOTPRINT: [[&str; 2]; 3] = [
    [
        "guidance.beyond_footprint_lift_down",
        "guidance.beyond_footprint_lift_down_up_stops",
    ],
    [
        "guidance.beyond_footprint_banked",
        "guidance.beyond_footprint_banked_up_stops",
    ],
    [
        "guidance.beyond_footprint_no_bank",
        "guidance.beyond_footprint_no_bank_up_stops",
    ],
];

/// The error of a target no reference reaches: the target's range beside the shortest and the
/// longest the flight reaches.
fn unreachable_error(u: &Unreachable) -> ScenarioError {
    let km = |m: f64| format!("{:.1}", m_to_km(m));
    let range = km(u.target_range_m);
    let shortest = u
        .shortest
        .map(|(m, bank)| (km(m), bank, format!("{:.1}", rad_to_deg(bank))));
    let up = u.lift_up.as_ref().map(|m| km(*m)).map_err(|s| s.id());
    let mut vars: Vec<(&'static str, &dyn std::fmt::Display)> = vec![("range", &range)];
    let short = match &shortest {
        Some((m, bank, _)) if *bank >= std::f64::consts::PI - 1e-12 => {
            vars.push(("short", m));
            0
        }
        Some((m, _, deg)) => {
            vars.push(("short", m));
            vars.push(("bank", deg));
            1
        }
        None => 2,
    };
    let long = match &up {
        Ok(m) => {
            vars.push(("up", m));
            0
        }
        Err(stop) => {
            vars.push(("stop", stop));
            1
        }
    };
    ScenarioError::new("target", BEYOND_FOOTPRINT[short][long], &vars)
}

/// Sets the guided bank of `sc`'s vehicle to the reference's pre-bank once the guidance is
/// designed (its sign is the guidance's initial state's).
pub(super) fn install(sc: &mut Scenario, g: EntryGuidance) {
    let state = g.initial_state(sc.start.lat_rad, sc.start.lon_rad, sc.start.heading_rad);
    sc.world.vehicle.bank = Bank::Guided {
        start_rad: state.commanded_rad,
    };
    if let EntryLaw::Aerocapture(a) = &g.law {
        // Below −μ/r_EI the orbit's major axis lies inside the interface: no exit (a fall-in).
        sc.stop.energy_j_kg = Some(-sc.world.planet.mu_m3_s2 / a.interface_radius_m);
    }
    sc.world.entry_guidance = Some(Arc::new(g));
}

impl Scenario {
    /// The same flight without its feedback: the entry guidance replaced by the bank its
    /// nominal run flew, as a schedule in time (linear between the run's samples), so that a
    /// dispersed run flies the nominal's bank whatever happens (what `--compare-open-loop`
    /// sets beside the guided runs). A scenario without entry guidance is returned as it is.
    pub fn open_loop(&self) -> Scenario {
        if self.world.entry_guidance.is_none() {
            return self.clone();
        }
        let nominal = self.run();
        let mut points: Vec<(f64, f64)> = Vec::with_capacity(nominal.samples.len());
        for s in &nominal.samples {
            if points.last().is_none_or(|p| s.t_s > p.0) {
                points.push((s.t_s, s.bank_rad));
            }
        }
        let mut sc = self.clone();
        sc.world.entry_guidance = None;
        sc.world.vehicle.bank = match crate::vehicle::Schedule::new(&points) {
            Ok(s) => Bank::ByTime(s),
            Err(_) => Bank::Constant(points.first().map_or(0.0, |p| p.1)),
        };
        sc
    }
}
