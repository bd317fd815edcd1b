//! A launch vehicle's laws as guidance: the thrust of the stage burning (T_vac − p_a A_e),
//! pointed by the lower stages' law (held start path, gravity turn, pitch table) or the upper
//! stages' (E-guidance to a target altitude, fixed attitude), and yawed so that the ground track
//! stays a great circle.

use super::{Command, Guidance, Observed, ThrustCommand};
use crate::ascent::{AscentVehicle, AscentView, UpperLaw};
use crate::gravity;
use crate::math::DetMath;
use crate::state::SphericalState;
use crate::world::{PlanetModel, World};

impl Guidance for AscentVehicle {
    fn command(&self, world: &World, o: &Observed) -> Command {
        let st = &o.cfg.ascent;
        if !st.burning {
            return Command::default();
        }
        let k = o.kinematics;
        let stage = &self.stages[st.stage];
        let t = stage.thrust_n(o.ambient_pressure_pa);
        let sg = k.sin_gamma;
        let cg = (1.0 - sg * sg).max(0.0).sqrt();
        let view = if matches!(self.upper_law(st), Some(UpperLaw::Explicit { .. })) {
            AscentView {
                t_s: k.t_s,
                alt_m: k.alt_m,
                r_m: k.r_m,
                vertical_speed_m_s: k.speed_m_s * sg,
                inertial_horizontal_speed_m_s: k.inertial_horizontal_speed_m_s,
                thrust_m_s2: t / k.mass_kg,
                gravity_m_s2: gravity::local(world.gravity, &world.planet, k.r_m, 0.0).down_m_s2,
            }
        } else {
            AscentView {
                t_s: k.t_s,
                alt_m: k.alt_m,
                r_m: k.r_m,
                vertical_speed_m_s: 0.0,
                inertial_horizontal_speed_m_s: 0.0,
                thrust_m_s2: 0.0,
                gravity_m_s2: 0.0,
            }
        };
        let (along, normal) = self.thrust_direction(
            st,
            &view,
            (sg, cg),
            k.mass_kg,
            (world.planet.mu_m3_s2, world.planet.radius_m),
        );
        let sideways_fraction = o
            .orientation
            .and_then(|s| great_circle_yaw(world, s, t * (1.0 / k.mass_kg)));
        Command {
            bank_rad: None,
            thrust: Some(ThrustCommand {
                thrust_n: t,
                along,
                normal,
                sideways_fraction,
                throttle: 1.0,
                mass_flow_kg_s: stage.mass_flow_kg_s(),
            }),
        }
    }
}

/// Yaw steering: the fraction of the thrust acceleration `thrust_m_s2` turned sideways so that
/// the ground track stays a great circle (ψ̇ = V cos γ sin ψ tan φ / r), cancelling the
/// Coriolis, centrifugal and J2 terms of the ψ equation:
/// T_s/m = 2ωV (sin γ cos φ cos ψ − cos γ sin φ) − ω² r sin φ cos φ sin ψ + g_n sin ψ.
/// `None` over a flat planet (its ψ equation has none of them) or without thrust.
fn great_circle_yaw(world: &World, s: &SphericalState, thrust_m_s2: f64) -> Option<f64> {
    if thrust_m_s2 <= 0.0 || world.model == PlanetModel::Flat {
        return None;
    }
    let w = world.omega_rad_s();
    let g = gravity::local(world.gravity, &world.planet, s.r_m, s.lat_rad);
    let (sg, cg) = s.flight_path_rad.dsin_cos();
    let (sp, cp) = s.lat_rad.dsin_cos();
    let (ss, cs) = s.heading_rad.dsin_cos();
    let need = 2.0 * w * s.speed_m_s * (sg * cp * cs - cg * sp) - w * w * s.r_m * sp * cp * ss
        + g.north_m_s2 * ss;
    Some((need / thrust_m_s2).clamp(-1.0, 1.0))
}
