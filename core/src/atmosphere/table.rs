//! Tabulated atmosphere profiles (altitude, temperature, pressure, density, speed of sound).
//!
//! The text format is the one of the GRAM-derived mean profiles in `data/atmospheres/`: one row
//! per altitude with five whitespace-separated columns — altitude (m), temperature (K), pressure
//! (Pa), density (kg/m³), speed of sound (m/s) — and `#` comment lines. Rows may be ascending or
//! descending. Density and pressure are interpolated in their logarithm by a cubic spline
//! (exact for an isothermal layer, where the logarithm is linear), temperature and speed
//! of sound linearly. The spline has continuous first and second derivatives: interpolating
//! linearly in the logarithm gave the density a kink at every row, and each kink costs the
//! adaptive integrator its order over the step that straddles it (FIRE II's peaks were 50 times
//! less accurate for 40 % more steps). Above the top row the density and pressure continue with
//! the spline's end slope (the top's scale height); below the bottom row the bottom row holds.

use super::AirState;
use crate::math::DetMath;

/// Why a table could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TableError {
    /// A row that is not five finite numbers.
    #[error("line {line}: {reason}")]
    BadRow {
        /// 1-based line number.
        line: usize,
        /// What is wrong with it.
        reason: String,
    },
    /// Fewer than two rows, or two rows at the same altitude.
    #[error("{0}")]
    Shape(String),
    /// More rows than [`MAX_TABLE_ROWS`].
    #[error("more than {MAX_TABLE_ROWS} rows: a table is at most {MAX_TABLE_ROWS} rows")]
    TooLong,
}

/// The most rows an atmosphere table may have (the published profiles have a few hundred; a
/// metre-by-metre profile to 100 km has 100 001).
pub const MAX_TABLE_ROWS: usize = 200_000;

/// A tabulated atmosphere profile, ascending in altitude.
#[derive(Debug, Clone, PartialEq)]
pub struct AtmosphereTable {
    alt_m: Vec<f64>,
    ln_density: Vec<f64>,
    ln_pressure: Vec<f64>,
    /// The spline's second derivatives of ln ρ at the rows (1/m²).
    ln_density_d2: Vec<f64>,
    /// The spline's second derivatives of ln p at the rows (1/m²).
    ln_pressure_d2: Vec<f64>,
    temperature_k: Vec<f64>,
    speed_of_sound_m_s: Vec<f64>,
}

/// Second derivatives M of the cubic spline through (`x`, `y`) with parabolic run-out ends
/// (M₀ = M₁, M_{n−1} = M_{n−2}: the end segments are parabolas), by the tridiagonal (Thomas)
/// algorithm. A natural spline (M = 0 at the ends) is off by h² |y''| / 8 in its end segments, as
/// much as linear interpolation; the run-out ends keep the error near h⁴ there too.
fn spline_d2(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    // Rows i = 1..n−2: h₀ M_{i−1} + 2(h₀ + h₁) M_i + h₁ M_{i+1} = 6 (Δ₁ − Δ₀), with M₀ folded
    // into the first row's diagonal and M_{n−1} into the last's.
    let mut c_prime = vec![0.0; n];
    let mut d_prime = vec![0.0; n];
    for i in 1..n - 1 {
        let (h0, h1) = (x[i] - x[i - 1], x[i + 1] - x[i]);
        let rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
        let mut diag = 2.0 * (h0 + h1);
        let mut upper = h1;
        if i == 1 {
            diag += h0;
        }
        if i == n - 2 {
            diag += h1;
            upper = 0.0;
        }
        let diag = diag - if i == 1 { 0.0 } else { h0 * c_prime[i - 1] };
        c_prime[i] = upper / diag;
        d_prime[i] = (rhs - if i == 1 { 0.0 } else { h0 * d_prime[i - 1] }) / diag;
    }
    for i in (1..n - 1).rev() {
        m[i] = d_prime[i] - c_prime[i] * if i == n - 2 { 0.0 } else { m[i + 1] };
    }
    m[0] = m[1];
    m[n - 1] = m[n - 2];
    m
}

