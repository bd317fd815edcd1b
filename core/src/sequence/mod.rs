//! The events a run watches and what they do: stops, the switch to the Cartesian form, and the
//! descent sequence (parachute deploy, inflation, jettison, release; engine ignition, gate,
//! burnout); the launch vehicle's are in `ascent.rs`. Which events are armed depends on the
//! configuration; every action changes it.

mod ascent;

use super::descent::{BurnPhase, Configuration, DeployTrigger, EngineLaw, EngineStatus, Ignition};
use super::dynamics::Observation;
use super::propagate::StopConditions;
use super::trajectory::{EventKind, StopReason};
use super::units::G0_M_S2;
use super::world::World;
use crate::math::DetMath;
use ascent::{apply_ascent, ascent_specs};

/// A quantity an event watches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Quantity {
    Altitude,
    Speed,
    FlightPath,
    Deceleration,
    Mach,
    DynamicPressure,
    Time,
    Mass,
    /// cos γ, signed: a spherical state integrated through vertical flight has |γ| > 90°.
    CosFlightPath,
    /// cos φ, signed: a spherical state integrated across a pole has |φ| > 90°.
    CosLatitude,
    /// The gravity-turn law's required throttle.
    RequiredThrottle,
    /// Specific orbital energy v_i²/2 − μ/r (J/kg) of the inertial velocity.
    OrbitalEnergy,
}

impl Quantity {
    fn of(self, world: &World, o: &Observation) -> f64 {
        match self {
            Self::Altitude => o.alt_m,
            Self::Speed => o.state.speed_m_s,
            Self::FlightPath => o.state.flight_path_rad,
            Self::Deceleration => o.conditions.sensed_acceleration_m_s2() / G0_M_S2,
            Self::Mach => o.conditions.mach,
            Self::DynamicPressure => o.conditions.dynamic_pressure_pa,
            Self::Time => o.t_s,
            Self::Mass => o.state.mass_kg,
            Self::CosFlightPath => o.state.flight_path_rad.dcos(),
            Self::CosLatitude => o.state.lat_rad.dcos(),
            Self::RequiredThrottle => world.descent.engine.as_ref().map_or(0.0, |e| {
                let k = super::forces::Kinematics::of(world, o);
                e.required_throttle(&world.descent_view(&k, o.conditions.drag_m_s2))
            }),
            Self::OrbitalEnergy => {
                let v = o.state.inertial_velocity(world.omega_rad_s()).speed_m_s;
                0.5 * v * v - world.planet.mu_m3_s2 / o.state.r_m
            }
        }
    }
}

/// Which way a quantity crosses its threshold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Direction {
    Down,
    Up,
}

/// What an event does besides being recorded.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Action {
    /// Nothing: the event is only recorded.
    Record,
    /// Ends the run.
    Stop(fn() -> StopReason),
    /// Leaves the singular region of the spherical equations for the Cartesian form.
    SwitchToCartesian,
    /// Deploys parachute i.
    Deploy(usize),
    /// Parachute i is fully inflated.
    Inflated(usize),
    /// Parachute i's jettison mass is dropped.
    Jettison(usize),
    /// Parachute i is cut away.
    Release(usize),
    /// Lights the descent engine.
    Ignite,
    /// The Apollo law reaches its gate: vertical descent from here.
    Gate,
    /// The propellant is exhausted.
    Burnout,
    /// Retro-thrust stopped the vehicle above the ground: the engine shuts down.
    Cutoff,
    /// The launch vehicle's next stage lights.
    StageIgnite,
    /// The stage burning reaches the end of its burn (then is dropped if one is above it).
    StageBurnout,
    /// The fairing goes.
    FairingJettison,
    /// The held start path ends (the velocity turned to the pitch-over angle, if one is given).
    PitchOver,
    /// The upper stage reaches the target orbit's energy and cuts off.
    Insertion,
    /// On a held path the speed falls to zero: the top of a vertical flight.
    HeldApogee,
    /// A cycle of the entry guidance computer: a new bank command.
    GuidanceCycle,
}

