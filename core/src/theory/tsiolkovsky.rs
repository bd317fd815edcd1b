//! The rocket equation (Tsiolkovsky): Δv = Isp g0 ln(m0 / mf), in free space.

use crate::math::DetMath;
use crate::units::G0_M_S2;

/// Ideal velocity change (m/s) of a burn from mass `m0_kg` to `mf_kg` at specific impulse
/// `isp_s` (s).
pub fn delta_v_m_s(isp_s: f64, m0_kg: f64, mf_kg: f64) -> f64 {
    isp_s * G0_M_S2 * (m0_kg / mf_kg).dln()
}

/// Final-to-initial mass ratio mf/m0 needed for `delta_v_m_s` at `isp_s`: exp(−Δv/(Isp g0)).
pub fn mass_ratio(isp_s: f64, delta_v_m_s: f64) -> f64 {
    (-delta_v_m_s / (isp_s * G0_M_S2)).dexp()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_of_each_other() {
        let dv = delta_v_m_s(320.0, 1000.0, 250.0);
        // 320 × 9.80665 × ln 4 = 4350.3 m/s.
        assert!((dv - 320.0 * 9.80665 * 4f64.dln()).abs() < 1e-9);
        assert!((mass_ratio(320.0, dv) - 0.25).abs() < 1e-15);
    }
}
