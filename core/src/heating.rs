//! Stagnation-point heating: convective (Sutton–Graves; Detra–Kemp–Riddell for air), radiative
//! (Tauber–Sutton for Earth and Mars) and the radiative-equilibrium wall temperature.
//!
//! All fluxes in W/m² with SI inputs; the correlations published in W/cm² are converted here.

use crate::math::DetMath;
use crate::units::CM2_PER_M2;
use std::sync::OnceLock;

/// Sutton–Graves stagnation-point convective heat flux q = k √(ρ / R_n) V³ (W/m²).
///
/// `k_si` in kg^½/m (1.7415e-4 for Earth air, 1.9027e-4 for CO₂; Sutton & Graves, NASA TR R-376,
/// 1971), density `rho_kg_m3`, nose radius `nose_radius_m`, speed `speed_m_s`.
pub fn sutton_graves_w_m2(k_si: f64, rho_kg_m3: f64, nose_radius_m: f64, speed_m_s: f64) -> f64 {
    // The speed's magnitude: a held path's speed lands a hair below zero at its top (−2e-16
    // m/s), which gave a negative flux here and a NaN in the Detra–Kemp–Riddell power.
    k_si * (rho_kg_m3 / nose_radius_m).sqrt() * speed_m_s.abs().powi(3)
}

/// Detra–Kemp–Riddell cold-wall convective heat flux for air (W/m²):
/// q = 1.1035e4 W/cm² · R_n^−½ · √(ρ/ρ_SL) · (V/V_c)^3.15, with R_n in m, ρ_SL = 1.225 kg/m³ and
/// V_c = 7924.8 m/s (26 000 ft/s). Detra, Kemp & Riddell, "Addendum to Heat transfer to
/// satellite vehicles re-entering the atmosphere", Jet Propulsion 27(12), 1957; 17 600
/// BTU ft^−1.5 s^−1 converted to SI (R_n in m) is 1.10348e4 W/cm².
pub fn detra_kemp_riddell_w_m2(rho_kg_m3: f64, nose_radius_m: f64, speed_m_s: f64) -> f64 {
    const C_W_CM2: f64 = 1.1035e4;
    const RHO_SL_KG_M3: f64 = 1.225;
    const V_CIRC_M_S: f64 = 7924.8;
    C_W_CM2 * CM2_PER_M2 / nose_radius_m.sqrt()
        * (rho_kg_m3 / RHO_SL_KG_M3).sqrt()
        // x^3.15 as exp(3.15 ln x): the same to ~1e-15 at half of libm pow's cost.
        * (3.15 * (speed_m_s.abs() / V_CIRC_M_S).dln()).dexp()
}

/// The gas of a Tauber–Sutton radiative correlation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum RadiativeGas {
    /// Earth air (Tauber & Sutton 1991, Eq. 2).
    EarthAir,
    /// Mars, 97 % CO₂ / 3 % N₂ (Tauber & Sutton 1991, Eq. 3).
    MarsCo2,
}

/// f(V) of Tauber & Sutton's Earth relation: (V m/s, f).
const F_EARTH: [(f64, f64); 19] = [
    (9000.0, 1.5),
    (9250.0, 4.3),
    (9500.0, 9.7),
    (9750.0, 19.5),
    (10000.0, 35.0),
    (10250.0, 55.0),
    (10500.0, 81.0),
    (10750.0, 115.0),
    (11000.0, 151.0),
    (11500.0, 238.0),
    (12000.0, 359.0),
    (12500.0, 495.0),
    (13000.0, 660.0),
    (13500.0, 850.0),
    (14000.0, 1065.0),
    (14500.0, 1313.0),
    (15000.0, 1550.0),
    (15500.0, 1780.0),
    (16000.0, 2040.0),
];

/// f(V) of Tauber & Sutton's Mars relation: (V m/s, f).
const F_MARS: [(f64, f64); 17] = [
    (6000.0, 0.2),
    (6150.0, 1.0),
    (6300.0, 1.95),
    (6500.0, 3.42),
    (6700.0, 5.1),
    (6900.0, 7.1),
    (7000.0, 8.1),
    (7200.0, 10.2),
    (7400.0, 12.5),
    (7600.0, 14.8),
    (7800.0, 17.1),
    (8000.0, 19.2),
    (8200.0, 21.4),
    (8400.0, 24.1),
    (8600.0, 26.0),
    (8800.0, 28.9),
    (9000.0, 32.8),
];

