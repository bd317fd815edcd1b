//! Allen & Eggers ballistic entry (NACA Report 1381, 1958): no gravity, no lift, a constant
//! flight-path angle γ_E and an exponential atmosphere ρ = ρ0 e^(−h/H); β = m / (C_D S).

use crate::math::DetMath;
/// The inputs of the closed form.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BallisticEntry {
    /// Entry speed V_E (m/s).
    pub entry_speed_m_s: f64,
    /// Entry flight-path angle γ_E (rad, negative descending).
    pub flight_path_rad: f64,
    /// Ballistic coefficient β (kg/m²).
    pub ballistic_coefficient_kg_m2: f64,
    /// Surface density ρ0 (kg/m³).
    pub surface_density_kg_m3: f64,
    /// Scale height H (m).
    pub scale_height_m: f64,
}

impl BallisticEntry {
    /// Sets `entry_speed_m_s` (the closed form's speed at h → ∞) so that the speed at altitude
    /// `alt_m` is `speed_m_s`: V_E = V(h) exp(ρ(h) H / (2 β sin|γ|)). A simulation that starts
    /// at a finite entry interface h0 with V0 matches the closed form with this V_E (at 120 km
    /// on Earth the correction is ~1e-6 relative).
    pub fn with_speed_at(mut self, alt_m: f64, speed_m_s: f64) -> Self {
        let s = self.flight_path_rad.dsin().abs();
        self.entry_speed_m_s = speed_m_s
            * (self.density_kg_m3(alt_m) * self.scale_height_m
                / (2.0 * self.ballistic_coefficient_kg_m2 * s))
                .dexp();
        self
    }

    /// Density at altitude `alt_m` (kg/m³).
    pub fn density_kg_m3(&self, alt_m: f64) -> f64 {
        self.surface_density_kg_m3 * (-alt_m / self.scale_height_m).dexp()
    }

    /// Speed at altitude `alt_m`: V = V_E exp(−ρ H / (2 β sin|γ|)) (m/s).
    pub fn speed_m_s(&self, alt_m: f64) -> f64 {
        let s = self.flight_path_rad.dsin().abs();
        self.entry_speed_m_s
            * (-self.density_kg_m3(alt_m) * self.scale_height_m
                / (2.0 * self.ballistic_coefficient_kg_m2 * s))
                .dexp()
    }

    /// Deceleration at altitude `alt_m` (m/s²): ρ V² / (2β).
    pub fn deceleration_m_s2(&self, alt_m: f64) -> f64 {
        let v = self.speed_m_s(alt_m);
        self.density_kg_m3(alt_m) * v * v / (2.0 * self.ballistic_coefficient_kg_m2)
    }

    /// Peak deceleration V_E² sin|γ| / (2 e H) (m/s²), independent of β.
    pub fn peak_deceleration_m_s2(&self) -> f64 {
        self.entry_speed_m_s.powi(2) * self.flight_path_rad.dsin().abs()
            / (2.0 * std::f64::consts::E * self.scale_height_m)
    }

    /// Speed at peak deceleration: V_E e^(−1/2) (m/s).
    pub fn speed_at_peak_deceleration_m_s(&self) -> f64 {
        self.entry_speed_m_s * (-0.5f64).dexp()
    }

    /// Altitude of peak deceleration (m): where ρ = β sin|γ| / H.
    pub fn altitude_at_peak_deceleration_m(&self) -> f64 {
        let rho = self.ballistic_coefficient_kg_m2 * self.flight_path_rad.dsin().abs()
            / self.scale_height_m;
        self.scale_height_m * (self.surface_density_kg_m3 / rho).dln()
    }

    /// Speed at peak Sutton–Graves heating (q ∝ √ρ V³): V_E e^(−1/6) (m/s).
    pub fn speed_at_peak_heating_m_s(&self) -> f64 {
        self.entry_speed_m_s * (-1.0f64 / 6.0).dexp()
    }

    /// Sutton–Graves heat flux at altitude `alt_m` (W/m²) for constant `k_si` and nose radius
    /// `nose_radius_m`: k √(ρ/R_n) V³ along the closed-form V(h).
    pub fn heat_flux_w_m2(&self, k_si: f64, nose_radius_m: f64, alt_m: f64) -> f64 {
        k_si * (self.density_kg_m3(alt_m) / nose_radius_m).sqrt() * self.speed_m_s(alt_m).powi(3)
    }

    /// Peak Sutton–Graves heat flux (W/m²): k V_E³ √(β sin|γ| / (3 e H R_n)), at V = V_E e^(−1/6)
    /// where ρ = β sin|γ| / (3H).
    pub fn peak_heat_flux_w_m2(&self, k_si: f64, nose_radius_m: f64) -> f64 {
        let s = self.flight_path_rad.dsin().abs();
        k_si * self.entry_speed_m_s.powi(3)
            * (self.ballistic_coefficient_kg_m2 * s
                / (3.0 * std::f64::consts::E * self.scale_height_m * nose_radius_m))
                .sqrt()
    }

