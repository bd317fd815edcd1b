//! Scenario files (TOML): the format, its validation with clear errors, and the built-in presets.
//!
//! Every value is range-checked; an error names the key, the value and the allowed range, on one
//! line. Units are in the key names (`altitude_km`, `flight_path_deg`, …): this is one of the
//! edges where km and degrees are converted to SI, through [`super::units`].

use serde::Deserialize;

use super::atmosphere::{Atmosphere, AtmosphereTable, Exponential, builtin_table};
use super::gravity::GravityModel;
use super::integrate::Method;
use super::planet::{self, Planet};
use super::propagate::{StopConditions, propagate};
use super::state::SphericalState;
use super::trajectory::Trajectory;
use super::units::{deg_to_rad, km_to_m};
use super::vehicle::{Bank, Drag, Schedule, Vehicle};
use super::world::{PlanetModel, World};

/// Reads a file named in a scenario (`atmosphere.file`) and returns its text, or why not.
pub type FileReader<'a> = &'a dyn Fn(&str) -> Result<String, String>;

/// A scenario error: which key, and what is wrong with it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{key}: {message}")]
pub struct ScenarioError {
    /// Dotted key path, e.g. `vehicle.mass_kg` (or `scenario` for file-level problems).
    pub key: String,
    /// What is wrong, with the value and the allowed range.
    pub message: String,
}

impl ScenarioError {
    fn new(key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            key: key.into(),
            message: message.into(),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The file format.

#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
/// The scenario file as written (edge units). See `scenarios/*.toml` for examples.
pub struct ScenarioFile {
    /// Scenario name.
    pub name: Option<String>,
    /// One-line description.
    pub description: Option<String>,
    /// `earth | mars | venus | titan | moon`.
    pub planet: Option<String>,
    /// `rotating | non-rotating | flat`.
    pub model: Option<String>,
    /// `none | constant | inverse-square | j2`.
    pub gravity: Option<String>,
    /// The atmosphere; omitted: the planet's default.
    pub atmosphere: Option<AtmosphereFile>,
    /// Initial state (planet-relative).
    pub start: Option<StartFile>,
    /// The vehicle.
    pub vehicle: Option<VehicleFile>,
    /// Stop conditions.
    pub stop: Option<StopFile>,
    /// Integrator settings.
    pub integrator: Option<IntegratorFile>,
}

/// `[atmosphere]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AtmosphereFile {
    /// `none | exponential | us76 | table`.
    pub kind: Option<String>,
    /// Exponential: ρ0 (kg/m³).
    pub surface_density_kg_m3: Option<f64>,
    /// Exponential: H (km).
    pub scale_height_km: Option<f64>,
    /// Table: a built-in table name (`earth-gram`, `mars-gram`, `venus-gram`, `titan-gram`).
    pub table: Option<String>,
    /// Table: a file path (relative to the scenario file), read by the caller.
    pub file: Option<String>,
}

/// `[start]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StartFile {
    /// Altitude (km).
    pub altitude_km: Option<f64>,
    /// Planet-relative speed (km/s).
    pub speed_km_s: Option<f64>,
    /// Flight-path angle (deg, positive up).
    pub flight_path_deg: Option<f64>,
    /// Heading (deg from North, positive towards East).
    pub heading_deg: Option<f64>,
    /// Latitude (deg).
    pub latitude_deg: Option<f64>,
    /// Longitude (deg).
    pub longitude_deg: Option<f64>,
}

/// `[vehicle]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct VehicleFile {
    /// Mass (kg).
    pub mass_kg: Option<f64>,
    /// Reference area (m²); or `diameter_m`.
    pub reference_area_m2: Option<f64>,
    /// Reference diameter (m): area π d²/4.
    pub diameter_m: Option<f64>,
    /// Constant drag coefficient; or `ballistic_coefficient_kg_m2` or `drag_mach_table`.
    pub drag_coefficient: Option<f64>,
    /// β = m/(C_D S) (kg/m²).
    pub ballistic_coefficient_kg_m2: Option<f64>,
    /// C_D against Mach: `[[mach, cd], …]`.
    pub drag_mach_table: Option<Vec<[f64; 2]>>,
    /// Lift-to-drag ratio.
    pub lift_to_drag: Option<f64>,
    /// Constant bank angle (deg).
    pub bank_deg: Option<f64>,
    /// Bank schedule against time: `[[time_s, bank_deg], …]`.
    pub bank_schedule_time: Option<Vec<[f64; 2]>>,
    /// Bank schedule against speed: `[[speed_km_s, bank_deg], …]`.
    pub bank_schedule_speed: Option<Vec<[f64; 2]>>,
    /// Nose radius (m).
    pub nose_radius_m: Option<f64>,
}

