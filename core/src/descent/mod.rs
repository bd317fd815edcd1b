//! Descent and landing: parachutes deployed in sequence, a descent engine with its guidance, and
//! their parts of the configuration ([`ChuteStatus`], [`EngineStatus`]; the whole value is
//! [`crate::configuration::Configuration`]).
//!
//! The configuration changes only at events (deploy, full inflation, jettison, release,
//! ignition, gate, burnout); between events the equations are smooth, so every change stops the
//! integration step exactly on the event and restarts the integrator from there.

mod engine;
mod parachute;
mod report;

pub use engine::{
    ApolloTargets, DescentEngine, DescentView, EngineCommand, EngineLaw, GATE_HANDOVER_S, Ignition,
    gravity_turn_required_acceleration_m_s2,
};
pub use parachute::{DeployTrigger, Parachute};
pub use report::{ChuteReport, DescentReport, EngineReport, GateReport, Touchdown};

/// At most this many parachutes in a sequence (the configuration is a fixed-size value).
pub const MAX_PARACHUTES: usize = 4;

/// The descent and landing system of a vehicle: parachutes (deployed in order) and a descent
/// engine. Empty for a bare entry vehicle.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DescentSystem {
    /// Parachutes in deployment order (at most [`MAX_PARACHUTES`]).
    pub parachutes: Vec<Parachute>,
    /// Descent engine (powered descent, retro-rockets), if any.
    pub engine: Option<DescentEngine>,
}

impl DescentSystem {
    /// Whether there is anything to descend with (a vehicle with one is meant to land).
    pub fn is_empty(&self) -> bool {
        self.parachutes.is_empty() && self.engine.is_none()
    }
}

/// Where one parachute is in its sequence.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ChuteStatus {
    /// Deploy time (s), once deployed.
    pub deployed_s: Option<f64>,
    /// Fully inflated (its drag area is the full one).
    pub inflated: bool,
    /// Its jettison mass has been dropped.
    pub jettisoned: bool,
    /// Cut away (no more drag).
    pub released: bool,
}

/// The phase of a guided burn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BurnPhase {
    /// Thrust as the guidance mode says, no gate (gravity turn, constant thrust).
    Steady,
    /// Apollo-style braking towards the gate, which the polynomial reaches at `gate_s` (s); the
    /// vertical descent takes over [`GATE_HANDOVER_S`] before.
    Braking {
        /// Time at which the polynomial reaches the gate (s).
        gate_s: f64,
    },
    /// Vertical descent from the gate to touchdown.
    Vertical,
}

/// The engine's state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum EngineStatus {
    /// Not (yet) ignited.
    #[default]
    Off,
    /// Burning.
    Burning {
        /// Ignition time (s).
        ignited_s: f64,
        /// Mass at ignition (kg).
        ignition_mass_kg: f64,
        /// Mass at which the propellant runs out (kg).
        burnout_mass_kg: f64,
        /// Guidance phase.
        phase: BurnPhase,
    },
    /// Shut down: burnt out, or cut off when retro-thrust stopped the vehicle above the ground.
    Stopped {
        /// Ignition time (s).
        ignited_s: f64,
        /// Mass at ignition (kg).
        ignition_mass_kg: f64,
        /// Mass at which the propellant would run out (kg).
        burnout_mass_kg: f64,
    },
}

impl EngineStatus {
    /// Mass dropped that is not propellant (a heat shield, a back shell) lowers the mass at
    /// which the propellant runs out by as much (kg): the burn still ends when it is gone.
    pub fn drop_inert_mass(&mut self, mass_kg: f64) {
        if let Self::Burning {
            burnout_mass_kg, ..
        }
        | Self::Stopped {
            burnout_mass_kg, ..
        } = self
        {
            *burnout_mass_kg -= mass_kg;
        }
    }
}
