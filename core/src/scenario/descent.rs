//! Validation of the `[[parachutes]]` and `[descent_engine]` blocks.

use super::checks::{choice, ranged, required};
use super::{ScenarioError, ScenarioFile};
use crate::descent::{
    ApolloTargets, DeployTrigger, DescentEngine, DescentSystem, EngineLaw, Ignition,
    MAX_PARACHUTES, Parachute,
};
use crate::params as P;
use crate::units::km_to_m;

/// Filling time when a parachute gives none (s).
pub const DEFAULT_INFLATION_TIME_S: f64 = 1.0;
/// Gate of the Apollo law when none is given: Apollo's low gate, ~500 ft (km).
pub const DEFAULT_GATE_ALTITUDE_KM: f64 = 0.15;
/// Descent rate at that gate (m/s).
pub const DEFAULT_GATE_SPEED_M_S: f64 = 5.0;
/// Descent rate at touchdown of the Apollo law (m/s).
pub const DEFAULT_TOUCHDOWN_SPEED_M_S: f64 = 1.0;
/// The allowed range of a parachute's deploy and release altitudes, in words.
const ABOVE_GROUND: &str = "km (above the terrain, up to the start altitude)";

impl ScenarioFile {
    /// The descent system; `mass_kg` is the vehicle's start mass and `start_alt_km` the start
    /// altitude (upper bound of the altitude triggers).
    pub(super) fn descent(
        &self,
        mass_kg: f64,
        start_alt_km: f64,
        terrain_km: f64,
        planet: &crate::planet::Planet,
    ) -> Result<DescentSystem, ScenarioError> {
        let files = self.parachutes.clone().unwrap_or_default();
        if files.len() > MAX_PARACHUTES {
            return Err(ScenarioError::new(
                "parachutes",
                "descent.too_many_parachutes",
                &[("count", &files.len()), ("max", &MAX_PARACHUTES)],
            ));
        }
        let mut parachutes = Vec::new();
        let mut jettisoned_kg = 0.0;
        for (i, f) in files.iter().enumerate() {
            let parachute = parachute(i, f, mass_kg, start_alt_km, terrain_km)?;
            jettisoned_kg += parachute.jettison_mass_kg;
            parachutes.push(parachute);
        }
        if jettisoned_kg >= mass_kg {
            return Err(ScenarioError::new(
                "parachutes",
                "descent.jettison_too_heavy",
                &[("jettisoned", &jettisoned_kg), ("mass", &mass_kg)],
            ));
        }
        let engine = match &self.descent_engine {
            Some(e) => {
                let wet_kg = mass_kg - jettisoned_kg;
                let engine = self.descent_engine(e, wet_kg, start_alt_km, terrain_km)?;
                check_engine_can_sink(&engine, wet_kg, planet)?;
                Some(engine)
            }
            None => None,
        };
        Ok(DescentSystem { parachutes, engine })
    }

