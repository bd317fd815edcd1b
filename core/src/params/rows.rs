//! The rows of the parameter table, in the file's order: start, stop, integrator, atmosphere,
//! vehicle, parachutes, descent engine, stages, guidance, and the app's and `[dispersions]`'
//! own parameters.

use super::Conversion::{Degrees, Kilo, Si};
use super::Param;
use super::limits::*;
use crate::units::M_PER_KM;

mod guidance_rows;
pub use guidance_rows::*;

/// `start.altitude_km`.
pub const START_ALTITUDE: Param = Param::new(
    "start.altitude_km",
    "km",
    Kilo,
    (0.0, false, ALTITUDE_KM),
)
.slider(20.0, 1500.0, false, "inputs.altitude_km.help");
/// `start.speed_km_s` (a launch vehicle may start from rest; anything else from 1 m/s).
pub const START_SPEED: Param =
    Param::new("start.speed_km_s", "km/s", Kilo, (0.0, false, SPEED_KM_S))
        .slider(0.5, 16.0, false, "inputs.speed_km_s.help")
        .spread(5.0);
/// `start.v_infinity_km_s`: the hyperbolic excess speed of an approach (`from = "approach"`).
pub const START_V_INFINITY: Param = Param::new(
    "start.v_infinity_km_s",
    "km/s",
    Kilo,
    (0.0, true, SPEED_KM_S),
);
/// `start.periapsis_altitude_km`: the approach hyperbola's vacuum periapsis (below the entry
/// interface; below the surface for a steep entry).
pub const START_PERIAPSIS_ALTITUDE: Param = Param::new(
    "start.periapsis_altitude_km",
    "km",
    Kilo,
    (-1.0e5, false, 1.0e6),
);
/// `start.asymptote_declination_deg`: the declination of an approach's incoming asymptote.
pub const START_ASYMPTOTE_DECLINATION: Param = Param::new(
    "start.asymptote_declination_deg",
    "deg",
    Degrees,
    (-90.0, false, 90.0),
);
/// `start.asymptote_right_ascension_deg`: the right ascension of an approach's incoming
/// asymptote.
pub const START_ASYMPTOTE_RIGHT_ASCENSION: Param = Param::new(
    "start.asymptote_right_ascension_deg",
    "deg",
    Degrees,
    (-360.0, false, 360.0),
);
/// `start.b_plane_angle_deg`: the angle of an approach's aim point in the B-plane.
pub const START_B_PLANE_ANGLE: Param = Param::new(
    "start.b_plane_angle_deg",
    "deg",
    Degrees,
    (-360.0, false, 360.0),
);
/// The slowest start of a vehicle that is not a launch vehicle (km/s): its 1/V terms need a speed.
pub const MIN_ENTRY_SPEED_KM_S: f64 = 0.001;

/// The start speed's range (km/s): a launch vehicle may start from rest, anything else needs a
/// speed for its 1/V terms. The file's validation and a dispersed run both check it.
pub fn start_speed_range(launch_vehicle: bool) -> super::Range {
    super::Range {
        lo: if launch_vehicle {
            START_SPEED.range.lo
        } else {
            MIN_ENTRY_SPEED_KM_S
        },
        ..START_SPEED.range
    }
}
/// `start.flight_path_deg`.
pub const START_FLIGHT_PATH: Param = Param::new(
    "start.flight_path_deg",
    "deg",
    Degrees,
    (-90.0, false, 90.0),
)
.slider(-90.0, 10.0, false, "inputs.flight_path_deg.help")
.spread(30.0);
/// `start.heading_deg`.
pub const START_HEADING: Param =
    Param::new("start.heading_deg", "deg", Degrees, (-360.0, false, 360.0)).spread(30.0);
/// `start.latitude_deg`.
pub const START_LATITUDE: Param =
    Param::new("start.latitude_deg", "deg", Degrees, (-90.0, false, 90.0)).spread(30.0);
