//! The result of a simulation: samples, events, stop reason and a summary of peaks; CSV and
//! JSON export (in the edge units: km, km/s, degrees, g, W/cm², J/cm²).

use serde::Serialize;

pub use super::event::{Event, EventKind};

use super::configuration::Configuration;
use super::dynamics::Formulation;
use super::heating::radiative_equilibrium_wall_k;
use super::integrate::Step;
use super::state::LocalVelocity;
use super::units::{j_m2_to_j_cm2, rad_to_deg, w_m2_to_w_cm2};
use super::world::World;
use crate::math::DetMath;

/// Where the vehicle is, alone (what a ground track or a globe's polyline needs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Position {
    /// Latitude (rad).
    pub lat_rad: f64,
    /// Longitude (rad).
    pub lon_rad: f64,
    /// Altitude above the reference sphere (m).
    pub alt_m: f64,
}

impl Position {
    /// The position of a sample.
    pub fn of(s: &Sample) -> Self {
        Self {
            lat_rad: s.lat_rad,
            lon_rad: s.lon_rad,
            alt_m: s.alt_m,
        }
    }
}

/// One output sample (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Time since start (s).
    pub t_s: f64,
    /// Altitude above the reference sphere (m).
    pub alt_m: f64,
    /// Planet-relative speed (m/s).
    pub speed_m_s: f64,
    /// Flight-path angle (rad).
    pub flight_path_rad: f64,
    /// Heading from North (rad).
    pub heading_rad: f64,
    /// Latitude (rad).
    pub lat_rad: f64,
    /// Longitude (rad).
    pub lon_rad: f64,
    /// Surface distance from the start point (m).
    pub downrange_m: f64,
    /// Mach number.
    pub mach: f64,
    /// Air density (kg/m³).
    pub density_kg_m3: f64,
    /// Dynamic pressure ½ρV² (Pa).
    pub dynamic_pressure_pa: f64,
    /// Sensed load: |aerodynamic + thrust acceleration| / g0.
    pub deceleration_g: f64,
    /// Stagnation-point convective heat flux (W/m²), Sutton–Graves.
    pub heat_flux_w_m2: f64,
    /// Integrated stagnation-point convective heat load (J/m²).
    pub heat_load_j_m2: f64,
    /// Stagnation-point convective heat flux of the second correlation (W/m²):
    /// Detra–Kemp–Riddell for air, zero for other gases.
    pub heat_flux_dkr_w_m2: f64,
    /// Stagnation-point radiative heat flux (W/m²), Tauber–Sutton (zero where it has no
    /// relation for the planet's gas).
    pub radiative_heat_flux_w_m2: f64,
    /// Integrated radiative heat load (J/m²).
    pub radiative_heat_load_j_m2: f64,
    /// Radiative-equilibrium wall temperature for the total heat flux (K).
    pub wall_temperature_k: f64,
    /// Mass (kg).
    pub mass_kg: f64,
    /// Thrust of the engine burning (N; 0 when none is).
    pub thrust_n: f64,
    /// Throttle of the descent engine (fraction of full thrust; 0 when it is off).
    pub throttle: f64,
    /// Propellant left in the descent engine (kg; 0 without one).
    pub propellant_kg: f64,
    /// Drag area C_D S of the body and the open parachutes (m²).
    pub drag_area_m2: f64,
    /// Thrust pitch above the local horizontal (rad): γ plus the thrust's angle from the
    /// velocity in the vertical plane; γ itself when nothing burns.
    pub pitch_rad: f64,
    /// Inertial speed (m/s): the planet-relative velocity plus the surface's spin.
    pub inertial_speed_m_s: f64,
    /// Bank angle flown (rad).
    pub bank_rad: f64,
    /// Bank angle commanded by the entry guidance at its last cycle (rad); the bank flown
    /// without one.
    pub bank_command_rad: f64,
    /// Great-circle distance to the `[target]` (m; 0 without one).
    pub range_to_go_m: f64,
    /// The target's distance from the velocity's great circle (m, positive with the target to
    /// the right; 0 without one).
    pub crossrange_m: f64,
    /// The size of each acceleration term of the full equations of motion here (m/s²).
    pub terms: TermMagnitudes,
}

impl Sample {
    /// Convective plus radiative stagnation-point heat flux (W/m²).
    pub fn total_heat_flux_w_m2(&self) -> f64 {
        self.heat_flux_w_m2 + self.radiative_heat_flux_w_m2
    }

