//! The guidance seam: from what the flight computer observes at an instant (the motion, the
//! sensed drag, the ambient pressure, the configuration), the bank angle, the thrust direction
//! and the throttle. Every law is an implementation of [`Guidance`]:
//!
//! - the open-loop bank programmes (constant, against time, against speed): [`bank`];
//! - the launch vehicle's laws (the held start path and gravity turn, the pitch table, fixed
//!   attitude, E-guidance to a target altitude, and the yaw steering that keeps the ground track
//!   a great circle): [`ascent`];
//! - closed-loop entry guidance to a target (MSL's entry terminal point controller, the Apollo
//!   final-phase law with a pre-bank and a heading alignment): [`entry`];
//! - the descent engine's laws (gravity-turn suicide burn, constant thrust, Apollo's explicit
//!   law to a gate then vertical descent): [`descent`].
//!
//! The equations of motion only read the answer ([`crate::world::World::conditions`]); the
//! configuration says which engine is lit, and so which law answers the thrust.

pub mod ascent;
pub mod bank;
pub mod descent;
pub mod entry;

use crate::configuration::Configuration;
use crate::descent::EngineStatus;
use crate::forces::Kinematics;
use crate::state::SphericalState;
use crate::world::World;

/// What a guidance law observes at one instant (SI units).
#[derive(Debug, Clone, Copy)]
pub struct Observed<'a> {
    /// What is deployed, dropped and lit.
    pub cfg: &'a Configuration,
    /// The motion: time, altitude, radius, speed, sin γ, mass, inertial horizontal speed.
    pub kinematics: &'a Kinematics,
    /// The planet-relative state, where the formulation carries the heading and latitude that
    /// the yaw steering needs (the spherical and Cartesian forms); `None` elsewhere.
    pub orientation: Option<&'a SphericalState>,
    /// Sensed drag acceleration (m/s², along −V).
    pub drag_m_s2: f64,
    /// Ambient pressure (Pa), for the thrust of a nozzle at altitude.
    pub ambient_pressure_pa: f64,
}

/// A thrust command: magnitude, direction and throttle of the engine burning.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThrustCommand {
    /// Thrust (N).
    pub thrust_n: f64,
    /// cos ε: the direction's component along the planet-relative velocity.
    pub along: f64,
    /// sin ε: its component normal to the velocity in the vertical plane (towards up).
    pub normal: f64,
    /// Yaw steering: the fraction of the thrust turned sideways (towards a positive bank's
    /// side), the other components shrinking to keep |T|; `None` for thrust in the vertical
    /// plane.
    pub sideways_fraction: Option<f64>,
    /// Throttle (fraction of the engine's full thrust).
    pub throttle: f64,
    /// Propellant mass flow (kg/s).
    pub mass_flow_kg_s: f64,
}

/// What a guidance law answers; `None` for a channel the law does not steer.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Command {
    /// Bank angle σ (rad).
    pub bank_rad: Option<f64>,
    /// The thrust, if an engine the law steers is lit.
    pub thrust: Option<ThrustCommand>,
}

/// A guidance law: the command for an observation in `world`.
pub trait Guidance {
    /// The bank angle, thrust direction and throttle this law commands.
    fn command(&self, world: &World, o: &Observed) -> Command;
}

/// The vehicle's guidance: its bank programme, and the law of the engine the configuration
/// has lit (a launch vehicle's stage, or the descent engine).
#[derive(Debug, Clone, Copy)]
pub struct FlightGuidance;

impl Guidance for FlightGuidance {
    #[inline]
    fn command(&self, world: &World, o: &Observed) -> Command {
        let bank_rad = world.vehicle.bank.command(world, o).bank_rad;
        let thrust = match (&world.descent.engine, o.cfg.engine) {
            // The descent engine's law answers while it burns, even over a stage burning at the
            // same time (a file may declare both).
            (Some(e), EngineStatus::Burning { .. }) => e.command(world, o).thrust,
            _ => world
                .ascent
                .as_ref()
                .filter(|_| o.cfg.ascent.burning)
                .and_then(|a| a.command(world, o).thrust),
        };
        Command { bank_rad, thrust }
    }
}
