//! Validation of a scenario file into a [`Scenario`] in SI units: planet, model, start, stop,
//! integrator (the atmosphere and vehicle blocks are in `vehicle_and_atmosphere.rs`).

use super::checks::{DEFAULT_RTOL, below_start_speed, choice, ranged, required};
use super::{FileReader, Scenario, ScenarioError, ScenarioFile, StartFrame};
use crate::gravity::GravityModel;
use crate::integrate::Method;
use crate::params as P;
use crate::planet::{self, Planet};
use crate::propagate::{StopAt, StopConditions};
use crate::state::SphericalState;
use crate::units::{deg_to_rad, km_to_m};
use crate::world::{PlanetModel, World};

impl ScenarioFile {
    /// Validates the file into a [`Scenario`].
    pub fn validate(&self, read_file: Option<FileReader<'_>>) -> Result<Scenario, ScenarioError> {
        self.validate_with_reference(read_file, None)
    }

    /// [`Self::validate`], an entry guidance flying `reference` instead of one designed from
    /// this file's nominal flight (the app keeps its preset's while the sliders move: the
    /// flight computer's load stays what it was designed for, and nothing is designed per
    /// frame).
    pub fn validate_with_reference(
        &self,
        read_file: Option<FileReader<'_>>,
        reference: Option<&crate::guidance::entry::Reference>,
    ) -> Result<Scenario, ScenarioError> {
        let planet_id = self.planet.as_deref().unwrap_or("earth");
        let planet: &Planet = planet::by_id(planet_id).ok_or_else(|| {
            ScenarioError::new(
                "planet",
                "start.unknown_planet",
                &[
                    ("planet", &format!("{planet_id:?}")),
                    ("allowed", &planet::PLANETS.map(|p| p.id).join(", ")),
                ],
            )
        })?;
        let model = match choice(
            "model",
            self.model.as_deref().unwrap_or("rotating"),
            &["rotating", "non-rotating", "flat"],
        )? {
            "rotating" => PlanetModel::Rotating,
            "non-rotating" => PlanetModel::NonRotating,
            _ => PlanetModel::Flat,
        };
        let gravity = match choice(
            "gravity",
            self.gravity.as_deref().unwrap_or("inverse-square"),
            &["none", "constant", "inverse-square", "j2"],
        )? {
            "none" => GravityModel::None,
            "constant" => GravityModel::Constant,
            "inverse-square" => GravityModel::InverseSquare,
            _ => GravityModel::J2,
        };
        let atmosphere = self.atmosphere(planet, read_file)?;

        let st = self
            .start
            .as_ref()
            .ok_or_else(|| ScenarioError::new("start", "start.missing_block", &[]))?;
        let alt_km = P::START_ALTITUDE.check(required(
            "start.altitude_km",
            st.altitude_km,
            "start.missing_altitude",
        )?)?;
        let approach = match choice(
            "start.from",
            st.from.as_deref().unwrap_or("interface"),
            &["interface", "approach"],
        )? {
            "approach" => Some(super::approach::interface_state(st, planet, alt_km)?),
            _ => {
                for (key, given) in [
                    ("start.v_infinity_km_s", st.v_infinity_km_s.is_some()),
                    (
                        "start.periapsis_altitude_km",
                        st.periapsis_altitude_km.is_some(),
                    ),
                    (
                        P::START_ASYMPTOTE_DECLINATION.key,
                        st.asymptote_declination_deg.is_some(),
                    ),
                    (
                        P::START_ASYMPTOTE_RIGHT_ASCENSION.key,
                        st.asymptote_right_ascension_deg.is_some(),
                    ),
                    (P::START_B_PLANE_ANGLE.key, st.b_plane_angle_deg.is_some()),
                ] {
                    if given {
                        return Err(ScenarioError::new(key, "start.applies_to_approach", &[]));
                    }
                }
                None
            }
        };
        let speed_km_s = P::check_range(
            P::START_SPEED.key,
            match approach {
                Some(a) => a.speed_km_s,
                None => required("start.speed_km_s", st.speed_km_s, "start.missing_speed")?,
            },
            P::start_speed_range(self.stages.is_some()),
            P::START_SPEED.unit,
        )?;
        let gamma_deg = P::START_FLIGHT_PATH.check(match approach {
            Some(a) => a.flight_path_deg,
            None => required(
                "start.flight_path_deg",
                st.flight_path_deg,
                "start.missing_flight_path",
            )?,
        })?;
        // The arrival asymptote places the point and the heading; else the file does.
        let (lat_deg, lon_deg, heading_deg) = match approach.and_then(|a| a.point_deg) {
            Some(point) => point,
            None => {
                let heading = P::START_HEADING.check(st.heading_deg.unwrap_or(90.0))?;
                (
                    P::START_LATITUDE.check(st.latitude_deg.unwrap_or(0.0))?,
                    P::START_LONGITUDE.check(st.longitude_deg.unwrap_or(0.0))?,
                    heading,
                )
            }
        };

        let frame = match choice(
            "start.frame",
            st.frame.as_deref().unwrap_or("planet-relative"),
            &["planet-relative", "inertial"],
        )? {
            // An approach's state is the hyperbola's: inertial.
            _ if approach.is_some() => StartFrame::Inertial,
            "inertial" => StartFrame::Inertial,
            _ => StartFrame::PlanetRelative,
        };

        let terrain_km_given = self
            .stop
            .as_ref()
            .and_then(|s| s.terrain_altitude_km)
            .unwrap_or(0.0);
        let from_pad = speed_km_s == 0.0 && alt_km <= terrain_km_given;
        if speed_km_s == 0.0 && gamma_deg <= 0.0 {
            return Err(ScenarioError::new(
                "start.flight_path_deg",
                "start.launch_not_upwards",
                &[("value", &gamma_deg)],
            ));
        }
        let ascent = self.ascent(&super::ascent::AscentContext {
            surface_pressure_pa: atmosphere.at(km_to_m(terrain_km_given)).pressure_pa,
            start_gravity_m_s2: crate::gravity::local(
                gravity,
                planet,
                planet.radius_m + km_to_m(alt_km),
                deg_to_rad(lat_deg),
            )
            .down_m_s2,
            from_pad,
            start_flight_path_rad: deg_to_rad(gamma_deg),
        })?;
        let vehicle = self.vehicle(ascent.as_ref().map(|a| a.liftoff_mass_kg()))?;
        let mut start = SphericalState {
            r_m: planet.radius_m + km_to_m(alt_km),
            lon_rad: deg_to_rad(lon_deg),
            lat_rad: deg_to_rad(lat_deg),
            speed_m_s: km_to_m(speed_km_s),
            flight_path_rad: deg_to_rad(gamma_deg),
            heading_rad: deg_to_rad(heading_deg),
            mass_kg: vehicle.mass_kg,
            heat_load_j_m2: 0.0,
        };
        let terrain_km = ranged(
            "stop.terrain_altitude_km",
            self.stop
                .as_ref()
                .and_then(|s| s.terrain_altitude_km)
                .unwrap_or(0.0),
            P::STOP_TERRAIN_ALTITUDE.range.lo,
            false,
            P::STOP_TERRAIN_ALTITUDE.range.hi.min(alt_km),
            "km (and below the start altitude)",
        )?;
        let descent = self.descent(vehicle.mass_kg, alt_km, terrain_km, planet)?;
        let lands = !descent.is_empty();
        let world = World {
            planet: planet.clone(),
            model,
            gravity,
            atmosphere,
            vehicle,
            descent,
            ascent,
            density_scale: Default::default(),
            terrain_altitude_m: km_to_m(terrain_km),
            target: None,
            entry_guidance: None,
        };
        if frame == StartFrame::Inertial {
            // The published inertial state, seen from the atmosphere that turns with the planet
            // (the model's ω: zero for the non-rotating and flat models).
            let rel = start.relative_velocity().inertial_to_relative(
                start.r_m,
                start.lat_rad,
                world.omega_rad_s(),
            );
            if rel.speed_m_s < 1.0 {
                return Err(ScenarioError::new(
                    "start.speed_km_s",
                    "start.inertial_speed_too_low",
                    &[],
                ));
            }
            start.speed_m_s = rel.speed_m_s;
            start.flight_path_rad = rel.flight_path_rad;
            start.heading_rad = rel.heading_rad;
        }
        let stop = self.stop(alt_km, speed_km_s, lands)?;
        let method = self.method()?;
        let mut world = world;
        world.target = self.target(speed_km_s, model)?;
        let mut sc = Scenario {
            name: self.name.clone().unwrap_or_else(|| "unnamed".into()),
            description: self.description.clone().unwrap_or_default(),
            world,
            start,
            start_frame: frame,
            stop,
            method,
            dispersions: self.dispersions()?,
        };
        if let Some(g) = self.entry_guidance(&sc, reference)? {
            super::entry_guidance::install(&mut sc, g);
        }
        Ok(sc)
    }

