//! Flight conditions at one instant: the air, Mach number, aerodynamic and thrust accelerations,
//! and the stagnation-point heat flux. Shared by every formulation of the equations of motion so
//! that they differ only in kinematics.

use super::atmosphere::AirState;
use super::configuration::Configuration;
use super::descent::DescentView;
use super::gravity;
use super::guidance::{FlightGuidance, Guidance, Observed};
use super::heating;
use super::state::SphericalState;
use super::world::{PlanetModel, World};
use crate::math::DetMath;

/// What the vehicle experiences at one instant (all accelerations are force per unit mass).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightConditions {
    /// The air around the vehicle.
    pub air: AirState,
    /// Mach number V/a.
    pub mach: f64,
    /// Dynamic pressure ½ρV² (Pa).
    pub dynamic_pressure_pa: f64,
    /// Drag area C_D S of the body and the open parachutes (m²).
    pub drag_area_m2: f64,
    /// Drag acceleration D (m/s²), along −V.
    pub drag_m_s2: f64,
    /// Lift acceleration L (m/s²), perpendicular to V (zero once a parachute is out).
    pub lift_m_s2: f64,
    /// Bank angle σ (rad).
    pub bank_rad: f64,
    /// Thrust acceleration T (m/s²), its magnitude.
    pub thrust_m_s2: f64,
    /// Thrust component along V, T cos ε (m/s²).
    pub thrust_along_m_s2: f64,
    /// Thrust component normal to V in the vertical plane, towards up (m/s²).
    pub thrust_normal_m_s2: f64,
    /// Thrust component normal to V and to the vertical plane, on the side a positive bank
    /// turns the lift to (m/s²).
    pub thrust_side_m_s2: f64,
    /// Throttle (fraction of the engine's full thrust; 0 with no engine burning).
    pub throttle: f64,
    /// Propellant mass flow (kg/s, positive while burning).
    pub mass_flow_kg_s: f64,
    /// Stagnation-point convective heat flux (W/m²), Sutton–Graves.
    pub heat_flux_w_m2: f64,
}

impl FlightConditions {
    /// The force normal to the velocity (m/s²): (in the vertical plane, sideways), i.e.
    /// (L cos σ + T_n, L sin σ + T_s). The bank's trigonometry is skipped when there is no lift
    /// to bank (the common ballistic case; the right-hand side is hot).
    pub fn normal_components(&self) -> (f64, f64) {
        let (sb, cb) = if self.lift_m_s2 != 0.0 && self.bank_rad != 0.0 {
            self.bank_rad.dsin_cos()
        } else {
            (0.0, 1.0)
        };
        (
            self.lift_m_s2 * cb + self.thrust_normal_m_s2,
            self.lift_m_s2 * sb + self.thrust_side_m_s2,
        )
    }

    /// Sensed acceleration: magnitude of the aerodynamic plus thrust acceleration (m/s²).
    pub fn sensed_acceleration_m_s2(&self) -> f64 {
        let along = self.thrust_along_m_s2 - self.drag_m_s2;
        let (n, s) = self.normal_components();
        along.dhypot(n.dhypot(s))
    }
}

/// The motion the forces depend on at one instant (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    /// Time since start (s).
    pub t_s: f64,
    /// Altitude (m).
    pub alt_m: f64,
    /// Distance from the planet centre (m).
    pub r_m: f64,
    /// Planet-relative speed (m/s).
    pub speed_m_s: f64,
    /// sin γ of the planet-relative velocity.
    pub sin_gamma: f64,
    /// Mass (kg).
    pub mass_kg: f64,
    /// Inertial horizontal speed (m/s): computed only when an explicit ascent law needs it
    /// ([`World::needs_inertial_horizontal_speed`]), 0 otherwise.
    pub inertial_horizontal_speed_m_s: f64,
}

impl World {
    /// Stagnation-point radiative heat flux (W/m²) at density `rho_kg_m3` and speed `speed_m_s`:
    /// Tauber–Sutton for the planet's gas, zero where the planet has no such relation.
    pub fn radiative_heat_flux_w_m2(&self, rho_kg_m3: f64, speed_m_s: f64) -> f64 {
        self.planet.radiative_gas.map_or(0.0, |gas| {
            heating::tauber_sutton_w_m2(gas, rho_kg_m3, self.vehicle.nose_radius_m, speed_m_s)
        })
    }

    /// Detra–Kemp–Riddell convective heat flux (W/m²) for air (Earth), zero for other gases.
    pub fn heat_flux_dkr_w_m2(&self, rho_kg_m3: f64, speed_m_s: f64) -> f64 {
        if self.planet.id == "earth" {
            heating::detra_kemp_riddell_w_m2(rho_kg_m3, self.vehicle.nose_radius_m, speed_m_s)
        } else {
            0.0
        }
    }

    /// Flight conditions of the motion `k` with the descent configuration `cfg`, in a
    /// formulation that does not carry the heading (no yaw steering).
    pub fn conditions(&self, cfg: &Configuration, k: &Kinematics) -> FlightConditions {
        self.conditions_oriented(cfg, k, None)
    }

