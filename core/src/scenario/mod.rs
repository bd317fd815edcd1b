//! Scenario files (TOML): the format, its validation with clear errors, and the built-in presets.
//!
//! Every value is range-checked; an error names the key, the value and the allowed range, on one
//! line. Units are in the key names (`altitude_km`, `flight_path_deg`, …): this is one of the
//! edges where km and degrees are converted to SI, through [`super::units`].

mod approach;
mod ascent;
mod checks;
mod descent;
mod dispersions;
pub mod edit;
mod entry_guidance;
pub mod error;
mod file;
pub mod messages;
mod presets;
mod validate;
mod vehicle_and_atmosphere;

pub use checks::{
    DEFAULT_RTOL, MAX_INLINE_TABLE_ROWS, MAX_SCENARIO_BYTES, RTOL_RANGE, check_scenario_size,
};
pub use error::ScenarioError;
pub use file::{
    AtmosphereFile, DescentEngineFile, DispersionsFile, GuidanceFile, IntegratorFile,
    ParachuteFile, ScenarioFile, SpreadFile, StageFile, StartFile, StopFile, VehicleFile,
};
pub use presets::{DEFAULT_PRESET, PRESETS, Preset, preset};

use super::integrate::Method;
use super::propagate::{StopConditions, propagate};
use super::state::SphericalState;
use super::trajectory::Trajectory;
use super::world::{PlanetModel, World};

/// Reads a file named in a scenario (`atmosphere.file`) and returns its text, or why not.
pub type FileReader<'a> = &'a dyn Fn(&str) -> Result<String, String>;

// ---------------------------------------------------------------------------------------------
// The validated scenario.

/// The frame of the start velocity in a scenario file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum StartFrame {
    /// Speed, flight-path angle and heading relative to the rotating planet (the default).
    #[default]
    PlanetRelative,
    /// Inertial speed, flight-path angle and heading (as entry states are usually published),
    /// converted to planet-relative at t = 0.
    Inertial,
}

impl StartFrame {
    /// Scenario-file name.
    pub fn id(self) -> &'static str {
        match self {
            Self::PlanetRelative => "planet-relative",
            Self::Inertial => "inertial",
        }
    }
}

/// A validated scenario in SI units, ready to fly.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Name.
    pub name: String,
    /// Description.
    pub description: String,
    /// Planet, model, gravity, atmosphere, vehicle.
    pub world: World,
    /// Initial state at t = 0 (planet-relative, whatever the file's frame).
    pub start: SphericalState,
    /// The frame the file gave the start velocity in.
    pub start_frame: StartFrame,
    /// Stop conditions.
    pub stop: StopConditions,
    /// Integrator.
    pub method: Method,
    /// The Monte Carlo, if the file has `[dispersions]`.
    pub dispersions: Option<crate::dispersion::Dispersions>,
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
    /// A flight to orbit leaves the flat model out: without V²/r there is no orbit to reach.
    pub fn model_variants(&self) -> Vec<(String, Trajectory)> {
        let to_orbit = self.stop.at == Some(super::propagate::StopAt::Orbit);
        PlanetModel::ALL
            .into_iter()
            .filter(|&m| m != self.world.model)
            .filter(|&m| !(to_orbit && m == PlanetModel::Flat))
            .map(|m| (m.id().to_string(), self.with_model(m).run()))
            .collect()
    }

    /// Gravity at the start point (m/s², downwards).
    pub fn start_gravity_m_s2(&self) -> f64 {
        crate::gravity::local(
            self.world.gravity,
            &self.world.planet,
            self.start.r_m,
            self.start.lat_rad,
        )
        .down_m_s2
    }

    /// Ambient pressure at the ground (Pa): where a first stage's sea-level thrust is given.
    pub fn surface_pressure_pa(&self) -> f64 {
        self.world
            .atmosphere
            .at(self.world.terrain_altitude_m)
            .pressure_pa
    }

    /// The same scenario flown with another form of the equations (the notes' particular cases).
    /// Over the flat planet a target's latitude and longitude mean nothing: a guided entry
    /// flies its nominal's bank open loop there ([`Scenario::open_loop`]), with no target.
    pub fn with_model(&self, model: PlanetModel) -> Scenario {
        let mut s = if model == PlanetModel::Flat {
            let mut s = self.open_loop();
            s.world.target = None;
            s
        } else {
            self.clone()
        };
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
    check_scenario_size(text.len() as u64)?;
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
            return ScenarioError::new(key, "unknown_key", &[("allowed", &allowed)]);
        }
        ScenarioError::new(key, "invalid_value", &[("detail", &msg)])
    })
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

fn toml_error(text: &str, e: &toml::de::Error) -> ScenarioError {
    let detail = one_line(e.message());
    match e.span() {
        Some(sp) => {
            let before = &text[..sp.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
            ScenarioError::new(
                "scenario",
                "not_toml_at",
                &[("detail", &detail), ("line", &line), ("column", &column)],
            )
        }
        None => ScenarioError::new("scenario", "not_toml", &[("detail", &detail)]),
    }
}
