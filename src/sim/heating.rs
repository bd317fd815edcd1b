//! Stagnation-point heating.

/// Sutton–Graves stagnation-point convective heat flux q = k √(ρ / R_n) V³ (W/m²).
///
/// `k_si` in kg^½/m (1.7415e-4 for Earth air, 1.9027e-4 for CO₂; Sutton & Graves, NASA TR R-376,
/// 1971), density `rho_kg_m3`, nose radius `nose_radius_m`, speed `speed_m_s`.
pub fn sutton_graves_w_m2(k_si: f64, rho_kg_m3: f64, nose_radius_m: f64, speed_m_s: f64) -> f64 {
    k_si * (rho_kg_m3 / nose_radius_m).sqrt() * speed_m_s.powi(3)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A hand evaluation: ρ = 1e-4 kg/m³, R_n = 1 m, V = 7 km/s → q = 1.7415e-4 · 0.01 · 3.43e11
    /// = 597.3 kW/m² (exact arithmetic, so 1e-12 relative).
    #[test]
    fn sutton_graves_hand_value() {
        let q = sutton_graves_w_m2(1.7415e-4, 1e-4, 1.0, 7000.0);
        assert!((q / (1.7415e-4 * 0.01 * 3.43e11) - 1.0).abs() < 1e-12);
    }
}
