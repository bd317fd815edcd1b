//! The parachutes' part of the sequence: the events armed in their statuses (each open canopy's
//! inflation, jettison and release, then the next deploy) and what each action does to them.

use super::{Action, Applied, Direction, EventSpec, Quantity};
use crate::descent::{ChuteStatus, DeployTrigger, DescentSystem};
use crate::dynamics::Observation;
use crate::trajectory::EventKind;

/// The parachutes' events armed in `chutes` (one status per declared parachute, in order).
pub(super) fn parachute_specs(sys: &DescentSystem, chutes: &[ChuteStatus]) -> Vec<EventSpec> {
    use Direction::{Down, Up};
    let mut specs = Vec::new();
    for (i, (p, c)) in sys.parachutes.iter().zip(chutes).enumerate() {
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
    let next = (0..sys.parachutes.len()).find(|&i| chutes[i].deployed_s.is_none());
    if let Some(i) = next {
        let previous = i
            .checked_sub(1)
            .and_then(|p| chutes[p].deployed_s)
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
    specs
}

/// Applies a parachute action at `o` to the statuses `chutes`; a jettison's dropped mass goes
/// into `out`.
pub(super) fn apply_parachute(
    sys: &DescentSystem,
    action: Action,
    o: &Observation,
    chutes: &mut [ChuteStatus],
    out: &mut Applied,
) {
    match action {
        Action::Deploy(i) => {
            // The one before is cut away when this one opens (drogue → main).
            if let Some(p) = i.checked_sub(1) {
                chutes[p].released = true;
            }
            // An instant opening (filling time 0) is inflated at once by its own event, armed
            // already past.
            chutes[i].deployed_s = Some(o.t_s);
        }
        Action::Inflated(i) => chutes[i].inflated = true,
        Action::Jettison(i) => {
            chutes[i].jettisoned = true;
            out.drop_mass_kg = sys.parachutes[i].jettison_mass_kg;
        }
        Action::Release(i) => chutes[i].released = true,
        _ => {}
    }
}