    fn descent_engine(
        &self,
        e: &super::file::DescentEngineFile,
        dry_bound_kg: f64,
        start_alt_km: f64,
        terrain_km: f64,
    ) -> Result<DescentEngine, ScenarioError> {
        let max_thrust_n = 1000.0
            * P::ENGINE_THRUST.check(required(
                "descent_engine.thrust_kn",
                e.thrust_kn,
                "descent.missing_thrust",
            )?)?;
        let isp_s = P::ENGINE_ISP.check(required(
            "descent_engine.isp_s",
            e.isp_s,
            "descent.missing_isp",
        )?)?;
        let propellant_kg = required(
            "descent_engine.propellant_kg",
            e.propellant_kg,
            "descent.missing_propellant",
        )?;
        if !(propellant_kg.is_finite() && propellant_kg > 0.0 && propellant_kg < dry_bound_kg) {
            return Err(ScenarioError::new(
                "descent_engine.propellant_kg",
                "descent.propellant_out_of_range",
                &[("value", &propellant_kg), ("max", &dry_bound_kg)],
            ));
        }
        let min_throttle = P::ENGINE_MIN_THROTTLE.check(e.min_throttle.unwrap_or(0.0))?;
        let max_throttle = P::ENGINE_MAX_THROTTLE.check(e.max_throttle.unwrap_or(1.0))?;
        if min_throttle > max_throttle {
            return Err(ScenarioError::new(
                "descent_engine.min_throttle",
                "descent.min_throttle_above_max",
                &[("min", &min_throttle), ("max", &max_throttle)],
            ));
        }
        let triggers: Vec<&str> = [
            ("ignite_altitude_km", e.ignite_altitude_km.is_some()),
            ("ignite_speed_m_s", e.ignite_speed_m_s.is_some()),
            ("ignite_throttle", e.ignite_throttle.is_some()),
        ]
        .iter()
        .filter(|(_, set)| *set)
        .map(|(k, _)| *k)
        .collect();
        let ignition = match triggers.as_slice() {
            [] => Ignition::AtStart,
            ["ignite_altitude_km"] => Ignition::Altitude(km_to_m(ranged(
                "descent_engine.ignite_altitude_km",
                e.ignite_altitude_km.unwrap_or_default(),
                terrain_km,
                true,
                start_alt_km,
                "km (above the terrain, up to the start altitude)",
            )?)),
            ["ignite_speed_m_s"] => Ignition::Speed(
                P::ENGINE_IGNITE_SPEED.check(e.ignite_speed_m_s.unwrap_or_default())?,
            ),
            ["ignite_throttle"] => Ignition::RequiredThrottle(ranged(
                "descent_engine.ignite_throttle",
                e.ignite_throttle.unwrap_or_default(),
                0.0,
                true,
                max_throttle,
                "(max_throttle is the upper bound: lit later, the engine could not stop in time)",
            )?),
            many => {
                return Err(ScenarioError::new(
                    format!("descent_engine.{}", many[1]),
                    "descent.too_many_ignition_triggers",
                    &[("found", &many.join(" and "))],
                ));
            }
        };
        let guidance = choice(
            "descent_engine.guidance",
            e.guidance.as_deref().unwrap_or("gravity-turn"),
            &["gravity-turn", "constant-thrust", "apollo"],
        )?;
        let gate_keys = [
            ("gate_altitude_km", e.gate_altitude_km.is_some()),
            ("gate_speed_m_s", e.gate_speed_m_s.is_some()),
            ("gate_time_s", e.gate_time_s.is_some()),
            ("touchdown_speed_m_s", e.touchdown_speed_m_s.is_some()),
        ];
        let guidance = if guidance == "apollo" {
            let touchdown = P::ENGINE_TOUCHDOWN_SPEED
                .check(e.touchdown_speed_m_s.unwrap_or(DEFAULT_TOUCHDOWN_SPEED_M_S))?;
            // The gate lies below where the engine lights (the start when lit at start).
            let lit_km = match ignition {
                Ignition::Altitude(h) => crate::units::m_to_km(h),
                _ => start_alt_km,
            };
            EngineLaw::Apollo(ApolloTargets {
                gate_height_m: km_to_m(ranged(
                    "descent_engine.gate_altitude_km",
                    e.gate_altitude_km.unwrap_or(DEFAULT_GATE_ALTITUDE_KM),
                    terrain_km,
                    true,
                    lit_km,
                    "km (above the terrain, below the ignition altitude)",
                )?) - km_to_m(terrain_km),
                gate_speed_m_s: ranged(
                    "descent_engine.gate_speed_m_s",
                    e.gate_speed_m_s.unwrap_or(DEFAULT_GATE_SPEED_M_S),
                    touchdown,
                    false,
                    200.0,
                    "m/s (the touchdown speed is the lower bound)",
                )?,
                gate_time_s: match e.gate_time_s {
                    Some(t) => Some(P::ENGINE_GATE_TIME.check(t)?),
                    None => None,
                },
                touchdown_speed_m_s: touchdown,
            })
        } else {
            if let Some((k, _)) = gate_keys.iter().find(|(_, set)| *set) {
                return Err(ScenarioError::new(
                    format!("descent_engine.{k}"),
                    "descent.applies_only_to_apollo",
                    &[("guidance", &format!("{guidance:?}"))],
                ));
            }
            if guidance == "constant-thrust" {
                EngineLaw::ConstantThrust
            } else {
                EngineLaw::GravityTurn
            }
        };
        Ok(DescentEngine {
            max_thrust_n,
            min_throttle,
            max_throttle,
            isp_s,
            propellant_kg,
            ignition,
            guidance,
        })
    }
}

