//! The configuration: what the vehicle has deployed, dropped and lit at one instant, one value
//! of four parts, each stepped by one part of the event sequence ([`crate::sequence`]) and read
//! by the equations of motion.
//!
//! What a run can become is declared data of its [`crate::world::World`] (the parachutes and
//! descent engine of [`DescentSystem`], the stages of [`crate::ascent::AscentVehicle`], the
//! entry guidance); the configuration says where the run is in it. It changes only at events,
//! each action changing one part:
//!
//! | part | declared by | stepped by |
//! |---|---|---|
//! | `chutes` | `DescentSystem::parachutes` | `sequence/parachutes.rs` (deploy, inflation, jettison, release) |
//! | `engine` | `DescentSystem::engine` | `sequence/engine.rs` (ignition, gate, burnout, cutoff) |
//! | `ascent` | `AscentVehicle` | `sequence/ascent.rs` (stage ignition and burnout, fairing, pitch-over, insertion) |
//! | `guidance` | `EntryGuidance` | `sequence/guidance.rs` (the guidance cycle) |
//!
//! The one flow between parts goes through the sequence's dispatcher, not through shared
//! state: mass a parachute's jettison drops is not propellant, so the descent engine's burnout
//! mass falls with it ([`crate::descent::EngineStatus::drop_inert_mass`]).

use crate::ascent::AscentStatus;
use crate::descent::{ChuteStatus, DescentSystem, EngineStatus, MAX_PARACHUTES};
use crate::guidance::entry::GuidanceState;
use crate::state::SphericalState;
use crate::world::World;

/// What the vehicle has deployed, dropped and lit at one instant: a small value carried by every
/// integration step so that its continuous output can be re-evaluated later.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Configuration {
    /// Per parachute, in order.
    pub chutes: [ChuteStatus; MAX_PARACHUTES],
    /// The engine.
    pub engine: EngineStatus,
    /// A launch vehicle's staging sequence.
    pub ascent: AscentStatus,
    /// The entry guidance computer's state (its phase, command and bank slew).
    pub guidance: GuidanceState,
}

impl Configuration {
    /// The configuration at the start of a run from `start` in `world`: nothing deployed or
    /// lit, the first stage waiting for its coast, the entry guidance's computer initialised
    /// at the start's position and heading; `held` when the flight starts on a held path (the
    /// pitch-over still to come).
    pub fn initial(world: &World, start: &SphericalState, held: bool) -> Self {
        let mut cfg = Self::default();
        cfg.ascent.pitched_over = !held;
        if let Some(a) = &world.ascent {
            cfg.ascent.next_ignition_s = a.stages.first().map_or(0.0, |s| s.coast_before_s);
        }
        if let Some(g) = &world.entry_guidance {
            cfg.guidance = g.initial_state(start.lat_rad, start.lon_rad, start.heading_rad);
        }
        cfg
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
