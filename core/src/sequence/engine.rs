//! The descent engine's part of the sequence: the events armed in its status (ignition; then
//! burnout, the retro cutoff and the Apollo gate) and what each action does to it.

use super::{Action, Applied, Direction, EventSpec, Quantity, RETRO_CUTOFF_SPEED_M_S};
use crate::descent::{
    BurnPhase, DescentEngine, EngineLaw, EngineStatus, GATE_HANDOVER_S, Ignition,
};
use crate::dynamics::Observation;
use crate::forces::Kinematics;
use crate::trajectory::{EventKind, StopReason};
use crate::world::World;

/// The engine `e`'s events armed in `status`.
pub(super) fn engine_specs(e: &DescentEngine, status: &EngineStatus) -> Vec<EventSpec> {
    use Direction::{Down, Up};
    let mut specs = Vec::new();
    match *status {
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
                        gate_s - GATE_HANDOVER_S,
                        Up,
                    )
                    .with(Action::Gate),
                );
            }
        }
        EngineStatus::Stopped { .. } => {}
    }
    specs
}

/// Applies an engine action at `o` to `status`; a guided descent that runs dry stops the run
/// (`out.stop`).
pub(super) fn apply_engine(
    world: &World,
    e: &DescentEngine,
    action: Action,
    o: &Observation,
    status: &mut EngineStatus,
    out: &mut Applied,
) {
    match action {
        Action::Ignite => {
            let m = o.state.mass_kg;
            let phase = match e.guidance {
                EngineLaw::Apollo(g) => {
                    let k = Kinematics::of(world, o);
                    let t_go = g
                        .gate_time_s
                        .unwrap_or_else(|| {
                            e.default_gate_time_s(&world.descent_view(&k, o.conditions.drag_m_s2))
                        })
                        .max(2.0 * GATE_HANDOVER_S);
                    BurnPhase::Braking {
                        gate_s: o.t_s + t_go,
                    }
                }
                EngineLaw::GravityTurn | EngineLaw::ConstantThrust => BurnPhase::Steady,
            };
            *status = EngineStatus::Burning {
                ignited_s: o.t_s,
                ignition_mass_kg: m,
                burnout_mass_kg: m - e.propellant_kg,
                phase,
            };
        }
        Action::Gate => {
            if let EngineStatus::Burning { phase, .. } = status {
                *phase = BurnPhase::Vertical;
            }
        }
        Action::Burnout | Action::Cutoff => {
            if let EngineStatus::Burning {
                ignited_s,
                ignition_mass_kg,
                burnout_mass_kg,
                ..
            } = *status
            {
                *status = EngineStatus::Stopped {
                    ignited_s,
                    ignition_mass_kg,
                    burnout_mass_kg,
                };
                // Solid retro-rockets burn out by design; a guided descent that runs dry fails.
                let guided = e.guidance != EngineLaw::ConstantThrust;
                if guided && matches!(action, Action::Burnout) {
                    out.stop = Some(StopReason::PropellantDepleted);
                }
            }
        }
        _ => {}
    }
}
