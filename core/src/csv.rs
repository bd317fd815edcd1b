//! The samples of a trajectory as columns (name with its unit, one value per sample), and as
//! CSV, one row per sample: the CSV is written from the columns, so a reader of either (the
//! Python package's arrays, a spreadsheet) gets the same numbers.

use std::fmt::Write as _;

use super::nondimensional::Nondimensional;
use super::trajectory::{Sample, TermMagnitudes, Trajectory};
use super::units::{j_m2_to_j_cm2, m_to_km, rad_to_deg, w_m2_to_w_cm2};

/// One column of the sample table: its name (the unit in it, as the CSV's header writes it),
/// how the CSV writes its numbers, and its values, one per sample.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleColumn {
    /// The name, e.g. `altitude_km`.
    pub name: &'static str,
    /// Written in exponent form (`1.2e-5`) rather than plainly; both are the shortest text
    /// that reads back as the same number.
    pub exponent: bool,
    /// The values, in the unit of the name.
    pub values: Vec<f64>,
}

/// A column's name, its CSV form, and its value at a sample.
type ColumnOf = (&'static str, bool, fn(&Sample) -> f64);

/// The columns every run has, in the CSV's order.
const BASE_COLUMNS: [ColumnOf; 29] = [
    ("time_s", false, |s| s.t_s),
    ("altitude_km", false, |s| s.alt_m / 1000.0),
    ("speed_km_s", false, |s| s.speed_m_s / 1000.0),
    ("flight_path_deg", false, |s| rad_to_deg(s.flight_path_rad)),
    ("heading_deg", false, |s| rad_to_deg(s.heading_rad)),
    ("latitude_deg", false, |s| rad_to_deg(s.lat_rad)),
    ("longitude_deg", false, |s| rad_to_deg(s.lon_rad)),
    ("downrange_km", false, |s| s.downrange_m / 1000.0),
    ("mach", false, |s| s.mach),
    ("density_kg_m3", true, |s| s.density_kg_m3),
    ("dynamic_pressure_pa", false, |s| s.dynamic_pressure_pa),
    ("deceleration_g", false, |s| s.deceleration_g),
    ("heat_flux_w_cm2", false, |s| {
        w_m2_to_w_cm2(s.heat_flux_w_m2)
    }),
    ("heat_load_j_cm2", false, |s| {
        j_m2_to_j_cm2(s.heat_load_j_m2)
    }),
    ("mass_kg", false, |s| s.mass_kg),
    ("radiative_heat_flux_w_cm2", false, |s| {
        w_m2_to_w_cm2(s.radiative_heat_flux_w_m2)
    }),
    ("total_heat_flux_w_cm2", false, |s| {
        w_m2_to_w_cm2(s.total_heat_flux_w_m2())
    }),
    ("total_heat_load_j_cm2", false, |s| {
        j_m2_to_j_cm2(s.total_heat_load_j_m2())
    }),
    ("wall_temperature_k", false, |s| s.wall_temperature_k),
    ("heat_flux_dkr_w_cm2", false, |s| {
        w_m2_to_w_cm2(s.heat_flux_dkr_w_m2)
    }),
    ("vertical_speed_m_s", false, |s| s.vertical_speed_m_s()),
    ("thrust_n", false, |s| s.thrust_n),
    ("throttle", false, |s| s.throttle),
    ("propellant_kg", false, |s| s.propellant_kg),
    ("drag_area_m2", false, |s| s.drag_area_m2),
    ("pitch_deg", false, |s| rad_to_deg(s.pitch_rad)),
    ("inertial_speed_m_s", false, |s| s.inertial_speed_m_s),
    ("bank_deg", false, |s| rad_to_deg(s.bank_rad)),
    ("bank_command_deg", false, |s| {
        rad_to_deg(s.bank_command_rad)
    }),
];

/// The columns of a run with a `[target]`.
const TARGET_COLUMNS: [ColumnOf; 2] = [
    ("range_to_go_km", false, |s| m_to_km(s.range_to_go_m)),
    ("crossrange_km", false, |s| m_to_km(s.crossrange_m)),
];

impl Trajectory {
    /// The sample table as columns, in the CSV's order: the state and loads, the equations'
    /// term magnitudes, the non-dimensional groups, and with a `[target]` the range to go and
    /// the crossrange.
    pub fn sample_columns(&self) -> Vec<SampleColumn> {
        let of = |(name, exponent, f): ColumnOf| SampleColumn {
            name,
            exponent,
            values: self.samples.iter().map(f).collect(),
        };
        let mut out: Vec<SampleColumn> = BASE_COLUMNS.into_iter().map(of).collect();
        for (k, (name, _)) in TermMagnitudes::default().named().into_iter().enumerate() {
            out.push(SampleColumn {
                name,
                exponent: true,
                values: self.samples.iter().map(|s| s.terms.named()[k].1).collect(),
            });
        }
        let groups: Vec<[f64; 6]> = self
            .samples
            .iter()
            .map(|s| self.nondimensional(s).values())
            .collect();
        for (k, name) in Nondimensional::COLUMNS.into_iter().enumerate() {
            out.push(SampleColumn {
                name,
                exponent: true,
                values: groups.iter().map(|g| g[k]).collect(),
            });
        }
        if self.world.target.is_some() {
            out.extend(TARGET_COLUMNS.into_iter().map(of));
        }
        out
    }

    /// Writes the samples as CSV, one row per sample, units in the column names.
    pub fn to_csv(&self) -> String {
        let columns = self.sample_columns();
        let names: Vec<&str> = columns.iter().map(|c| c.name).collect();
        let mut out = names.join(",");
        out.push('\n');
        for i in 0..self.samples.len() {
            for (k, c) in columns.iter().enumerate() {
                if k > 0 {
                    out.push(',');
                }
                let v = c.values[i];
                let _ = if c.exponent {
                    write!(out, "{v:e}")
                } else {
                    write!(out, "{v}")
                };
            }
            out.push('\n');
        }
        out
    }
}
