//! Messages of the parachutes and the descent engine.

/// (id, English template).
pub(super) const MESSAGES: &[(&str, &str)] = &[
    (
        "descent.too_many_parachutes",
        "{count} parachutes: allowed at most {max}",
    ),
    (
        "descent.jettison_too_heavy",
        "the jettison masses add up to {jettisoned} kg: allowed below vehicle.mass_kg = {mass} kg",
    ),
    ("descent.missing_thrust", "missing: full thrust in kN"),
    ("descent.missing_isp", "missing: specific impulse in s"),
    (
        "descent.missing_propellant",
        "missing: propellant carried in kg",
    ),
    (
        "descent.propellant_out_of_range",
        "{value} is out of range: allowed (0, {max}) kg (vehicle.mass_kg less the jettison masses: the propellant cannot be more than the vehicle carries)",
    ),
    (
        "descent.min_throttle_above_max",
        "{min} is above max_throttle = {max}: allowed [0, max_throttle]",
    ),
    (
        "descent.too_many_ignition_triggers",
        "the engine has at most one ignition trigger (none: at start); found {found}",
    ),
    (
        "descent.applies_only_to_apollo",
        "applies only to guidance = \"apollo\" (not {guidance})",
    ),
    (
        "descent.missing_drag_coefficient",
        "missing: the canopy's drag coefficient on its nominal area",
    ),
    (
        "descent.jettison_delay_without_mass",
        "does not apply without jettison_mass_kg",
    ),
    (
        "descent.release_not_below_deploy",
        "{release} is not below deploy_altitude_km = {deploy}: the parachute would be cut away as it opens",
    ),
    (
        "descent.engine_cannot_sink",
        "{min_throttle}: the smallest thrust, {smallest} kN, is more than the dry vehicle's weight on {planet}, {weight} kN: it could not descend at the end of the burn (allowed: min_throttle ≤ {max_min_throttle})",
    ),
    (
        "descent.diameter_and_area",
        "give diameter_m or area_m2, not both",
    ),
    (
        "descent.missing_diameter",
        "missing: the canopy's nominal diameter in m (or area_m2)",
    ),
    (
        "descent.first_after_previous",
        "the first parachute has no previous one: use deploy_time_s",
    ),
    (
        "descent.missing_deploy_trigger",
        "missing: one deploy trigger (deploy_mach, deploy_dynamic_pressure_pa, deploy_altitude_km, deploy_time_s or deploy_after_previous_s)",
    ),
    (
        "descent.too_many_deploy_triggers",
        "a parachute has exactly one deploy trigger; found {found}",
    ),
];
