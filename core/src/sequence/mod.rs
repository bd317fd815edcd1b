//! The events a run watches and what they do: stops, phase marks and the switch to the
//! Cartesian form (here), and the sequence that steps the [`Configuration`] through what the
//! world declares, one part per file: the parachutes (`parachutes.rs`), the descent engine
//! (`engine.rs`), the launch vehicle (`ascent.rs`), the entry guidance's cycle (`guidance.rs`).
//! Each part arms its events from its own status and its actions change that status alone.

mod ascent;
mod engine;
mod guidance;
mod parachutes;

use super::configuration::Configuration;
use super::dynamics::Observation;
use super::propagate::StopConditions;
use super::trajectory::{EventKind, StopReason};
use super::units::G0_M_S2;
use super::world::World;
use crate::math::DetMath;
use ascent::{apply_ascent, ascent_specs};
use engine::{apply_engine, engine_specs};
use guidance::{apply_guidance_cycle, guidance_cycle_spec};
use parachutes::{apply_parachute, parachute_specs};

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

/// The sequence's events armed in configuration `cfg`, each part's from its own status: the
/// open canopies' and the next deploy, the descent engine's, the launch vehicle's, the entry
/// guidance's cycle.
pub(crate) fn sequence_specs(world: &World, cfg: &Configuration) -> Vec<EventSpec> {
    let mut specs = parachute_specs(&world.descent, &cfg.chutes);
    if let Some(e) = &world.descent.engine {
        specs.extend(engine_specs(e, &cfg.engine));
    }
    if let Some(a) = &world.ascent {
        specs.extend(ascent_specs(world, a, &cfg.ascent));
    }
    // The entry guidance flies until a canopy opens (the capsule then hangs below it).
    if world.entry_guidance.is_some() && !cfg.any_chute_deployed() {
        specs.push(guidance_cycle_spec(&cfg.guidance));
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

/// Applies a sequence action at observation `o`: the part of `cfg` that owns the action
/// changes, and nothing else but the one declared flow between parts (a jettisoned mass is not
/// the descent engine's propellant).
pub(crate) fn apply(
    world: &World,
    action: Action,
    o: &Observation,
    cfg: &mut Configuration,
) -> Applied {
    let mut out = Applied {
        drop_mass_kg: 0.0,
        stop: None,
        also: None,
        leave_held: None,
        last_burn_over: false,
    };
    match action {
        Action::Deploy(_) | Action::Inflated(_) | Action::Jettison(_) | Action::Release(_) => {
            apply_parachute(&world.descent, action, o, &mut cfg.chutes, &mut out);
            cfg.engine.drop_inert_mass(out.drop_mass_kg);
        }
        Action::Ignite | Action::Gate | Action::Burnout | Action::Cutoff => {
            if let Some(e) = &world.descent.engine {
                apply_engine(world, e, action, o, &mut cfg.engine, &mut out);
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
            if let Some(g) = &world.entry_guidance {
                apply_guidance_cycle(world, g, o, &mut cfg.guidance, &mut out);
            }
        }
        Action::Record | Action::Stop(_) | Action::SwitchToCartesian | Action::HeldApogee => {}
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::Formulation;

    /// Which part of the configuration an action belongs to.
    fn owner(action: Action) -> &'static str {
        match action {
            Action::Deploy(_) | Action::Inflated(_) | Action::Jettison(_) | Action::Release(_) => {
                "chutes"
            }
            Action::Ignite | Action::Gate | Action::Burnout | Action::Cutoff => "engine",
            Action::GuidanceCycle => "guidance",
            _ => "ascent",
        }
    }

    /// Each part of `cfg` that differs from `before`'s.
    fn changed(before: &Configuration, after: &Configuration) -> Vec<&'static str> {
        let mut parts = Vec::new();
        if before.chutes != after.chutes {
            parts.push("chutes");
        }
        if before.engine != after.engine {
            parts.push("engine");
        }
        if before.ascent != after.ascent {
            parts.push("ascent");
        }
        if before.guidance != after.guidance {
            parts.push("guidance");
        }
        parts
    }

    #[test]
    fn every_action_steps_only_its_own_part_of_the_configuration() {
        // Every configuration reachable by firing armed events in any order (at the start
        // state, whatever the physics would do first), over presets that between them declare
        // parachutes with jettisons, a descent engine, stages with a fairing, and an entry
        // guidance.
        let declared = [
            ("pathfinder", &["chutes", "engine"][..]),
            ("apollo-lm", &["engine"]),
            ("msl-guided", &["guidance"]),
            ("saturn-v", &["ascent"]),
        ];
        for (id, parts_declared) in declared {
            let sc = crate::preset(id).expect("a preset").scenario();
            let w = &sc.world;
            let y = sc.start.to_vector();
            let o = w.observe(Formulation::Spherical, 0.0, &y);
            let (mut todo, mut seen) = (
                vec![Configuration::initial(w, &sc.start, false)],
                Vec::new(),
            );
            let mut stepped: Vec<&str> = Vec::new();
            let mut flows = 0;
            while let Some(cfg) = todo.pop() {
                if seen.contains(&cfg) || seen.len() > 500 {
                    continue;
                }
                for spec in sequence_specs(w, &cfg) {
                    let mut next = cfg;
                    let out = apply(w, spec.action, &o, &mut next);
                    let parts = changed(&cfg, &next);
                    let own = owner(spec.action);
                    if !stepped.contains(&own) {
                        stepped.push(own);
                    }
                    // The one declared flow: a jettisoned mass lowers the engine's burnout mass.
                    let flow =
                        own == "chutes" && out.drop_mass_kg > 0.0 && parts == ["chutes", "engine"];
                    flows += usize::from(flow);
                    assert!(
                        parts.iter().all(|p| *p == own) || flow,
                        "{id}: {:?} changed {parts:?}, not only {own}",
                        spec.action
                    );
                    todo.push(next);
                }
                seen.push(cfg);
            }
            stepped.sort_unstable();
            assert_eq!(
                stepped, parts_declared,
                "{id}: the parts its actions stepped"
            );
            // Pathfinder drops its heat shield and back shell under the canopy, before and
            // after the retro-rockets light: the flow is met there.
            assert_eq!(
                flows > 0,
                id == "pathfinder",
                "{id}: jettisons with the engine lit"
            );
        }
    }
}
