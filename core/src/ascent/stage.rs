//! One stage of a launch vehicle: its masses and its engine (lecture notes 3.1–3.3).
//!
//! The mass flow is constant through a burn; the thrust varies with the ambient pressure through
//! the nozzle exit area, T = T_vac − p_a A_e (Sutton & Biblarz, *Rocket Propulsion Elements*,
//! eq. 2-14), so the specific impulse at altitude is T/(ṁ g0).

use crate::units::G0_M_S2;

/// A stage: structure, propellant and engine.
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    /// Name (e.g. "S-IC").
    pub name: String,
    /// Propellant loaded (kg).
    pub propellant_kg: f64,
    /// Dry (structural) mass, dropped at staging (kg).
    pub dry_kg: f64,
    /// Vacuum specific impulse (s).
    pub isp_vacuum_s: f64,
    /// Vacuum thrust (N).
    pub vacuum_thrust_n: f64,
    /// Nozzle exit area A_e (m², all engines together; 0: thrust independent of pressure).
    pub nozzle_exit_area_m2: f64,
    /// Burn duration from ignition to cutoff (s): the propellant's burn time unless the file
    /// cuts it short.
    pub burn_time_s: f64,
    /// Coast from the previous stage's burnout to this ignition (s).
    pub coast_before_s: f64,
}

impl Stage {
    /// Propellant mass flow ṁ = T_vac/(Isp_vac g0) (kg/s).
    pub fn mass_flow_kg_s(&self) -> f64 {
        self.vacuum_thrust_n / (self.isp_vacuum_s * G0_M_S2)
    }

    /// Vacuum effective exhaust speed c = Isp_vac g0 (m/s).
    pub fn exhaust_speed_vacuum_m_s(&self) -> f64 {
        self.isp_vacuum_s * G0_M_S2
    }

    /// Thrust (N) at ambient pressure `ambient_pa`: T_vac − p_a A_e, never negative.
    pub fn thrust_n(&self, ambient_pa: f64) -> f64 {
        (self.vacuum_thrust_n - ambient_pa * self.nozzle_exit_area_m2).max(0.0)
    }

    /// Propellant burned from ignition to cutoff (kg).
    pub fn propellant_burned_kg(&self) -> f64 {
        (self.mass_flow_kg_s() * self.burn_time_s).min(self.propellant_kg)
    }

    /// The stage's loaded mass (kg).
    pub fn loaded_kg(&self) -> f64 {
        self.dry_kg + self.propellant_kg
    }
}
