//! The result of a simulation: samples, events, stop reason and a summary of peaks; CSV and
//! JSON export (in the edge units: km, km/s, degrees, g, W/cm², J/cm²).

use std::fmt::Write as _;

use serde::Serialize;

use super::dynamics::Formulation;
use super::integrate::Step;
use super::units::{j_m2_to_j_cm2, rad_to_deg, w_m2_to_w_cm2};
use super::world::World;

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
    /// Stagnation-point convective heat flux (W/m²).
    pub heat_flux_w_m2: f64,
    /// Integrated stagnation-point heat load (J/m²).
    pub heat_load_j_m2: f64,
    /// Mass (kg).
    pub mass_kg: f64,
}

/// What happened at an event.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum EventKind {
    /// The stop altitude was crossed downwards.
    AltitudeReached,
    /// The surface was reached.
    GroundImpact,
    /// The speed fell below the stop speed.
    SpeedReached,
    /// The vehicle climbed out through the entry interface.
    SkipOut,
    /// Flight-path angle crossed zero downwards (apoapsis / top of a skip).
    Apoapsis,
    /// Flight-path angle crossed zero upwards (periapsis / bottom of a skip).
    Periapsis,
    /// The integration switched to the Cartesian form (near-vertical flight or near a pole,
    /// where the spherical equations are singular).
    SwitchedToCartesian,
}

/// An event located on the continuous output.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Event {
    /// What happened.
    pub kind: EventKind,
    /// Time (s).
    pub t_s: f64,
    /// Altitude (m).
    pub alt_m: f64,
    /// Speed (m/s).
    pub speed_m_s: f64,
}

/// Why a run ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case", tag = "kind", content = "detail")]
pub enum StopReason {
    /// The stop altitude was reached.
    AltitudeReached,
    /// The vehicle hit the ground.
    GroundImpact,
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
}

impl StopReason {
    /// Short machine-readable identifier.
    pub fn id(&self) -> &'static str {
        match self {
            Self::AltitudeReached => "altitude-reached",
            Self::GroundImpact => "ground-impact",
            Self::SpeedReached => "speed-reached",
            Self::SkipOut => "skip-out",
            Self::TimeLimit => "time-limit",
            Self::StepLimit => "step-limit",
            Self::IntegrationFailure(_) => "integration-failure",
        }
    }

    /// A sentence for people.
    pub fn describe(&self) -> String {
        match self {
            Self::AltitudeReached => "reached the stop altitude".into(),
            Self::GroundImpact => "hit the ground".into(),
            Self::SpeedReached => "slowed to the stop speed".into(),
            Self::SkipOut => {
                "skipped out of the atmosphere (climbed through the entry interface)".into()
            }
            Self::TimeLimit => "reached the time limit".into(),
            Self::StepLimit => "reached the step limit before finishing".into(),
            Self::IntegrationFailure(m) => format!("integration failed: {m}"),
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
    /// Peak stagnation-point heat flux (value in W/m²).
    pub peak_heat_flux: Peak,
    /// Peak dynamic pressure (value in Pa).
    pub peak_dynamic_pressure: Peak,
    /// Total stagnation-point heat load (J/m²).
    pub heat_load_j_m2: f64,
}

/// One integration step with the formulation it was taken in.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// The formulation of the step's state vectors.
    pub formulation: Formulation,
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
    /// Samples at the start and at the end of every step.
    pub samples: Vec<Sample>,
    /// Events in time order.
    pub events: Vec<Event>,
    /// Why it ended.
    pub stop_reason: StopReason,
    /// Peaks and totals.
    pub summary: Summary,
    /// The steps, for continuous output at any time.
    pub segments: Vec<Segment>,
    /// Right-hand-side evaluations used.
    pub evaluations: usize,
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

    /// Writes the samples as CSV, one row per sample, units in the column names.
    pub fn to_csv(&self) -> String {
        let mut out = String::from(
            "time_s,altitude_km,speed_km_s,flight_path_deg,heading_deg,latitude_deg,longitude_deg,\
             downrange_km,mach,density_kg_m3,dynamic_pressure_pa,deceleration_g,heat_flux_w_cm2,\
             heat_load_j_cm2,mass_kg\n",
        );
        for s in &self.samples {
            let _ = writeln!(
                out,
                "{},{},{},{},{},{},{},{},{},{:e},{},{},{},{},{}",
                s.t_s,
                s.alt_m / 1000.0,
                s.speed_m_s / 1000.0,
                rad_to_deg(s.flight_path_rad),
                rad_to_deg(s.heading_rad),
                rad_to_deg(s.lat_rad),
                rad_to_deg(s.lon_rad),
                s.downrange_m / 1000.0,
                s.mach,
                s.density_kg_m3,
                s.dynamic_pressure_pa,
                s.deceleration_g,
                w_m2_to_w_cm2(s.heat_flux_w_m2),
                j_m2_to_j_cm2(s.heat_load_j_m2),
                s.mass_kg
            );
        }
        out
    }

    /// The summary as the JSON document of `edla simulate --json` (edge units in key names).
    pub fn summary_json(&self) -> serde_json::Value {
        let s = &self.summary;
        let f = &s.final_sample;
        serde_json::json!({
            "scenario": self.name,
            "stop_reason": self.stop_reason.id(),
            "stop_detail": self.stop_reason.describe(),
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
            "peak_heat_flux": {
                "value_w_cm2": w_m2_to_w_cm2(s.peak_heat_flux.value),
                "time_s": s.peak_heat_flux.t_s,
                "altitude_m": s.peak_heat_flux.alt_m,
                "speed_m_s": s.peak_heat_flux.speed_m_s,
            },
            "heat_load_j_cm2": j_m2_to_j_cm2(s.heat_load_j_m2),
            "peak_dynamic_pressure": {
                "value_pa": s.peak_dynamic_pressure.value,
                "time_s": s.peak_dynamic_pressure.t_s,
                "altitude_m": s.peak_dynamic_pressure.alt_m,
            },
            "events": self.events.iter().map(|e| serde_json::json!({
                "kind": e.kind,
                "time_s": e.t_s,
                "altitude_m": e.alt_m,
                "speed_m_s": e.speed_m_s,
            })).collect::<Vec<_>>(),
            "samples": self.samples.len(),
            "digest": self.digest(),
        })
    }
}
