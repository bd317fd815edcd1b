//! The events of a run: what can happen (a crossing, a deployment, a burnout, an insertion),
//! and an event as located on the continuous output (time, altitude, speed, the item it
//! concerns).

use serde::Serialize;

/// What happened at an event.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum EventKind {
    /// The stop altitude was crossed downwards.
    AltitudeReached,
    /// The surface was reached.
    GroundImpact,
    /// The speed fell below the stop speed.
    SpeedReached,
    /// The vehicle climbed out through the entry interface.
    SkipOut,
    /// Flight-path angle crossed zero downwards (apoapsis / top of a skip).
    Apoapsis,
    /// Flight-path angle crossed zero upwards (periapsis / bottom of a skip).
    Periapsis,
    /// The integration switched to the Cartesian form (near-vertical flight or near a pole,
    /// where the spherical equations are singular).
    SwitchedToCartesian,
    /// The sensed deceleration rose through 0.05 g (onset of significant deceleration).
    DecelerationOnset,
    /// The Mach number fell through 5 (end of the hypersonic phase).
    HypersonicEnd,
    /// The Mach number fell through 1.
    Subsonic,
    /// A parachute deployed (its trigger fired).
    ParachuteDeploy,
    /// A parachute reached its full drag area.
    ParachuteInflated,
    /// A mass was dropped (e.g. the heat shield after the parachute opened).
    Jettison,
    /// A parachute was cut away.
    ParachuteRelease,
    /// A parachute's trigger never fired before the run ended.
    ParachuteNotDeployed,
    /// The descent engine lit.
    EngineIgnition,
    /// The descent engine ran out of propellant.
    EngineBurnout,
    /// Retro-thrust stopped the vehicle above the ground and the engine shut down.
    EngineCutoff,
    /// The descent engine's trigger never fired before the run ended.
    EngineNotIgnited,
    /// The guided descent reached its gate (vertical descent from here).
    Gate,
    /// The vehicle landed.
    Touchdown,
    /// Under a fully open canopy the speed relaxed to the terminal speed: the quasi-steady
    /// descent takes over the integration.
    TerminalDescent,
    /// The Mach number rose through 1 (an ascent).
    Supersonic,
    /// A launch-vehicle stage lit (index: the stage, 0-based).
    StageIgnition,
    /// A stage's burn ended (index: the stage).
    StageBurnout,
    /// A spent stage was dropped (index: the stage).
    Staging,
    /// The payload fairing was jettisoned.
    FairingJettison,
    /// The held start path ended: the pitch-over of a gravity turn, or the pitch table leaving
    /// the vertical.
    PitchOver,
    /// The upper stage cut off at the energy of the target orbit.
    OrbitInsertion,
    /// The entry guidance commanded a bank reversal (the lift turned to the other side).
    BankReversal,
    /// A cycle of the entry guidance computer (armed, never recorded).
    GuidanceCycle,
    /// The specific orbital energy fell to the stop energy.
    EnergyReached,
}

impl EventKind {
    /// Every kind of event.
    pub const ALL: [EventKind; 32] = [
        Self::AltitudeReached,
        Self::GroundImpact,
        Self::SpeedReached,
        Self::SkipOut,
        Self::Apoapsis,
        Self::Periapsis,
        Self::SwitchedToCartesian,
        Self::DecelerationOnset,
        Self::HypersonicEnd,
        Self::Subsonic,
        Self::ParachuteDeploy,
        Self::ParachuteInflated,
        Self::Jettison,
        Self::ParachuteRelease,
        Self::ParachuteNotDeployed,
        Self::EngineIgnition,
        Self::EngineBurnout,
        Self::EngineCutoff,
        Self::EngineNotIgnited,
        Self::Gate,
        Self::Touchdown,
        Self::TerminalDescent,
        Self::Supersonic,
        Self::StageIgnition,
        Self::StageBurnout,
        Self::Staging,
        Self::FairingJettison,
        Self::PitchOver,
        Self::OrbitInsertion,
        Self::BankReversal,
        Self::GuidanceCycle,
        Self::EnergyReached,
    ];

    /// Machine-readable identifier (as in the JSON).
    pub fn id(self) -> &'static str {
        match self {
            Self::AltitudeReached => "altitude-reached",
            Self::GroundImpact => "ground-impact",
            Self::SpeedReached => "speed-reached",
            Self::SkipOut => "skip-out",
            Self::Apoapsis => "apoapsis",
            Self::Periapsis => "periapsis",
            Self::SwitchedToCartesian => "switched-to-cartesian",
            Self::DecelerationOnset => "deceleration-onset",
            Self::HypersonicEnd => "hypersonic-end",
            Self::Subsonic => "subsonic",
            Self::ParachuteDeploy => "parachute-deploy",
            Self::ParachuteInflated => "parachute-inflated",
            Self::Jettison => "jettison",
            Self::ParachuteRelease => "parachute-release",
            Self::ParachuteNotDeployed => "parachute-not-deployed",
            Self::EngineIgnition => "engine-ignition",
            Self::EngineBurnout => "engine-burnout",
            Self::EngineCutoff => "engine-cutoff",
            Self::EngineNotIgnited => "engine-not-ignited",
            Self::Gate => "gate",
            Self::Touchdown => "touchdown",
            Self::TerminalDescent => "terminal-descent",
            Self::Supersonic => "supersonic",
            Self::StageIgnition => "stage-ignition",
            Self::StageBurnout => "stage-burnout",
            Self::Staging => "staging",
            Self::FairingJettison => "fairing-jettison",
            Self::PitchOver => "pitch-over",
            Self::OrbitInsertion => "orbit-insertion",
            Self::BankReversal => "bank-reversal",
            Self::GuidanceCycle => "guidance-cycle",
            Self::EnergyReached => "energy-reached",
        }
    }

    /// Whether the event belongs to the descent and landing sequence (shown on its timeline).
    pub fn is_descent(self) -> bool {
        matches!(
            self,
            Self::ParachuteDeploy
                | Self::ParachuteInflated
                | Self::Jettison
                | Self::ParachuteRelease
                | Self::ParachuteNotDeployed
                | Self::EngineIgnition
                | Self::EngineBurnout
                | Self::EngineCutoff
                | Self::EngineNotIgnited
                | Self::Gate
                | Self::Touchdown
        )
    }

    /// Whether the event belongs to a launch vehicle's sequence (shown on the ascent timeline).
    pub fn is_ascent(self) -> bool {
        matches!(
            self,
            Self::StageIgnition
                | Self::StageBurnout
                | Self::Staging
                | Self::FairingJettison
                | Self::PitchOver
                | Self::OrbitInsertion
        )
    }
}

/// An event located on the continuous output.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Event {
    /// What happened.
    pub kind: EventKind,
    /// Time (s).
    pub t_s: f64,
    /// Altitude (m).
    pub alt_m: f64,
    /// Speed (m/s).
    pub speed_m_s: f64,
    /// The parachute or stage it concerns (index in its sequence), if any.
    pub index: Option<usize>,
}