/// The parachute `i` of the `[[parachutes]]` block: its area (diameter or area), drag
/// coefficient, one deploy trigger, jettison and release, each checked against its row
/// (`mass_kg` bounds the jettison mass; `terrain_km` and `start_alt_km` the altitudes, km).
fn parachute(
    i: usize,
    f: &super::file::ParachuteFile,
    mass_kg: f64,
    start_alt_km: f64,
    terrain_km: f64,
) -> Result<Parachute, ScenarioError> {
    let key = |k: &str| format!("parachutes[{i}].{k}");
    let area_m2 = canopy_area_m2(i, f)?;
    let cd = P::PARACHUTE_DRAG_COEFFICIENT.check_at(
        &key("drag_coefficient"),
        required(
            &key("drag_coefficient"),
            f.drag_coefficient,
            "descent.missing_drag_coefficient",
        )?,
    )?;
    let trigger = deploy_trigger(i, f, start_alt_km, terrain_km)?;
    let jettison_mass_kg = ranged(
        &key("jettison_mass_kg"),
        f.jettison_mass_kg.unwrap_or(0.0),
        0.0,
        false,
        mass_kg,
        "kg (the vehicle's mass is the upper bound)",
    )?;
    if f.jettison_delay_s.is_some() && f.jettison_mass_kg.is_none() {
        return Err(ScenarioError::new(
            key("jettison_delay_s"),
            "descent.jettison_delay_without_mass",
            &[],
        ));
    }
    if let (Some(r), DeployTrigger::Altitude(h)) = (f.release_altitude_km, trigger)
        && km_to_m(r) >= h
    {
        return Err(ScenarioError::new(
            key("release_altitude_km"),
            "descent.release_not_below_deploy",
            &[("release", &r), ("deploy", &crate::units::m_to_km(h))],
        ));
    }
    Ok(Parachute {
        name: f
            .name
            .clone()
            .unwrap_or_else(|| format!("parachute {}", i + 1)),
        drag_area_m2: cd * area_m2,
        drag_coefficient: cd,
        trigger,
        inflation_time_s: P::PARACHUTE_INFLATION_TIME.check_at(
            &key("inflation_time_s"),
            f.inflation_time_s.unwrap_or(DEFAULT_INFLATION_TIME_S),
        )?,
        jettison_mass_kg,
        jettison_delay_s: P::PARACHUTE_JETTISON_DELAY
            .check_at(&key("jettison_delay_s"), f.jettison_delay_s.unwrap_or(0.0))?,
        release_altitude_m: match f.release_altitude_km {
            Some(h) => Some(km_to_m(ranged(
                &key("release_altitude_km"),
                h,
                terrain_km,
                true,
                start_alt_km,
                ABOVE_GROUND,
            )?)),
            None => None,
        },
    })
}

/// A guided (Apollo-law) descent must be able to sink at the end of its burn: its smallest
/// thrust below the dry vehicle's weight on `planet` (`wet_kg` the mass when it lights, kg).
fn check_engine_can_sink(
    engine: &DescentEngine,
    wet_kg: f64,
    planet: &crate::planet::Planet,
) -> Result<(), ScenarioError> {
    let dry_weight_n = (wet_kg - engine.propellant_kg) * planet.surface_gravity_m_s2();
    let smallest_n = engine.min_throttle * engine.max_thrust_n;
    if matches!(engine.guidance, EngineLaw::Apollo(_)) && smallest_n > dry_weight_n {
        return Err(ScenarioError::new(
            "descent_engine.min_throttle",
            "descent.engine_cannot_sink",
            &[
                ("min_throttle", &engine.min_throttle),
                ("smallest", &format!("{:.1}", smallest_n / 1e3)),
                ("planet", &planet.name),
                ("weight", &format!("{:.1}", dry_weight_n / 1e3)),
                (
                    "max_min_throttle",
                    &format!("{:.3}", dry_weight_n / engine.max_thrust_n),
                ),
            ],
        ));
    }
    Ok(())
}

