//! The parameter table: one row per numeric scenario key, with its unit and conversion to SI,
//! its physical range, and where it has them, the app's slider range, the largest spread a
//! `[dispersions]` entry may give it, and the string-table key of its tooltip. The scenario
//! validation, the app's sliders and URL state, `[dispersions]` and the comparisons that vary a
//! parameter all read it: a range is written once, here.
//!
//! Ranges are in the file's units (km, deg, kN, …), as a student writes them. A bound that
//! depends on the rest of the file (a stop altitude below the start altitude, a jettisoned mass
//! below the vehicle's) narrows the row's range where the validation knows it.

use crate::scenario::ScenarioError;
use crate::units::{deg_to_rad, km_to_m, m_to_km, rad_to_deg};

/// How a file unit converts to SI.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Conversion {
    /// Already SI (m, s, kg, Pa, m/s, a ratio).
    Si,
    /// Kilometres (km, km/s) to metres.
    Kilo,
    /// Degrees to radians.
    Degrees,
    /// Multiples of standard gravity g₀ to m/s².
    Gravities,
}

impl Conversion {
    /// `v` in file units, in SI.
    pub fn to_si(self, v: f64) -> f64 {
        match self {
            Self::Si => v,
            Self::Kilo => km_to_m(v),
            Self::Degrees => deg_to_rad(v),
            Self::Gravities => crate::units::g_to_m_s2(v),
        }
    }

    /// `v` in SI, in file units.
    pub fn from_si(self, v: f64) -> f64 {
        match self {
            Self::Si => v,
            Self::Kilo => m_to_km(v),
            Self::Degrees => rad_to_deg(v),
            Self::Gravities => crate::units::m_s2_to_g(v),
        }
    }
}

/// A closed or half-open interval `[lo, hi]` or `(lo, hi]` (file units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lower bound.
    pub lo: f64,
    /// Whether the lower bound is excluded.
    pub lo_open: bool,
    /// Upper bound (included).
    pub hi: f64,
}

impl Range {
    /// Whether `v` is finite and inside.
    pub fn contains(&self, v: f64) -> bool {
        v.is_finite()
            && (if self.lo_open {
                v > self.lo
            } else {
                v >= self.lo
            })
            && v <= self.hi
    }
}

/// An app slider over part of a parameter's range (file units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slider {
    /// Left end.
    pub min: f64,
    /// Right end.
    pub max: f64,
    /// A logarithmic slider (for quantities spanning decades).
    pub logarithmic: bool,
}

/// One row of the table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Param {
    /// The key as a file writes it; an array's items as `[]` (`parachutes[].diameter_m`).
    pub key: &'static str,
    /// The unit as the file and its error messages write it (`km`, `deg`, empty for a ratio).
    pub unit: &'static str,
    /// Its conversion to SI.
    pub conversion: Conversion,
    /// The physical range: what a file may give.
    pub range: Range,
    /// The app's slider, for a parameter the app lets a student move.
    pub slider: Option<Slider>,
    /// The largest σ or half-width a `[dispersions]` entry may give (file units).
    pub spread_max: Option<f64>,
    /// The string-table key of its tooltip in the app.
    pub tooltip: Option<&'static str>,
}

impl Param {
    const fn new(
        key: &'static str,
        unit: &'static str,
        conversion: Conversion,
        (lo, lo_open, hi): (f64, bool, f64),
    ) -> Self {
        Self {
            key,
            unit,
            conversion,
            range: Range { lo, lo_open, hi },
            slider: None,
            spread_max: None,
            tooltip: None,
        }
    }

    const fn slider(
        mut self,
        min: f64,
        max: f64,
        logarithmic: bool,
        tooltip: &'static str,
    ) -> Self {
        self.slider = Some(Slider {
            min,
            max,
            logarithmic,
        });
        self.tooltip = Some(tooltip);
        self
    }

    const fn spread(mut self, max: f64) -> Self {
        self.spread_max = Some(max);
        self
    }

    /// `v` (file units) checked against the row's range; the error names `key` (the row's
    /// key with its index, e.g. `parachutes[1].diameter_m`), the value and the range.
    pub fn check_at(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        check_range(key, v, self.range, self.unit)
    }

    /// `v` (file units) checked against the row's range, the error naming the row's key.
    pub fn check(&self, v: f64) -> Result<f64, ScenarioError> {
        self.check_at(self.key, v)
    }

    /// `v` in SI checked against the row's range (converted to file units), the error naming
    /// `key`: how a dispersed run's values are validated like a file's.
    pub fn check_si_at(&self, key: &str, v_si: f64) -> Result<f64, ScenarioError> {
        check_range(key, self.conversion.from_si(v_si), self.range, self.unit).map(|_| v_si)
    }
}

