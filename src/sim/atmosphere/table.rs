//! Tabulated atmosphere profiles (altitude, temperature, pressure, density, speed of sound).
//!
//! The text format is the one of the GRAM-derived mean profiles in `data/atmospheres/`: one row
//! per altitude with five whitespace-separated columns — altitude (m), temperature (K), pressure
//! (Pa), density (kg/m³), speed of sound (m/s) — and `#` comment lines. Rows may be ascending or
//! descending. Density and pressure are interpolated linearly in their logarithm (exact for an
//! isothermal layer), temperature and speed of sound linearly. Above the top row the density and
//! pressure continue with the top segment's scale height; below the bottom row the bottom row
//! holds.

use super::AirState;
use crate::sim::math::DetMath;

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
}

/// A tabulated atmosphere profile, ascending in altitude.
#[derive(Debug, Clone, PartialEq)]
pub struct AtmosphereTable {
    alt_m: Vec<f64>,
    ln_density: Vec<f64>,
    ln_pressure: Vec<f64>,
    temperature_k: Vec<f64>,
    speed_of_sound_m_s: Vec<f64>,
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
        Ok(Self {
            alt_m: rows.iter().map(|r| r[0]).collect(),
            temperature_k: rows.iter().map(|r| r[1]).collect(),
            ln_pressure: rows.iter().map(|r| r[2].dln()).collect(),
            ln_density: rows.iter().map(|r| r[3].dln()).collect(),
            speed_of_sound_m_s: rows.iter().map(|r| r[4]).collect(),
        })
    }

    /// Lowest and highest tabulated altitudes (m).
    pub fn altitude_range_m(&self) -> (f64, f64) {
        (self.alt_m[0], self.alt_m[self.alt_m.len() - 1])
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
        let f = (alt_m - h0) / (h1 - h0);
        let lerp = |v: &[f64]| v[i] + f * (v[i + 1] - v[i]);
        let fc = f.min(1.0);
        let lerp_clamped = |v: &[f64]| v[i] + fc * (v[i + 1] - v[i]);
        AirState {
            density_kg_m3: lerp(&self.ln_density).dexp(),
            pressure_pa: lerp(&self.ln_pressure).dexp(),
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