/// `start.longitude_deg`.
pub const START_LONGITUDE: Param = Param::new(
    "start.longitude_deg",
    "deg",
    Degrees,
    (-360.0, false, 360.0),
)
.spread(180.0);

/// `stop.terrain_altitude_km` (and below the start altitude).
pub const STOP_TERRAIN_ALTITUDE: Param =
    Param::new("stop.terrain_altitude_km", "km", Kilo, (0.0, false, 10.0));
/// `stop.altitude_km` (the start altitude is the upper bound).
pub const STOP_ALTITUDE: Param =
    Param::new("stop.altitude_km", "km", Kilo, (0.0, false, ALTITUDE_KM));
/// `stop.speed_km_s` (the start speed is the upper bound).
pub const STOP_SPEED: Param = Param::new("stop.speed_km_s", "km/s", Kilo, (0.0, true, SPEED_KM_S));
/// `stop.time_s`.
pub const STOP_TIME: Param = Param::new("stop.time_s", "s", Si, (0.0, true, TIME_S));

/// `integrator.step_s`: DOPRI5's largest step (RK4's fixed step is at most 1e4 s).
pub const INTEGRATOR_STEP: Param = Param::new("integrator.step_s", "s", Si, (0.0, true, 1.0e5));
/// RK4's largest fixed step (s).
pub const RK4_MAX_STEP_S: f64 = 1.0e4;
/// `integrator.rtol`: below 1e-14 the error estimate is rounding noise in f64; above 1e-2 the
/// peaks are off by percent.
pub const INTEGRATOR_RTOL: Param = Param::new("integrator.rtol", "", Si, (1e-14, false, 1e-2));

/// `atmosphere.surface_density_kg_m3`.
pub const ATMOSPHERE_SURFACE_DENSITY: Param = Param::new(
    "atmosphere.surface_density_kg_m3",
    "kg/m3",
    Si,
    (0.0, true, 1.0e4),
);
/// `atmosphere.scale_height_km`.
pub const ATMOSPHERE_SCALE_HEIGHT: Param =
    Param::new("atmosphere.scale_height_km", "km", Kilo, (0.0, true, 1.0e3));

/// `vehicle.mass_kg`.
pub const VEHICLE_MASS: Param =
    Param::new("vehicle.mass_kg", "kg", Si, (MIN_MASS_KG, false, MASS_KG)).spread(MASS_KG);
/// `vehicle.reference_area_m2`.
pub const VEHICLE_REFERENCE_AREA: Param = Param::new(
    "vehicle.reference_area_m2",
    "m2",
    Si,
    (MIN_AREA_M2, false, AREA_M2),
);
/// `vehicle.diameter_m`.
pub const VEHICLE_DIAMETER: Param = Param::new(
    "vehicle.diameter_m",
    "m",
    Si,
    (MIN_DIAMETER_M, false, 100.0),
);
/// `vehicle.ballistic_coefficient_kg_m2`.
pub const VEHICLE_BALLISTIC_COEFFICIENT: Param = Param::new(
    "vehicle.ballistic_coefficient_kg_m2",
    "kg/m2",
    Si,
    (MIN_BALLISTIC_KG_M2, false, 1.0e6),
)
.slider(
    1.0,
    20000.0,
    true,
    "inputs.ballistic_coefficient_kg_m2.help",
);
/// `vehicle.drag_coefficient`.
pub const VEHICLE_DRAG_COEFFICIENT: Param =
    Param::new("vehicle.drag_coefficient", "", Si, (0.0, true, 10.0));
/// `vehicle.lift_to_drag` (negative: the lift down at zero bank). A glide needs it positive.
pub const VEHICLE_LIFT_TO_DRAG: Param =
    Param::new("vehicle.lift_to_drag", "", Si, (-5.0, false, 5.0))
        .slider(0.0, 3.0, false, "inputs.lift_to_drag.help")
        .spread(3.0);
/// `vehicle.bank_deg` (and each bank in a schedule).
pub const VEHICLE_BANK: Param =
    Param::new("vehicle.bank_deg", "deg", Degrees, (-180.0, false, 180.0))
        .slider(-180.0, 180.0, false, "inputs.bank_deg.help")
        .spread(180.0);
