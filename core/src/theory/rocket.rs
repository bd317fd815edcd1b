//! Rocket basics (lecture notes 3.1–3.2): mass parameters, engine performance, and burnout in
//! free space and straight up under constant gravity.
//!
//! Definitions as in Curtis, *Orbital Mechanics for Engineering Students*, ch. 11: structural
//! coefficient ε = m_s/(m_s + m_p), payload ratio λ = m_L/(m_s + m_p), mass ratio
//! n = m0/m_f = (m_L + m_s + m_p)/(m_L + m_s) = (1 + λ)/(ε + λ), propellant fraction
//! ζ = m_p/m0; thrust T = ṁ c with c = Isp g0, and at ambient pressure p_a, T = T_vac − p_a A_e.

use crate::math::DetMath;
use crate::units::G0_M_S2;

/// The mass parameters of one stage with its payload (kg in, ratios out).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MassParameters {
    /// Structural coefficient ε = m_s/(m_s + m_p).
    pub structural_coefficient: f64,
    /// Payload ratio λ = m_L/(m_s + m_p).
    pub payload_ratio: f64,
    /// Mass ratio n = m0/m_f.
    pub mass_ratio: f64,
    /// Propellant fraction ζ = m_p/m0.
    pub propellant_fraction: f64,
}

impl MassParameters {
    /// From the payload `payload_kg`, structure `structure_kg` and propellant `propellant_kg`.
    pub fn of(payload_kg: f64, structure_kg: f64, propellant_kg: f64) -> Self {
        let m0 = payload_kg + structure_kg + propellant_kg;
        let step = structure_kg + propellant_kg;
        Self {
            structural_coefficient: structure_kg / step,
            payload_ratio: payload_kg / step,
            mass_ratio: m0 / (payload_kg + structure_kg),
            propellant_fraction: propellant_kg / m0,
        }
    }
}

/// Effective exhaust speed c = Isp g0 (m/s) of a specific impulse `isp_s` (s).
pub fn exhaust_speed_m_s(isp_s: f64) -> f64 {
    isp_s * G0_M_S2
}

/// Thrust (N) at ambient pressure `ambient_pa` of an engine of vacuum thrust `vacuum_thrust_n`
/// and nozzle exit area `exit_area_m2`: T = T_vac − p_a A_e.
pub fn thrust_at_pressure_n(vacuum_thrust_n: f64, exit_area_m2: f64, ambient_pa: f64) -> f64 {
    vacuum_thrust_n - ambient_pa * exit_area_m2
}

/// Burnout of a constant-thrust burn of exhaust speed `c_m_s`, mass ratio `n` and duration
/// `burn_time_s` starting at rest: (speed m/s, distance m) in free space,
/// v = c ln n and s = c t_b (1 − ln n / (n − 1)).
pub fn free_space_burnout(c_m_s: f64, n: f64, burn_time_s: f64) -> (f64, f64) {
    let ln_n = n.dln();
    (c_m_s * ln_n, c_m_s * burn_time_s * (1.0 - ln_n / (n - 1.0)))
}

/// The same burn straight up under constant gravity `g_m_s2`, starting at speed `v0_m_s`:
/// (burnout speed v0 + c ln n − g t_b, height gained v0 t_b + s_free − g t_b²/2, and the apogee
/// above the start, that height plus v_bo²/(2g)) in m/s and m.
pub fn vertical_burnout(
    c_m_s: f64,
    n: f64,
    burn_time_s: f64,
    g_m_s2: f64,
    v0_m_s: f64,
) -> (f64, f64, f64) {
    let (dv, s) = free_space_burnout(c_m_s, n, burn_time_s);
    let v = v0_m_s + dv - g_m_s2 * burn_time_s;
    let h = v0_m_s * burn_time_s + s - 0.5 * g_m_s2 * burn_time_s * burn_time_s;
    (v, h, h + v * v / (2.0 * g_m_s2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mass_parameters_by_hand() {
        // 1000 kg payload, 2000 kg structure, 17 000 kg propellant: ε = 2/19, λ = 1/19,
        // n = 20 000/3000, ζ = 17/20; and n = (1 + λ)/(ε + λ).
        let p = MassParameters::of(1000.0, 2000.0, 17_000.0);
        assert!((p.structural_coefficient - 2.0 / 19.0).abs() < 1e-15);
        assert!((p.payload_ratio - 1.0 / 19.0).abs() < 1e-15);
        assert!((p.mass_ratio - 20.0 / 3.0).abs() < 1e-14);
        assert!((p.propellant_fraction - 0.85).abs() < 1e-15);
        let n = (1.0 + p.payload_ratio) / (p.structural_coefficient + p.payload_ratio);
        assert!((n - p.mass_ratio).abs() < 1e-13);
    }

    #[test]
    fn engine_and_burnout_by_hand() {
        assert!((exhaust_speed_m_s(300.0) - 2941.995).abs() < 1e-9);
        // 1000 kN in vacuum, 1.5 m² exit at sea level (101 325 Pa): 848 012.5 N.
        assert!((thrust_at_pressure_n(1.0e6, 1.5, 101_325.0) - 848_012.5).abs() < 1e-6);
        // n = e: v = c, s = c t_b (1 − 1/(e − 1)).
        let (v, s) = free_space_burnout(3000.0, std::f64::consts::E, 100.0);
        assert!((v - 3000.0).abs() < 1e-9);
        assert!((s - 3000.0 * 100.0 * (1.0 - 1.0 / (std::f64::consts::E - 1.0))).abs() < 1e-6);
    }
}