    /// Convective plus radiative heat load (J/m²).
    pub fn total_heat_load_j_m2(&self) -> f64 {
        self.heat_load_j_m2 + self.radiative_heat_load_j_m2
    }

    /// Vertical speed V sin γ (m/s, positive up).
    pub fn vertical_speed_m_s(&self) -> f64 {
        self.speed_m_s * self.flight_path_rad.dsin()
    }

    /// Horizontal speed V cos γ (m/s).
    pub fn horizontal_speed_m_s(&self) -> f64 {
        self.speed_m_s * self.flight_path_rad.dcos().abs()
    }

    /// The planet-relative velocity as speed, flight-path angle and heading.
    pub fn relative_velocity(&self) -> LocalVelocity {
        LocalVelocity {
            speed_m_s: self.speed_m_s,
            flight_path_rad: self.flight_path_rad,
            heading_rad: self.heading_rad,
        }
    }
}

/// The magnitude of each acceleration term of the equations of motion at one instant (m/s²),
/// for the order-of-magnitude argument of the lecture notes (1.4.3). The rotation terms use the
/// planet's ω whatever the model, so a student sees what the non-rotating and flat models drop.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct TermMagnitudes {
    /// Lift L/m.
    pub lift_m_s2: f64,
    /// Drag D/m.
    pub drag_m_s2: f64,
    /// Gravity |g|.
    pub gravity_m_s2: f64,
    /// Centrifugal V²/r of the motion over the sphere.
    pub centrifugal_m_s2: f64,
    /// Coriolis |2 ω × V|.
    pub coriolis_m_s2: f64,
    /// Transport (centripetal of the planet's spin) |ω × (ω × r)| = ω² r cos φ.
    pub transport_m_s2: f64,
}

impl TermMagnitudes {
    /// The terms with their CSV names.
    pub fn named(&self) -> [(&'static str, f64); 6] {
        [
            ("lift_m_s2", self.lift_m_s2),
            ("drag_m_s2", self.drag_m_s2),
            ("gravity_m_s2", self.gravity_m_s2),
            ("centrifugal_m_s2", self.centrifugal_m_s2),
            ("coriolis_m_s2", self.coriolis_m_s2),
            ("transport_m_s2", self.transport_m_s2),
        ]
    }
}

/// Why a run ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case", tag = "kind", content = "detail")]
pub enum StopReason {
    /// The stop altitude was reached.
    AltitudeReached,
    /// The vehicle hit the ground (it has no descent system and no stop altitude).
    GroundImpact,
    /// The vehicle landed (it has a descent system, or the stop altitude is 0).
    Touchdown,
    /// A guided descent engine ran out of propellant before touchdown.
    PropellantDepleted,
    /// The stop speed was reached.
    SpeedReached,
    /// The vehicle skipped out of the atmosphere.
    SkipOut,
    /// The time limit was reached.
    TimeLimit,
    /// The step-count limit was reached before any other stop.
    StepLimit,
    /// The integrator failed (message says why).
    IntegrationFailure(String),
    /// The launch vehicle reached orbit: insertion cutoff, or the last burnout with the
    /// perigee above the orbit floor (`[stop] at = "orbit"`).
    OrbitInsertion,
    /// The last stage burnt out below orbit (`[stop] at = "orbit"`).
    OrbitNotReached,
    /// The highest point of the flight (`[stop] at = "apogee"`).
    Apogee,
    /// The specific orbital energy fell to the stop energy (an aerocapture pass that can no
    /// longer leave with an apoapsis above its target).
    EnergyReached,
    /// A guided aerocapture left the atmosphere on a closed orbit.
    Captured,
    /// A guided aerocapture left the atmosphere on an open orbit (a hyperbola): not captured.
    Escaped,
    /// A guided aerocapture lost the energy to leave the atmosphere (its orbit's major axis
    /// fell inside the entry interface): it falls in.
    FellIn,
}

impl StopReason {
    /// Short machine-readable identifier.
    pub fn id(&self) -> &'static str {
        match self {
            Self::AltitudeReached => "altitude-reached",
            Self::GroundImpact => "ground-impact",
            Self::Touchdown => "touchdown",
            Self::PropellantDepleted => "propellant-depleted",
            Self::SpeedReached => "speed-reached",
            Self::SkipOut => "skip-out",
            Self::TimeLimit => "time-limit",
            Self::StepLimit => "step-limit",
            Self::IntegrationFailure(_) => "integration-failure",
            Self::OrbitInsertion => "orbit-insertion",
            Self::OrbitNotReached => "orbit-not-reached",
            Self::Apogee => "apogee",
            Self::EnergyReached => "energy-reached",
            Self::Captured => "captured",
            Self::Escaped => "escaped",
            Self::FellIn => "fell-in",
        }
    }

