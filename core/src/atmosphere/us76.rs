//! US Standard Atmosphere 1976 (NOAA-S/T 76-1562).
//!
//! 0–86 km: the standard's layer model in geopotential altitude (linear molecular-temperature
//! segments, hydrostatic pressure), with the molecular-weight ratio M/M0 of its Table 8 between
//! 80 and 86 km for the kinetic temperature. Above 86 km the standard's diffusive upper model is
//! represented by a table generated from an independent implementation of it
//! (`data/atmospheres/us76-upper.dat`, see `data/README.md`), interpolated in log density.

use crate::math::DetMath;
use std::sync::OnceLock;

use super::hermite::HermiteProfile;
use super::{AirState, AtmosphereTable};

/// Standard gravity (m/s²).
const G0: f64 = 9.80665;
/// Universal gas constant as the standard defines it (J/(mol K)).
const R_STAR: f64 = 8.31432;
/// Sea-level mean molecular weight (kg/mol).
const M0: f64 = 28.9644e-3;
/// Effective Earth radius for geopotential altitude (m).
const R0: f64 = 6_356_766.0;
/// Ratio of specific heats for the speed of sound.
const GAMMA: f64 = 1.4;
/// Sea-level pressure (Pa).
const P_SEA_LEVEL: f64 = 101_325.0;
/// Top of the layer model in geometric altitude (m); 84.852 km geopotential.
const LAYER_MODEL_TOP_M: f64 = 86_000.0;

/// Layer bases: geopotential altitude (m), molecular temperature (K), lapse rate (K/m).
const LAYERS: [(f64, f64, f64); 7] = [
    (0.0, 288.15, -6.5e-3),
    (11_000.0, 216.65, 0.0),
    (20_000.0, 216.65, 1.0e-3),
    (32_000.0, 228.65, 2.8e-3),
    (47_000.0, 270.65, 0.0),
    (51_000.0, 270.65, -2.8e-3),
    (71_000.0, 214.65, -2.0e-3),
];

/// M/M0 from 80 to 86 km geometric altitude in 0.5 km steps (the standard's Table 8).
const MOLECULAR_WEIGHT_RATIO: [f64; 13] = [
    1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870, 0.999829, 0.999786,
    0.999741, 0.999694, 0.999641, 0.999579,
];

/// Pressure (Pa) at each layer base, integrated from sea level with the hydrostatic equation.
fn base_pressures() -> &'static [f64; 7] {
    static P: OnceLock<[f64; 7]> = OnceLock::new();
    P.get_or_init(|| {
        let mut p = [P_SEA_LEVEL; 7];
        for i in 1..7 {
            let (hb, tb, l) = LAYERS[i - 1];
            p[i] = layer_pressure(p[i - 1], tb, l, LAYERS[i].0 - hb);
        }
        p
    })
}

/// Hydrostatic pressure `dh` metres (geopotential) above a base at `pb`, `tb` with lapse `l`.
fn layer_pressure(pb: f64, tb: f64, l: f64, dh: f64) -> f64 {
    let k = G0 * M0 / R_STAR;
    if l == 0.0 {
        pb * (-k * dh / tb).dexp()
    } else {
        // x^y as exp(y ln x): the same to ~1e-15 here, at a third of libm pow's cost.
        pb * ((k / l) * (tb / (tb + l * dh)).dln()).dexp()
    }
}

/// The upper table, its density and pressure levelled to the layer model's at 86 km. The two
/// sources differ there by 5e-5 (the table's generator and this layer model round the
/// standard's constants differently); left alone, that step in density is a discontinuity in
/// the equations of motion that the adaptive integrator pays for in accuracy.
fn upper_table() -> &'static AtmosphereTable {
    static T: OnceLock<AtmosphereTable> = OnceLock::new();
    T.get_or_init(|| {
        let mut t =
            AtmosphereTable::parse(include_str!("../../../data/atmospheres/us76-upper.dat"))
                .expect("the vendored US76 upper table parses (tested)");
        let (top, base) = (layer_model(LAYER_MODEL_TOP_M), t.at(LAYER_MODEL_TOP_M));
        t.rescale(
            top.density_kg_m3 / base.density_kg_m3,
            top.pressure_pa / base.pressure_pa,
        );
        t
    })
}

/// Geometric altitudes (m) where the standard's density has a kink (its slope jumps with the
/// temperature's lapse rate): the layer bases from 11 km geopotential up, and 86 km, where the
/// layer model's last lapse rate meets the isothermal start of the upper model.
pub fn us76_kink_altitudes_m() -> &'static [f64; 7] {
    static K: OnceLock<[f64; 7]> = OnceLock::new();
    K.get_or_init(|| {
        let mut k = [LAYER_MODEL_TOP_M; 7];
        for (i, l) in LAYERS.iter().skip(1).enumerate() {
            // Geometric from geopotential: z = R₀ h / (R₀ − h).
            k[i] = R0 * l.0 / (R0 - l.0);
        }
        k
    })
}

