//! Messages of the launch vehicle: stages, fairing, ascent guidance.

/// (id, English template).
pub(super) const MESSAGES: &[(&str, &str)] = &[
    (
        "ascent.needs_stages",
        "applies to a launch vehicle: add [[stages]]",
    ),
    ("ascent.stage_count", "{count} stages: allowed 1 to {max}"),
    (
        "ascent.missing_fairing_altitude",
        "missing: the altitude in km at which the fairing goes",
    ),
    (
        "ascent.missing_fairing_mass",
        "missing: the fairing's mass in kg (for its jettison altitude)",
    ),
    (
        "ascent.mass_disagrees",
        "{mass} kg disagrees with the lift-off mass of the stages, payload and fairing ({liftoff} kg): omit it",
    ),
    (
        "ascent.thrust_to_weight",
        "thrust-to-weight at lift-off {ratio} ≤ 1 ({thrust} kN against {weight} kN): the vehicle cannot leave the pad",
    ),
    (
        "ascent.missing_inclined_start_guidance",
        "missing: an inclined start from rest needs kind = \"gravity-turn\" with its pitch-over (the end of the held start path)",
    ),
    (
        "ascent.missing_guidance_kind",
        "missing: gravity-turn or pitch-table",
    ),
    (
        "ascent.pitch_table_needs_kind",
        "applies to kind = \"pitch-table\"",
    ),
    (
        "ascent.one_pitch_over",
        "give exactly one of pitch_over_altitude_km, pitch_over_time_s, pitch_over_speed_m_s",
    ),
    (
        "ascent.missing_pitch_table",
        "missing: [[time_s, pitch_deg], …] in increasing time",
    ),
    (
        "ascent.pitch_table_needs_a_point",
        "needs at least one [time_s, pitch_deg] point",
    ),
    (
        "ascent.pitch_table_out_of_order",
        "time {time} s is out of order: times must increase (previous {previous} s)",
    ),
    (
        "ascent.pitch_table_start",
        "from rest the table must start at the start flight-path angle ({angle}°)",
    ),
    (
        "ascent.needs_upper_stage_law",
        "applies with upper_stage_law",
    ),
    (
        "ascent.upper_from_stage_out_of_range",
        "{value} is out of range: allowed [1, {stages}] (1 = the bottom stage)",
    ),
    (
        "ascent.not_for_upper_stage_law",
        "does not apply to upper_stage_law = \"{law}\"",
    ),
    (
        "ascent.missing_target_altitude",
        "missing: the target orbit's altitude in km",
    ),
    (
        "ascent.missing_upper_pitch",
        "missing: the pitch above the horizon in degrees",
    ),
    (
        "ascent.missing_stage_propellant",
        "missing: propellant mass in kg",
    ),
    (
        "ascent.missing_stage_dry",
        "missing: dry (structural) mass in kg",
    ),
    (
        "ascent.nozzle_needs_isp_vacuum",
        "applies with isp_vacuum_s (a thrust that changes with the ambient pressure)",
    ),
    (
        "ascent.isp_and_isp_vacuum",
        "give isp_s or isp_vacuum_s, not both",
    ),
    (
        "ascent.missing_isp",
        "missing: specific impulse in s (isp_s, or isp_vacuum_s with nozzle_exit_area_m2)",
    ),
    (
        "ascent.several_thrusts",
        "give one of thrust_kn, thrust_vacuum_kn, mass_flow_kg_s",
    ),
    (
        "ascent.missing_thrust",
        "missing: one of thrust_kn, thrust_vacuum_kn, mass_flow_kg_s (or burn_time_s alone)",
    ),
    (
        "ascent.burn_longer_than_propellant",
        "{time} s is longer than the propellant lasts ({propellant_time} s at {flow} kg/s)",
    ),
];