impl AtmosphereTable {
    /// Parses the five-column text format described in the module documentation.
    pub fn parse(text: &str) -> Result<Self, TableError> {
        let mut rows: Vec<[f64; 5]> = Vec::new();
        for (i, raw) in text.lines().enumerate() {
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = line.split_whitespace().collect();
            if fields.len() < 5 {
                return Err(TableError::BadRow {
                    line: i + 1,
                    reason: format!(
                        "expected 5 columns (altitude m, T K, p Pa, rho kg/m3, a m/s), found {}",
                        fields.len()
                    ),
                });
            }
            let mut row = [0.0; 5];
            for (k, f) in fields.iter().take(5).enumerate() {
                let v: f64 = f.parse().map_err(|_| TableError::BadRow {
                    line: i + 1,
                    reason: format!("column {} is not a number: {f:?}", k + 1),
                })?;
                let ok = v.is_finite() && (k == 0 || v > 0.0);
                if !ok {
                    return Err(TableError::BadRow {
                        line: i + 1,
                        reason: format!(
                            "column {} = {v}: must be finite{}",
                            k + 1,
                            if k == 0 { "" } else { " and > 0" }
                        ),
                    });
                }
                row[k] = v;
            }
            if rows.len() == MAX_TABLE_ROWS {
                return Err(TableError::TooLong);
            }
            rows.push(row);
        }
        Self::from_rows(rows)
    }

    /// Builds a table from rows `[alt_m, T_K, p_Pa, rho_kg_m3, a_m_s]` in any order.
    pub fn from_rows(mut rows: Vec<[f64; 5]>) -> Result<Self, TableError> {
        if rows.len() < 2 {
            return Err(TableError::Shape(format!(
                "an atmosphere table needs at least 2 rows, found {}",
                rows.len()
            )));
        }
        rows.sort_by(|a, b| a[0].total_cmp(&b[0]));
        if let Some(w) = rows.windows(2).find(|w| w[1][0] <= w[0][0]) {
            return Err(TableError::Shape(format!(
                "two rows at altitude {} m",
                w[0][0]
            )));
        }
        let alt_m: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        let ln_pressure: Vec<f64> = rows.iter().map(|r| r[2].dln()).collect();
        let ln_density: Vec<f64> = rows.iter().map(|r| r[3].dln()).collect();
        Ok(Self {
            ln_density_d2: spline_d2(&alt_m, &ln_density),
            ln_pressure_d2: spline_d2(&alt_m, &ln_pressure),
            temperature_k: rows.iter().map(|r| r[1]).collect(),
            speed_of_sound_m_s: rows.iter().map(|r| r[4]).collect(),
            alt_m,
            ln_pressure,
            ln_density,
        })
    }

    /// Multiplies every density by `density_factor` and every pressure by `pressure_factor`
    /// (both > 0): the shape of the profile kept, its level moved.
    pub(crate) fn rescale(&mut self, density_factor: f64, pressure_factor: f64) {
        let (ln_rho, ln_p) = (density_factor.dln(), pressure_factor.dln());
        self.ln_density.iter_mut().for_each(|v| *v += ln_rho);
        self.ln_pressure.iter_mut().for_each(|v| *v += ln_p);
    }

    /// Lowest and highest tabulated altitudes (m).
    pub fn altitude_range_m(&self) -> (f64, f64) {
        (self.alt_m[0], self.alt_m[self.alt_m.len() - 1])
    }