/// `vehicle.nose_radius_m`.
pub const VEHICLE_NOSE_RADIUS: Param =
    Param::new("vehicle.nose_radius_m", "m", Si, (1e-3, false, 100.0))
        .slider(0.01, 10.0, true, "inputs.nose_radius_m.help")
        .spread(10.0);
/// `vehicle.emissivity`.
pub const VEHICLE_EMISSIVITY: Param = Param::new("vehicle.emissivity", "", Si, (0.01, false, 1.0));
/// `vehicle.drag_area_under_canopy_m2`.
pub const VEHICLE_DRAG_AREA_UNDER_CANOPY: Param = Param::new(
    "vehicle.drag_area_under_canopy_m2",
    "m²",
    Si,
    (0.0, false, AREA_M2),
);
/// `vehicle.payload_kg` (a launch vehicle's).
pub const VEHICLE_PAYLOAD: Param = Param::new(
    "vehicle.payload_kg",
    "kg",
    Si,
    (0.0, false, MASS_KG),
)
.slider(1.0, 200000.0, true, "inputs.payload_kg.help");
/// `vehicle.fairing_kg`.
pub const VEHICLE_FAIRING: Param = Param::new("vehicle.fairing_kg", "kg", Si, (0.0, true, MASS_KG));
/// `vehicle.fairing_jettison_altitude_km`.
pub const VEHICLE_FAIRING_JETTISON_ALTITUDE: Param = Param::new(
    "vehicle.fairing_jettison_altitude_km",
    "km",
    Kilo,
    (0.0, true, 1.0e4),
);

/// `parachutes[].diameter_m` (the app's slider moves the last, the main).
pub const PARACHUTE_DIAMETER: Param = Param::new(
    "parachutes[].diameter_m",
    "m",
    Si,
    (0.0, true, 200.0),
)
.slider(0.5, 80.0, true, "inputs.last_parachute_diameter_m.help");
/// `parachutes[].area_m2`.
pub const PARACHUTE_AREA: Param =
    Param::new("parachutes[].area_m2", "m²", Si, (0.0, true, AREA_M2 * 3.0));
/// `parachutes[].drag_coefficient`.
pub const PARACHUTE_DRAG_COEFFICIENT: Param =
    Param::new("parachutes[].drag_coefficient", "", Si, (0.0, true, 3.0));
/// `parachutes[].deploy_mach`.
pub const PARACHUTE_DEPLOY_MACH: Param =
    Param::new("parachutes[].deploy_mach", "", Si, (0.0, true, 50.0));
/// `parachutes[].deploy_dynamic_pressure_pa`.
pub const PARACHUTE_DEPLOY_DYNAMIC_PRESSURE: Param = Param::new(
    "parachutes[].deploy_dynamic_pressure_pa",
    "Pa",
    Si,
    (0.0, true, 1.0e7),
);
/// `parachutes[].deploy_altitude_km` (above the terrain, up to the start altitude).
pub const PARACHUTE_DEPLOY_ALTITUDE: Param = Param::new(
    "parachutes[].deploy_altitude_km",
    "km",
    Kilo,
    (0.0, true, ALTITUDE_KM),
);
/// `parachutes[].deploy_time_s`.
pub const PARACHUTE_DEPLOY_TIME: Param =
    Param::new("parachutes[].deploy_time_s", "s", Si, (0.0, false, TIME_S));