/// `[stop]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StopFile {
    /// Stop altitude (km).
    pub altitude_km: Option<f64>,
    /// Stop speed (km/s).
    pub speed_km_s: Option<f64>,
    /// Time limit (s).
    pub time_s: Option<f64>,
    /// Step limit.
    pub max_steps: Option<u64>,
    /// Stop on skip-out (default true).
    pub skip_out: Option<bool>,
}

/// `[integrator]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct IntegratorFile {
    /// `dopri5 | rk4`.
    pub method: Option<String>,
    /// Relative tolerance (dopri5).
    pub rtol: Option<f64>,
    /// Step (s) for rk4; largest step for dopri5.
    pub step_s: Option<f64>,
}

// ---------------------------------------------------------------------------------------------
// The validated scenario.

/// A validated scenario in SI units, ready to fly.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Name.
    pub name: String,
    /// Description.
    pub description: String,
    /// Planet, model, gravity, atmosphere, vehicle.
    pub world: World,
    /// Initial state at t = 0.
    pub start: SphericalState,
    /// Stop conditions.
    pub stop: StopConditions,
    /// Integrator.
    pub method: Method,
}

impl Scenario {
    /// Flies the scenario.
    pub fn run(&self) -> Trajectory {
        propagate(
            &self.name,
            &self.world,
            &self.start,
            &self.stop,
            self.method,
        )
    }

    /// The same scenario flown with each of the other forms of the equations, labelled with the
    /// model's name (the overlays of the lecture notes' particular cases).
    pub fn model_variants(&self) -> Vec<(String, Trajectory)> {
        PlanetModel::ALL
            .into_iter()
            .filter(|&m| m != self.world.model)
            .map(|m| (m.id().to_string(), self.with_model(m).run()))
            .collect()
    }

    /// The same scenario flown with another form of the equations (the notes' particular cases).
    pub fn with_model(&self, model: PlanetModel) -> Scenario {
        let mut s = self.clone();
        s.world.model = model;
        s
    }

    /// Parses and validates scenario text. `read_file` resolves `atmosphere.file` (the core does
    /// no I/O; the CLI passes a reader, the browser passes none).
    pub fn from_toml(text: &str, read_file: Option<FileReader<'_>>) -> Result<Self, ScenarioError> {
        let file = parse_file(text)?;
        file.validate(read_file)
    }
}

/// Parses scenario text into the file structure (unknown keys and wrong types are errors that
/// name the key).
pub fn parse_file(text: &str) -> Result<ScenarioFile, ScenarioError> {
    let de = toml::Deserializer::parse(text).map_err(|e| toml_error(text, &e))?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        let msg = one_line(inner.message());
        let key = if path == "." || path.is_empty() {
            "scenario".to_string()
        } else {
            path
        };
        // serde_path_to_error's path already ends with an unknown key's name.
        if let Some(rest) = msg.strip_prefix("unknown field `") {
            let allowed = rest
                .split_once("expected ")
                .map(|(_, a)| a.trim_start_matches("one of ").replace('`', ""))
                .unwrap_or_default();
            return ScenarioError::new(key, format!("unknown key (allowed: {allowed})"));
        }
        ScenarioError::new(key, msg)
    })
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

fn toml_error(text: &str, e: &toml::de::Error) -> ScenarioError {
    let at = e.span().map(|sp| {
        let before = &text[..sp.start.min(text.len())];
        let line = before.matches('\n').count() + 1;
        let col = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
        format!(" (line {line}, column {col})")
    });
    ScenarioError::new(
        "scenario",
        format!(
            "not valid TOML: {}{}",
            one_line(e.message()),
            at.unwrap_or_default()
        ),
    )
}

