//! The entry guidance's part of the sequence: its computer's cycle, armed at the status's next
//! cycle time, which writes a new bank command into the status.

use super::{Action, Applied, Direction, EventSpec, Quantity};
use crate::dynamics::Observation;
use crate::guidance::entry::{EntryGuidance, GuidanceState};
use crate::trajectory::EventKind;
use crate::world::World;

/// The guidance computer's next cycle.
pub(super) fn guidance_cycle_spec(st: &GuidanceState) -> EventSpec {
    EventSpec::new(
        EventKind::GuidanceCycle,
        Quantity::Time,
        st.next_cycle_s,
        Direction::Up,
    )
    .with(Action::GuidanceCycle)
}

/// Runs one cycle of `g` at `o` on `st`; a reversal of the bank's sign is recorded beside it
/// (`out.also`).
pub(super) fn apply_guidance_cycle(
    world: &World,
    g: &EntryGuidance,
    o: &Observation,
    st: &mut GuidanceState,
    out: &mut Applied,
) {
    if g.cycle(world, o, st) {
        out.also = Some(EventKind::BankReversal);
    }
}
