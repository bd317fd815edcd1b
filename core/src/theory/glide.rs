//! The equilibrium glide (NACA Report 1382; lecture notes 2.5): lift balances weight less the
//! centrifugal term, ½ρV²S C_L cos σ = m (g − V²/r), with γ ≈ 0 and an exponential atmosphere.
//!
//! With E = (L/D) cos σ the vertical lift-to-drag ratio, β = m/(C_D S) and u = V/√(g r):
//! - V(h)² = g r / (1 + ρ r E / (2β)),
//! - D/m = g (1 − u²) / E,
//! - range s = (E r / 2) ln[(1 − u_f²)/(1 − u_0²)],
//! - time t = (E/2) √(r/g) ln[(1 + u_0)(1 − u_f) / ((1 − u_0)(1 + u_f))],
//! - Sutton–Graves q = k √(2β/(E r R_n)) (g r)^{3/2} u² √(1 − u²), largest at u² = 2/3:
//!   q_max = (2/(3√3)) k g r √(2 β g / (E R_n)),
//! - heat load Q = (k/2) g r^{3/2} √(2 β E / R_n) [asin u − u √(1 − u²)] from u_f to u_0.
//!
//! V(h) uses the local r = R + h and g = μ/r²; range, time and the heat closed forms hold r and
//! g constant at their values at the reference altitude (the glide's altitude band is ~1 % of r).

use serde::Serialize;

use super::fit::ExponentialFit;
use crate::math::DetMath;

/// The inputs of the equilibrium-glide closed forms.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EquilibriumGlide {
    /// Vertical lift-to-drag ratio E = (L/D) cos σ (> 0).
    pub vertical_lift_to_drag: f64,
    /// The full L/D (the sensed load is D √(1 + (L/D)²)).
    pub lift_to_drag: f64,
    /// Ballistic coefficient β = m / (C_D S) (kg/m²).
    pub ballistic_coefficient_kg_m2: f64,
    /// The exponential atmosphere.
    pub fit: ExponentialFit,
    /// Planet radius R (m).
    pub planet_radius_m: f64,
    /// Gravitational parameter μ (m³/s²).
    pub mu_m3_s2: f64,
    /// Altitude at which r and g are held for range, time and heating (m).
    pub reference_altitude_m: f64,
}

impl EquilibriumGlide {
    fn r_ref(&self) -> f64 {
        self.planet_radius_m + self.reference_altitude_m
    }

    fn g_ref(&self) -> f64 {
        self.mu_m3_s2 / self.r_ref().powi(2)
    }

    /// Circular speed √(g r) at the reference altitude (m/s).
    pub fn circular_speed_m_s(&self) -> f64 {
        (self.g_ref() * self.r_ref()).sqrt()
    }

    /// u = V / √(g r) at the reference altitude.
    pub fn u(&self, speed_m_s: f64) -> f64 {
        speed_m_s / self.circular_speed_m_s()
    }

    /// Equilibrium-glide speed at altitude `alt_m` (m/s).
    pub fn speed_m_s(&self, alt_m: f64) -> f64 {
        let r = self.planet_radius_m + alt_m;
        let g = self.mu_m3_s2 / (r * r);
        let z = self.fit.density_kg_m3(alt_m) * r * self.vertical_lift_to_drag
            / (2.0 * self.ballistic_coefficient_kg_m2);
        (g * r / (1.0 + z)).sqrt()
    }

    /// Drag deceleration D/m at altitude `alt_m` on the glide (m/s²): (g − V²/r)/E.
    pub fn deceleration_m_s2(&self, alt_m: f64) -> f64 {
        let r = self.planet_radius_m + alt_m;
        let g = self.mu_m3_s2 / (r * r);
        let v = self.speed_m_s(alt_m);
        (g - v * v / r) / self.vertical_lift_to_drag
    }

    /// Sensed deceleration |L + D|/m at altitude `alt_m` (m/s²): D √(1 + (L/D)²).
    pub fn sensed_deceleration_m_s2(&self, alt_m: f64) -> f64 {
        self.deceleration_m_s2(alt_m) * (1.0 + self.lift_to_drag * self.lift_to_drag).sqrt()
    }

    /// Ground range flown from speed `v0_m_s` down to `vf_m_s` (m); `None` at or above the
    /// circular speed (no equilibrium glide there).
    pub fn range_m(&self, v0_m_s: f64, vf_m_s: f64) -> Option<f64> {
        let (u0, uf) = (self.u(v0_m_s), self.u(vf_m_s));
        (u0 < 1.0).then(|| {
            0.5 * self.vertical_lift_to_drag
                * self.r_ref()
                * ((1.0 - uf * uf) / (1.0 - u0 * u0)).dln()
        })
    }