/// A finite number within `[lo, hi]` (or `(lo, hi]` when `lo_open`), with its key and unit.
fn ranged(
    key: &str,
    v: f64,
    lo: f64,
    lo_open: bool,
    hi: f64,
    unit: &str,
) -> Result<f64, ScenarioError> {
    let ok = v.is_finite() && (if lo_open { v > lo } else { v >= lo }) && v <= hi;
    if ok {
        Ok(v)
    } else {
        let range = format!("{}{lo}, {hi}]", if lo_open { "(" } else { "[" });
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        Err(ScenarioError::new(
            key,
            format!("{v} is out of range: allowed {range}{unit}"),
        ))
    }
}

fn required<T: Copy>(key: &str, v: Option<T>, what: &str) -> Result<T, ScenarioError> {
    v.ok_or_else(|| ScenarioError::new(key, format!("missing: {what}")))
}

fn choice<'a>(key: &str, v: &'a str, allowed: &[&str]) -> Result<&'a str, ScenarioError> {
    if allowed.contains(&v) {
        Ok(v)
    } else {
        Err(ScenarioError::new(
            key,
            format!("unknown value {v:?} (allowed: {})", allowed.join(", ")),
        ))
    }
}

fn schedule(
    key: &str,
    pts: &[[f64; 2]],
    x_unit: (f64, f64, &str),
    y_unit: (f64, f64, &str),
) -> Result<Vec<(f64, f64)>, ScenarioError> {
    if pts.is_empty() {
        return Err(ScenarioError::new(key, "needs at least one [x, y] point"));
    }
    pts.iter()
        .enumerate()
        .map(|(i, p)| {
            let k = format!("{key}[{i}]");
            Ok((
                ranged(&k, p[0], x_unit.0, false, x_unit.1, x_unit.2)?,
                ranged(&k, p[1], y_unit.0, false, y_unit.1, y_unit.2)?,
            ))
        })
        .collect()
}

/// Default relative tolerance of DOPRI5: peaks of the presets agree with rtol = 1e-11 runs to
/// ~1e-5 relative (FIRE II: peak g 77.4448 vs 77.4454), well inside any model uncertainty.
pub const DEFAULT_RTOL: f64 = 1e-7;

/// Largest speed, altitude and other limits accepted in scenario files.
mod limits {
    pub const ALTITUDE_KM: f64 = 1.0e6;
    pub const SPEED_KM_S: f64 = 50.0;
    pub const MASS_KG: f64 = 1.0e8;
    pub const AREA_M2: f64 = 1.0e4;
    pub const TIME_S: f64 = 1.0e8;
}

impl ScenarioFile {
    /// Validates the file into a [`Scenario`].
    pub fn validate(&self, read_file: Option<FileReader<'_>>) -> Result<Scenario, ScenarioError> {
        let planet_id = self.planet.as_deref().unwrap_or("earth");
        let planet: &Planet = planet::by_id(planet_id).ok_or_else(|| {
            ScenarioError::new(
                "planet",
                format!(
                    "unknown planet {planet_id:?} (allowed: {})",
                    planet::PLANETS.map(|p| p.id).join(", ")
                ),
            )
        })?;
        let model = match choice(
            "model",
            self.model.as_deref().unwrap_or("rotating"),
            &["rotating", "non-rotating", "flat"],
        )? {
            "rotating" => PlanetModel::Rotating,
            "non-rotating" => PlanetModel::NonRotating,
            _ => PlanetModel::Flat,
        };
        let gravity = match choice(
            "gravity",
            self.gravity.as_deref().unwrap_or("inverse-square"),
            &["none", "constant", "inverse-square", "j2"],
        )? {
            "none" => GravityModel::None,
            "constant" => GravityModel::Constant,
            "inverse-square" => GravityModel::InverseSquare,
            _ => GravityModel::J2,
        };
        let atmosphere = self.atmosphere(planet, read_file)?;

        let st = self.start.as_ref().ok_or_else(|| {
            ScenarioError::new(
                "start",
                "missing block [start] (altitude_km, speed_km_s, flight_path_deg, …)",
            )
        })?;
        let alt_km = ranged(
            "start.altitude_km",
            required("start.altitude_km", st.altitude_km, "start altitude in km")?,
            0.0,
            false,
            limits::ALTITUDE_KM,
            "km",
        )?;
        let speed_km_s = ranged(
            "start.speed_km_s",
            required(
                "start.speed_km_s",
                st.speed_km_s,
                "planet-relative speed in km/s",
            )?,
            0.001,
            false,
            limits::SPEED_KM_S,
            "km/s",
        )?;
        let gamma_deg = ranged(
            "start.flight_path_deg",
            required(
                "start.flight_path_deg",
                st.flight_path_deg,
                "flight-path angle in degrees",
            )?,
            -90.0,
            false,
            90.0,
            "deg",
        )?;
        let heading_deg = ranged(
            "start.heading_deg",
            st.heading_deg.unwrap_or(90.0),
            -360.0,
            false,
            360.0,
            "deg",
        )?;
        let lat_deg = ranged(
            "start.latitude_deg",
            st.latitude_deg.unwrap_or(0.0),
            -90.0,
            false,
            90.0,
            "deg",
        )?;
        let lon_deg = ranged(
            "start.longitude_deg",
            st.longitude_deg.unwrap_or(0.0),
            -360.0,
            false,
            360.0,
            "deg",
        )?;

        let vehicle = self.vehicle()?;
        let start = SphericalState {
            r_m: planet.radius_m + km_to_m(alt_km),
            lon_rad: deg_to_rad(lon_deg),
            lat_rad: deg_to_rad(lat_deg),
            speed_m_s: km_to_m(speed_km_s),
            flight_path_rad: deg_to_rad(gamma_deg),
            heading_rad: deg_to_rad(heading_deg),
            mass_kg: vehicle.mass_kg,
            heat_load_j_m2: 0.0,
        };
        let stop = self.stop(alt_km, speed_km_s)?;
        let method = self.method()?;
        Ok(Scenario {
            name: self.name.clone().unwrap_or_else(|| "unnamed".into()),
            description: self.description.clone().unwrap_or_default(),
            world: World {
                planet: planet.clone(),
                model,
                gravity,
                atmosphere,
                vehicle,
                engine: None,
            },
            start,
            stop,
            method,
        })
    }

