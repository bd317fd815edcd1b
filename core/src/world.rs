//! Everything the equations of motion need besides the state: planet, gravity, atmosphere,
//! vehicle, descent system, launch vehicle, and which form of the equations (rotating, non-rotating, flat).

use super::ascent::AscentVehicle;
use super::atmosphere::Atmosphere;
use super::descent::DescentSystem;
use super::gravity::GravityModel;
use super::planet::Planet;
use super::vehicle::Vehicle;

/// The form of the equations of motion: the full system or one of the lecture notes'
/// particular cases.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PlanetModel {
    /// Spherical planet rotating at ω with a co-rotating atmosphere (Coriolis and centrifugal
    /// terms included).
    Rotating,
    /// Spherical planet with ω = 0.
    NonRotating,
    /// Flat, non-rotating planet: r → R in the kinematics and no V²/r term.
    Flat,
}

impl PlanetModel {
    /// Scenario-file name.
    pub fn id(self) -> &'static str {
        match self {
            Self::Rotating => "rotating",
            Self::NonRotating => "non-rotating",
            Self::Flat => "flat",
        }
    }

    /// All models, in the order the lecture notes take them.
    pub const ALL: [PlanetModel; 3] = [Self::Rotating, Self::NonRotating, Self::Flat];

    /// The model named `id` (`rotating`, `non-rotating`, `flat`).
    pub fn by_id(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.id() == id)
    }
}

/// The environment and vehicle of one simulation.
#[derive(Debug, Clone, PartialEq)]
pub struct World {
    /// The planet.
    pub planet: Planet,
    /// Form of the equations.
    pub model: PlanetModel,
    /// Gravity field.
    pub gravity: GravityModel,
    /// Atmosphere.
    pub atmosphere: Atmosphere,
    /// The vehicle's aerodynamics and heating geometry.
    pub vehicle: Vehicle,
    /// Parachutes and descent engine (empty for a bare entry vehicle).
    pub descent: DescentSystem,
    /// A launch vehicle's stages, payload, fairing and guidance (none for an entry vehicle).
    pub ascent: Option<AscentVehicle>,
    /// The density's dispersion about the atmosphere model (1 for a nominal run).
    pub density_scale: DensityScale,
    /// Height of the ground above the reference sphere (m): where a run meets the surface,
    /// and what the descent guidance measures its height above.
    pub terrain_altitude_m: f64,
    /// Where the flight aims (`[target]`), guided or not: its miss is reported.
    pub target: Option<crate::guidance::entry::Target>,
    /// The closed-loop entry guidance (`[guidance]` of an entry vehicle), which flies
    /// [`crate::vehicle::Bank::Guided`]; shared, not copied, by the dispersed runs.
    pub entry_guidance: Option<std::sync::Arc<crate::guidance::entry::EntryGuidance>>,
}

/// A scaling of the atmosphere's density, ρ × (factor + per_m h): a Monte Carlo run's
/// dispersed atmosphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DensityScale {
    /// The factor at h = 0.
    pub factor: f64,
    /// Its change with altitude (1/m).
    pub per_m: f64,
}

impl Default for DensityScale {
    fn default() -> Self {
        Self {
            factor: 1.0,
            per_m: 0.0,
        }
    }
}

impl World {
    /// The air at altitude `alt_m`, the density scaled by the run's [`DensityScale`] (pressure
    /// and temperature are the model's).
    pub fn air_at(&self, alt_m: f64) -> super::atmosphere::AirState {
        let mut air = self.atmosphere.at(alt_m);
        let s = self.density_scale;
        if s.factor != 1.0 || s.per_m != 0.0 {
            air.density_kg_m3 *= (s.factor + s.per_m * alt_m).max(0.01);
        }
        air
    }

    /// Planet rotation rate used by the equations (rad/s): the planet's for the rotating model,
    /// zero otherwise.
    pub fn omega_rad_s(&self) -> f64 {
        match self.model {
            PlanetModel::Rotating => self.planet.rotation_rad_s,
            PlanetModel::NonRotating | PlanetModel::Flat => 0.0,
        }
    }

    /// Whether the forces need the inertial horizontal speed (an explicit ascent law flies).
    pub fn needs_inertial_horizontal_speed(&self) -> bool {
        self.ascent.as_ref().is_some_and(|a| a.has_explicit_law())
    }
}