/// `parachutes[].deploy_after_previous_s`.
pub const PARACHUTE_DEPLOY_AFTER_PREVIOUS: Param = Param::new(
    "parachutes[].deploy_after_previous_s",
    "s",
    Si,
    (0.0, false, TIME_S),
);
/// `parachutes[].jettison_mass_kg` (the vehicle's mass is the upper bound).
pub const PARACHUTE_JETTISON_MASS: Param = Param::new(
    "parachutes[].jettison_mass_kg",
    "kg",
    Si,
    (0.0, false, MASS_KG),
);
/// `parachutes[].inflation_time_s`.
pub const PARACHUTE_INFLATION_TIME: Param = Param::new(
    "parachutes[].inflation_time_s",
    "s",
    Si,
    (0.0, false, 600.0),
);
/// `parachutes[].jettison_delay_s`.
pub const PARACHUTE_JETTISON_DELAY: Param = Param::new(
    "parachutes[].jettison_delay_s",
    "s",
    Si,
    (0.0, false, TIME_S),
);
/// `parachutes[].release_altitude_km` (above the terrain, up to the start altitude).
pub const PARACHUTE_RELEASE_ALTITUDE: Param = Param::new(
    "parachutes[].release_altitude_km",
    "km",
    Kilo,
    (0.0, true, ALTITUDE_KM),
);

/// `descent_engine.thrust_kn`.
pub const ENGINE_THRUST: Param = Param::new(
    "descent_engine.thrust_kn",
    "kN",
    Kilo,
    (0.0, true, 1.0e5),
)
.slider(0.1, 500.0, true, "inputs.engine_thrust_kn.help");
/// `descent_engine.isp_s`.
pub const ENGINE_ISP: Param = Param::new("descent_engine.isp_s", "s", Si, (0.0, true, 1.0e4));
/// `descent_engine.min_throttle`.
pub const ENGINE_MIN_THROTTLE: Param =
    Param::new("descent_engine.min_throttle", "", Si, (0.0, false, 1.0));
/// `descent_engine.max_throttle`.
pub const ENGINE_MAX_THROTTLE: Param =
    Param::new("descent_engine.max_throttle", "", Si, (0.0, true, 1.0));
/// `descent_engine.ignite_altitude_km` (above the terrain, up to the start altitude).
pub const ENGINE_IGNITE_ALTITUDE: Param = Param::new(
    "descent_engine.ignite_altitude_km",
    "km",
    Kilo,
    (0.0, true, ALTITUDE_KM),
);
/// `descent_engine.ignite_speed_m_s`.
pub const ENGINE_IGNITE_SPEED: Param = Param::new(
    "descent_engine.ignite_speed_m_s",
    "m/s",
    Si,
    (0.0, true, M_PER_KM * SPEED_KM_S),
);
/// `descent_engine.ignite_throttle` (max_throttle is the upper bound).
pub const ENGINE_IGNITE_THROTTLE: Param =
    Param::new("descent_engine.ignite_throttle", "", Si, (0.0, true, 1.0));
/// `descent_engine.touchdown_speed_m_s`.
pub const ENGINE_TOUCHDOWN_SPEED: Param = Param::new(
    "descent_engine.touchdown_speed_m_s",
    "m/s",
    Si,
    (0.0, true, 3.0),
);
/// `descent_engine.gate_altitude_km` (above the terrain, below the ignition altitude).
pub const ENGINE_GATE_ALTITUDE: Param = Param::new(
    "descent_engine.gate_altitude_km",
    "km",
    Kilo,
    (0.0, true, ALTITUDE_KM),
);
/// `descent_engine.gate_speed_m_s` (the touchdown speed is the lower bound).
pub const ENGINE_GATE_SPEED: Param = Param::new(
    "descent_engine.gate_speed_m_s",
    "m/s",
    Si,
    (0.0, false, 200.0),
);
/// `descent_engine.gate_time_s`.
pub const ENGINE_GATE_TIME: Param =
    Param::new("descent_engine.gate_time_s", "s", Si, (10.0, false, TIME_S));

/// `stages[].propellant_kg`.
pub const STAGE_PROPELLANT: Param =
    Param::new("stages[].propellant_kg", "kg", Si, (0.0, true, MASS_KG));