    fn atmosphere(
        &self,
        planet: &Planet,
        read_file: Option<FileReader<'_>>,
    ) -> Result<Atmosphere, ScenarioError> {
        let default_kind = match planet.id {
            "earth" => "us76",
            "moon" => "none",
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
                    format!("does not apply to kind = {kind:?}"),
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
                        format!(
                            "\"us76\" is Earth's atmosphere, not {}'s (allowed for {}: none, exponential, table)",
                            planet.name, planet.name
                        ),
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
                        format!(
                            "{} has no default atmosphere: give surface_density_kg_m3 and scale_height_km",
                            planet.name
                        ),
                    ));
                }
                let rho0 = ranged(
                    "atmosphere.surface_density_kg_m3",
                    a.surface_density_kg_m3
                        .unwrap_or(planet.exp_surface_density_kg_m3),
                    0.0,
                    true,
                    1.0e4,
                    "kg/m3",
                )?;
                let h_km = ranged(
                    "atmosphere.scale_height_km",
                    a.scale_height_km
                        .unwrap_or(planet.exp_scale_height_m / 1000.0),
                    0.0,
                    true,
                    1.0e3,
                    "km",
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
                            "give either table or file, not both",
                        ));
                    }
                    (None, Some(path)) => {
                        let reader = read_file.ok_or_else(|| {
                            ScenarioError::new(
                                "atmosphere.file",
                                "files cannot be read here; use a built-in table",
                            )
                        })?;
                        let text = reader(path).map_err(|e| {
                            ScenarioError::new("atmosphere.file", format!("{path:?}: {e}"))
                        })?;
                        AtmosphereTable::parse(&text).map_err(|e| {
                            ScenarioError::new("atmosphere.file", format!("{path:?}: {e}"))
                        })?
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
                                    format!(
                                        "{} has no built-in table (allowed kinds: none, exponential)",
                                        planet.name
                                    ),
                                ));
                            }
                        };
                        let name = t.as_deref().unwrap_or(default);
                        builtin_table(name).ok_or_else(|| {
                            ScenarioError::new(
                                "atmosphere.table",
                                format!(
                                    "unknown table {name:?} (allowed: {})",
                                    super::atmosphere::BUILTIN_TABLES.join(", ")
                                ),
                            )
                        })?
                    }
                };
                Atmosphere::Table(table)
            }
        })
    }

    fn vehicle(&self) -> Result<Vehicle, ScenarioError> {
        let v = self.vehicle.as_ref().ok_or_else(|| {
            ScenarioError::new(
                "vehicle",
                "missing block [vehicle] (mass_kg, reference_area_m2, drag_coefficient, …)",
            )
        })?;
        let mass = ranged(
            "vehicle.mass_kg",
            required("vehicle.mass_kg", v.mass_kg, "mass in kg")?,
            0.0,
            true,
            limits::MASS_KG,
            "kg",
        )?;
        let area = match (v.reference_area_m2, v.diameter_m) {
            (Some(_), Some(_)) => {
                return Err(ScenarioError::new(
                    "vehicle.diameter_m",
                    "give either reference_area_m2 or diameter_m, not both",
                ));
            }
            (Some(a), None) => Some(ranged(
                "vehicle.reference_area_m2",
                a,
                0.0,
                true,
                limits::AREA_M2,
                "m2",
            )?),
            (None, Some(d)) => Some(
                std::f64::consts::PI / 4.0
                    * ranged("vehicle.diameter_m", d, 0.0, true, 100.0, "m")?.powi(2),
            ),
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
                "give one of drag_coefficient, ballistic_coefficient_kg_m2, drag_mach_table",
            ));
        }
        let (area, drag) = if let Some(beta) = v.ballistic_coefficient_kg_m2 {
            let beta = ranged(
                "vehicle.ballistic_coefficient_kg_m2",
                beta,
                0.0,
                true,
                1.0e6,
                "kg/m2",
            )?;
            // β = m/(C_D S): with no area given, S = 1 m² carries C_D = m/β.
            let s = area.unwrap_or(1.0);
            let cd = mass / (beta * s);
            (s, Drag::Constant(cd))
        } else {
            let s = area.ok_or_else(|| {
                ScenarioError::new(
                    "vehicle.reference_area_m2",
                    "missing: reference area in m2 (or diameter_m, or ballistic_coefficient_kg_m2)",
                )
            })?;
            let drag = if let Some(t) = &v.drag_mach_table {
                let pts = schedule(
                    "vehicle.drag_mach_table",
                    t,
                    (0.0, 100.0, ""),
                    (1e-6, 10.0, ""),
                )?;
                Drag::MachTable(
                    Schedule::new(&pts)
                        .map_err(|e| ScenarioError::new("vehicle.drag_mach_table", e))?,
                )
            } else {
                let cd = required(
                    "vehicle.drag_coefficient",
                    v.drag_coefficient,
                    "drag coefficient (or ballistic_coefficient_kg_m2, or drag_mach_table)",
                )?;
                Drag::Constant(ranged("vehicle.drag_coefficient", cd, 0.0, true, 10.0, "")?)
            };
            (s, drag)
        };
        let ld = ranged(
            "vehicle.lift_to_drag",
            v.lift_to_drag.unwrap_or(0.0),
            -5.0,
            false,
            5.0,
            "",
        )?;
        let bank_given = [
            v.bank_deg.is_some(),
            v.bank_schedule_time.is_some(),
            v.bank_schedule_speed.is_some(),
        ];
        if bank_given.iter().filter(|g| **g).count() > 1 {
            return Err(ScenarioError::new(
                "vehicle.bank_deg",
                "give one of bank_deg, bank_schedule_time, bank_schedule_speed",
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
                (0.0, limits::TIME_S, "s"),
                (-180.0, 180.0, "deg"),
            )?;
            Bank::ByTime(
                Schedule::new(&to_rad(pts, 1.0))
                    .map_err(|e| ScenarioError::new("vehicle.bank_schedule_time", e))?,
            )
        } else if let Some(t) = &v.bank_schedule_speed {
            let pts = schedule(
                "vehicle.bank_schedule_speed",
                t,
                (0.0, limits::SPEED_KM_S, "km/s"),
                (-180.0, 180.0, "deg"),
            )?;
            Bank::BySpeed(
                Schedule::new(&to_rad(pts, 1000.0))
                    .map_err(|e| ScenarioError::new("vehicle.bank_schedule_speed", e))?,
            )
        } else {
            Bank::Constant(deg_to_rad(ranged(
                "vehicle.bank_deg",
                v.bank_deg.unwrap_or(0.0),
                -180.0,
                false,
                180.0,
                "deg",
            )?))
        };
        let nose = ranged(
            "vehicle.nose_radius_m",
            v.nose_radius_m.unwrap_or(1.0),
            0.0,
            true,
            100.0,
            "m",
        )?;
        Ok(Vehicle {
            mass_kg: mass,
            reference_area_m2: area,
            drag,
            lift_to_drag: ld,
            bank,
            nose_radius_m: nose,
        })
    }

    fn stop(
        &self,
        start_alt_km: f64,
        start_speed_km_s: f64,
    ) -> Result<StopConditions, ScenarioError> {
        let s = self.stop.clone().unwrap_or_default();
        let altitude_m = match s.altitude_km {
            Some(h) => Some(km_to_m(ranged(
                "stop.altitude_km",
                h,
                0.0,
                false,
                start_alt_km,
                "km (the start altitude is the upper bound)",
            )?)),
            None => None,
        };
        let speed_m_s = match s.speed_km_s {
            Some(v) => Some(km_to_m(ranged(
                "stop.speed_km_s",
                v,
                0.0,
                true,
                start_speed_km_s,
                "km/s (the start speed is the upper bound)",
            )?)),
            None => None,
        };
        let time_s = ranged(
            "stop.time_s",
            s.time_s.unwrap_or(10_800.0),
            0.0,
            true,
            limits::TIME_S,
            "s",
        )?;
        let max_steps = s.max_steps.unwrap_or(200_000);
        if !(1..=100_000_000).contains(&max_steps) {
            return Err(ScenarioError::new(
                "stop.max_steps",
                format!("{max_steps} is out of range: allowed [1, 100000000]"),
            ));
        }
        Ok(StopConditions {
            altitude_m,
            speed_m_s,
            time_s,
            max_steps: max_steps as usize,
            skip_out: s.skip_out.unwrap_or(true),
        })
    }

    fn method(&self) -> Result<Method, ScenarioError> {
        let i = self.integrator.clone().unwrap_or_default();
        let m = choice(
            "integrator.method",
            i.method.as_deref().unwrap_or("dopri5"),
            &["dopri5", "rk4"],
        )?;
        Ok(if m == "rk4" {
            if i.rtol.is_some() {
                return Err(ScenarioError::new(
                    "integrator.rtol",
                    "does not apply to method = \"rk4\" (a fixed step: set step_s)",
                ));
            }
            Method::Rk4 {
                step_s: ranged(
                    "integrator.step_s",
                    i.step_s.unwrap_or(0.1),
                    0.0,
                    true,
                    1.0e4,
                    "s",
                )?,
            }
        } else {
            Method::DormandPrince {
                rtol: ranged(
                    "integrator.rtol",
                    i.rtol.unwrap_or(DEFAULT_RTOL),
                    1e-14,
                    false,
                    1e-2,
                    "",
                )?,
                max_step_s: ranged(
                    "integrator.step_s",
                    i.step_s.unwrap_or(30.0),
                    0.0,
                    true,
                    1.0e5,
                    "s",
                )?,
            }
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Presets.

/// A built-in scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Preset {
    /// Identifier (`edla simulate --preset ID`).
    pub id: &'static str,
    /// The scenario file text.
    pub toml: &'static str,
}

/// The built-in scenarios; the first is the default.
pub const PRESETS: [Preset; 6] = [
    Preset {
        id: "fire-ii",
        toml: include_str!("../../scenarios/fire-ii.toml"),
    },
    Preset {
        id: "apollo-skip",
        toml: include_str!("../../scenarios/apollo-skip.toml"),
    },
    Preset {
        id: "stardust",
        toml: include_str!("../../scenarios/stardust.toml"),
    },
    Preset {
        id: "shuttle-glide",
        toml: include_str!("../../scenarios/shuttle-glide.toml"),
    },
    Preset {
        id: "mars-pathfinder",
        toml: include_str!("../../scenarios/mars-pathfinder.toml"),
    },
    Preset {
        id: "ballistic-flat",
        toml: include_str!("../../scenarios/ballistic-flat.toml"),
    },
];

/// The default preset's identifier.
pub const DEFAULT_PRESET: &str = PRESETS[0].id;

/// A preset by identifier.
pub fn preset(id: &str) -> Option<&'static Preset> {
    PRESETS.iter().find(|p| p.id == id)
}

impl Preset {
    /// The preset as a validated scenario.
    pub fn scenario(&self) -> Scenario {
        Scenario::from_toml(self.toml, None).expect("every preset validates (tested)")
    }
}
