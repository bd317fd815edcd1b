//! The samples of a trajectory as CSV, one row per sample, units in the column names.

use std::fmt::Write as _;

use super::nondimensional::Nondimensional;
use super::trajectory::{TermMagnitudes, Trajectory};
use super::units::{j_m2_to_j_cm2, m_to_km, rad_to_deg, w_m2_to_w_cm2};

impl Trajectory {
    /// Writes the samples as CSV, one row per sample, units in the column names.
    pub fn to_csv(&self) -> String {
        let mut out = String::from(
            "time_s,altitude_km,speed_km_s,flight_path_deg,heading_deg,latitude_deg,longitude_deg,\
             downrange_km,mach,density_kg_m3,dynamic_pressure_pa,deceleration_g,heat_flux_w_cm2,\
             heat_load_j_cm2,mass_kg,radiative_heat_flux_w_cm2,total_heat_flux_w_cm2,\
             total_heat_load_j_cm2,wall_temperature_k,heat_flux_dkr_w_cm2,vertical_speed_m_s,\
             thrust_n,throttle,propellant_kg,drag_area_m2,pitch_deg,inertial_speed_m_s,bank_deg,\
             bank_command_deg",
        );
        let target = self.world.target;
        for (name, _) in TermMagnitudes::default().named() {
            out.push(',');
            out.push_str(name);
        }
        for name in Nondimensional::COLUMNS {
            out.push(',');
            out.push_str(name);
        }
        if target.is_some() {
            out.push_str(",range_to_go_km,crossrange_km");
        }
        out.push('\n');
        for s in &self.samples {
            let _ = write!(
                out,
                "{},{},{},{},{},{},{},{},{},{:e},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                s.t_s,
                s.alt_m / 1000.0,
                s.speed_m_s / 1000.0,
                rad_to_deg(s.flight_path_rad),
                rad_to_deg(s.heading_rad),
                rad_to_deg(s.lat_rad),
                rad_to_deg(s.lon_rad),
                s.downrange_m / 1000.0,
                s.mach,
                s.density_kg_m3,
                s.dynamic_pressure_pa,
                s.deceleration_g,
                w_m2_to_w_cm2(s.heat_flux_w_m2),
                j_m2_to_j_cm2(s.heat_load_j_m2),
                s.mass_kg,
                w_m2_to_w_cm2(s.radiative_heat_flux_w_m2),
                w_m2_to_w_cm2(s.total_heat_flux_w_m2()),
                j_m2_to_j_cm2(s.total_heat_load_j_m2()),
                s.wall_temperature_k,
                w_m2_to_w_cm2(s.heat_flux_dkr_w_m2),
                s.vertical_speed_m_s(),
                s.thrust_n,
                s.throttle,
                s.propellant_kg,
                s.drag_area_m2,
                rad_to_deg(s.pitch_rad),
                s.inertial_speed_m_s,
                rad_to_deg(s.bank_rad),
                rad_to_deg(s.bank_command_rad),
            );
            for (_, v) in s.terms.named() {
                let _ = write!(out, ",{v:e}");
            }
            for v in self.nondimensional(s).values() {
                let _ = write!(out, ",{v:e}");
            }
            if target.is_some() {
                let _ = write!(
                    out,
                    ",{},{}",
                    m_to_km(s.range_to_go_m),
                    m_to_km(s.crossrange_m)
                );
            }
            out.push('\n');
        }
        out
    }
}
