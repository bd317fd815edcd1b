//! Messages of the target, the entry guidance and the aerocapture.

/// (id, English template).
pub(super) const MESSAGES: &[(&str, &str)] = &[
    // [target]
    (
        "guidance.target_on_flat_model",
        "a latitude and longitude on the sphere: it needs model = \"rotating\" or \"non-rotating\", not \"flat\"",
    ),
    ("guidance.missing_latitude", "missing: latitude in degrees"),
    (
        "guidance.missing_longitude",
        "missing: longitude in degrees",
    ),
    // [guidance] of an entry vehicle
    (
        "guidance.launch_key_on_entry",
        "applies to a launch vehicle's guidance, not to kind = {kind}",
    ),
    (
        "guidance.vehicle_without_lift",
        "{kind} steers the lift, and the vehicle has none (vehicle.lift_to_drag = 0): give it a lift-to-drag ratio or remove [guidance]",
    ),
    (
        "guidance.bank_flown_by_guidance",
        "the bank is flown by [guidance] kind = {kind}: remove {key}",
    ),
    (
        "guidance.key_of_other_kind",
        "applies to [guidance] kind = {kind_a}, not to kind = {kind}",
    ),
    (
        "guidance.key_of_other_kinds",
        "applies to [guidance] kind = {kind_a} or {kind_b}, not to kind = {kind}",
    ),
    (
        "guidance.missing_target",
        "missing block [target] (latitude_deg, longitude_deg, speed_km_s): kind = {kind} steers to it",
    ),
    (
        "guidance.missing_target_speed",
        "missing: the guidance aims at the target when the speed falls to it (e.g. the parachute deploy)",
    ),
    // A target beyond the reachable footprint: the shortest range (full lift down, a bank
    // short of it, or none) beside the longest (full lift up, or none).
    (
        "guidance.beyond_footprint_lift_down",
        "beyond the reachable footprint: the target is {range} km from the start, and the flight reaches {short} km with full lift down and {up} km with full lift up (at the target speed)",
    ),
    (
        "guidance.beyond_footprint_lift_down_up_stops",
        "beyond the reachable footprint: the target is {range} km from the start, and the flight reaches {short} km with full lift down and no range with full lift up (it stops with {stop}) (at the target speed)",
    ),
    (
        "guidance.beyond_footprint_banked",
        "beyond the reachable footprint: the target is {range} km from the start, and the flight reaches {short} km banked {bank}° (steeper flights hit the ground before the target speed) and {up} km with full lift up (at the target speed)",
    ),
    (
        "guidance.beyond_footprint_banked_up_stops",
        "beyond the reachable footprint: the target is {range} km from the start, and the flight reaches {short} km banked {bank}° (steeper flights hit the ground before the target speed) and no range with full lift up (it stops with {stop}) (at the target speed)",
    ),
    (
        "guidance.beyond_footprint_no_bank",
        "beyond the reachable footprint: the target is {range} km from the start, and the flight reaches no range at any bank (every flight stops before the target speed) and {up} km with full lift up (at the target speed)",
    ),
    (
        "guidance.beyond_footprint_no_bank_up_stops",
        "beyond the reachable footprint: the target is {range} km from the start, and the flight reaches no range at any bank (every flight stops before the target speed) and no range with full lift up (it stops with {stop}) (at the target speed)",
    ),
    // The aerocapture
    (
        "guidance.aerocapture_on_flat_model",
        "\"aerocapture\" flies to an orbit, and the flat model has none: use model = \"rotating\" or \"non-rotating\"",
    ),
    (
        "guidance.aerocapture_not_descending",
        "an aerocapture starts descending into the atmosphere: allowed (-90, 0) deg",
    ),
    (
        "guidance.aerocapture_without_skip_out",
        "an aerocapture ends where it leaves the atmosphere: remove skip_out = false",
    ),
    (
        "guidance.missing_target_apoapsis",
        "missing: the target apoapsis altitude in km",
    ),
    (
        "guidance.missing_target_periapsis",
        "missing: the periapsis altitude in km that the burn at the first apoapsis raises the orbit to",
    ),
    (
        "guidance.periapsis_above_apoapsis",
        "{peri} km is above the target apoapsis: allowed (0, {apo}] km",
    ),
];
