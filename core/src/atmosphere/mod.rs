//! Atmosphere models: none, exponential, US Standard Atmosphere 1976, tabulated profiles.
//!
//! Every model answers the same question: at geometric altitude h (m), what are the density
//! (kg/m³), pressure (Pa), temperature (K) and speed of sound (m/s)?

use crate::math::DetMath;
mod hermite;
mod table;
mod us76;

pub use table::{AtmosphereTable, BUILTIN_TABLES, TableError, builtin_table};
pub use us76::{us76, us76_kink_altitudes_m, us76_layer_formulas, us76_upper_spline};

/// The state of the air at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirState {
    /// Density ρ (kg/m³).
    pub density_kg_m3: f64,
    /// Pressure p (Pa).
    pub pressure_pa: f64,
    /// Temperature T (K).
    pub temperature_k: f64,
    /// Speed of sound a (m/s).
    pub speed_of_sound_m_s: f64,
}

impl AirState {
    /// Vacuum: zero density and pressure; temperature and speed of sound are nominal (1) so
    /// that a Mach number stays finite.
    pub const VACUUM: AirState = AirState {
        density_kg_m3: 0.0,
        pressure_pa: 0.0,
        temperature_k: 0.0,
        speed_of_sound_m_s: 1.0,
    };
}

/// An atmosphere model.
#[derive(Debug, Clone, PartialEq)]
pub enum Atmosphere {
    /// No atmosphere.
    None,
    /// Isothermal exponential atmosphere ρ = ρ0 exp(−h/H).
    Exponential(Exponential),
    /// US Standard Atmosphere 1976 (0–86 km layer model, 86–1000 km tabulated).
    Us76,
    /// A tabulated profile (altitude, T, p, ρ, a).
    Table(AtmosphereTable),
}

/// Isothermal exponential atmosphere ρ = ρ0 exp(−h/H).
///
/// Its temperature is the isothermal one that makes H a hydrostatic scale height,
/// T = g_s H / R_gas, and the speed of sound is a = √(γ R_gas T) = √(γ g_s H).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exponential {
    /// Surface density ρ0 (kg/m³).
    pub surface_density_kg_m3: f64,
    /// Scale height H (m).
    pub scale_height_m: f64,
    /// Isothermal temperature (K).
    pub temperature_k: f64,
    /// Specific gas constant (J/(kg K)).
    pub gas_constant_j_kg_k: f64,
    /// Ratio of specific heats.
    pub heat_capacity_ratio: f64,
}

impl Exponential {
    /// An exponential atmosphere with the planet's gas and surface gravity `g_surface_m_s2`.
    pub fn new(
        surface_density_kg_m3: f64,
        scale_height_m: f64,
        g_surface_m_s2: f64,
        gas_constant_j_kg_k: f64,
        heat_capacity_ratio: f64,
    ) -> Self {
        Self {
            surface_density_kg_m3,
            scale_height_m,
            temperature_k: g_surface_m_s2 * scale_height_m / gas_constant_j_kg_k,
            gas_constant_j_kg_k,
            heat_capacity_ratio,
        }
    }

    /// Air state at altitude `alt_m`.
    pub fn at(&self, alt_m: f64) -> AirState {
        let rho = self.surface_density_kg_m3 * (-alt_m / self.scale_height_m).dexp();
        AirState {
            density_kg_m3: rho,
            pressure_pa: rho * self.gas_constant_j_kg_k * self.temperature_k,
            temperature_k: self.temperature_k,
            speed_of_sound_m_s: (self.heat_capacity_ratio
                * self.gas_constant_j_kg_k
                * self.temperature_k)
                .sqrt(),
        }
    }
}

impl Atmosphere {
    /// Air state at geometric altitude `alt_m` (m). Below the surface the surface state holds.
    pub fn at(&self, alt_m: f64) -> AirState {
        match self {
            Atmosphere::None => AirState::VACUUM,
            Atmosphere::Exponential(e) => e.at(alt_m.max(0.0)),
            Atmosphere::Us76 => us76(alt_m.max(0.0)),
            Atmosphere::Table(t) => t.at(alt_m),
        }
    }

    /// Altitudes (m, ascending) where the density's slope jumps: the adaptive integrator ends
    /// its steps there rather than straddle them (a step across a kink loses the method's
    /// order). The tables are interpolated smoothly and have none.
    pub fn kink_altitudes_m(&self) -> &'static [f64] {
        match self {
            Atmosphere::Us76 => us76_kink_altitudes_m(),
            _ => &[],
        }
    }

    /// Scenario-file name of the model kind.
    pub fn kind_id(&self) -> &'static str {
        match self {
            Atmosphere::None => "none",
            Atmosphere::Exponential(_) => "exponential",
            Atmosphere::Us76 => "us76",
            Atmosphere::Table(_) => "table",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponential_is_exponential_and_hydrostatic() {
        let e = Exponential::new(1.225, 7200.0, 9.798, 287.053, 1.4);
        let a = e.at(7200.0);
        assert!((a.density_kg_m3 - 1.225 / std::f64::consts::E).abs() < 1e-12);
        // Hydrostatic: dp/dh = -ρ g  ⇔  p/ρ = g H.
        assert!((a.pressure_pa / a.density_kg_m3 - 9.798 * 7200.0).abs() < 1e-6);
    }
}
