//! Rocket propulsion: an engine's thrust, specific impulse and thrust angle.
//!
//! The equations of motion carry thrust (T cos ε along V, T sin ε in the lift plane) and the
//! mass flow ṁ = −T/(Isp g0). Staging sequences and their events arrive with the ascent work;
//! here an engine burns at constant thrust while the mass is above its burnout mass.

use super::units::G0_M_S2;

/// A constant-thrust engine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Engine {
    /// Vacuum thrust T (N).
    pub thrust_n: f64,
    /// Specific impulse Isp (s).
    pub isp_s: f64,
    /// Thrust angle ε from the velocity vector, in the lift plane (rad).
    pub thrust_angle_rad: f64,
    /// Mass (kg) at which the propellant is exhausted and the engine stops.
    pub burnout_mass_kg: f64,
}

impl Engine {
    /// Thrust (N) at vehicle mass `mass_kg`: full thrust until burnout, then zero.
    pub fn thrust_at(&self, mass_kg: f64) -> f64 {
        if mass_kg > self.burnout_mass_kg {
            self.thrust_n
        } else {
            0.0
        }
    }

    /// Mass flow rate (kg/s, positive) at thrust `thrust_n`: T / (Isp g0).
    pub fn mass_flow_kg_s(&self, thrust_n: f64) -> f64 {
        thrust_n / (self.isp_s * G0_M_S2)
    }
}