/// US Standard Atmosphere 1976 at geometric altitude `alt_m` (m, ≥ 0). Up to 150 km it is read
/// from cubic Hermite tables of the layer model's formulas (below 86 km) and of the upper
/// table's spline (above), within 1.1e-8 and 1.4e-7 of them at a quarter of their cost; higher
/// up, the upper table itself.
pub fn us76(alt_m: f64) -> AirState {
    if alt_m <= LAYER_MODEL_TOP_M {
        let h = R0 * alt_m / (R0 + alt_m);
        let mut air = layer_grid().at(h);
        air.temperature_k *= molecular_weight_ratio(alt_m);
        return air;
    }
    let fine = upper_grid();
    if alt_m < fine.end_m() {
        return fine.at(alt_m);
    }
    upper_table().at(alt_m)
}

/// The layer model by its formulas (the reference the grid is built from and tested on).
pub fn us76_layer_formulas(alt_m: f64) -> AirState {
    layer_model(alt_m.min(LAYER_MODEL_TOP_M))
}

/// The upper table by its spline (the reference its grid is built from and tested on).
pub fn us76_upper_spline(alt_m: f64) -> AirState {
    upper_table().at(alt_m.max(LAYER_MODEL_TOP_M))
}

/// Grid spacing (m) of both Hermite tables: it divides every layer base (in geopotential
/// altitude) and every row of the upper table, so no interval straddles a kink or a row. The
/// interpolation error is ~(Δ/H)⁴/384 relative: 1.1e-8 for the smallest scale height (5.46 km,
/// at 186.9 K).
const GRID_SPACING_M: f64 = 250.0;
/// Intervals of the layer grid: up to 85 km geopotential, past the layer model's 84.852 km top.
const LAYER_GRID_INTERVALS: usize = 340;
/// Intervals of the upper grid: 86 to 150 km, where entries decelerate; above, the table.
const UPPER_GRID_INTERVALS: usize = 256;

/// The layer model on a grid in geopotential altitude h, with the exact slopes taken with each
/// interval's own lapse rate L (the hydrostatic d ln p/dh = −g₀M₀/(R* T_M),
/// d ln ρ/dh = d ln p/dh − L/T_M, d ln a/dh = L/(2 T_M), dT_M/dh = L), so the kinks at the layer
/// bases are kept exactly and T_M, linear in h, is exact.
fn layer_grid() -> &'static HermiteProfile {
    static G: OnceLock<HermiteProfile> = OnceLock::new();
    G.get_or_init(|| {
        let k = G0 * M0 / R_STAR;
        HermiteProfile::build(0.0, GRID_SPACING_M, LAYER_GRID_INTERVALS, |i, h| {
            let layer = layer_index((i as f64 + 0.5) * GRID_SPACING_M);
            let (hb, tb, l) = LAYERS[layer];
            let tm = tb + l * (h - hb);
            let p = layer_pressure(base_pressures()[layer], tb, l, h - hb);
            let rho = p * M0 / (R_STAR * tm);
            let a = (GAMMA * R_STAR * tm / M0).sqrt();
            let dlnp = -k / tm;
            [
                (rho, rho * (dlnp - l / tm)),
                (p, p * dlnp),
                (a, a * l / (2.0 * tm)),
                (tm, l),
            ]
        })
    })
}

/// The upper table's spline on a grid in geometric altitude from 86 km, with its slopes.
fn upper_grid() -> &'static HermiteProfile {
    static G: OnceLock<HermiteProfile> = OnceLock::new();
    G.get_or_init(|| {
        let t = upper_table();
        HermiteProfile::build(
            LAYER_MODEL_TOP_M,
            GRID_SPACING_M,
            UPPER_GRID_INTERVALS,
            |i, z| t.value_and_slope(z, LAYER_MODEL_TOP_M + (i as f64 + 0.5) * GRID_SPACING_M),
        )
    })
}

/// The layer holding geopotential altitude `h` (m).
fn layer_index(h: f64) -> usize {
    LAYERS.partition_point(|l| l.0 <= h).clamp(1, 7) - 1
}

/// M/M₀ at geometric altitude `alt_m` (m): 1 up to 80 km, the standard's Table 8 above.
fn molecular_weight_ratio(alt_m: f64) -> f64 {
    if alt_m > 80_000.0 {
        let x = (alt_m - 80_000.0) / 500.0;
        let j = (x.floor() as usize).min(11);
        let f = x - j as f64;
        MOLECULAR_WEIGHT_RATIO[j] + f * (MOLECULAR_WEIGHT_RATIO[j + 1] - MOLECULAR_WEIGHT_RATIO[j])
    } else {
        1.0
    }
}

/// The standard's layer model (0–86 km) at geometric altitude `alt_m` (m).
fn layer_model(alt_m: f64) -> AirState {
    let h = R0 * alt_m / (R0 + alt_m);
    let i = layer_index(h);
    let (hb, tb, l) = LAYERS[i];
    let tm = tb + l * (h - hb);
    let p = layer_pressure(base_pressures()[i], tb, l, h - hb);
    AirState {
        density_kg_m3: p * M0 / (R_STAR * tm),
        pressure_pa: p,
        temperature_k: tm * molecular_weight_ratio(alt_m),
        speed_of_sound_m_s: (GAMMA * R_STAR * tm / M0).sqrt(),
    }
}
