//! Messages of the planet, the start state (from rest, a given state, an approach), the stop and the integrator.

/// (id, English template).
pub(super) const MESSAGES: &[(&str, &str)] = &[
    (
        "start.unknown_planet",
        "unknown planet {planet} (allowed: {allowed})",
    ),
    (
        "start.missing_block",
        "missing block [start] (altitude_km, speed_km_s, flight_path_deg, …)",
    ),
    ("start.missing_altitude", "missing: start altitude in km"),
    (
        "start.applies_to_approach",
        "applies to an approach: add from = \"approach\" to [start], or remove it",
    ),
    (
        "start.missing_speed",
        "missing: planet-relative speed in km/s",
    ),
    (
        "start.missing_flight_path",
        "missing: flight-path angle in degrees",
    ),
    (
        "start.launch_not_upwards",
        "{value} from rest: a launch starts upwards, allowed (0, 90] deg",
    ),
    (
        "start.inertial_speed_too_low",
        "the inertial velocity equals the planet's surface velocity: the planet-relative speed is below 1 m/s",
    ),
    (
        "start.rtol_not_for_rk4",
        "does not apply to method = \"rk4\" (a fixed step: set step_s)",
    ),
    (
        "start.approach_speed_given",
        "an approach's speed comes from v_infinity_km_s: remove speed_km_s",
    ),
    (
        "start.missing_v_infinity",
        "missing: the hyperbolic excess speed in km/s",
    ),
    (
        "start.periapsis_and_flight_path",
        "an approach takes its periapsis altitude or its flight-path angle, not both",
    ),
    (
        "start.periapsis_outside",
        "{value} km: the periapsis lies between the planet's centre and the entry interface, allowed ({centre}, {interface}) km",
    ),
    (
        "start.missing_periapsis",
        "missing: an approach takes its vacuum periapsis altitude in km (or flight_path_deg)",
    ),
    (
        "start.asymptote_incomplete",
        "the arrival asymptote takes asymptote_declination_deg, asymptote_right_ascension_deg and b_plane_angle_deg together",
    ),
    (
        "start.asymptote_and_point",
        "the arrival asymptote places the interface point and heading: remove latitude_deg, longitude_deg and heading_deg",
    ),
    (
        "start.asymptote_grazing",
        "an approach along an asymptote arrives: the periapsis must lie below the interface (a flight-path angle below 0)",
    ),
];