    /// Every stop reason's [`StopReason::id`], for a reader that meets one as text (a
    /// Monte Carlo chunk read back from a file or another process).
    pub const IDS: [&'static str; 16] = [
        "altitude-reached",
        "ground-impact",
        "touchdown",
        "propellant-depleted",
        "speed-reached",
        "skip-out",
        "time-limit",
        "step-limit",
        "integration-failure",
        "orbit-insertion",
        "orbit-not-reached",
        "apogee",
        "energy-reached",
        "captured",
        "escaped",
        "fell-in",
    ];

    /// The key of its sentence in the string tables (`core.stop.<id>`): the edges put it into
    /// words (`edla::words::StopReasonWords`), with [`StopReason::detail`] as `{detail}`.
    pub fn message_key(&self) -> String {
        format!("core.stop.{}", self.id())
    }

    /// The value of the sentence's `{detail}`: what failed, for an integration failure.
    pub fn detail(&self) -> Option<&str> {
        match self {
            Self::IntegrationFailure(m) => Some(m),
            _ => None,
        }
    }
}

/// A peak of a quantity, located on the continuous output.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// The peak value (SI unit of the quantity).
    pub value: f64,
    /// Time (s).
    pub t_s: f64,
    /// Altitude (m).
    pub alt_m: f64,
    /// Speed (m/s).
    pub speed_m_s: f64,
}

/// Peaks and totals of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// The last sample.
    pub final_sample: Sample,
    /// Peak sensed load (value in g).
    pub peak_deceleration: Peak,
    /// Peak stagnation-point convective heat flux (value in W/m²).
    pub peak_heat_flux: Peak,
    /// Peak stagnation-point radiative heat flux (value in W/m²).
    pub peak_radiative_heat_flux: Peak,
    /// Peak convective + radiative heat flux (value in W/m²).
    pub peak_total_heat_flux: Peak,
    /// Peak Detra–Kemp–Riddell convective heat flux (value in W/m²; zero for other gases
    /// than air).
    pub peak_heat_flux_dkr: Peak,
    /// Peak dynamic pressure (value in Pa).
    pub peak_dynamic_pressure: Peak,
    /// Total stagnation-point convective heat load (J/m²).
    pub heat_load_j_m2: f64,
    /// Convective + radiative heat load (J/m²).
    pub total_heat_load_j_m2: f64,
}

/// One integration step with the formulation it was taken in.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// The formulation of the step's state vectors.
    pub formulation: Formulation,
    /// What was deployed, dropped and lit during the step.
    pub config: Configuration,
    /// The step with its continuous output.
    pub step: Step,
}

/// A simulated trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// Scenario name.
    pub name: String,
    /// The world it was flown in.
    pub world: World,
    /// Samples at the start and at the end of every stored step.
    pub samples: Vec<Sample>,
    /// Events in time order.
    pub events: Vec<Event>,
    /// Why it ended.
    pub stop_reason: StopReason,
    /// Peaks and totals.
    pub summary: Summary,
    /// The stored steps, for continuous output at any time: every step the integrator took, or
    /// fewer, longer ones when a run over [`STORED_STEPS_BUDGET`] steps was thinned.
    ///
    /// [`STORED_STEPS_BUDGET`]: super::record::STORED_STEPS_BUDGET
    pub segments: Vec<Segment>,
    /// Right-hand-side evaluations used.
    pub evaluations: usize,
    /// Integrator steps taken (more than `segments` when the record was thinned).
    pub steps: usize,
}

impl Trajectory {
    /// The first event of a kind.
    pub fn event(&self, kind: EventKind) -> Option<&Event> {
        self.events.iter().find(|e| e.kind == kind)
    }

    /// A digest of the samples (FNV-1a over the bits of every sample's time, state and heat
    /// load, hex): equal digests mean bit-identical trajectories, e.g. native against wasm.
    pub fn digest(&self) -> String {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for s in &self.samples {
            for v in [
                s.t_s,
                s.alt_m,
                s.speed_m_s,
                s.flight_path_rad,
                s.heading_rad,
                s.lat_rad,
                s.lon_rad,
                s.heat_load_j_m2,
                s.mass_kg,
            ] {
                for b in v.to_bits().to_le_bytes() {
                    h ^= u64::from(b);
                    h = h.wrapping_mul(0x0000_0100_0000_01b3);
                }
            }
        }
        format!("{h:016x}-{}", self.samples.len())
    }