/// An event: what it records, the quantity it watches, the threshold and the crossing.
#[derive(Debug, Clone, Copy)]
pub(crate) struct EventSpec {
    pub kind: EventKind,
    pub quantity: Quantity,
    pub target: f64,
    pub direction: Direction,
    pub action: Action,
    /// The parachute it concerns, if any.
    pub index: Option<usize>,
}

impl EventSpec {
    fn new(kind: EventKind, quantity: Quantity, target: f64, direction: Direction) -> Self {
        Self {
            kind,
            quantity,
            target,
            direction,
            action: Action::Record,
            index: None,
        }
    }

    /// The top of a flight on a held path: its speed falling through zero.
    pub(crate) fn held_apogee() -> Self {
        Self::new(EventKind::Apoapsis, Quantity::Speed, 0.0, Direction::Down)
            .with(Action::HeldApogee)
    }

    fn with(mut self, action: Action) -> Self {
        self.action = action;
        self
    }

    fn on(mut self, index: usize) -> Self {
        self.index = Some(index);
        self
    }

    /// The watched quantity minus its threshold.
    pub fn value(&self, world: &World, o: &Observation) -> f64 {
        self.quantity.of(world, o) - self.target
    }

    /// Whether values `g0` then `g1` of [`EventSpec::value`] cross the threshold.
    pub fn crossed(&self, g0: f64, g1: f64) -> bool {
        match self.direction {
            // A start exactly on the threshold counts when the motion leaves it the crossing way.
            Direction::Down => (g0 > 0.0 && g1 <= 0.0) || (g0 == 0.0 && g1 < 0.0),
            Direction::Up => (g0 < 0.0 && g1 >= 0.0) || (g0 == 0.0 && g1 > 0.0),
        }
    }

    /// Whether the threshold is already past at `g`, for the triggers that fire at once when
    /// armed late: altitude, time, speed, Mach and the suicide-burn throttle (quantities that
    /// only go one way through a descent). Dynamic pressure rises before it falls, so its
    /// trigger waits for a downward crossing after the peak.
    fn already_past(&self, g: f64) -> bool {
        matches!(
            self.quantity,
            Quantity::Altitude
                | Quantity::Time
                | Quantity::Speed
                | Quantity::Mach
                | Quantity::RequiredThrottle
        ) && match self.direction {
            Direction::Down => g <= 0.0,
            Direction::Up => g >= 0.0,
        }
    }
}

/// Deceleration that marks the onset of the entry's significant-deceleration phase (g).
pub const DECELERATION_ONSET_G: f64 = 0.05;
/// Mach number that ends the hypersonic phase.
pub const HYPERSONIC_MACH: f64 = 5.0;
/// Speed (m/s) below which retro-thrust (against the velocity) has stopped the vehicle: the
/// engine shuts down rather than push it back up.
pub const RETRO_CUTOFF_SPEED_M_S: f64 = 0.01;
/// Below this |cos γ| or |cos φ| the spherical equations (1/cos γ, tan φ) are abandoned for the
/// Cartesian form: within 0.057° of vertical flight or of a pole.
pub const SINGULARITY_COS: f64 = 1e-3;