    /// (value, d/d alt) of density, pressure, speed of sound and temperature at `alt_m`, on the
    /// table segment holding `segment_alt_m` (so that a slope at a row can be taken on either
    /// side); inside the table only.
    pub(crate) fn value_and_slope(&self, alt_m: f64, segment_alt_m: f64) -> [(f64, f64); 4] {
        let n = self.alt_m.len();
        let i = (self.alt_m.partition_point(|&a| a <= segment_alt_m)).clamp(1, n - 1) - 1;
        let (h0, h1) = (self.alt_m[i], self.alt_m[i + 1]);
        let step = h1 - h0;
        let b = (alt_m - h0) / step;
        let a = 1.0 - b;
        let spline = |v: &[f64], d2: &[f64]| {
            let value = a * v[i]
                + b * v[i + 1]
                + ((a * a * a - a) * d2[i] + (b * b * b - b) * d2[i + 1]) * step * step / 6.0;
            let slope = (v[i + 1] - v[i]) / step
                + ((1.0 - 3.0 * a * a) * d2[i] + (3.0 * b * b - 1.0) * d2[i + 1]) * step / 6.0;
            let e = value.dexp();
            (e, e * slope)
        };
        let linear = |v: &[f64]| {
            let slope = (v[i + 1] - v[i]) / step;
            (v[i] + b * (v[i + 1] - v[i]), slope)
        };
        [
            spline(&self.ln_density, &self.ln_density_d2),
            spline(&self.ln_pressure, &self.ln_pressure_d2),
            linear(&self.speed_of_sound_m_s),
            linear(&self.temperature_k),
        ]
    }

    /// Air state at altitude `alt_m` (m).
    pub fn at(&self, alt_m: f64) -> AirState {
        let n = self.alt_m.len();
        if alt_m <= self.alt_m[0] {
            return self.row(0);
        }
        // Index of the segment [i, i+1] holding alt_m (the top segment above the table).
        let i = (self.alt_m.partition_point(|&a| a <= alt_m)).clamp(1, n - 1) - 1;
        let (h0, h1) = (self.alt_m[i], self.alt_m[i + 1]);
        let step = h1 - h0;
        let f = (alt_m - h0) / step;
        let fc = f.min(1.0);
        let lerp_clamped = |v: &[f64]| v[i] + fc * (v[i + 1] - v[i]);
        let spline = |v: &[f64], d2: &[f64]| {
            if f > 1.0 {
                // Above the top: straight on with the end slope (the top's scale height).
                let slope = (v[i + 1] - v[i]) / step + step * (d2[i] + 2.0 * d2[i + 1]) / 6.0;
                return v[i + 1] + slope * (alt_m - h1);
            }
            let (b, a) = (f, 1.0 - f);
            a * v[i]
                + b * v[i + 1]
                + ((a * a * a - a) * d2[i] + (b * b * b - b) * d2[i + 1]) * step * step / 6.0
        };
        AirState {
            density_kg_m3: spline(&self.ln_density, &self.ln_density_d2).dexp(),
            pressure_pa: spline(&self.ln_pressure, &self.ln_pressure_d2).dexp(),
            temperature_k: lerp_clamped(&self.temperature_k),
            speed_of_sound_m_s: lerp_clamped(&self.speed_of_sound_m_s),
        }
    }

    fn row(&self, i: usize) -> AirState {
        AirState {
            density_kg_m3: self.ln_density[i].dexp(),
            pressure_pa: self.ln_pressure[i].dexp(),
            temperature_k: self.temperature_k[i],
            speed_of_sound_m_s: self.speed_of_sound_m_s[i],
        }
    }
}

/// Names of the built-in tables, for scenario files and error messages.
pub const BUILTIN_TABLES: [&str; 4] = ["earth-gram", "mars-gram", "venus-gram", "titan-gram"];

/// The text of a built-in table by name (see `data/README.md` for sources).
fn builtin_text(name: &str) -> Option<&'static str> {
    Some(match name {
        "earth-gram" => include_str!("../../../data/atmospheres/earth-gram-avg.dat"),
        "mars-gram" => include_str!("../../../data/atmospheres/mars-gram-avg.dat"),
        "venus-gram" => include_str!("../../../data/atmospheres/venus-gram-avg.dat"),
        "titan-gram" => include_str!("../../../data/atmospheres/titan-gram-avg.dat"),
        _ => return None,
    })
}

