//! The scenario file format as written (edge units: km, km/s, degrees), deserialised by serde.

use serde::Deserialize;

#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
/// The scenario file as written (edge units). See `scenarios/*.toml` for examples.
pub struct ScenarioFile {
    /// Scenario name.
    pub name: Option<String>,
    /// One-line description.
    pub description: Option<String>,
    /// `earth | mars | venus | titan | moon | jupiter`.
    pub planet: Option<String>,
    /// `rotating | non-rotating | flat`.
    pub model: Option<String>,
    /// `none | constant | inverse-square | j2`.
    pub gravity: Option<String>,
    /// The atmosphere; omitted: the planet's default.
    pub atmosphere: Option<AtmosphereFile>,
    /// Initial state (planet-relative).
    pub start: Option<StartFile>,
    /// The vehicle.
    pub vehicle: Option<VehicleFile>,
    /// Stop conditions.
    pub stop: Option<StopFile>,
    /// Integrator settings.
    pub integrator: Option<IntegratorFile>,
    /// `[descent_engine]`: powered descent or retro-rockets.
    pub descent_engine: Option<DescentEngineFile>,
    /// `[[parachutes]]`, deployed in order.
    pub parachutes: Option<Vec<ParachuteFile>>,
    /// `[[stages]]` of a launch vehicle, bottom stage first.
    pub stages: Option<Vec<StageFile>>,
    /// `[guidance]`: a launch vehicle's ascent laws, or an entry vehicle's closed-loop entry
    /// guidance (`kind = "msl"`).
    pub guidance: Option<GuidanceFile>,
    /// `[target]`: where the flight aims; its miss is reported.
    pub target: Option<TargetFile>,
    /// `[dispersions]`: the Monte Carlo of `edla montecarlo`.
    pub dispersions: Option<DispersionsFile>,
}

/// One dispersed input: `{ normal = σ }` or `{ uniform = half-width }`, in the input's unit.
#[derive(Debug, Clone, Copy, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SpreadFile {
    /// Gaussian standard deviation.
    pub normal: Option<f64>,
    /// Uniform half-width.
    pub uniform: Option<f64>,
}

/// `[dispersions]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DispersionsFile {
    /// Number of runs.
    pub runs: Option<u64>,
    /// Seed of the runs' random streams.
    pub seed: Option<u64>,
    /// Start speed (km/s).
    pub speed_km_s: Option<SpreadFile>,
    /// Start flight-path angle (deg).
    pub flight_path_deg: Option<SpreadFile>,
    /// Start heading (deg).
    pub heading_deg: Option<SpreadFile>,
    /// Start latitude (deg).
    pub latitude_deg: Option<SpreadFile>,
    /// Start longitude (deg).
    pub longitude_deg: Option<SpreadFile>,
    /// Mass (kg).
    pub mass_kg: Option<SpreadFile>,
    /// Drag coefficient, relative (C_D × (1 + x)).
    pub drag_coefficient_factor: Option<SpreadFile>,
    /// Lift-to-drag ratio.
    pub lift_to_drag: Option<SpreadFile>,
    /// Bank angle (deg).
    pub bank_deg: Option<SpreadFile>,
    /// Nose radius (m).
    pub nose_radius_m: Option<SpreadFile>,
    /// Density, relative (ρ × (1 + x)).
    pub density_factor: Option<SpreadFile>,
    /// Density, relative per 100 km of altitude (ρ × (1 + x h / 100 km)).
    pub density_factor_per_100km: Option<SpreadFile>,
}