    fn stop(
        &self,
        start_alt_km: f64,
        start_speed_km_s: f64,
        has_descent_system: bool,
    ) -> Result<StopConditions, ScenarioError> {
        let s = self.stop.clone().unwrap_or_default();
        // `altitude_km = 0` flies to the ground: the surface event ends it as a touchdown.
        let altitude_m = match s.altitude_km {
            Some(0.0) => None,
            Some(h) => Some(km_to_m(ranged(
                "stop.altitude_km",
                h,
                0.0,
                false,
                start_alt_km,
                "km (the start altitude is the upper bound)",
            )?)),
            None => None,
        };
        let speed_m_s = match s.speed_km_s {
            Some(v) => Some(km_to_m(below_start_speed(
                "stop.speed_km_s",
                v,
                start_speed_km_s,
            )?)),
            None => None,
        };
        let time_s = P::STOP_TIME.check(s.time_s.unwrap_or(10_800.0))?;
        let max_steps = s.max_steps.unwrap_or(200_000);
        if !(1..=100_000_000).contains(&max_steps) {
            return Err(ScenarioError::new(
                "stop.max_steps",
                "out_of_range",
                &[("value", &max_steps), ("range", &"[1, 100000000]")],
            ));
        }
        Ok(StopConditions {
            altitude_m,
            speed_m_s,
            time_s,
            max_steps: max_steps as usize,
            skip_out: s.skip_out.unwrap_or(true),
            lands: has_descent_system || s.altitude_km == Some(0.0),
            quasi_steady_descent: self
                .integrator
                .as_ref()
                .and_then(|i| i.terminal_descent)
                .unwrap_or(true),
            energy_j_kg: None,
            at: match s.at.as_deref() {
                None => None,
                Some(a) => Some(match choice("stop.at", a, &["orbit", "apogee"])? {
                    "orbit" => StopAt::Orbit,
                    _ => StopAt::Apogee,
                }),
            },
        })
    }

    fn method(&self) -> Result<Method, ScenarioError> {
        let i = self.integrator.clone().unwrap_or_default();
        let m = choice(
            "integrator.method",
            i.method.as_deref().unwrap_or("dopri5"),
            &["dopri5", "rk4"],
        )?;
        Ok(if m == "rk4" {
            if i.rtol.is_some() {
                return Err(ScenarioError::new(
                    "integrator.rtol",
                    "start.rtol_not_for_rk4",
                    &[],
                ));
            }
            Method::Rk4 {
                step_s: ranged(
                    "integrator.step_s",
                    i.step_s.unwrap_or(0.1),
                    P::INTEGRATOR_STEP.range.lo,
                    true,
                    P::RK4_MAX_STEP_S,
                    P::INTEGRATOR_STEP.unit,
                )?,
            }
        } else {
            Method::DormandPrince {
                rtol: P::INTEGRATOR_RTOL.check(i.rtol.unwrap_or(DEFAULT_RTOL))?,
                max_step_s: P::INTEGRATOR_STEP.check(i.step_s.unwrap_or(30.0))?,
            }
        })
    }
}