/// Monotone cubic (PCHIP, Fritsch & Carlson, SIAM J. Numer. Anal. 17(2), 1980, with
/// Fritsch & Butland's harmonic-mean slopes) interpolation in a velocity table: zero below its
/// first speed (the relation gives no radiation there), held at the last value above its last
/// speed. The values at the tabulated speeds are the published ones; between them the slope is
/// continuous. Linear interpolation put a corner in the flux at every tabulated speed, which
/// split Hayabusa's radiative peak into two humps and cost the heat-load quadrature its order.
fn table_f(t: &[(f64, f64)], slopes: &[f64], v: f64) -> f64 {
    let n = t.len();
    if v.is_nan() || v < t[0].0 {
        return 0.0;
    }
    let i = t.partition_point(|p| p.0 <= v);
    if i >= n {
        return t[n - 1].1;
    }
    let (xa, ya) = t[i - 1];
    let (xb, yb) = t[i];
    let h = xb - xa;
    let s = (v - xa) / h;
    let (da, db) = (slopes[i - 1], slopes[i]);
    let (s2, s3) = (s * s, s * s * s);
    (2.0 * s3 - 3.0 * s2 + 1.0) * ya
        + (s3 - 2.0 * s2 + s) * h * da
        + (-2.0 * s3 + 3.0 * s2) * yb
        + (s3 - s2) * h * db
}

/// The PCHIP slopes of a table at its nodes.
fn pchip_slopes(t: &[(f64, f64)]) -> Vec<f64> {
    (0..t.len()).map(|k| pchip_slope(t, k)).collect()
}

/// The PCHIP slopes of the Earth and Mars f(V) tables, computed once.
fn f_slopes(gas: RadiativeGas) -> &'static [f64] {
    static EARTH: OnceLock<Vec<f64>> = OnceLock::new();
    static MARS: OnceLock<Vec<f64>> = OnceLock::new();
    match gas {
        RadiativeGas::EarthAir => EARTH.get_or_init(|| pchip_slopes(&F_EARTH)),
        RadiativeGas::MarsCo2 => MARS.get_or_init(|| pchip_slopes(&F_MARS)),
    }
}

/// The PCHIP slope dy/dx at node `k` of the table: the weighted harmonic mean of the adjacent
/// secants inside (zero at a local extremum), the shape-preserving three-point formula at the
/// ends.
fn pchip_slope(t: &[(f64, f64)], k: usize) -> f64 {
    let n = t.len();
    let secant = |j: usize| (t[j + 1].1 - t[j].1) / (t[j + 1].0 - t[j].0);
    let width = |j: usize| t[j + 1].0 - t[j].0;
    if n < 3 {
        return secant(0);
    }
    let end = |h0: f64, h1: f64, d0: f64, d1: f64| {
        let d = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if d.signum() != d0.signum() {
            0.0
        } else if d0.signum() != d1.signum() && d.abs() > 3.0 * d0.abs() {
            3.0 * d0
        } else {
            d
        }
    };
    if k == 0 {
        return end(width(0), width(1), secant(0), secant(1));
    }
    if k == n - 1 {
        return end(width(n - 2), width(n - 3), secant(n - 2), secant(n - 3));
    }
    let (d0, d1) = (secant(k - 1), secant(k));
    if d0 * d1 <= 0.0 {
        return 0.0;
    }
    let (h0, h1) = (width(k - 1), width(k));
    let (w1, w2) = (2.0 * h1 + h0, h1 + 2.0 * h0);
    (w1 + w2) / (w1 / d0 + w2 / d1)
}