    /// Sutton–Graves heat load from the top of the atmosphere (h → ∞) down to altitude `alt_m`
    /// (J/m²); a run from a finite entry interface h0 takes Q(h) − Q(h0), since the √ρ weighting
    /// leaves a few tenths of a percent above a 120 km interface:
    /// Q = ∫ q dt with dt = −dh / (V sin|γ|) and dh = −H dρ/ρ, which gives
    /// Q(ρ) = k V_E² √(π β H / (R_n sin|γ|)) erf(√(ρ H / (β sin|γ|))).
    pub fn heat_load_j_m2(&self, k_si: f64, nose_radius_m: f64, alt_m: f64) -> f64 {
        let s = self.flight_path_rad.dsin().abs();
        let a = self.scale_height_m / (self.ballistic_coefficient_kg_m2 * s);
        self.total_heat_load_j_m2(k_si, nose_radius_m)
            * (a * self.density_kg_m3(alt_m)).sqrt().derf()
    }

    /// The whole Sutton–Graves heat load (to ρ → ∞): k V_E² √(π β H / (R_n sin|γ|)) (J/m²).
    pub fn total_heat_load_j_m2(&self, k_si: f64, nose_radius_m: f64) -> f64 {
        let s = self.flight_path_rad.dsin().abs();
        k_si * self.entry_speed_m_s.powi(2)
            * (std::f64::consts::PI * self.ballistic_coefficient_kg_m2 * self.scale_height_m
                / (nose_radius_m * s))
                .sqrt()
    }

    /// Altitude of peak Sutton–Graves heating (m): where ρ = β sin|γ| / (3H).
    pub fn altitude_at_peak_heating_m(&self) -> f64 {
        let rho = self.ballistic_coefficient_kg_m2 * self.flight_path_rad.dsin().abs()
            / (3.0 * self.scale_height_m);
        self.scale_height_m * (self.surface_density_kg_m3 / rho).dln()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The heat-flux curve at the closed-form peak altitude equals the closed-form peak, and the
    /// heat load's derivative −dQ/dh equals q / (V sin|γ|) (central difference, 1e-6).
    #[test]
    fn heat_formulas_agree_with_each_other() {
        let e = BallisticEntry {
            entry_speed_m_s: 12_000.0,
            flight_path_rad: (-8.0f64).to_radians(),
            ballistic_coefficient_kg_m2: 60.0,
            surface_density_kg_m3: 1.225,
            scale_height_m: 7000.0,
        };
        let (k, rn) = (1.7415e-4, 0.23);
        let h = e.altitude_at_peak_heating_m();
        assert!((e.heat_flux_w_m2(k, rn, h) / e.peak_heat_flux_w_m2(k, rn) - 1.0).abs() < 1e-12);
        let dh = 1.0;
        let dq = (e.heat_load_j_m2(k, rn, h - dh) - e.heat_load_j_m2(k, rn, h + dh)) / (2.0 * dh);
        let expect = e.heat_flux_w_m2(k, rn, h) / (e.speed_m_s(h) * e.flight_path_rad.sin().abs());
        assert!((dq / expect - 1.0).abs() < 1e-6, "{dq} {expect}");
        assert!(e.heat_load_j_m2(k, rn, 0.0) <= e.total_heat_load_j_m2(k, rn));
    }

    #[test]
    fn with_speed_at_reproduces_the_given_speed() {
        let e = BallisticEntry {
            entry_speed_m_s: 0.0,
            flight_path_rad: -0.3,
            ballistic_coefficient_kg_m2: 100.0,
            surface_density_kg_m3: 1.225,
            scale_height_m: 7200.0,
        }
        .with_speed_at(60e3, 5000.0);
        assert!((e.speed_m_s(60e3) - 5000.0).abs() < 1e-9);
        assert!(e.entry_speed_m_s > 5000.0);
    }

    /// The closed form is self-consistent: the deceleration formula evaluated at the closed-form
    /// peak altitude equals the closed-form peak value (both from NACA 1381), to rounding.
    #[test]
    fn peak_formulas_agree_with_the_deceleration_curve() {
        let e = BallisticEntry {
            entry_speed_m_s: 7500.0,
            flight_path_rad: (-20.0f64).to_radians(),
            ballistic_coefficient_kg_m2: 300.0,
            surface_density_kg_m3: 1.225,
            scale_height_m: 7200.0,
        };
        let h = e.altitude_at_peak_deceleration_m();
        assert!((e.deceleration_m_s2(h) / e.peak_deceleration_m_s2() - 1.0).abs() < 1e-12);
        assert!((e.speed_m_s(h) / e.speed_at_peak_deceleration_m_s() - 1.0).abs() < 1e-12);
        assert!(
            (e.speed_m_s(e.altitude_at_peak_heating_m()) / e.speed_at_peak_heating_m_s() - 1.0)
                .abs()
                < 1e-12
        );
    }
}
