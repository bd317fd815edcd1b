//! Descent and landing: parachutes deployed in sequence, a descent engine with its guidance, and
//! the configuration (what is deployed, burning or dropped) that the equations of motion see.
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

/// What the vehicle has deployed, dropped and lit at one instant: a small value carried by every
/// integration step so that its continuous output can be re-evaluated later.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Configuration {
    /// Per parachute, in order.
    pub chutes: [ChuteStatus; MAX_PARACHUTES],
    /// The engine.
    pub engine: EngineStatus,
    /// A launch vehicle's staging sequence.
    pub ascent: crate::ascent::AscentStatus,
    /// The entry guidance computer's state (its phase, command and bank slew).
    pub guidance: crate::guidance::entry::GuidanceState,
}

impl Configuration {
    /// Index of the next parachute to deploy, if any is left.
    pub fn next_chute(&self, system: &DescentSystem) -> Option<usize> {
        (0..system.parachutes.len()).find(|&i| self.chutes[i].deployed_s.is_none())
    }

    /// Whether any parachute has been deployed (the capsule then hangs below it: no lift).
    pub fn any_chute_deployed(&self) -> bool {
        self.chutes.iter().any(|c| c.deployed_s.is_some())
    }

    /// The parachutes' drag area Σ C_D S f(t) (m²) at time `t_s`, with f the inflation fraction.
    pub fn chute_drag_area_m2(&self, system: &DescentSystem, t_s: f64) -> f64 {
        system
            .parachutes
            .iter()
            .zip(&self.chutes)
            .filter_map(|(p, c)| match c.deployed_s {
                Some(td) if !c.released => Some(if c.inflated {
                    p.drag_area_m2
                } else {
                    p.drag_area_m2 * p.inflation_fraction(t_s - td)
                }),
                _ => None,
            })
            .sum()
    }
}