/// The events of a run that do not depend on the configuration: stops, phase marks, the
/// singular regions.
pub(crate) fn fixed_specs(
    world: &World,
    stop: &StopConditions,
    start_alt_m: f64,
    start_gamma_rad: f64,
) -> Vec<EventSpec> {
    use Direction::{Down, Up};
    let ground: (EventKind, fn() -> StopReason) = if stop.lands {
        (EventKind::Touchdown, || StopReason::Touchdown)
    } else {
        (EventKind::GroundImpact, || StopReason::GroundImpact)
    };
    let mut specs = vec![
        EventSpec::new(ground.0, Quantity::Altitude, world.terrain_altitude_m, Down)
            .with(Action::Stop(ground.1)),
    ];
    if let Some(h) = stop.altitude_m {
        specs.push(
            EventSpec::new(EventKind::AltitudeReached, Quantity::Altitude, h, Down)
                .with(Action::Stop(|| StopReason::AltitudeReached)),
        );
    }
    if let Some(e) = stop.energy_j_kg {
        specs.push(
            EventSpec::new(EventKind::EnergyReached, Quantity::OrbitalEnergy, e, Down)
                .with(Action::Stop(|| StopReason::EnergyReached)),
        );
    }
    if let Some(v) = stop.speed_m_s {
        specs.push(
            EventSpec::new(EventKind::SpeedReached, Quantity::Speed, v, Down)
                .with(Action::Stop(|| StopReason::SpeedReached)),
        );
    }
    let has_air = world.atmosphere.at(0.0).density_kg_m3 > 0.0;
    if has_air && world.ascent.is_some() {
        specs.push(EventSpec::new(
            EventKind::Supersonic,
            Quantity::Mach,
            1.0,
            Up,
        ));
    }
    if stop.skip_out && has_air && start_gamma_rad < 0.0 {
        specs.push(
            EventSpec::new(EventKind::SkipOut, Quantity::Altitude, start_alt_m, Up)
                .with(Action::Stop(|| StopReason::SkipOut)),
        );
    }
    let apoapsis = EventSpec::new(EventKind::Apoapsis, Quantity::FlightPath, 0.0, Down);
    specs.push(if stop.at == Some(super::propagate::StopAt::Apogee) {
        apoapsis.with(Action::Stop(|| StopReason::Apogee))
    } else {
        apoapsis
    });
    specs.push(EventSpec::new(
        EventKind::Periapsis,
        Quantity::FlightPath,
        0.0,
        Up,
    ));
    if has_air {
        specs.push(EventSpec::new(
            EventKind::DecelerationOnset,
            Quantity::Deceleration,
            DECELERATION_ONSET_G,
            Up,
        ));
        specs.push(EventSpec::new(
            EventKind::HypersonicEnd,
            Quantity::Mach,
            HYPERSONIC_MACH,
            Down,
        ));
        specs.push(EventSpec::new(
            EventKind::Subsonic,
            Quantity::Mach,
            1.0,
            Down,
        ));
    }
    for q in [Quantity::CosFlightPath, Quantity::CosLatitude] {
        specs.push(
            EventSpec::new(EventKind::SwitchedToCartesian, q, SINGULARITY_COS, Down)
                .with(Action::SwitchToCartesian),
        );
    }
    specs
}