/// Tauber–Sutton stagnation-point radiative heat flux q = C R_n^a ρ^b f(V) (W/m²). Tauber &
/// Sutton, "Stagnation-point radiative heating relations for Earth and Mars entries", J.
/// Spacecraft and Rockets 28(1), 1991 (tables as transcribed in public codes that cite it).
///
/// Earth: C = 4.736e4 W/cm², b = 1.22, a = 1.072e6 V^−1.88 ρ^−0.325 capped at 1, and at 0.6 for
/// 1 ≤ R_n ≤ 2 m and 0.5 for 2 < R_n ≤ 3 m. Mars: C = 2.35e4, a = 0.526, b = 1.19. The tables
/// span 9–16 km/s (Earth) and 6–9 km/s (Mars): zero below, held above. The relations were fitted
/// for R_n 0.3–3 m ([`tauber_sutton_nose_radius_ok`]).
pub fn tauber_sutton_w_m2(
    gas: RadiativeGas,
    rho_kg_m3: f64,
    nose_radius_m: f64,
    speed_m_s: f64,
) -> f64 {
    if rho_kg_m3 <= 0.0 {
        return 0.0;
    }
    // Powers as exp(y ln x) with ln ρ taken once (the same to ~1e-14; libm pow costs three
    // times as much and this runs at every sample and quadrature point).
    let ln_rho = rho_kg_m3.dln();
    let (c, a, b, f) = match gas {
        RadiativeGas::EarthAir => {
            let f = table_f(&F_EARTH, f_slopes(gas), speed_m_s);
            if f == 0.0 {
                return 0.0;
            }
            let a =
                earth_exponent_uncapped(ln_rho, speed_m_s).min(earth_exponent_cap(nose_radius_m));
            (4.736e4, a, 1.22, f)
        }
        RadiativeGas::MarsCo2 => (
            2.35e4,
            0.526,
            1.19,
            table_f(&F_MARS, f_slopes(gas), speed_m_s),
        ),
    };
    if f == 0.0 {
        return 0.0;
    }
    c * (a * nose_radius_m.dln() + b * ln_rho).dexp() * f * CM2_PER_M2
}

/// Tauber–Sutton's Earth exponent of R_n before its cap, 1.072e6 V^−1.88 ρ^−0.325.
fn earth_exponent_uncapped(ln_rho: f64, speed_m_s: f64) -> f64 {
    1.072e6 * (-1.88 * speed_m_s.dln() - 0.325 * ln_rho).dexp()
}

/// The cap on Tauber–Sutton's Earth exponent of R_n: 1, or 0.6 for 1 ≤ R_n ≤ 2 m and 0.5 above.
fn earth_exponent_cap(nose_radius_m: f64) -> f64 {
    if (1.0..=2.0).contains(&nose_radius_m) {
        0.6
    } else if nose_radius_m > 2.0 {
        0.5
    } else {
        1.0
    }
}

/// Where the relation's flux has a corner in (ρ, V) besides its table: the logarithm of the
/// Earth exponent over its cap, ln(a_uncapped / a_cap), which changes sign where the cap starts
/// to hold; `None` for a relation without one (Mars's exponent is constant).
pub fn tauber_sutton_cap_margin(
    gas: RadiativeGas,
    rho_kg_m3: f64,
    nose_radius_m: f64,
    speed_m_s: f64,
) -> Option<f64> {
    match gas {
        // ln 1.072e6 − 1.88 ln V − 0.325 ln ρ − ln a_cap, without the exponential.
        RadiativeGas::EarthAir if rho_kg_m3 > 0.0 => Some(
            1.072e6f64.dln()
                - 1.88 * speed_m_s.dln()
                - 0.325 * rho_kg_m3.dln()
                - earth_exponent_cap(nose_radius_m).dln(),
        ),
        _ => None,
    }
}

/// The lowest speed (m/s) at which a Tauber–Sutton relation gives any radiation (the first
/// speed of its table).
pub fn tauber_sutton_min_speed_m_s(gas: RadiativeGas) -> f64 {
    match gas {
        RadiativeGas::EarthAir => F_EARTH[0].0,
        RadiativeGas::MarsCo2 => F_MARS[0].0,
    }
}

/// Whether a nose radius (m) lies in the range Tauber & Sutton fitted (0.3–3 m).
pub fn tauber_sutton_nose_radius_ok(nose_radius_m: f64) -> bool {
    (0.3..=3.0).contains(&nose_radius_m)
}