/// `stages[].dry_kg`.
pub const STAGE_DRY: Param = Param::new("stages[].dry_kg", "kg", Si, (0.0, true, MASS_KG));
/// `stages[].isp_s`.
pub const STAGE_ISP: Param = Param::new("stages[].isp_s", "s", Si, (0.0, true, ISP_S));
/// `stages[].isp_vacuum_s`.
pub const STAGE_ISP_VACUUM: Param =
    Param::new("stages[].isp_vacuum_s", "s", Si, (0.0, true, ISP_S));
/// `stages[].nozzle_exit_area_m2`.
pub const STAGE_NOZZLE_EXIT_AREA: Param = Param::new(
    "stages[].nozzle_exit_area_m2",
    "m²",
    Si,
    (0.0, false, AREA_M2),
);
/// `stages[].burn_time_s`.
pub const STAGE_BURN_TIME: Param = Param::new("stages[].burn_time_s", "s", Si, (0.0, true, TIME_S));
/// `stages[].thrust_kn` (at the pad).
pub const STAGE_THRUST: Param = Param::new("stages[].thrust_kn", "kN", Kilo, (0.0, true, 1.0e6));
/// `stages[].thrust_vacuum_kn`.
pub const STAGE_THRUST_VACUUM: Param =
    Param::new("stages[].thrust_vacuum_kn", "kN", Kilo, (0.0, true, 1.0e6));
/// `stages[].mass_flow_kg_s`.
pub const STAGE_MASS_FLOW: Param =
    Param::new("stages[].mass_flow_kg_s", "kg/s", Si, (0.0, true, 1.0e6));
/// `stages[].coast_before_s`.
pub const STAGE_COAST_BEFORE: Param =
    Param::new("stages[].coast_before_s", "s", Si, (0.0, false, TIME_S));

/// `guidance.pitch_over_flight_path_deg`.
pub const GUIDANCE_PITCH_OVER_FLIGHT_PATH: Param = Param::new(
    "guidance.pitch_over_flight_path_deg",
    "deg",
    Degrees,
    (0.0, true, 90.0),
);
/// `guidance.pitch_over_altitude_km`.
pub const GUIDANCE_PITCH_OVER_ALTITUDE: Param = Param::new(
    "guidance.pitch_over_altitude_km",
    "km",
    Kilo,
    (0.0, true, 1.0e3),
);
/// `guidance.pitch_over_time_s`.
pub const GUIDANCE_PITCH_OVER_TIME: Param =
    Param::new("guidance.pitch_over_time_s", "s", Si, (0.0, true, 1.0e4));
/// `guidance.pitch_over_speed_m_s`.
pub const GUIDANCE_PITCH_OVER_SPEED: Param = Param::new(
    "guidance.pitch_over_speed_m_s",
    "m/s",
    Si,
    (0.0, true, 1.0e4),
);
/// `guidance.pitch_table[]`: time (s) of a row.
pub const GUIDANCE_PITCH_TABLE_TIME: Param =
    Param::new("guidance.pitch_table[]", "s", Si, (0.0, false, TIME_S));
/// `guidance.pitch_table[]`: pitch (deg) of a row.
pub const GUIDANCE_PITCH_TABLE_PITCH: Param = Param::new(
    "guidance.pitch_table[]",
    "deg",
    Degrees,
    (-90.0, false, 90.0),
);
/// `guidance.target_altitude_km`.
pub const GUIDANCE_TARGET_ALTITUDE: Param = Param::new(
    "guidance.target_altitude_km",
    "km",
    Kilo,
    (0.0, true, 1.0e5),
);
/// `guidance.upper_pitch_deg`.
pub const GUIDANCE_UPPER_PITCH: Param = Param::new(
    "guidance.upper_pitch_deg",
    "deg",
    Degrees,
    (-90.0, false, 90.0),
);

/// The app's pitch-over kick: 90° less `guidance.pitch_over_flight_path_deg` (a slider of the
/// app, not a key of the file).
pub const APP_PITCH_OVER_KICK: Param = Param::new(
    "pitch_over_kick_deg",
    "deg",
    Degrees,
    (0.0, true, 90.0),
)
.slider(0.01, 10.0, true, "inputs.pitch_over_kick_deg.help");
/// The app's lift-off thrust-to-weight ratio of the first stage (sets `stages[0].thrust_kn`).
pub const APP_LIFTOFF_THRUST_TO_WEIGHT: Param = Param::new(
    "liftoff_thrust_to_weight",
    "",
    Si,
    (0.0, true, 1.0e6),
)
.slider(1.02, 5.0, false, "inputs.liftoff_thrust_to_weight.help");