/// The descent-sequence events armed in configuration `cfg`.
pub(crate) fn sequence_specs(world: &World, cfg: &Configuration) -> Vec<EventSpec> {
    use Direction::{Down, Up};
    let sys = &world.descent;
    let mut specs = Vec::new();
    for (i, (p, c)) in sys.parachutes.iter().zip(&cfg.chutes).enumerate() {
        let Some(td) = c.deployed_s else { continue };
        if !c.inflated && !c.released {
            specs.push(
                EventSpec::new(
                    EventKind::ParachuteInflated,
                    Quantity::Time,
                    td + p.inflation_time_s,
                    Up,
                )
                .with(Action::Inflated(i))
                .on(i),
            );
        }
        if p.jettison_mass_kg > 0.0 && !c.jettisoned {
            specs.push(
                EventSpec::new(
                    EventKind::Jettison,
                    Quantity::Time,
                    td + p.jettison_delay_s,
                    Up,
                )
                .with(Action::Jettison(i))
                .on(i),
            );
        }
        if let (Some(h), false) = (p.release_altitude_m, c.released) {
            specs.push(
                EventSpec::new(EventKind::ParachuteRelease, Quantity::Altitude, h, Down)
                    .with(Action::Release(i))
                    .on(i),
            );
        }
    }
    // The next deploy after the open canopies' own events, so that at one instant an opening
    // completes before the next canopy cuts it away.
    if let Some(i) = cfg.next_chute(sys) {
        let previous = i
            .checked_sub(1)
            .and_then(|p| cfg.chutes[p].deployed_s)
            .unwrap_or(0.0);
        let (q, target, dir) = match sys.parachutes[i].trigger {
            DeployTrigger::Mach(m) => (Quantity::Mach, m, Down),
            DeployTrigger::DynamicPressure(p) => (Quantity::DynamicPressure, p, Down),
            DeployTrigger::Altitude(h) => (Quantity::Altitude, h, Down),
            DeployTrigger::Time(t) => (Quantity::Time, t, Up),
            DeployTrigger::AfterPrevious(dt) => (Quantity::Time, previous + dt, Up),
        };
        specs.push(
            EventSpec::new(EventKind::ParachuteDeploy, q, target, dir)
                .with(Action::Deploy(i))
                .on(i),
        );
    }
    if let Some(e) = &sys.engine {
        match cfg.engine {
            EngineStatus::Off => {
                let spec = |q, target, dir| {
                    EventSpec::new(EventKind::EngineIgnition, q, target, dir).with(Action::Ignite)
                };
                specs.push(match e.ignition {
                    // Time 0 is already past at the start: it fires at once.
                    Ignition::AtStart => spec(Quantity::Time, 0.0, Up),
                    Ignition::Altitude(h) => spec(Quantity::Altitude, h, Down),
                    Ignition::Speed(v) => spec(Quantity::Speed, v, Down),
                    Ignition::RequiredThrottle(x) => spec(Quantity::RequiredThrottle, x, Up),
                });
            }
            EngineStatus::Burning {
                burnout_mass_kg,
                phase,
                ..
            } => {
                specs.push(
                    EventSpec::new(
                        EventKind::EngineBurnout,
                        Quantity::Mass,
                        burnout_mass_kg,
                        Down,
                    )
                    .with(Action::Burnout),
                );
                if matches!(
                    e.guidance,
                    EngineLaw::GravityTurn | EngineLaw::ConstantThrust
                ) {
                    specs.push(
                        EventSpec::new(
                            EventKind::EngineCutoff,
                            Quantity::Speed,
                            RETRO_CUTOFF_SPEED_M_S,
                            Down,
                        )
                        .with(Action::Cutoff),
                    );
                }
                if let BurnPhase::Braking { gate_s } = phase {
                    specs.push(
                        EventSpec::new(
                            EventKind::Gate,
                            Quantity::Time,
                            gate_s - super::descent::GATE_HANDOVER_S,
                            Up,
                        )
                        .with(Action::Gate),
                    );
                }
            }
            EngineStatus::Stopped { .. } => {}
        }
    }
    if let Some(a) = &world.ascent {
        specs.extend(ascent_specs(world, a, &cfg.ascent));
    }
    // The entry guidance flies until a canopy opens (the capsule then hangs below it).
    if world.entry_guidance.is_some() && !cfg.any_chute_deployed() {
        specs.push(
            EventSpec::new(
                EventKind::GuidanceCycle,
                Quantity::Time,
                cfg.guidance.next_cycle_s,
                Up,
            )
            .with(Action::GuidanceCycle),
        );
    }
    specs
}

/// Triggers armed in `specs` whose threshold is already past at `o` (altitude and time
/// triggers armed late, the ignition at start): they fire at once.
pub(crate) fn due_now(world: &World, specs: &[EventSpec], o: &Observation) -> Option<EventSpec> {
    specs
        .iter()
        .find(|s| {
            !matches!(
                s.action,
                Action::Record | Action::Stop(_) | Action::SwitchToCartesian | Action::HeldApogee
            ) && s.already_past(s.value(world, o))
        })
        .copied()
}

/// What applying an action did to the state, besides the configuration.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Applied {
    /// Mass to subtract from the state (kg).
    pub drop_mass_kg: f64,
    /// The run stops (a guided burn ran out of propellant).
    pub stop: Option<StopReason>,
    /// A second event at the same instant (a spent stage dropped at its burnout).
    pub also: Option<EventKind>,
    /// The held start path ends, the velocity turned to this flight-path angle (rad) if given.
    pub leave_held: Option<Option<f64>>,
    /// The last burn ended (burnout of the last stage, or the insertion cutoff).
    pub last_burn_over: bool,
}