/// Parses a built-in table by name; `None` if no table has that name.
pub fn builtin_table(name: &str) -> Option<AtmosphereTable> {
    builtin_text(name).map(|t| AtmosphereTable::parse(t).expect("built-in tables parse (tested)"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_table_parses_and_decreases_in_density() {
        for name in BUILTIN_TABLES {
            let t = builtin_table(name).unwrap();
            let (lo, hi) = t.altitude_range_m();
            assert!(hi > lo + 50e3, "{name} covers at least 50 km");
            assert!(
                t.at(lo).density_kg_m3 > t.at(hi).density_kg_m3 * 1e3,
                "{name}"
            );
        }
    }

    #[test]
    fn log_interpolation_is_exact_for_isothermal_rows() {
        // Two rows of an isothermal layer with H = 7 km: the midpoint density is exact.
        let t = AtmosphereTable::from_rows(vec![
            [0.0, 250.0, 1.0e5, 1.0, 300.0],
            [
                14_000.0,
                250.0,
                1.0e5 * (-2.0f64).dexp(),
                (-2.0f64).dexp(),
                300.0,
            ],
        ])
        .unwrap();
        assert!((t.at(7000.0).density_kg_m3 - (-1.0f64).dexp()).abs() < 1e-15);
        // Above the top the scale height continues.
        assert!((t.at(21_000.0).density_kg_m3 - (-3.0f64).dexp()).abs() < 1e-15);
    }

    /// Rows of a layer with a linear temperature T = T₀ + L h (L = 3 K/km), whose density is
    /// ρ₀ (T/T₀)^−(1 + g/(R L)) (hydrostatic, ideal gas): smooth, not isothermal.
    fn linear_layer_rows(step_m: f64) -> (impl Fn(f64) -> f64, Vec<[f64; 5]>) {
        let (t0, lapse, g, r) = (200.0, 3.0e-3, 9.81, 287.0);
        let rho = move |h: f64| ((t0 + lapse * h) / t0).dpowf(-(1.0 + g / (r * lapse)));
        let rows = (0..=20)
            .map(|k| {
                let h = k as f64 * step_m;
                let t = t0 + lapse * h;
                [h, t, rho(h) * r * t, rho(h), (1.4 * r * t).sqrt()]
            })
            .collect();
        (rho, rows)
    }

    #[test]
    fn the_log_density_spline_is_accurate_and_smooth_between_rows() {
        let (rho, rows) = linear_layer_rows(2000.0);
        let t = AtmosphereTable::from_rows(rows).unwrap();
        // Midway between rows 2 km apart the cubic's error is ~h⁴ |(ln ρ)''''| / 384 ≈ 1.6e-7
        // here; linear interpolation in ln ρ was off by h² |(ln ρ)''| / 8 ≈ 1.4e-3. The run-out
        // ends are an approximation that fades within a few rows (2.3e-5 in the end segment).
        for k in 0..19 {
            let h = 2000.0 * k as f64 + 1000.0;
            let rel = (t.at(h).density_kg_m3 / rho(h) - 1.0).abs();
            let bound = if (4..16).contains(&k) { 2e-7 } else { 3e-5 };
            assert!(rel < bound, "{h} m: {rel:e}");
        }
        // The slope of ln ρ is continuous across a row (it jumped by ~4e-6 /m, 3 % of itself,
        // with linear interpolation).
        let ln = |h: f64| t.at(h).density_kg_m3.dln();
        let d = 1e-3;
        let below = (ln(10_000.0) - ln(10_000.0 - d)) / d;
        let above = (ln(10_000.0 + d) - ln(10_000.0)) / d;
        assert!(((above - below) / below).abs() < 1e-5, "{below} {above}");
    }

    #[test]
    fn bad_rows_are_reported_with_their_line() {
        let e = AtmosphereTable::parse("# h T p rho a\n0 250 1e5 1.2 300\n1000 250 x 1 300\n")
            .unwrap_err();
        assert_eq!(
            e,
            TableError::BadRow {
                line: 3,
                reason: "column 3 is not a number: \"x\"".into()
            }
        );
        assert!(AtmosphereTable::parse("0 250 1e5 1.2 300\n").is_err());
        assert!(AtmosphereTable::parse("0 250 1e5 -1.2 300\n10 250 1e5 1 300").is_err());
    }
}