/// The speeds (m/s) a Tauber–Sutton relation was fitted over: 10–16 km/s for Earth (Tauber &
/// Sutton 1991; its f(V) table starts at 9 km/s, where radiation begins); for Mars its f(V)
/// table's own span, 6–9 km/s (the paper gives no separate range: estimated from the table).
pub fn tauber_sutton_speed_range_m_s(gas: RadiativeGas) -> (f64, f64) {
    match gas {
        RadiativeGas::EarthAir => (10.0e3, 16.0e3),
        RadiativeGas::MarsCo2 => (F_MARS[0].0, F_MARS[F_MARS.len() - 1].0),
    }
}

/// Whether a free-stream density (kg/m³) lies in the range Tauber & Sutton fitted: 6.66e-5 to
/// 6.31e-4 for Earth (the paper's); 1e-4 to 1e-3 for Mars, an estimate of the densities of its
/// Mars cases, which the paper does not state as a range (so are the nose radii, 0.3–3 m, for
/// Mars).
pub fn tauber_sutton_density_ok(gas: RadiativeGas, rho_kg_m3: f64) -> bool {
    match gas {
        RadiativeGas::EarthAir => (6.66e-5..=6.31e-4).contains(&rho_kg_m3),
        RadiativeGas::MarsCo2 => (1e-4..=1e-3).contains(&rho_kg_m3),
    }
}

/// Stefan–Boltzmann constant σ (W m⁻² K⁻⁴), exact in the 2019 SI (CODATA 2018).
pub const STEFAN_BOLTZMANN_W_M2_K4: f64 = 5.670_374_419e-8;