/// The nominal area (m²) of parachute `i`: from its diameter or its area, not both.
fn canopy_area_m2(i: usize, f: &super::file::ParachuteFile) -> Result<f64, ScenarioError> {
    let key = |k: &str| format!("parachutes[{i}].{k}");
    let area_m2 = match (f.diameter_m, f.area_m2) {
        (Some(d), None) => {
            let d = P::PARACHUTE_DIAMETER.check_at(&key("diameter_m"), d)?;
            std::f64::consts::PI * d * d / 4.0
        }
        (None, Some(a)) => P::PARACHUTE_AREA.check_at(&key("area_m2"), a)?,
        (Some(_), Some(_)) => {
            return Err(ScenarioError::new(
                key("area_m2"),
                "descent.diameter_and_area",
                &[],
            ));
        }
        (None, None) => {
            return Err(ScenarioError::new(
                key("diameter_m"),
                "descent.missing_diameter",
                &[],
            ));
        }
    };
    Ok(area_m2)
}

/// Parachute `i`'s deploy trigger: exactly one of Mach, dynamic pressure, altitude (between
/// `terrain_km` and `start_alt_km`), time, or delay after the previous parachute.
fn deploy_trigger(
    i: usize,
    f: &super::file::ParachuteFile,
    start_alt_km: f64,
    terrain_km: f64,
) -> Result<DeployTrigger, ScenarioError> {
    let key = |k: &str| format!("parachutes[{i}].{k}");
    let given: Vec<&str> = [
        ("deploy_mach", f.deploy_mach.is_some()),
        (
            "deploy_dynamic_pressure_pa",
            f.deploy_dynamic_pressure_pa.is_some(),
        ),
        ("deploy_altitude_km", f.deploy_altitude_km.is_some()),
        ("deploy_time_s", f.deploy_time_s.is_some()),
        (
            "deploy_after_previous_s",
            f.deploy_after_previous_s.is_some(),
        ),
    ]
    .iter()
    .filter(|(_, set)| *set)
    .map(|(k, _)| *k)
    .collect();
    let trigger = match given.as_slice() {
        ["deploy_mach"] => DeployTrigger::Mach(
            P::PARACHUTE_DEPLOY_MACH
                .check_at(&key("deploy_mach"), f.deploy_mach.unwrap_or_default())?,
        ),
        ["deploy_dynamic_pressure_pa"] => {
            DeployTrigger::DynamicPressure(P::PARACHUTE_DEPLOY_DYNAMIC_PRESSURE.check_at(
                &key("deploy_dynamic_pressure_pa"),
                f.deploy_dynamic_pressure_pa.unwrap_or_default(),
            )?)
        }
        ["deploy_altitude_km"] => DeployTrigger::Altitude(km_to_m(ranged(
            &key("deploy_altitude_km"),
            f.deploy_altitude_km.unwrap_or_default(),
            terrain_km,
            true,
            start_alt_km,
            ABOVE_GROUND,
        )?)),
        ["deploy_time_s"] => DeployTrigger::Time(
            P::PARACHUTE_DEPLOY_TIME
                .check_at(&key("deploy_time_s"), f.deploy_time_s.unwrap_or_default())?,
        ),
        ["deploy_after_previous_s"] if i == 0 => {
            return Err(ScenarioError::new(
                key("deploy_after_previous_s"),
                "descent.first_after_previous",
                &[],
            ));
        }
        ["deploy_after_previous_s"] => {
            DeployTrigger::AfterPrevious(P::PARACHUTE_DEPLOY_AFTER_PREVIOUS.check_at(
                &key("deploy_after_previous_s"),
                f.deploy_after_previous_s.unwrap_or_default(),
            )?)
        }
        [] => {
            return Err(ScenarioError::new(
                key("deploy_mach"),
                "descent.missing_deploy_trigger",
                &[],
            ));
        }
        many => {
            return Err(ScenarioError::new(
                key(many[1]),
                "descent.too_many_deploy_triggers",
                &[("found", &many.join(" and "))],
            ));
        }
    };
    Ok(trigger)
}
