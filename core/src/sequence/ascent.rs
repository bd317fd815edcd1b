//! The launch vehicle's part of the sequence: the events armed in a staging status (ignition,
//! burnout, insertion cutoff, fairing, pitch-over) and what each action does to the status.

use super::{Action, Applied, Direction, EventSpec, Quantity};
use crate::ascent::{AscentStatus, AscentVehicle, LowerGuidance, PitchOver, UpperLaw};
use crate::dynamics::Observation;
use crate::trajectory::EventKind;
use crate::world::World;

/// The launch vehicle's events armed in status `st`: the next ignition or the burn's end (and
/// the insertion cutoff of the explicit law), the fairing, the pitch-over.
pub(super) fn ascent_specs(world: &World, a: &AscentVehicle, st: &AscentStatus) -> Vec<EventSpec> {
    use Direction::{Down, Up};
    let mut specs = Vec::new();
    if !st.done {
        if st.burning {
            specs.push(
                EventSpec::new(
                    EventKind::StageBurnout,
                    Quantity::Mass,
                    st.cutoff_mass_kg,
                    Down,
                )
                .with(Action::StageBurnout)
                .on(st.stage),
            );
            if let Some(UpperLaw::Explicit { target_altitude_m }) = a.upper_law(st) {
                let r = world.planet.radius_m + target_altitude_m;
                specs.push(
                    EventSpec::new(
                        EventKind::OrbitInsertion,
                        Quantity::OrbitalEnergy,
                        -world.planet.mu_m3_s2 / (2.0 * r),
                        Up,
                    )
                    .with(Action::Insertion)
                    .on(st.stage),
                );
            }
        } else {
            specs.push(
                EventSpec::new(
                    EventKind::StageIgnition,
                    Quantity::Time,
                    st.next_ignition_s,
                    Up,
                )
                .with(Action::StageIgnite)
                .on(st.stage),
            );
        }
    }
    if let (Some(f), false) = (a.fairing, st.fairing_jettisoned) {
        specs.push(
            EventSpec::new(
                EventKind::FairingJettison,
                Quantity::Altitude,
                f.jettison_altitude_m,
                Up,
            )
            .with(Action::FairingJettison),
        );
    }
    if !st.pitched_over {
        let trigger = match &a.guidance.lower {
            LowerGuidance::GravityTurn { pitch_over, .. } => Some(match *pitch_over {
                PitchOver::Altitude(h) => (Quantity::Altitude, h),
                PitchOver::Time(t) => (Quantity::Time, t),
                PitchOver::Speed(v) => (Quantity::Speed, v),
            }),
            LowerGuidance::PitchTable { points, .. } => {
                let start = world_start_held_rad(points);
                let t = LowerGuidance::table_leaves_s(points, start);
                t.is_finite().then_some((Quantity::Time, t))
            }
            LowerGuidance::AlongVelocity => None,
        };
        if let Some((q, target)) = trigger {
            specs.push(EventSpec::new(EventKind::PitchOver, q, target, Up).with(Action::PitchOver));
        }
    }
    specs
}

/// The pitch a table holds at its start (rad): its first value, the start path it leaves.
fn world_start_held_rad(points: &[(f64, f64)]) -> f64 {
    points.first().map_or(std::f64::consts::FRAC_PI_2, |p| p.1)
}

/// Applies a launch-vehicle action at `o` to the staging status `st`.
pub(super) fn apply_ascent(
    a: &AscentVehicle,
    action: Action,
    o: &Observation,
    st: &mut AscentStatus,
    out: &mut Applied,
) {
    let m = o.state.mass_kg;
    match action {
        Action::StageIgnite => {
            let s = &a.stages[st.stage];
            st.burning = true;
            st.ignited_s = o.t_s;
            st.ignition_mass_kg = m;
            st.cutoff_mass_kg = m - s.propellant_burned_kg();
        }
        Action::StageBurnout => {
            st.burning = false;
            let s = &a.stages[st.stage];
            if st.stage + 1 < a.stages.len() {
                // The spent stage goes with whatever propellant it did not burn.
                out.drop_mass_kg = s.dry_kg + (s.propellant_kg - s.propellant_burned_kg());
                out.also = Some(EventKind::Staging);
                st.stage += 1;
                st.next_ignition_s = o.t_s + a.stages[st.stage].coast_before_s;
            } else {
                st.done = true;
                out.last_burn_over = true;
            }
        }
        Action::Insertion => {
            st.burning = false;
            st.done = true;
            out.last_burn_over = true;
        }
        Action::FairingJettison => {
            st.fairing_jettisoned = true;
            out.drop_mass_kg = a.fairing.map_or(0.0, |f| f.mass_kg);
            // Not propellant: the burn still ends when its propellant is gone.
            st.cutoff_mass_kg -= out.drop_mass_kg;
        }
        Action::PitchOver => {
            st.pitched_over = true;
            out.leave_held = Some(match &a.guidance.lower {
                LowerGuidance::GravityTurn {
                    flight_path_rad, ..
                } => *flight_path_rad,
                LowerGuidance::PitchTable {
                    kick_flight_path_rad,
                    ..
                } => Some(*kick_flight_path_rad),
                LowerGuidance::AlongVelocity => None,
            });
        }
        _ => {}
    }
}
