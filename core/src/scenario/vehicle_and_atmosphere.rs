//! Validation of the `[atmosphere]` and `[vehicle]` blocks.

use super::checks::{DEFAULT_EMISSIVITY, choice, required, schedule};
use super::{FileReader, ScenarioError, ScenarioFile};
use crate::atmosphere::{Atmosphere, AtmosphereTable, Exponential, builtin_table};
use crate::params as P;
use crate::planet::Planet;
use crate::units::{deg_to_rad, km_to_m};
use crate::vehicle::{Bank, Drag, Schedule, Vehicle};

impl ScenarioFile {
    pub(super) fn atmosphere(
        &self,
        planet: &Planet,
        read_file: Option<FileReader<'_>>,
    ) -> Result<Atmosphere, ScenarioError> {
        let default_kind = match planet.id {
            "earth" => "us76",
            "moon" => "none",
            "jupiter" => "exponential",
            _ => "table",
        };
        let a = self.atmosphere.clone().unwrap_or_default();
        let kind = choice(
            "atmosphere.kind",
            a.kind.as_deref().unwrap_or(default_kind),
            &["none", "exponential", "us76", "table"],
        )?;
        let only = |allowed: &[&str]| -> Result<(), ScenarioError> {
            let given = [
                ("surface_density_kg_m3", a.surface_density_kg_m3.is_some()),
                ("scale_height_km", a.scale_height_km.is_some()),
                ("table", a.table.is_some()),
                ("file", a.file.is_some()),
            ];
            match given.iter().find(|(k, set)| *set && !allowed.contains(k)) {
                Some((k, _)) => Err(ScenarioError::new(
                    format!("atmosphere.{k}"),
                    "vehicle.atmosphere_key_not_for_kind",
                    &[("kind", &format!("{kind:?}"))],
                )),
                None => Ok(()),
            }
        };
        Ok(match kind {
            "none" => {
                only(&[])?;
                Atmosphere::None
            }
            "us76" => {
                only(&[])?;
                if planet.id != "earth" {
                    return Err(ScenarioError::new(
                        "atmosphere.kind",
                        "vehicle.us76_only_earth",
                        &[("planet", &planet.name)],
                    ));
                }
                Atmosphere::Us76
            }
            "exponential" => {
                only(&["surface_density_kg_m3", "scale_height_km"])?;
                if !planet.has_atmosphere()
                    && (a.surface_density_kg_m3.is_none() || a.scale_height_km.is_none())
                {
                    return Err(ScenarioError::new(
                        "atmosphere.surface_density_kg_m3",
                        "vehicle.no_default_atmosphere",
                        &[("planet", &planet.name)],
                    ));
                }
                let rho0 = P::ATMOSPHERE_SURFACE_DENSITY.check(
                    a.surface_density_kg_m3
                        .unwrap_or(planet.exp_surface_density_kg_m3),
                )?;
                let h_km = P::ATMOSPHERE_SCALE_HEIGHT.check(
                    a.scale_height_km
                        .unwrap_or(planet.exp_scale_height_m / 1000.0),
                )?;
                let (gas, gamma) = if planet.gas_constant_j_kg_k > 0.0 {
                    (planet.gas_constant_j_kg_k, planet.heat_capacity_ratio)
                } else {
                    (287.053, 1.4)
                };
                Atmosphere::Exponential(Exponential::new(
                    rho0,
                    km_to_m(h_km),
                    planet.surface_gravity_m_s2(),
                    gas,
                    gamma,
                ))
            }
            _ => {
                only(&["table", "file"])?;
                let table = match (&a.table, &a.file) {
                    (Some(_), Some(_)) => {
                        return Err(ScenarioError::new(
                            "atmosphere.file",
                            "vehicle.atmosphere_table_and_file",
                            &[],
                        ));
                    }
                    (None, Some(path)) => {
                        let reader = read_file.ok_or_else(|| {
                            ScenarioError::new(
                                "atmosphere.file",
                                "vehicle.atmosphere_files_not_readable",
                                &[],
                            )
                        })?;
                        let file_error = |e: &dyn std::fmt::Display| {
                            ScenarioError::new(
                                "atmosphere.file",
                                "vehicle.atmosphere_file_error",
                                &[("path", &format!("{path:?}")), ("detail", e)],
                            )
                        };
                        let text = reader(path).map_err(|e| file_error(&e))?;
                        AtmosphereTable::parse(&text).map_err(|e| file_error(&e))?
                    }
                    (t, None) => {
                        let default = match planet.id {
                            "earth" => "earth-gram",
                            "mars" => "mars-gram",
                            "venus" => "venus-gram",
                            "titan" => "titan-gram",
                            _ => {
                                return Err(ScenarioError::new(
                                    "atmosphere.table",
                                    "vehicle.no_builtin_table",
                                    &[("planet", &planet.name)],
                                ));
                            }
                        };
                        let name = t.as_deref().unwrap_or(default);
                        builtin_table(name).ok_or_else(|| {
                            ScenarioError::new(
                                "atmosphere.table",
                                "vehicle.unknown_atmosphere_table",
                                &[
                                    ("name", &format!("{name:?}")),
                                    ("allowed", &crate::atmosphere::BUILTIN_TABLES.join(", ")),
                                ],
                            )
                        })?
                    }
                };
                Atmosphere::Table(table)
            }
        })
    }