    /// Flight conditions of the motion `k` with the descent configuration `cfg`; `orientation`
    /// is the planet-relative state where the formulation carries its heading and latitude (the
    /// spherical and Cartesian forms), for the guidance's yaw steering. The bank angle, the
    /// thrust direction and the throttle come from the guidance seam ([`FlightGuidance`]): one
    /// source of thrust, the engine the configuration has lit.
    #[inline]
    pub fn conditions_oriented(
        &self,
        cfg: &Configuration,
        k: &Kinematics,
        orientation: Option<&SphericalState>,
    ) -> FlightConditions {
        let air = self.air_at(k.alt_m);
        let v = &self.vehicle;
        let speed = k.speed_m_s;
        let mach = speed / air.speed_of_sound_m_s;
        let qbar = 0.5 * air.density_kg_m3 * speed * speed;
        let mut body_area = v.reference_area_m2 * v.drag_coefficient(mach);
        let mut chute_area = 0.0;
        let mut under_canopy = false;
        if !self.descent.parachutes.is_empty() && cfg.any_chute_deployed() {
            under_canopy = true;
            chute_area = cfg.chute_drag_area_m2(&self.descent, k.t_s);
            if let Some(a) = v.drag_area_under_canopy_m2 {
                body_area = a;
            }
        }
        // One reciprocal for the six force-per-mass quotients (divisions dominate the cost of
        // the right-hand side).
        let inv_m = 1.0 / k.mass_kg;
        let drag = qbar * (body_area + chute_area) * inv_m;
        // Hanging under a parachute, the capsule flies no lift.
        let lift = if v.lift_to_drag == 0.0 || under_canopy {
            0.0
        } else {
            qbar * body_area * v.lift_to_drag * inv_m
        };
        let cmd = FlightGuidance.command(
            self,
            &Observed {
                cfg,
                kinematics: k,
                orientation,
                drag_m_s2: drag,
                ambient_pressure_pa: air.pressure_pa,
            },
        );
        let mut thrust = ThrustAcceleration::default();
        if let Some(t) = cmd.thrust {
            thrust = ThrustAcceleration {
                magnitude_m_s2: t.thrust_n * inv_m,
                along_m_s2: t.thrust_n * t.along * inv_m,
                normal_m_s2: t.thrust_n * t.normal * inv_m,
                side_m_s2: 0.0,
                throttle: t.throttle,
                flow_kg_s: t.mass_flow_kg_s,
            };
            if let Some(side) = t.sideways_fraction {
                // The other components shrink to keep |T|.
                let keep = (1.0 - side * side).sqrt();
                thrust.along_m_s2 *= keep;
                thrust.normal_m_s2 *= keep;
                thrust.side_m_s2 = side * thrust.magnitude_m_s2;
            }
        }
        FlightConditions {
            air,
            mach,
            dynamic_pressure_pa: qbar,
            drag_area_m2: body_area + chute_area,
            drag_m_s2: drag,
            lift_m_s2: lift,
            bank_rad: cmd.bank_rad.unwrap_or(0.0),
            thrust_m_s2: thrust.magnitude_m_s2,
            thrust_along_m_s2: thrust.along_m_s2,
            thrust_normal_m_s2: thrust.normal_m_s2,
            thrust_side_m_s2: thrust.side_m_s2,
            throttle: thrust.throttle,
            mass_flow_kg_s: thrust.flow_kg_s,
            heat_flux_w_m2: self.planet.sutton_graves_k.map_or(0.0, |kk| {
                heating::sutton_graves_w_m2(kk, air.density_kg_m3, v.nose_radius_m, speed)
            }),
        }
    }

    /// What the guidance laws see of the motion `k` with the drag acceleration `drag_m_s2`:
    /// heights above the terrain.
    pub fn descent_view(&self, k: &Kinematics, drag_m_s2: f64) -> DescentView {
        let cos_gamma = (1.0 - k.sin_gamma * k.sin_gamma).max(0.0).sqrt();
        let vh = k.speed_m_s * cos_gamma;
        DescentView {
            t_s: k.t_s,
            alt_m: k.alt_m - self.terrain_altitude_m,
            speed_m_s: k.speed_m_s,
            drag_m_s2,
            sin_gamma: k.sin_gamma,
            cos_gamma,
            mass_kg: k.mass_kg,
            gravity_m_s2: gravity::local(self.gravity, &self.planet, k.r_m, 0.0).down_m_s2,
            curvature_m_s2: if self.model == PlanetModel::Flat {
                0.0
            } else {
                vh * vh / k.r_m
            },
        }
    }
}

impl Kinematics {
    /// The motion of an observation (its state, time and altitude) in `world`.
    pub fn of(world: &World, o: &super::dynamics::Observation) -> Self {
        Self {
            t_s: o.t_s,
            alt_m: o.alt_m,
            r_m: o.state.r_m,
            speed_m_s: o.state.speed_m_s,
            sin_gamma: o.state.flight_path_rad.dsin(),
            mass_kg: o.state.mass_kg,
            inertial_horizontal_speed_m_s: if world.needs_inertial_horizontal_speed() {
                world.inertial_horizontal_speed_m_s(&o.state)
            } else {
                0.0
            },
        }
    }
}

/// The thrust of the engine burning as accelerations (m/s²), and its mass flow.
#[derive(Debug, Clone, Copy, Default)]
struct ThrustAcceleration {
    magnitude_m_s2: f64,
    along_m_s2: f64,
    normal_m_s2: f64,
    side_m_s2: f64,
    throttle: f64,
    flow_kg_s: f64,
}
