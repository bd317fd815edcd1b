//! Messages of the vehicle, its aerodynamics and its bank, and the atmosphere.

/// (id, English template).
pub(super) const MESSAGES: &[(&str, &str)] = &[
    (
        "vehicle.atmosphere_key_not_for_kind",
        "does not apply to kind = {kind}",
    ),
    (
        "vehicle.us76_only_earth",
        "\"us76\" is Earth's atmosphere, not {planet}'s (allowed for {planet}: none, exponential, table)",
    ),
    (
        "vehicle.no_default_atmosphere",
        "{planet} has no default atmosphere: give surface_density_kg_m3 and scale_height_km",
    ),
    (
        "vehicle.atmosphere_table_and_file",
        "give either table or file, not both",
    ),
    (
        "vehicle.atmosphere_files_not_readable",
        "files cannot be read here; use a built-in table",
    ),
    ("vehicle.atmosphere_file_error", "{path}: {detail}"),
    (
        "vehicle.no_builtin_table",
        "{planet} has no built-in table (allowed kinds: none, exponential)",
    ),
    (
        "vehicle.unknown_atmosphere_table",
        "unknown table {name} (allowed: {allowed})",
    ),
    (
        "vehicle.missing_block",
        "missing block [vehicle] (mass_kg, reference_area_m2, drag_coefficient, …)",
    ),
    ("vehicle.missing_mass", "missing: mass in kg"),
    (
        "vehicle.area_and_diameter",
        "give either reference_area_m2 or diameter_m, not both",
    ),
    (
        "vehicle.drag_given_twice",
        "give one of drag_coefficient, ballistic_coefficient_kg_m2, drag_mach_table",
    ),
    (
        "vehicle.missing_reference_area",
        "missing: reference area in m2 (or diameter_m, or ballistic_coefficient_kg_m2)",
    ),
    (
        "vehicle.missing_drag_coefficient",
        "missing: drag coefficient (or ballistic_coefficient_kg_m2, or drag_mach_table)",
    ),
    (
        "vehicle.bank_given_twice",
        "give one of bank_deg, bank_schedule_time, bank_schedule_speed",
    ),
];