    /// The start velocity in the inertial frame (the model's ω: for the non-rotating and flat
    /// models it is the planet-relative one).
    pub fn start_inertial(&self) -> Option<LocalVelocity> {
        self.samples.first().map(|x| self.inertial_velocity(x))
    }

    /// The inertial velocity of a sample (the model's ω).
    pub fn inertial_velocity(&self, x: &Sample) -> LocalVelocity {
        let r = self.world.planet.radius_m + x.alt_m;
        x.relative_velocity()
            .relative_to_inertial(r, x.lat_rad, self.world.omega_rad_s())
    }

    /// The summary as the JSON document of `edla simulate --json` (edge units in key names),
    /// but for its words: `stop_detail`, the stop reason's sentence, is added by the edges
    /// (`edla::words::summary_json`).
    pub fn summary_json(&self) -> serde_json::Value {
        let velocity = |v: &LocalVelocity| {
            serde_json::json!({
                "speed_m_s": v.speed_m_s,
                "flight_path_deg": rad_to_deg(v.flight_path_rad),
                "heading_deg": rad_to_deg(v.heading_rad),
            })
        };
        let peak_w_cm2 = |p: &Peak| {
            serde_json::json!({
                "value_w_cm2": w_m2_to_w_cm2(p.value),
                "time_s": p.t_s,
                "altitude_m": p.alt_m,
                "speed_m_s": p.speed_m_s,
            })
        };
        let s = &self.summary;
        let f = &s.final_sample;
        let mut doc = serde_json::json!({
            "scenario": self.name,
            "stop_reason": self.stop_reason.id(),
            "start_relative": self.samples.first().map(|x| velocity(&x.relative_velocity())),
            "start_inertial": self.start_inertial().as_ref().map(velocity),
            "final": {
                "time_s": f.t_s,
                "altitude_m": f.alt_m,
                "speed_m_s": f.speed_m_s,
                "flight_path_deg": rad_to_deg(f.flight_path_rad),
                "heading_deg": rad_to_deg(f.heading_rad),
                "latitude_deg": rad_to_deg(f.lat_rad),
                "longitude_deg": rad_to_deg(f.lon_rad),
                "downrange_m": f.downrange_m,
                "mass_kg": f.mass_kg,
            },
            "peak_deceleration": {
                "value_g": s.peak_deceleration.value,
                "time_s": s.peak_deceleration.t_s,
                "altitude_m": s.peak_deceleration.alt_m,
                "speed_m_s": s.peak_deceleration.speed_m_s,
            },
            "peak_heat_flux": peak_w_cm2(&s.peak_heat_flux),
            "peak_heat_flux_detra_kemp_riddell": peak_w_cm2(&s.peak_heat_flux_dkr),
            "peak_radiative_heat_flux": peak_w_cm2(&s.peak_radiative_heat_flux),
            "peak_total_heat_flux": peak_w_cm2(&s.peak_total_heat_flux),
            "peak_wall_temperature_k": radiative_equilibrium_wall_k(
                s.peak_total_heat_flux.value,
                self.world.vehicle.emissivity,
            ),
            "emissivity": self.world.vehicle.emissivity,
            "heat_load_j_cm2": j_m2_to_j_cm2(s.heat_load_j_m2),
            "total_heat_load_j_cm2": j_m2_to_j_cm2(s.total_heat_load_j_m2),
            "phases": self.phases(),
            "skip": self.first_skip(),
            "peak_dynamic_pressure": {
                "value_pa": s.peak_dynamic_pressure.value,
                "time_s": s.peak_dynamic_pressure.t_s,
                "altitude_m": s.peak_dynamic_pressure.alt_m,
            },
            "touchdown": self.touchdown_json(),
            "guidance": self.guidance_json(),
            "aerocapture": self.aerocapture_json(),
            "descent": self.descent_json(),
            "events": self.events.iter().map(|e| serde_json::json!({
                "kind": e.kind.id(),
                "name": self.event_item(e),
                "time_s": e.t_s,
                "altitude_m": e.alt_m,
                "speed_m_s": e.speed_m_s,
            })).collect::<Vec<_>>(),
            "samples": self.samples.len(),
            "steps": self.steps,
            "stored_steps": self.segments.len(),
            "digest": self.digest(),
        });
        // A launch vehicle's keys sit at the top level (burnouts, orbit, Δv budget, …).
        if let (serde_json::Value::Object(a), serde_json::Value::Object(d)) =
            (self.ascent_json(), &mut doc)
        {
            d.extend(a);
        }
        doc
    }
}