/// One `[[stages]]` entry.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StageFile {
    /// Name (e.g. "S-IC").
    pub name: Option<String>,
    /// Propellant loaded (kg).
    pub propellant_kg: Option<f64>,
    /// Dry mass, dropped at staging (kg).
    pub dry_kg: Option<f64>,
    /// Specific impulse (s), the same at every altitude; or `isp_vacuum_s`.
    pub isp_s: Option<f64>,
    /// Vacuum specific impulse (s), with `nozzle_exit_area_m2` for the thrust at altitude.
    pub isp_vacuum_s: Option<f64>,
    /// Nozzle exit area of all engines (m²): T = T_vac − p_a A_e.
    pub nozzle_exit_area_m2: Option<f64>,
    /// Thrust (kN): with `isp_s` at every altitude, with `isp_vacuum_s` at the surface.
    pub thrust_kn: Option<f64>,
    /// Vacuum thrust (kN).
    pub thrust_vacuum_kn: Option<f64>,
    /// Propellant mass flow (kg/s).
    pub mass_flow_kg_s: Option<f64>,
    /// Burn duration (s): cuts the burn short, or alone sets the mass flow.
    pub burn_time_s: Option<f64>,
    /// Coast from the previous burnout to this ignition (s).
    pub coast_before_s: Option<f64>,
}

/// `[target]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TargetFile {
    /// Latitude (deg).
    pub latitude_deg: Option<f64>,
    /// Longitude (deg).
    pub longitude_deg: Option<f64>,
    /// The miss is measured where the speed falls to this (km/s); omitted: at the stop.
    pub speed_km_s: Option<f64>,
}

/// `[guidance]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GuidanceFile {
    /// A launch vehicle's `gravity-turn | pitch-table`, or an entry vehicle's `msl |
    /// predictor-corrector | aerocapture`.
    pub kind: Option<String>,
    /// Entry: largest bank rate (deg/s).
    pub bank_rate_deg_s: Option<f64>,
    /// Entry: largest bank acceleration (deg/s²).
    pub bank_acceleration_deg_s2: Option<f64>,
    /// Entry: guidance cycle (s).
    pub cycle_s: Option<f64>,
    /// Entry: over-control gain K3 of the range control.
    pub overcontrol_gain: Option<f64>,
    /// Entry: the drag (g) from which range control flies.
    pub range_control_start_g: Option<f64>,
    /// Entry: below this speed (km/s) the heading is aligned with the target (0: never).
    pub heading_alignment_speed_km_s: Option<f64>,
    /// Entry: heading alignment's bank per heading error (deg/deg).
    pub heading_alignment_gain: Option<f64>,
    /// Entry: the crossrange corridor's half-width at the start speed (km).
    pub crossrange_corridor_entry_km: Option<f64>,
    /// Entry: its half-width at the target speed (km).
    pub crossrange_corridor_final_km: Option<f64>,
    /// Entry: above this deceleration (g) fly full lift up.
    pub max_deceleration_g: Option<f64>,
    /// Predictor-corrector: the bank magnitude at the final energy (deg).
    pub final_bank_deg: Option<f64>,
    /// Predictor-corrector: the altitude (km) that, with the target speed, sets the final
    /// energy.
    pub final_altitude_km: Option<f64>,
    /// Numerical laws: the predictor's fixed step (s).
    pub predictor_step_s: Option<f64>,
    /// Numerical laws: the density estimate's filter gain per cycle (0: off).
    pub density_filter_gain: Option<f64>,
    /// Aerocapture: the target apoapsis altitude (km).
    pub target_apoapsis_km: Option<f64>,
    /// Aerocapture: the periapsis altitude (km) the burn at the first apoapsis raises to.
    pub target_periapsis_km: Option<f64>,
    /// Aerocapture: the deadband on the velocity's angle out of the entry plane (deg).
    pub plane_deadband_deg: Option<f64>,
    /// Gravity turn: pitch over when the altitude (km) rises through this value.
    pub pitch_over_altitude_km: Option<f64>,
    /// Gravity turn: pitch over at this time (s).
    pub pitch_over_time_s: Option<f64>,
    /// Gravity turn: pitch over when the speed (m/s) rises through this value.
    pub pitch_over_speed_m_s: Option<f64>,
    /// Flight-path angle (deg) the velocity is turned to at the pitch-over.
    pub pitch_over_flight_path_deg: Option<f64>,
    /// Pitch table: `[[time_s, pitch_deg], …]`, times increasing.
    pub pitch_table: Option<Vec<[f64; 2]>>,
    /// The upper stages' law: `explicit | fixed-attitude`.
    pub upper_stage_law: Option<String>,
    /// The first stage (1 = the bottom one) that flies the upper stages' law.
    pub upper_from_stage: Option<u64>,
    /// Explicit law: target orbit altitude (km).
    pub target_altitude_km: Option<f64>,
    /// Fixed attitude: pitch above the local horizontal (deg).
    pub upper_pitch_deg: Option<f64>,
}

