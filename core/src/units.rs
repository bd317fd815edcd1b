//! Unit conversions between the SI units of the core and the units people read and type.
//!
//! The core works in m, s, kg, rad, W/m² and J/m². Degrees, km, km/s, W/cm², J/cm² and g exist
//! only at the edges (scenario files, CLI output, UI, plots); every conversion goes through this
//! module so there is exactly one place where a factor can be wrong.

/// Standard acceleration of gravity g0 (m/s²), used for loads in g and for Isp (exact, by
/// definition; CGPM 1901, also the US Standard Atmosphere 1976 value).
pub const G0_M_S2: f64 = 9.80665;

/// Metres per kilometre.
pub const M_PER_KM: f64 = 1000.0;

/// Square metres per square centimetre inverse: W/m² → W/cm² divides by this (10⁴).
pub const CM2_PER_M2: f64 = 1.0e4;

/// Kilometres to metres.
pub fn km_to_m(km: f64) -> f64 {
    km * M_PER_KM
}

/// Metres to kilometres.
pub fn m_to_km(m: f64) -> f64 {
    m / M_PER_KM
}

/// Degrees to radians.
pub fn deg_to_rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// Radians to degrees.
pub fn rad_to_deg(rad: f64) -> f64 {
    rad.to_degrees()
}

/// Heat flux: W/m² to W/cm².
pub fn w_m2_to_w_cm2(q_w_m2: f64) -> f64 {
    q_w_m2 / CM2_PER_M2
}

/// Heat load: J/m² to J/cm².
pub fn j_m2_to_j_cm2(q_j_m2: f64) -> f64 {
    q_j_m2 / CM2_PER_M2
}

/// Multiples of standard gravity g0 to an acceleration (m/s²).
pub fn g_to_m_s2(g: f64) -> f64 {
    g * G0_M_S2
}

/// Acceleration (m/s²) to multiples of standard gravity g0.
pub fn m_s2_to_g(a_m_s2: f64) -> f64 {
    a_m_s2 / G0_M_S2
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips() {
        assert_eq!(m_to_km(km_to_m(12.5)), 12.5);
        assert!((rad_to_deg(deg_to_rad(33.0)) - 33.0).abs() < 1e-12);
        assert_eq!(w_m2_to_w_cm2(1.0e4), 1.0);
        assert_eq!(m_s2_to_g(G0_M_S2), 1.0);
    }
}