    /// Time to slow from `v0_m_s` to `vf_m_s` (s); `None` at or above the circular speed.
    pub fn time_s(&self, v0_m_s: f64, vf_m_s: f64) -> Option<f64> {
        let (u0, uf) = (self.u(v0_m_s), self.u(vf_m_s));
        (u0 < 1.0).then(|| {
            0.5 * self.vertical_lift_to_drag
                * (self.r_ref() / self.g_ref()).sqrt()
                * ((1.0 + u0) * (1.0 - uf) / ((1.0 - u0) * (1.0 + uf))).dln()
        })
    }

    /// Sutton–Graves heat flux on the glide at speed `speed_m_s` (W/m²).
    pub fn heat_flux_w_m2(&self, k_si: f64, nose_radius_m: f64, speed_m_s: f64) -> f64 {
        let u = self.u(speed_m_s).min(1.0);
        let (g, r) = (self.g_ref(), self.r_ref());
        k_si * (2.0 * self.ballistic_coefficient_kg_m2
            / (self.vertical_lift_to_drag * r * nose_radius_m))
            .sqrt()
            * (g * r).powf(1.5)
            * u
            * u
            * (1.0 - u * u).sqrt()
    }

    /// The largest Sutton–Graves heat flux of a glide entered at `v0_m_s` (W/m²) and the speed
    /// where it occurs: at u² = 2/3, or at the entry if that is slower.
    pub fn peak_heat_flux(&self, k_si: f64, nose_radius_m: f64, v0_m_s: f64) -> (f64, f64) {
        let v_star = ((2.0f64 / 3.0).sqrt() * self.circular_speed_m_s()).min(v0_m_s);
        (self.heat_flux_w_m2(k_si, nose_radius_m, v_star), v_star)
    }

    /// Sutton–Graves heat load from `v0_m_s` down to `vf_m_s` (J/m²).
    pub fn heat_load_j_m2(&self, k_si: f64, nose_radius_m: f64, v0_m_s: f64, vf_m_s: f64) -> f64 {
        let prim = |u: f64| {
            let u = u.clamp(0.0, 1.0);
            u.dasin() - u * (1.0 - u * u).sqrt()
        };
        let (g, r) = (self.g_ref(), self.r_ref());
        0.5 * k_si
            * g
            * r.powf(1.5)
            * (2.0 * self.ballistic_coefficient_kg_m2 * self.vertical_lift_to_drag / nose_radius_m)
                .sqrt()
            * (prim(self.u(v0_m_s)) - prim(self.u(vf_m_s)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn glide() -> EquilibriumGlide {
        EquilibriumGlide {
            vertical_lift_to_drag: 0.3,
            lift_to_drag: 0.3,
            ballistic_coefficient_kg_m2: 60.0,
            fit: ExponentialFit {
                surface_density_kg_m3: 1.225,
                scale_height_m: 7200.0,
                method: String::new(),
            },
            planet_radius_m: 6_371_000.0,
            mu_m3_s2: 3.986_004_418e14,
            reference_altitude_m: 60_000.0,
        }
    }

    /// The closed forms agree with each other: the peak heat flux is the maximum of the flux
    /// curve (scanned), dQ/dV = q dt/dV with dt/dV = −E/(g(1 − u²)), and ds/dV = V dt/dV.
    #[test]
    fn closed_forms_are_consistent() {
        let e = glide();
        let (k, rn) = (1.7415e-4, 0.23);
        let vc = e.circular_speed_m_s();
        let (qmax, vstar) = e.peak_heat_flux(k, rn, 0.99 * vc);
        let scan = (1..1000)
            .map(|i| e.heat_flux_w_m2(k, rn, vc * i as f64 / 1000.0))
            .fold(0.0, f64::max);
        assert!((scan / qmax - 1.0).abs() < 1e-5 && scan <= qmax * (1.0 + 1e-12));
        assert!((vstar / vc - (2.0f64 / 3.0).sqrt()).abs() < 1e-12);
        let (v, dv) = (0.6 * vc, 0.01);
        let g = e.g_ref();
        let u = e.u(v);
        let dt_dv = e.vertical_lift_to_drag / (g * (1.0 - u * u));
        let dq = (e.heat_load_j_m2(k, rn, v + dv, 0.1 * vc)
            - e.heat_load_j_m2(k, rn, v - dv, 0.1 * vc))
            / (2.0 * dv);
        assert!((dq / (e.heat_flux_w_m2(k, rn, v) * dt_dv) - 1.0).abs() < 1e-6);
        let ds = (e.range_m(v + dv, 0.1 * vc).unwrap() - e.range_m(v - dv, 0.1 * vc).unwrap())
            / (2.0 * dv);
        assert!((ds / (v * dt_dv) - 1.0).abs() < 1e-6);
        assert!(e.range_m(1.01 * vc, 0.5 * vc).is_none());
    }
}