/// One `[[parachutes]]` entry.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ParachuteFile {
    /// Name (e.g. "drogue").
    pub name: Option<String>,
    /// Nominal diameter (m): area π d²/4; or `area_m2`.
    pub diameter_m: Option<f64>,
    /// Reference area (m²).
    pub area_m2: Option<f64>,
    /// Drag coefficient on that area.
    pub drag_coefficient: Option<f64>,
    /// Deploy when the Mach number falls through this value.
    pub deploy_mach: Option<f64>,
    /// Deploy when the dynamic pressure (Pa) falls through this value.
    pub deploy_dynamic_pressure_pa: Option<f64>,
    /// Deploy when the altitude (km) falls through this value.
    pub deploy_altitude_km: Option<f64>,
    /// Deploy at this time since start (s).
    pub deploy_time_s: Option<f64>,
    /// Deploy this long (s) after the previous parachute.
    pub deploy_after_previous_s: Option<f64>,
    /// Filling time from deploy to full drag area (s).
    pub inflation_time_s: Option<f64>,
    /// Mass dropped after deploy (kg), e.g. the heat shield.
    pub jettison_mass_kg: Option<f64>,
    /// Delay of that drop after deploy (s).
    pub jettison_delay_s: Option<f64>,
    /// Cut away at this altitude (km).
    pub release_altitude_km: Option<f64>,
}

/// `[descent_engine]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DescentEngineFile {
    /// Full thrust (kN).
    pub thrust_kn: Option<f64>,
    /// Smallest throttle while burning (0–1).
    pub min_throttle: Option<f64>,
    /// Largest throttle (0–1).
    pub max_throttle: Option<f64>,
    /// Specific impulse (s).
    pub isp_s: Option<f64>,
    /// Propellant carried (kg).
    pub propellant_kg: Option<f64>,
    /// Light when the altitude (km) falls through this value.
    pub ignite_altitude_km: Option<f64>,
    /// Light when the speed (m/s) falls through this value.
    pub ignite_speed_m_s: Option<f64>,
    /// Light when the suicide-burn throttle rises through this value (0–1].
    pub ignite_throttle: Option<f64>,
    /// `gravity-turn | constant-thrust | apollo`.
    pub guidance: Option<String>,
    /// Apollo: gate altitude (km).
    pub gate_altitude_km: Option<f64>,
    /// Apollo: descent rate at the gate (m/s).
    pub gate_speed_m_s: Option<f64>,
    /// Apollo: time from ignition to the gate (s).
    pub gate_time_s: Option<f64>,
    /// Apollo: descent rate at touchdown (m/s).
    pub touchdown_speed_m_s: Option<f64>,
}

/// `[atmosphere]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AtmosphereFile {
    /// `none | exponential | us76 | table`.
    pub kind: Option<String>,
    /// Exponential: ρ0 (kg/m³).
    pub surface_density_kg_m3: Option<f64>,
    /// Exponential: H (km).
    pub scale_height_km: Option<f64>,
    /// Table: a built-in table name (`earth-gram`, `mars-gram`, `venus-gram`, `titan-gram`).
    pub table: Option<String>,
    /// Table: a file path (relative to the scenario file), read by the caller.
    pub file: Option<String>,
}