/// `[dispersions]`' C_D as a factor C_D × (1 + x) (it has no file key of its own).
pub const DISPERSED_DRAG_COEFFICIENT_FACTOR: Param =
    Param::new("drag_coefficient_factor", "", Si, (-1.0, true, 1.0e6)).spread(1.0);
/// `[dispersions]`' density as a factor ρ × (1 + x) at every altitude.
pub const DISPERSED_DENSITY_FACTOR: Param =
    Param::new("density_factor", "", Si, (-1.0, true, 1.0e6)).spread(1.0);
/// `[dispersions]`' density factor growing with altitude, ρ × (1 + x h / 100 km).
pub const DISPERSED_DENSITY_GRADIENT: Param =
    Param::new("density_factor_per_100km", "", Si, (-1.0e6, false, 1.0e6)).spread(1.0);

/// Every row, in the file's order.
pub const PARAMS: [&Param; 102] = [
    &START_ALTITUDE,
    &START_SPEED,
    &START_FLIGHT_PATH,
    &START_V_INFINITY,
    &START_PERIAPSIS_ALTITUDE,
    &START_ASYMPTOTE_DECLINATION,
    &START_ASYMPTOTE_RIGHT_ASCENSION,
    &START_B_PLANE_ANGLE,
    &START_HEADING,
    &START_LATITUDE,
    &START_LONGITUDE,
    &STOP_TERRAIN_ALTITUDE,
    &STOP_ALTITUDE,
    &STOP_SPEED,
    &STOP_TIME,
    &INTEGRATOR_STEP,
    &INTEGRATOR_RTOL,
    &ATMOSPHERE_SURFACE_DENSITY,
    &ATMOSPHERE_SCALE_HEIGHT,
    &VEHICLE_MASS,
    &VEHICLE_REFERENCE_AREA,
    &VEHICLE_DIAMETER,
    &VEHICLE_BALLISTIC_COEFFICIENT,
    &VEHICLE_DRAG_COEFFICIENT,
    &VEHICLE_LIFT_TO_DRAG,
    &VEHICLE_BANK,
    &VEHICLE_NOSE_RADIUS,
    &VEHICLE_EMISSIVITY,
    &VEHICLE_DRAG_AREA_UNDER_CANOPY,
    &VEHICLE_PAYLOAD,
    &VEHICLE_FAIRING,
    &VEHICLE_FAIRING_JETTISON_ALTITUDE,
    &PARACHUTE_DIAMETER,
    &PARACHUTE_AREA,
    &PARACHUTE_DRAG_COEFFICIENT,
    &PARACHUTE_DEPLOY_MACH,
    &PARACHUTE_DEPLOY_DYNAMIC_PRESSURE,
    &PARACHUTE_DEPLOY_ALTITUDE,
    &PARACHUTE_DEPLOY_TIME,
    &PARACHUTE_DEPLOY_AFTER_PREVIOUS,
    &PARACHUTE_JETTISON_MASS,
    &PARACHUTE_INFLATION_TIME,
    &PARACHUTE_JETTISON_DELAY,
    &PARACHUTE_RELEASE_ALTITUDE,
    &ENGINE_THRUST,
    &ENGINE_ISP,
    &ENGINE_MIN_THROTTLE,
    &ENGINE_MAX_THROTTLE,
    &ENGINE_IGNITE_ALTITUDE,
    &ENGINE_IGNITE_SPEED,
    &ENGINE_IGNITE_THROTTLE,
    &ENGINE_TOUCHDOWN_SPEED,
    &ENGINE_GATE_ALTITUDE,
    &ENGINE_GATE_SPEED,
    &ENGINE_GATE_TIME,
    &STAGE_PROPELLANT,
    &STAGE_DRY,
    &STAGE_ISP,
    &STAGE_ISP_VACUUM,
    &STAGE_NOZZLE_EXIT_AREA,
    &STAGE_BURN_TIME,
    &STAGE_THRUST,
    &STAGE_THRUST_VACUUM,
    &STAGE_MASS_FLOW,
    &STAGE_COAST_BEFORE,
    &GUIDANCE_PITCH_OVER_FLIGHT_PATH,
    &GUIDANCE_PITCH_OVER_ALTITUDE,
    &GUIDANCE_PITCH_OVER_TIME,
    &GUIDANCE_PITCH_OVER_SPEED,
    &GUIDANCE_PITCH_TABLE_TIME,
    &GUIDANCE_PITCH_TABLE_PITCH,
    &GUIDANCE_TARGET_ALTITUDE,
    &GUIDANCE_UPPER_PITCH,
    &APP_PITCH_OVER_KICK,
    &APP_LIFTOFF_THRUST_TO_WEIGHT,
    &TARGET_LATITUDE,
    &TARGET_LONGITUDE,
    &TARGET_SPEED,
    &GUIDANCE_BANK_RATE,
    &GUIDANCE_BANK_ACCELERATION,
    &GUIDANCE_CYCLE,
    &GUIDANCE_OVERCONTROL_GAIN,
    &GUIDANCE_RANGE_CONTROL_START,
    &GUIDANCE_HEADING_ALIGNMENT_SPEED,
    &GUIDANCE_HEADING_ALIGNMENT_GAIN,
    &GUIDANCE_CORRIDOR_ENTRY,
    &GUIDANCE_CORRIDOR_FINAL,
    &GUIDANCE_MAX_DECELERATION,
    &GUIDANCE_FINAL_BANK,
    &GUIDANCE_FINAL_ALTITUDE,
    &GUIDANCE_PREDICTOR_STEP,
    &GUIDANCE_DENSITY_FILTER_GAIN,
    &GUIDANCE_TARGET_APOAPSIS,
    &GUIDANCE_TARGET_PERIAPSIS,
    &GUIDANCE_PLANE_DEADBAND,
    &DISPERSED_DRAG_COEFFICIENT_FACTOR,
    &DISPERSED_DENSITY_FACTOR,
    &DISPERSED_DENSITY_GRADIENT,
    &VEHICLE_BANK_SCHEDULE_SPEED,
    &VEHICLE_BANK_SCHEDULE_TIME,
    &VEHICLE_DRAG_MACH_TABLE_MACH,
    &VEHICLE_DRAG_MACH_TABLE_DRAG_COEFFICIENT,
];

/// `vehicle.bank_schedule_speed[]`: the speed (km/s) of a row of the bank-against-speed
/// schedule (its bank is [`VEHICLE_BANK`]'s range).
pub const VEHICLE_BANK_SCHEDULE_SPEED: Param = Param::new(
    "vehicle.bank_schedule_speed[]",
    "km/s",
    Kilo,
    (0.0, false, SPEED_KM_S),
);
/// `vehicle.bank_schedule_time[]`: the time (s) of a row of the bank-against-time schedule.
pub const VEHICLE_BANK_SCHEDULE_TIME: Param = Param::new(
    "vehicle.bank_schedule_time[]",
    "s",
    Si,
    (0.0, false, TIME_S),
);
/// `vehicle.drag_mach_table[]`: the Mach number of a row.
pub const VEHICLE_DRAG_MACH_TABLE_MACH: Param =
    Param::new("vehicle.drag_mach_table[]", "", Si, (0.0, false, 100.0));
/// `vehicle.drag_mach_table[]`: the drag coefficient of a row.
pub const VEHICLE_DRAG_MACH_TABLE_DRAG_COEFFICIENT: Param =
    Param::new("vehicle.drag_mach_table[]", "", Si, (1e-6, false, 10.0));