/// Radiative-equilibrium wall temperature T_w = (q / (ε σ))^¼ (K): the temperature at which a
/// wall of emissivity `emissivity` re-radiates the whole incoming flux `q_w_m2` (W/m²).
pub fn radiative_equilibrium_wall_k(q_w_m2: f64, emissivity: f64) -> f64 {
    (q_w_m2.max(0.0) / (emissivity * STEFAN_BOLTZMANN_W_M2_K4))
        .sqrt()
        .sqrt()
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

    /// A published value: V = 7.8 km/s, ρ = 1.0e-4 kg/m³ (80 km of a ρ0 = 1.225, H = 8.5 km
    /// atmosphere), R_n = 0.5 m gives ≈ 1.17 MW/m² (the novasolver re-entry calculator, which
    /// uses the same k): 0.1 % covers its three-digit rounding.
    #[test]
    fn sutton_graves_published_value() {
        let rho = 1.225 * (-80.0f64 / 8.5).exp();
        let q = sutton_graves_w_m2(1.7415e-4, rho, 0.5, 7800.0);
        assert!((q / 1.17e6 - 1.0).abs() < 2e-3, "{q}");
    }

    /// At V = V_c the velocity factor is 1: q = 11035 · √(1e-4/1.225) = 99.702 W/cm² (R_n = 1 m),
    /// and the English form (17 600 BTU ft^-1.5 s^-1, R_n = 1 ft) gives the same within the
    /// 0.04 % of the constant's rounding.
    #[test]
    fn detra_kemp_riddell_hand_and_english_values() {
        let q = detra_kemp_riddell_w_m2(1e-4, 1.0, 7924.8) / 1e4;
        assert!((q - 11035.0 * (1e-4f64 / 1.225).sqrt()).abs() < 1e-9);
        assert!((q - 99.702).abs() < 1e-3);
        // English units: 17 600 BTU/(ft² s) for R_n = 1 ft; 1 BTU/(ft² s) = 11 356.53 W/m².
        let english_w_m2 = 17_600.0 * 11_356.53 * (1e-4f64 / 1.225).sqrt();
        let si = detra_kemp_riddell_w_m2(1e-4, 0.3048, 7924.8);
        assert!((si / english_w_m2 - 1.0).abs() < 4e-4);
    }

    /// Tauber–Sutton Earth at 11 km/s, ρ = 1e-4, R_n = 1 m: 4.736e4 · 10^-4.88 · 151 = 94.273
    /// W/cm²; the nose-radius caps (R_n = 3 m: a = 0.5) and the Mars relation at a table node.
    #[test]
    fn tauber_sutton_worked_values() {
        let e = |rho, rn, v| tauber_sutton_w_m2(RadiativeGas::EarthAir, rho, rn, v) / 1e4;
        assert!((e(1e-4, 1.0, 11_000.0) - 94.273).abs() < 1e-3);
        assert!(
            (e(1e-4, 3.0, 11_000.0) - 4.736e4 * 3f64.powf(0.5) * 1e-4f64.powf(1.22) * 151.0).abs()
                < 1e-9
        );
        // a = 0.725 uncapped at R_n = 0.5 m: 8.5537 W/cm².
        assert!((e(7e-5, 0.5, 10_000.0) - 8.5537).abs() < 1e-3);
        let m = tauber_sutton_w_m2(RadiativeGas::MarsCo2, 3e-4, 1.0, 7000.0) / 1e4;
        assert!((m - 12.2272).abs() < 1e-3);
        // Below the tables: no radiation.
        assert_eq!(e(1e-4, 1.0, 8000.0), 0.0);
    }

    /// The monotone cubic through f(V): the published value at every node, between two nodes
    /// within their values (monotone, no overshoot) and close to the chord where the table is
    /// nearly straight, and a slope without jumps at a node.
    /// The cap margin is ln(a_uncapped / a_cap): its exponential times the cap is the exponent
    /// written out, 1.072e6 V^−1.88 ρ^−0.325 (1e-12), and the flux's exponent is capped exactly
    /// where it is positive.
    #[test]
    fn cap_margin_marks_where_the_earth_exponent_is_capped() {
        for (rho, rn, v) in [
            (1e-5, 0.8, 11_000.0),
            (1e-3, 1.5, 10_000.0),
            (3e-4, 2.5, 12_000.0),
        ] {
            let m = tauber_sutton_cap_margin(RadiativeGas::EarthAir, rho, rn, v).unwrap();
            let written = 1.072e6 * v.powf(-1.88) * rho.powf(-0.325);
            assert!((m.exp() * earth_exponent_cap(rn) / written - 1.0).abs() < 1e-12);
        }
        let capped = tauber_sutton_cap_margin(RadiativeGas::EarthAir, 1e-6, 0.8, 11_000.0);
        let uncapped = tauber_sutton_cap_margin(RadiativeGas::EarthAir, 1e-2, 0.8, 11_000.0);
        assert!(capped.unwrap() > 0.0 && uncapped.unwrap() < 0.0);
        assert_eq!(
            tauber_sutton_cap_margin(RadiativeGas::MarsCo2, 1e-4, 1.0, 7000.0),
            None
        );
    }

    #[test]
    fn radiative_velocity_function_is_monotone_and_smooth() {
        for table in [&F_EARTH[..], &F_MARS[..]] {
            let slopes = pchip_slopes(table);
            let table_f = |t: &[(f64, f64)], v: f64| table_f(t, &slopes, v);
            for w in table.windows(2) {
                assert_eq!(table_f(table, w[0].0), w[0].1);
                let mid = table_f(table, 0.5 * (w[0].0 + w[1].0));
                assert!(mid > w[0].1 && mid < w[1].1, "{w:?}: {mid}");
            }
            for p in &table[1..table.len() - 1] {
                let dv = 1e-3;
                let below = (table_f(table, p.0) - table_f(table, p.0 - dv)) / dv;
                let above = (table_f(table, p.0 + dv) - table_f(table, p.0)) / dv;
                assert!((above - below).abs() < 1e-5 * below.abs(), "{p:?}");
            }
        }
        // Mars 7400–7600 m/s is nearly straight (secants 0.0105, 0.0115, 0.0115 /(m/s)): the
        // midpoint within 0.5 % of the chord's 13.65.
        let mars = table_f(&F_MARS, f_slopes(RadiativeGas::MarsCo2), 7500.0);
        assert!((mars / 13.65 - 1.0).abs() < 5e-3);
    }

    /// q = 1 MW/m², ε = 0.85 → 2134.24 K; ε = 1 → 2049.26 K (σ CODATA 2018).
    #[test]
    fn wall_temperature_values() {
        assert!((radiative_equilibrium_wall_k(1e6, 0.85) - 2134.24).abs() < 0.01);
        assert!((radiative_equilibrium_wall_k(1e6, 1.0) - 2049.26).abs() < 0.01);
        assert_eq!(radiative_equilibrium_wall_k(0.0, 0.5), 0.0);
    }
}