/// `[start]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StartFile {
    /// Altitude (km).
    pub altitude_km: Option<f64>,
    /// Planet-relative speed (km/s).
    pub speed_km_s: Option<f64>,
    /// Flight-path angle (deg, positive up).
    pub flight_path_deg: Option<f64>,
    /// Heading (deg from North, positive towards East).
    pub heading_deg: Option<f64>,
    /// Latitude (deg).
    pub latitude_deg: Option<f64>,
    /// Longitude (deg).
    pub longitude_deg: Option<f64>,
    /// `planet-relative` (default) or `inertial`: the frame of speed, flight-path angle and
    /// heading.
    pub frame: Option<String>,
    /// `interface` (default: the state is given at the start) or `approach`: the inertial
    /// speed and flight-path angle at the start altitude from the approach hyperbola.
    pub from: Option<String>,
    /// Approach: the hyperbolic excess speed v∞ (km/s).
    pub v_infinity_km_s: Option<f64>,
    /// Approach: the hyperbola's vacuum periapsis altitude (km); or `flight_path_deg`.
    pub periapsis_altitude_km: Option<f64>,
    /// Approach: the declination of the incoming asymptote (deg, the planet's equator): with
    /// its right ascension and the B-plane angle, it places the interface point and heading.
    pub asymptote_declination_deg: Option<f64>,
    /// Approach: the right ascension of the incoming asymptote (deg, from the prime meridian
    /// at t = 0).
    pub asymptote_right_ascension_deg: Option<f64>,
    /// Approach: the angle of the aim point in the B-plane (deg, from T̂ towards R̂).
    pub b_plane_angle_deg: Option<f64>,
}

/// `[vehicle]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct VehicleFile {
    /// Mass (kg).
    pub mass_kg: Option<f64>,
    /// Reference area (m²); or `diameter_m`.
    pub reference_area_m2: Option<f64>,
    /// Reference diameter (m): area π d²/4.
    pub diameter_m: Option<f64>,
    /// Constant drag coefficient; or `ballistic_coefficient_kg_m2` or `drag_mach_table`.
    pub drag_coefficient: Option<f64>,
    /// β = m/(C_D S) (kg/m²).
    pub ballistic_coefficient_kg_m2: Option<f64>,
    /// C_D against Mach: `[[mach, cd], …]`.
    pub drag_mach_table: Option<Vec<[f64; 2]>>,
    /// Lift-to-drag ratio.
    pub lift_to_drag: Option<f64>,
    /// Constant bank angle (deg).
    pub bank_deg: Option<f64>,
    /// Bank schedule against time: `[[time_s, bank_deg], …]`.
    pub bank_schedule_time: Option<Vec<[f64; 2]>>,
    /// Bank schedule against speed: `[[speed_km_s, bank_deg], …]`.
    pub bank_schedule_speed: Option<Vec<[f64; 2]>>,
    /// Nose radius (m).
    pub nose_radius_m: Option<f64>,
    /// Heat-shield emissivity (0, 1] for the radiative-equilibrium wall temperature.
    pub emissivity: Option<f64>,
    /// The body's own drag area C_D S (m²) once a parachute is out (e.g. the probe without its
    /// heat shield); omitted: the entry drag, unchanged.
    pub drag_area_under_canopy_m2: Option<f64>,
    /// A launch vehicle's payload (kg).
    pub payload_kg: Option<f64>,
    /// Payload fairing mass (kg).
    pub fairing_kg: Option<f64>,
    /// The fairing goes when the altitude (km) rises through this value.
    pub fairing_jettison_altitude_km: Option<f64>,
}

/// `[stop]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StopFile {
    /// Stop altitude (km).
    pub altitude_km: Option<f64>,
    /// Stop speed (km/s).
    pub speed_km_s: Option<f64>,
    /// Time limit (s).
    pub time_s: Option<f64>,
    /// Step limit.
    pub max_steps: Option<u64>,
    /// Stop on skip-out (default true).
    pub skip_out: Option<bool>,
    /// Height of the landing site above the reference sphere (km): the ground of a touchdown.
    pub terrain_altitude_km: Option<f64>,
    /// A launch vehicle's end: `orbit` (insertion) or `apogee`.
    pub at: Option<String>,
}

/// `[integrator]`.
#[derive(Debug, Clone, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct IntegratorFile {
    /// `dopri5 | rk4`.
    pub method: Option<String>,
    /// Relative tolerance (dopri5).
    pub rtol: Option<f64>,
    /// Step (s) for rk4; largest step for dopri5.
    pub step_s: Option<f64>,
    /// Integrate the quasi-steady terminal descent under a fully open canopy (default true);
    /// false keeps the full equations to the ground.
    pub terminal_descent: Option<bool>,
}