    /// The vehicle; `stages_mass_kg` is a launch vehicle's lift-off mass, which stands in for
    /// `mass_kg` (already checked against it).
    pub(super) fn vehicle(&self, stages_mass_kg: Option<f64>) -> Result<Vehicle, ScenarioError> {
        let v = self
            .vehicle
            .as_ref()
            .ok_or_else(|| ScenarioError::new("vehicle", "vehicle.missing_block", &[]))?;
        let mass = match stages_mass_kg {
            Some(m) => m,
            None => P::VEHICLE_MASS.check(required(
                "vehicle.mass_kg",
                v.mass_kg,
                "vehicle.missing_mass",
            )?)?,
        };
        let area = match (v.reference_area_m2, v.diameter_m) {
            (Some(_), Some(_)) => {
                return Err(ScenarioError::new(
                    "vehicle.diameter_m",
                    "vehicle.area_and_diameter",
                    &[],
                ));
            }
            (Some(a), None) => Some(P::VEHICLE_REFERENCE_AREA.check(a)?),
            (None, Some(d)) => {
                Some(std::f64::consts::PI / 4.0 * P::VEHICLE_DIAMETER.check(d)?.powi(2))
            }
            (None, None) => None,
        };
        let given = [
            v.drag_coefficient.is_some(),
            v.ballistic_coefficient_kg_m2.is_some(),
            v.drag_mach_table.is_some(),
        ];
        if given.iter().filter(|g| **g).count() > 1 {
            return Err(ScenarioError::new(
                "vehicle.drag_coefficient",
                "vehicle.drag_given_twice",
                &[],
            ));
        }
        let (area, drag) = if let Some(beta) = v.ballistic_coefficient_kg_m2 {
            let beta = P::VEHICLE_BALLISTIC_COEFFICIENT.check(beta)?;
            // β = m/(C_D S): with no area given, S = 1 m² carries C_D = m/β.
            let s = area.unwrap_or(1.0);
            let cd = mass / (beta * s);
            (s, Drag::Constant(cd))
        } else {
            let s = area.ok_or_else(|| {
                ScenarioError::new(
                    "vehicle.reference_area_m2",
                    "vehicle.missing_reference_area",
                    &[],
                )
            })?;
            let drag = if let Some(t) = &v.drag_mach_table {
                let pts = schedule(
                    "vehicle.drag_mach_table",
                    t,
                    &P::VEHICLE_DRAG_MACH_TABLE_MACH,
                    &P::VEHICLE_DRAG_MACH_TABLE_DRAG_COEFFICIENT,
                )?;
                Drag::MachTable(Schedule::new(&pts).map_err(|e| {
                    ScenarioError::new(
                        "vehicle.drag_mach_table",
                        "invalid_value",
                        &[("detail", &e)],
                    )
                })?)
            } else {
                let cd = required(
                    "vehicle.drag_coefficient",
                    v.drag_coefficient,
                    "vehicle.missing_drag_coefficient",
                )?;
                Drag::Constant(P::VEHICLE_DRAG_COEFFICIENT.check(cd)?)
            };
            (s, drag)
        };
        let ld = P::VEHICLE_LIFT_TO_DRAG.check(v.lift_to_drag.unwrap_or(0.0))?;
        let bank_given = [
            v.bank_deg.is_some(),
            v.bank_schedule_time.is_some(),
            v.bank_schedule_speed.is_some(),
        ];
        if bank_given.iter().filter(|g| **g).count() > 1 {
            return Err(ScenarioError::new(
                "vehicle.bank_deg",
                "vehicle.bank_given_twice",
                &[],
            ));
        }
        let to_rad = |pts: Vec<(f64, f64)>, x_si: f64| -> Vec<(f64, f64)> {
            pts.into_iter()
                .map(|(x, y)| (x * x_si, deg_to_rad(y)))
                .collect()
        };
        let bank = if let Some(t) = &v.bank_schedule_time {
            let pts = schedule(
                "vehicle.bank_schedule_time",
                t,
                &P::VEHICLE_BANK_SCHEDULE_TIME,
                &P::VEHICLE_BANK,
            )?;
            Bank::ByTime(Schedule::new(&to_rad(pts, 1.0)).map_err(|e| {
                ScenarioError::new(
                    "vehicle.bank_schedule_time",
                    "invalid_value",
                    &[("detail", &e)],
                )
            })?)
        } else if let Some(t) = &v.bank_schedule_speed {
            let pts = schedule(
                "vehicle.bank_schedule_speed",
                t,
                &P::VEHICLE_BANK_SCHEDULE_SPEED,
                &P::VEHICLE_BANK,
            )?;
            Bank::BySpeed(Schedule::new(&to_rad(pts, 1000.0)).map_err(|e| {
                ScenarioError::new(
                    "vehicle.bank_schedule_speed",
                    "invalid_value",
                    &[("detail", &e)],
                )
            })?)
        } else {
            Bank::Constant(deg_to_rad(
                P::VEHICLE_BANK.check(v.bank_deg.unwrap_or(0.0))?,
            ))
        };
        // Physical lower bounds: the heat flux grows as 1/√R_n and the wall temperature as
        // ε^(−1/4), so a 1e-320 m nose or emissivity wrote an infinite flux or temperature.
        let nose = P::VEHICLE_NOSE_RADIUS.check(v.nose_radius_m.unwrap_or(1.0))?;
        let emissivity = P::VEHICLE_EMISSIVITY.check(v.emissivity.unwrap_or(DEFAULT_EMISSIVITY))?;
        let under_canopy = match v.drag_area_under_canopy_m2 {
            Some(a) => Some(P::VEHICLE_DRAG_AREA_UNDER_CANOPY.check(a)?),
            None => None,
        };
        Ok(Vehicle {
            emissivity,
            drag_area_under_canopy_m2: under_canopy,
            mass_kg: mass,
            reference_area_m2: area,
            drag,
            lift_to_drag: ld,
            bank,
            nose_radius_m: nose,
        })
    }
}
