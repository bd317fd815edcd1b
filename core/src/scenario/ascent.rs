//! Validation of a launch vehicle: `[[stages]]`, `[guidance]` and the `[vehicle]` payload and
//! fairing keys.

use super::checks::{choice, required, table_rows};
use super::{ScenarioError, ScenarioFile};
use crate::ascent::{
    AscentGuidance, AscentVehicle, Fairing, LowerGuidance, MAX_STAGES, PitchOver, Stage, UpperLaw,
};
use crate::math::DetMath;
use crate::params as P;
use crate::units::{G0_M_S2, deg_to_rad, km_to_m};

/// Flight-path angle a pitch table's vertical start is turned to as the table leaves 90° (deg).
pub const DEFAULT_TABLE_KICK_DEG: f64 = 89.9;

/// What the ascent validation needs to know of the rest of the file.
pub(super) struct AscentContext {
    /// Ambient pressure at the pad (Pa), for a sea-level thrust.
    pub surface_pressure_pa: f64,
    /// Gravity at the start (m/s²), for the thrust-to-weight check.
    pub start_gravity_m_s2: f64,
    /// The start is on the ground at rest.
    pub from_pad: bool,
    /// Start flight-path angle (rad).
    pub start_flight_path_rad: f64,
}

fn err(
    key: impl Into<String>,
    id: &'static str,
    vars: &[(&'static str, &dyn std::fmt::Display)],
) -> ScenarioError {
    ScenarioError::new(key, id, vars)
}

impl ScenarioFile {
    /// The launch vehicle, if the file has `[[stages]]`; its keys without stages are errors.
    pub(super) fn ascent(
        &self,
        ctx: &AscentContext,
    ) -> Result<Option<AscentVehicle>, ScenarioError> {
        let v = self.vehicle.clone().unwrap_or_default();
        let Some(files) = &self.stages else {
            for (key, given) in [
                ("vehicle.payload_kg", v.payload_kg.is_some()),
                ("vehicle.fairing_kg", v.fairing_kg.is_some()),
                (
                    "vehicle.fairing_jettison_altitude_km",
                    v.fairing_jettison_altitude_km.is_some(),
                ),
                (
                    "guidance",
                    self.guidance.is_some() && !self.has_entry_guidance(),
                ),
                (
                    "stop.at",
                    self.stop.as_ref().is_some_and(|s| s.at.is_some()),
                ),
            ] {
                if given {
                    return Err(err(key, "ascent.needs_stages", &[]));
                }
            }
            return Ok(None);
        };
        if files.is_empty() || files.len() > MAX_STAGES {
            return Err(err(
                "stages",
                "ascent.stage_count",
                &[("count", &files.len()), ("max", &MAX_STAGES)],
            ));
        }
        let mut stages = Vec::new();
        for (i, f) in files.iter().enumerate() {
            stages.push(stage(i, f, ctx.surface_pressure_pa)?);
        }
        let payload_kg = P::VEHICLE_PAYLOAD.check(v.payload_kg.unwrap_or(0.0))?;
        let fairing = match (v.fairing_kg, v.fairing_jettison_altitude_km) {
            (Some(m), Some(h)) => Some(Fairing {
                mass_kg: P::VEHICLE_FAIRING.check(m)?,
                jettison_altitude_m: km_to_m(P::VEHICLE_FAIRING_JETTISON_ALTITUDE.check(h)?),
            }),
            (Some(_), None) => {
                return Err(err(
                    "vehicle.fairing_jettison_altitude_km",
                    "ascent.missing_fairing_altitude",
                    &[],
                ));
            }
            (None, Some(_)) => {
                return Err(err(
                    "vehicle.fairing_kg",
                    "ascent.missing_fairing_mass",
                    &[],
                ));
            }
            (None, None) => None,
        };
        let guidance = self.ascent_guidance(stages.len(), ctx)?;
        let vehicle = AscentVehicle {
            stages,
            payload_kg,
            fairing,
            guidance,
        };
        let m0 = vehicle.liftoff_mass_kg();
        if let Some(m) = v.mass_kg
            && (m - m0).abs() > 1e-9 * m0
        {
            return Err(err(
                "vehicle.mass_kg",
                "ascent.mass_disagrees",
                &[("mass", &m), ("liftoff", &m0)],
            ));
        }
        if ctx.from_pad {
            let s = &vehicle.stages[0];
            let weight = m0 * ctx.start_gravity_m_s2;
            let thrust = s.thrust_n(ctx.surface_pressure_pa);
            if s.coast_before_s == 0.0 && thrust <= weight {
                return Err(err(
                    "stages[0].thrust_kn",
                    "ascent.thrust_to_weight",
                    &[
                        ("ratio", &format!("{:.3}", thrust / weight)),
                        ("thrust", &format!("{:.1}", thrust / 1e3)),
                        ("weight", &format!("{:.1}", weight / 1e3)),
                    ],
                ));
            }
        }
        Ok(Some(vehicle))
    }

    fn ascent_guidance(
        &self,
        n_stages: usize,
        ctx: &AscentContext,
    ) -> Result<AscentGuidance, ScenarioError> {
        let Some(g) = &self.guidance else {
            if ctx.from_pad && ctx.start_flight_path_rad.dcos().abs() > 1e-9 {
                return Err(err(
                    "guidance",
                    "ascent.missing_inclined_start_guidance",
                    &[],
                ));
            }
            return Ok(AscentGuidance {
                lower: LowerGuidance::AlongVelocity,
                upper: None,
            });
        };
        let kind = choice(
            "guidance.kind",
            required(
                "guidance.kind",
                g.kind.as_deref(),
                "ascent.missing_guidance_kind",
            )?,
            &["gravity-turn", "pitch-table"],
        )?;
        let kick = match g.pitch_over_flight_path_deg {
            Some(d) => Some(deg_to_rad(P::GUIDANCE_PITCH_OVER_FLIGHT_PATH.check(d)?)),
            None => None,
        };
        let lower = if kind == "gravity-turn" {
            if g.pitch_table.is_some() {
                return Err(err(
                    "guidance.pitch_table",
                    "ascent.pitch_table_needs_kind",
                    &[],
                ));
            }
            let given: Vec<PitchOver> = [
                g.pitch_over_altitude_km
                    .map(|h| {
                        P::GUIDANCE_PITCH_OVER_ALTITUDE
                            .check(h)
                            .map(|h| PitchOver::Altitude(km_to_m(h)))
                    })
                    .transpose()?,
                g.pitch_over_time_s
                    .map(|t| P::GUIDANCE_PITCH_OVER_TIME.check(t).map(PitchOver::Time))
                    .transpose()?,
                g.pitch_over_speed_m_s
                    .map(|v| P::GUIDANCE_PITCH_OVER_SPEED.check(v).map(PitchOver::Speed))
                    .transpose()?,
            ]
            .into_iter()
            .flatten()
            .collect();
            if given.len() != 1 {
                return Err(err(
                    "guidance.pitch_over_altitude_km",
                    "ascent.one_pitch_over",
                    &[],
                ));
            }
            LowerGuidance::GravityTurn {
                pitch_over: given[0],
                flight_path_rad: kick,
            }
        } else {
            let pts = g
                .pitch_table
                .as_ref()
                .ok_or_else(|| err("guidance.pitch_table", "ascent.missing_pitch_table", &[]))?;
            if pts.is_empty() {
                return Err(err(
                    "guidance.pitch_table",
                    "ascent.pitch_table_needs_a_point",
                    &[],
                ));
            }
            table_rows("guidance.pitch_table", pts)?;
            let mut points = Vec::new();
            for (i, p) in pts.iter().enumerate() {
                let key = format!("guidance.pitch_table[{i}]");
                let t = P::GUIDANCE_PITCH_TABLE_TIME.check_at(&key, p[0])?;
                let pitch = P::GUIDANCE_PITCH_TABLE_PITCH.check_at(&key, p[1])?;
                if let Some(&(t_prev, _)) = points.last()
                    && t <= t_prev
                {
                    return Err(err(
                        key,
                        "ascent.pitch_table_out_of_order",
                        &[("time", &t), ("previous", &t_prev)],
                    ));
                }
                points.push((t, deg_to_rad(pitch)));
            }
            if ctx.from_pad && (points[0].1 - ctx.start_flight_path_rad).abs() > 1e-9 {
                return Err(err(
                    "guidance.pitch_table[0]",
                    "ascent.pitch_table_start",
                    &[(
                        "angle",
                        &crate::units::rad_to_deg(ctx.start_flight_path_rad),
                    )],
                ));
            }
            LowerGuidance::PitchTable {
                points,
                kick_flight_path_rad: kick.unwrap_or(deg_to_rad(DEFAULT_TABLE_KICK_DEG)),
            }
        };
        let upper = match g.upper_stage_law.as_deref() {
            None => {
                for (key, given) in [
                    ("guidance.upper_from_stage", g.upper_from_stage.is_some()),
                    (
                        "guidance.target_altitude_km",
                        g.target_altitude_km.is_some(),
                    ),
                    ("guidance.upper_pitch_deg", g.upper_pitch_deg.is_some()),
                ] {
                    if given {
                        return Err(err(key, "ascent.needs_upper_stage_law", &[]));
                    }
                }
                None
            }
            Some(law) => {
                let law = choice(
                    "guidance.upper_stage_law",
                    law,
                    &["explicit", "fixed-attitude"],
                )?;
                let from = g.upper_from_stage.unwrap_or(n_stages as u64);
                if from < 1 || from > n_stages as u64 {
                    return Err(err(
                        "guidance.upper_from_stage",
                        "ascent.upper_from_stage_out_of_range",
                        &[("value", &from), ("stages", &n_stages)],
                    ));
                }
                let (other, other_given) = if law == "explicit" {
                    ("guidance.upper_pitch_deg", g.upper_pitch_deg.is_some())
                } else {
                    (
                        "guidance.target_altitude_km",
                        g.target_altitude_km.is_some(),
                    )
                };
                if other_given {
                    return Err(err(
                        other,
                        "ascent.not_for_upper_stage_law",
                        &[("law", &law)],
                    ));
                }
                let law = if law == "explicit" {
                    UpperLaw::Explicit {
                        target_altitude_m: km_to_m(P::GUIDANCE_TARGET_ALTITUDE.check(required(
                            "guidance.target_altitude_km",
                            g.target_altitude_km,
                            "ascent.missing_target_altitude",
                        )?)?),
                    }
                } else {
                    UpperLaw::FixedAttitude {
                        pitch_rad: deg_to_rad(P::GUIDANCE_UPPER_PITCH.check(required(
                            "guidance.upper_pitch_deg",
                            g.upper_pitch_deg,
                            "ascent.missing_upper_pitch",
                        )?)?),
                    }
                };
                Some((from as usize - 1, law))
            }
        };
        Ok(AscentGuidance { lower, upper })
    }
}

/// One stage from its file entry; `surface_pa` is the pad's ambient pressure.
fn stage(i: usize, f: &super::StageFile, surface_pa: f64) -> Result<Stage, ScenarioError> {
    let key = |k: &str| format!("stages[{i}].{k}");
    let propellant_kg = P::STAGE_PROPELLANT.check_at(
        &key("propellant_kg"),
        required(
            &key("propellant_kg"),
            f.propellant_kg,
            "ascent.missing_stage_propellant",
        )?,
    )?;
    let dry_kg = P::STAGE_DRY.check_at(
        &key("dry_kg"),
        required(&key("dry_kg"), f.dry_kg, "ascent.missing_stage_dry")?,
    )?;
    let (isp_vacuum_s, area) = match (f.isp_s, f.isp_vacuum_s) {
        (Some(isp), None) => {
            if f.nozzle_exit_area_m2.is_some() {
                return Err(err(
                    key("nozzle_exit_area_m2"),
                    "ascent.nozzle_needs_isp_vacuum",
                    &[],
                ));
            }
            (P::STAGE_ISP.check_at(&key("isp_s"), isp)?, 0.0)
        }
        (None, Some(isp)) => (
            P::STAGE_ISP_VACUUM.check_at(&key("isp_vacuum_s"), isp)?,
            P::STAGE_NOZZLE_EXIT_AREA.check_at(
                &key("nozzle_exit_area_m2"),
                f.nozzle_exit_area_m2.unwrap_or(0.0),
            )?,
        ),
        (Some(_), Some(_)) => {
            return Err(err(key("isp_vacuum_s"), "ascent.isp_and_isp_vacuum", &[]));
        }
        (None, None) => {
            return Err(err(key("isp_s"), "ascent.missing_isp", &[]));
        }
    };
    let c = isp_vacuum_s * G0_M_S2;
    let given = [
        f.thrust_kn.is_some(),
        f.thrust_vacuum_kn.is_some(),
        f.mass_flow_kg_s.is_some(),
    ];
    if given.iter().filter(|g| **g).count() > 1 {
        return Err(err(key("mass_flow_kg_s"), "ascent.several_thrusts", &[]));
    }
    let burn_given = match f.burn_time_s {
        Some(t) => Some(P::STAGE_BURN_TIME.check_at(&key("burn_time_s"), t)?),
        None => None,
    };
    let vacuum_thrust_n = if let Some(t) = f.thrust_kn {
        // With a pressure-dependent engine, thrust_kn is the thrust at the pad.
        P::STAGE_THRUST.check_at(&key("thrust_kn"), t)? * 1e3 + surface_pa * area
    } else if let Some(t) = f.thrust_vacuum_kn {
        P::STAGE_THRUST_VACUUM.check_at(&key("thrust_vacuum_kn"), t)? * 1e3
    } else if let Some(m) = f.mass_flow_kg_s {
        P::STAGE_MASS_FLOW.check_at(&key("mass_flow_kg_s"), m)? * c
    } else if let Some(t) = burn_given {
        propellant_kg / t * c
    } else {
        return Err(err(key("thrust_kn"), "ascent.missing_thrust", &[]));
    };
    let flow = vacuum_thrust_n / c;
    let propellant_time_s = propellant_kg / flow;
    let burn_time_s = match burn_given {
        Some(t) if t > propellant_time_s * (1.0 + 1e-9) => {
            return Err(err(
                key("burn_time_s"),
                "ascent.burn_longer_than_propellant",
                &[
                    ("time", &t),
                    ("propellant_time", &format!("{propellant_time_s:.3}")),
                    ("flow", &format!("{flow:.3}")),
                ],
            ));
        }
        Some(t) => t.min(propellant_time_s),
        None => propellant_time_s,
    };
    Ok(Stage {
        name: f.name.clone().unwrap_or_else(|| format!("stage {}", i + 1)),
        propellant_kg,
        dry_kg,
        isp_vacuum_s,
        vacuum_thrust_n,
        nozzle_exit_area_m2: area,
        burn_time_s,
        coast_before_s: P::STAGE_COAST_BEFORE
            .check_at(&key("coast_before_s"), f.coast_before_s.unwrap_or(0.0))?,
    })
}