/// Applies a descent-sequence action at observation `o`, changing `cfg`.
pub(crate) fn apply(
    world: &World,
    action: Action,
    o: &Observation,
    cfg: &mut Configuration,
) -> Applied {
    let sys = &world.descent;
    let mut out = Applied {
        drop_mass_kg: 0.0,
        stop: None,
        also: None,
        leave_held: None,
        last_burn_over: false,
    };
    match action {
        Action::Deploy(i) => {
            // The one before is cut away when this one opens (drogue → main).
            if let Some(p) = i.checked_sub(1) {
                cfg.chutes[p].released = true;
            }
            // An instant opening (filling time 0) is inflated at once by its own event, armed
            // already past.
            cfg.chutes[i].deployed_s = Some(o.t_s);
        }
        Action::Inflated(i) => cfg.chutes[i].inflated = true,
        Action::Jettison(i) => {
            cfg.chutes[i].jettisoned = true;
            out.drop_mass_kg = sys.parachutes[i].jettison_mass_kg;
            // What is dropped is not propellant: the mass at which it runs out falls with it.
            if let EngineStatus::Burning {
                burnout_mass_kg, ..
            }
            | EngineStatus::Stopped {
                burnout_mass_kg, ..
            } = &mut cfg.engine
            {
                *burnout_mass_kg -= out.drop_mass_kg;
            }
        }
        Action::Release(i) => cfg.chutes[i].released = true,
        Action::Ignite => {
            if let Some(e) = &sys.engine {
                let m = o.state.mass_kg;
                let phase = match e.guidance {
                    EngineLaw::Apollo(g) => {
                        let k = super::forces::Kinematics::of(world, o);
                        let t_go = g
                            .gate_time_s
                            .unwrap_or_else(|| {
                                e.default_gate_time_s(
                                    &world.descent_view(&k, o.conditions.drag_m_s2),
                                )
                            })
                            .max(2.0 * super::descent::GATE_HANDOVER_S);
                        BurnPhase::Braking {
                            gate_s: o.t_s + t_go,
                        }
                    }
                    EngineLaw::GravityTurn | EngineLaw::ConstantThrust => BurnPhase::Steady,
                };
                cfg.engine = EngineStatus::Burning {
                    ignited_s: o.t_s,
                    ignition_mass_kg: m,
                    burnout_mass_kg: m - e.propellant_kg,
                    phase,
                };
            }
        }
        Action::Gate => {
            if let EngineStatus::Burning { phase, .. } = &mut cfg.engine {
                *phase = BurnPhase::Vertical;
            }
        }
        Action::Burnout | Action::Cutoff => {
            if let EngineStatus::Burning {
                ignited_s,
                ignition_mass_kg,
                burnout_mass_kg,
                ..
            } = cfg.engine
            {
                cfg.engine = EngineStatus::Stopped {
                    ignited_s,
                    ignition_mass_kg,
                    burnout_mass_kg,
                };
                // Solid retro-rockets burn out by design; a guided descent that runs dry fails.
                let guided = sys
                    .engine
                    .is_some_and(|e| e.guidance != EngineLaw::ConstantThrust);
                if guided && matches!(action, Action::Burnout) {
                    out.stop = Some(StopReason::PropellantDepleted);
                }
            }
        }
        Action::StageIgnite
        | Action::StageBurnout
        | Action::FairingJettison
        | Action::PitchOver
        | Action::Insertion => {
            if let Some(a) = &world.ascent {
                apply_ascent(a, action, o, &mut cfg.ascent, &mut out);
            }
        }
        Action::GuidanceCycle => {
            if let Some(g) = &world.entry_guidance
                && g.cycle(world, o, &mut cfg.guidance)
            {
                out.also = Some(EventKind::BankReversal);
            }
        }
        Action::Record | Action::Stop(_) | Action::SwitchToCartesian | Action::HeldApogee => {}
    }
    out
}