/// `v` checked against `range` (its unit written after it), the error naming `key`, the value
/// and the range.
pub fn check_range(key: &str, v: f64, range: Range, unit: &str) -> Result<f64, ScenarioError> {
    if range.contains(v) {
        return Ok(v);
    }
    let text = format!(
        "{}{}, {}]",
        if range.lo_open { "(" } else { "[" },
        number(range.lo),
        number(range.hi)
    );
    let unit = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    Err(ScenarioError::new(
        key,
        "out_of_range",
        &[("value", &number(v)), ("range", &format!("{text}{unit}"))],
    ))
}

/// A number as an error message writes it: plainly, or in exponent form when tiny or huge
/// (1e-308, not three hundred zeros).
pub fn number(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e9).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Largest and smallest values shared by several rows.
pub mod limits {
    /// Highest altitude (km).
    pub const ALTITUDE_KM: f64 = 1.0e6;
    /// Above Jupiter's escape speed (59.5 km/s), the fastest entries there are.
    pub const SPEED_KM_S: f64 = 80.0;
    /// Heaviest vehicle or stage (kg).
    pub const MASS_KG: f64 = 1.0e8;
    /// The lightest vehicle: 1 g, a pebble-sized meteoroid (lighter bodies burn up, and the
    /// continuum aerodynamics of the equations no longer hold).
    pub const MIN_MASS_KG: f64 = 1.0e-3;
    /// Largest reference area (m²).
    pub const AREA_M2: f64 = 1.0e4;
    /// The smallest reference area: 1 mm² (a diameter of 1.1 mm).
    pub const MIN_AREA_M2: f64 = 1.0e-6;
    /// The smallest diameter: 1 mm.
    pub const MIN_DIAMETER_M: f64 = 1.0e-3;
    /// The smallest ballistic coefficient: 0.01 kg/m², below a ballute's (~0.1 kg/m²).
    pub const MIN_BALLISTIC_KG_M2: f64 = 0.01;
    /// Longest time (s).
    pub const TIME_S: f64 = 1.0e8;
    /// Largest specific impulse (s): above any chemical engine (H2/O2 vacuum ≈ 465 s) and
    /// below the electric ones, which no ascent or landing flies.
    pub const ISP_S: f64 = 1000.0;
}

mod rows;
pub use rows::*;

/// The row of `key`, an array's index written or not (`parachutes[2].diameter_m` and
/// `parachutes[].diameter_m` name the same row).
pub fn param(key: &str) -> Option<&'static Param> {
    let mut plain = String::with_capacity(key.len());
    let mut in_index = false;
    for c in key.chars() {
        match c {
            '[' => {
                in_index = true;
                plain.push('[');
            }
            ']' => {
                in_index = false;
                plain.push(']');
            }
            _ if in_index => {}
            _ => plain.push(c),
        }
    }
    PARAMS.iter().copied().find(|p| p.key == plain)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_slider_and_spread_lies_inside_its_physical_range() {
        for p in PARAMS {
            if let Some(s) = p.slider {
                assert!(
                    p.range.contains(s.min) && p.range.contains(s.max) && s.min < s.max,
                    "{}: slider [{}, {}] outside {:?}",
                    p.key,
                    s.min,
                    s.max,
                    p.range
                );
                assert!(
                    !s.logarithmic || s.min > 0.0,
                    "{}: log slider from 0",
                    p.key
                );
                assert!(p.tooltip.is_some(), "{}: a slider without a tooltip", p.key);
            }
            if let Some(m) = p.spread_max {
                assert!(m > 0.0 && m.is_finite(), "{}", p.key);
            }
        }
    }

    #[test]
    fn keys_are_unique_and_found_with_or_without_an_index() {
        for (i, p) in PARAMS.iter().enumerate() {
            // A table's two columns share its key.
            let same = PARAMS[..i].iter().filter(|q| q.key == p.key).count();
            let two_columns = ["guidance.pitch_table[]", "vehicle.drag_mach_table[]"];
            assert!(same == 0 || two_columns.contains(&p.key), "{} twice", p.key);
        }
        assert_eq!(param("parachutes[3].diameter_m"), Some(&PARACHUTE_DIAMETER));
        assert_eq!(param("vehicle.lift_to_drag"), Some(&VEHICLE_LIFT_TO_DRAG));
        assert_eq!(param("vehicle.nothing"), None);
    }

    #[test]
    fn a_value_out_of_range_names_the_key_the_value_and_the_range() {
        let e = VEHICLE_LIFT_TO_DRAG.check(7.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "vehicle.lift_to_drag: 7 is out of range: allowed [-5, 5]"
        );
        let e = PARACHUTE_DIAMETER
            .check_at("parachutes[1].diameter_m", 0.0)
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "parachutes[1].diameter_m: 0 is out of range: allowed (0, 200] m"
        );
        // In SI: 95° of flight-path angle, converted back to the file's degrees.
        let e = START_FLIGHT_PATH
            .check_si_at("start.flight_path_deg", 95f64.to_radians())
            .unwrap_err();
        assert!(
            e.to_string().starts_with("start.flight_path_deg: 95"),
            "{e}"
        );
    }
}
