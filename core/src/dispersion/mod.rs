//! Monte Carlo dispersions: the spread of each uncertain input, the draw of one run's inputs
//! from the seed and the run's index, the outcomes of a run, their statistics and the landing
//! footprint.
//!
//! Every run draws from its own random stream (ChaCha8, seeded from the scenario's seed and the
//! run index through SplitMix64), so a run's inputs depend on nothing but (seed, index): the
//! statistics are the same whatever the number of threads and whatever order the runs finish in.
//! The core stays single-threaded (it also runs in the browser); the runners that spread the runs
//! over threads or frames are outside it.

mod outcome;
mod statistics;

pub use outcome::{OUTCOMES, Outcome, RunResult};
pub use statistics::{Footprint, Statistics, footprint, statistics, tangent_plane_km};

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::math::DetMath;

use super::scenario::Scenario;
use super::vehicle::{Bank, Drag};

/// At most this many runs in one Monte Carlo.
pub const MAX_RUNS: usize = 1_000_000;

/// A distribution of an input's deviation from its nominal value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spread {
    /// Gaussian with standard deviation σ (the parameter's unit).
    Normal(f64),
    /// Uniform on [−w, w], w the half-width (the parameter's unit).
    Uniform(f64),
}

/// The inputs that can be dispersed, with the unit of their spread.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Parameter {
    /// Start speed (km/s).
    Speed,
    /// Start flight-path angle (deg).
    FlightPath,
    /// Start heading (deg).
    Heading,
    /// Start latitude (deg).
    Latitude,
    /// Start longitude (deg).
    Longitude,
    /// Mass (kg).
    Mass,
    /// Drag coefficient, as a relative factor (C_D × (1 + x)).
    DragCoefficient,
    /// Lift-to-drag ratio (absolute).
    LiftToDrag,
    /// Bank angle (deg, added to the constant or to every point of the schedule).
    Bank,
    /// Nose radius (m).
    NoseRadius,
    /// Atmospheric density, as a relative factor ρ × (1 + x) at every altitude.
    DensityFactor,
    /// A density factor that grows with altitude: ρ × (1 + x h / 100 km).
    DensityGradient,
}

/// Runs of a Monte Carlo that says no number: of `[dispersions]` without `runs`, of the default
/// spread, of the command line and the app.
pub const DEFAULT_RUNS: usize = 1000;

impl Parameter {
    /// Its row of the parameter table: the file key it perturbs (or, for the factors, its own
    /// row), its range and its spread limit.
    pub fn param(self) -> &'static crate::params::Param {
        use crate::params as P;
        match self {
            Self::Speed => &P::START_SPEED,
            Self::FlightPath => &P::START_FLIGHT_PATH,
            Self::Heading => &P::START_HEADING,
            Self::Latitude => &P::START_LATITUDE,
            Self::Longitude => &P::START_LONGITUDE,
            Self::Mass => &P::VEHICLE_MASS,
            Self::DragCoefficient => &P::DISPERSED_DRAG_COEFFICIENT_FACTOR,
            Self::LiftToDrag => &P::VEHICLE_LIFT_TO_DRAG,
            Self::Bank => &P::VEHICLE_BANK,
            Self::NoseRadius => &P::VEHICLE_NOSE_RADIUS,
            Self::DensityFactor => &P::DISPERSED_DENSITY_FACTOR,
            Self::DensityGradient => &P::DISPERSED_DENSITY_GRADIENT,
        }
    }

    /// All parameters, in the file's and the table's order.
    pub const ALL: [Parameter; 12] = [
        Self::Speed,
        Self::FlightPath,
        Self::Heading,
        Self::Latitude,
        Self::Longitude,
        Self::Mass,
        Self::DragCoefficient,
        Self::LiftToDrag,
        Self::Bank,
        Self::NoseRadius,
        Self::DensityFactor,
        Self::DensityGradient,
    ];

    /// Key in `[dispersions]` and column of the runs table (the unit in the name).
    pub fn key(self) -> &'static str {
        match self {
            Self::Speed => "speed_km_s",
            Self::FlightPath => "flight_path_deg",
            Self::Heading => "heading_deg",
            Self::Latitude => "latitude_deg",
            Self::Longitude => "longitude_deg",
            Self::Mass => "mass_kg",
            Self::DragCoefficient => "drag_coefficient_factor",
            Self::LiftToDrag => "lift_to_drag",
            Self::Bank => "bank_deg",
            Self::NoseRadius => "nose_radius_m",
            Self::DensityFactor => "density_factor",
            Self::DensityGradient => "density_factor_per_100km",
        }
    }
}

/// The Monte Carlo of a scenario: how many runs, the seed, and the spread of each input.
#[derive(Debug, Clone, PartialEq)]
pub struct Dispersions {
    /// Number of runs.
    pub runs: usize,
    /// Seed of every run's stream.
    pub seed: u64,
    /// The dispersed inputs, in [`Parameter::ALL`] order.
    pub spreads: Vec<(Parameter, Spread)>,
}

/// One run's deviations from the nominal inputs, in the parameters' units.
#[derive(Debug, Clone, PartialEq)]
pub struct Draw {
    /// (parameter, deviation), in the order of the spreads.
    pub deviations: Vec<(Parameter, f64)>,
}

impl Draw {
    /// The deviation of `p` (0 when it is not dispersed).
    pub fn of(&self, p: Parameter) -> f64 {
        self.deviations
            .iter()
            .find(|(q, _)| *q == p)
            .map_or(0.0, |(_, v)| *v)
    }
}

/// SplitMix64 (Steele, Lea & Flood 2014): a well-mixed 64-bit value from a counter.
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A standard normal deviate by Box–Muller from two uniforms of `rng`, with the
/// deterministic libm functions: the same number natively and in the browser (rand_distr's
/// ziggurat would use the platform's ln and exp).
fn standard_normal(rng: &mut ChaCha8Rng) -> f64 {
    // u1 in (0, 1]: ln(u1) is finite.
    let u1 = 1.0 - rng.random::<f64>();
    let u2 = rng.random::<f64>();
    (-2.0 * u1.dln()).sqrt() * (std::f64::consts::TAU * u2).dcos()
}

/// The random stream of run `index` under `seed`.
pub fn stream(seed: u64, index: usize) -> ChaCha8Rng {
    let mut key = [0u8; 32];
    for (k, chunk) in key.chunks_mut(8).enumerate() {
        let v = splitmix64(seed ^ splitmix64(index as u64 ^ ((k as u64) << 56)));
        chunk.copy_from_slice(&v.to_le_bytes());
    }
    ChaCha8Rng::from_seed(key)
}

impl Dispersions {
    /// The deviations of run `index`.
    pub fn draw(&self, index: usize) -> Draw {
        let mut rng = stream(self.seed, index);
        let deviations = self
            .spreads
            .iter()
            .map(|&(p, s)| {
                let v = match s {
                    Spread::Normal(sigma) if sigma > 0.0 => sigma * standard_normal(&mut rng),
                    Spread::Uniform(w) if w > 0.0 => w * (2.0 * rng.random::<f64>() - 1.0),
                    _ => 0.0,
                };
                (p, v)
            })
            .collect();
        Draw { deviations }
    }

    /// The default spread of a scenario without `[dispersions]`: 1 000 runs, seed 1, σ of
    /// 10 m/s in speed, 0.1° in flight-path angle and heading, 1 % in mass, 3 % in C_D, 5 % in
    /// density (the spread of the density about a standard atmosphere at entry altitudes), and for
    /// a lifting vehicle 0.01 in L/D and 2° in bank.
    pub fn default_for(sc: &Scenario) -> Self {
        let v = &sc.world.vehicle;
        let mut spreads = vec![
            (Parameter::Speed, Spread::Normal(0.01)),
            (Parameter::FlightPath, Spread::Normal(0.1)),
            (Parameter::Heading, Spread::Normal(0.1)),
            (Parameter::Mass, Spread::Normal(0.01 * v.mass_kg)),
            (Parameter::DragCoefficient, Spread::Normal(0.03)),
        ];
        if v.lift_to_drag > 0.0 {
            spreads.push((Parameter::LiftToDrag, Spread::Normal(0.01)));
            spreads.push((Parameter::Bank, Spread::Normal(2.0)));
        }
        spreads.push((Parameter::DensityFactor, Spread::Normal(0.05)));
        Self {
            runs: DEFAULT_RUNS,
            seed: 1,
            spreads,
        }
    }
}

impl Scenario {
    /// This scenario with the deviations `d` applied (SI inside: the deviations are in the
    /// parameters' edge units and converted here). Quantities that must stay positive are kept
    /// above a floor (mass 1 % of nominal, nose radius 1 mm, C_D factor 0.01, density factor 0.01).
    pub fn dispersed(&self, d: &Draw) -> Scenario {
        use crate::units::{deg_to_rad, km_to_m};
        let mut s = self.clone();
        s.name = self.name.clone();
        let st = &mut s.start;
        st.speed_m_s = (st.speed_m_s + km_to_m(d.of(Parameter::Speed))).max(1.0);
        st.flight_path_rad += deg_to_rad(d.of(Parameter::FlightPath));
        st.heading_rad += deg_to_rad(d.of(Parameter::Heading));
        st.lat_rad = (st.lat_rad + deg_to_rad(d.of(Parameter::Latitude)))
            .clamp(-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
        st.lon_rad += deg_to_rad(d.of(Parameter::Longitude));
        let v = &mut s.world.vehicle;
        let dm = d.of(Parameter::Mass);
        if dm != 0.0 {
            let m = (v.mass_kg + dm).max(0.01 * v.mass_kg);
            v.mass_kg = m;
            s.start.mass_kg = m;
        }
        let f = (1.0 + d.of(Parameter::DragCoefficient)).max(0.01);
        if f != 1.0 {
            v.drag = match &v.drag {
                Drag::Constant(cd) => Drag::Constant(cd * f),
                Drag::MachTable(t) => {
                    let mut t = t.clone();
                    t.y.iter_mut().for_each(|y| *y *= f);
                    Drag::MachTable(t)
                }
            };
        }
        v.lift_to_drag = (v.lift_to_drag + d.of(Parameter::LiftToDrag)).max(0.0);
        let db = deg_to_rad(d.of(Parameter::Bank));
        if db != 0.0 {
            v.bank = match &v.bank {
                Bank::Constant(b) => Bank::Constant(b + db),
                Bank::ByTime(t) => {
                    let mut t = t.clone();
                    t.y.iter_mut().for_each(|y| *y += db);
                    Bank::ByTime(t)
                }
                Bank::BySpeed(t) => {
                    let mut t = t.clone();
                    t.y.iter_mut().for_each(|y| *y += db);
                    Bank::BySpeed(t)
                }
            };
        }
        v.nose_radius_m = (v.nose_radius_m + d.of(Parameter::NoseRadius)).max(1e-3);
        s.world.density_scale = crate::world::DensityScale {
            factor: (1.0 + d.of(Parameter::DensityFactor)).max(0.01),
            per_m: d.of(Parameter::DensityGradient) / 100.0e3,
        };
        s
    }
}

/// A Monte Carlo of a scenario: the nominal run's reference for the along- and cross-track
/// distances, and the runs drawn from the dispersions.
#[derive(Debug, Clone)]
pub struct MonteCarlo {
    /// The nominal scenario.
    pub base: Scenario,
    /// The spreads, runs and seed.
    pub dispersions: Dispersions,
    /// The nominal run's outcomes.
    pub nominal: Outcome,
    /// The nominal start (latitude, longitude, heading; rad): the along/cross-track reference.
    reference: (f64, f64, f64),
}

impl MonteCarlo {
    /// The Monte Carlo of `base` with `dispersions` (flies the nominal run once).
    pub fn new(base: &Scenario, dispersions: Dispersions) -> Self {
        let s = &base.start;
        let reference = (s.lat_rad, s.lon_rad, s.heading_rad);
        let nominal = Outcome::of(&base.run(), reference, base.world.planet.radius_m);
        Self {
            base: base.clone(),
            dispersions,
            nominal,
            reference,
        }
    }

    /// Run `index`: its draw, its flight, its outcomes.
    pub fn run(&self, index: usize) -> RunResult {
        let draw = self.dispersions.draw(index);
        let t = self.base.dispersed(&draw).run();
        RunResult {
            index,
            outcome: Outcome::of(&t, self.reference, self.base.world.planet.radius_m),
            draw,
        }
    }

    /// The trajectory of run `index` (for drawing).
    pub fn trajectory(&self, index: usize) -> crate::Trajectory {
        self.base.dispersed(&self.dispersions.draw(index)).run()
    }

    /// The runs of `range`, in order.
    pub fn runs(&self, range: std::ops::Range<usize>) -> Vec<RunResult> {
        range.map(|i| self.run(i)).collect()
    }

    /// The summary of `results` (in index order) as the JSON of `edla montecarlo`:
    /// `runs`, `seed`, `statistics` (per outcome {mean, std, p01, p50, p99, min, max}),
    /// `footprint` (the 3σ ellipse of the end points), `stop_reasons` (counts), `nominal`,
    /// `dispersions` (each spread).
    pub fn summary_json(&self, results: &[RunResult]) -> serde_json::Value {
        let mut stats = serde_json::Map::new();
        for (k, name) in OUTCOMES.iter().enumerate() {
            let v: Vec<f64> = results.iter().map(|r| r.outcome.values[k]).collect();
            if let Some(s) = statistics(&v) {
                stats.insert(
                    name.to_string(),
                    serde_json::to_value(s).unwrap_or_default(),
                );
            }
        }
        let mut inputs = serde_json::Map::new();
        for (p, _) in &self.dispersions.spreads {
            let v: Vec<f64> = results.iter().map(|r| r.draw.of(*p)).collect();
            if let Some(s) = statistics(&v) {
                inputs.insert(
                    p.key().to_string(),
                    serde_json::to_value(s).unwrap_or_default(),
                );
            }
        }
        let mut reasons: Vec<(&str, usize)> = Vec::new();
        for r in results {
            match reasons
                .iter_mut()
                .find(|(k, _)| *k == r.outcome.stop_reason)
            {
                Some((_, n)) => *n += 1,
                None => reasons.push((r.outcome.stop_reason, 1)),
            }
        }
        let nominal: serde_json::Map<String, serde_json::Value> = OUTCOMES
            .iter()
            .zip(self.nominal.values)
            .map(|(k, v)| (k.to_string(), v.into()))
            .collect();
        serde_json::json!({
            "scenario": self.base.name,
            "runs": results.len(),
            "seed": self.dispersions.seed,
            "dispersions": self.dispersions.spreads.iter().map(|(p, s)| {
                let (dist, w) = match s {
                    Spread::Normal(x) => ("normal", x),
                    Spread::Uniform(x) => ("uniform", x),
                };
                serde_json::json!({ "parameter": p.key(), "distribution": dist, "width": w })
            }).collect::<Vec<_>>(),
            "statistics": stats,
            "dispersed_inputs": inputs,
            "footprint": self.footprint(results, FOOTPRINT_SIGMA),
            "stop_reasons": reasons.iter().map(|(k, n)| (k.to_string(), serde_json::Value::from(*n))).collect::<serde_json::Map<_, _>>(),
            "nominal": nominal,
        })
    }

    /// The `sigma`-σ ellipse of the runs' end points.
    pub fn footprint(&self, results: &[RunResult], sigma: f64) -> Option<Footprint> {
        let (lat, lon) = (
            OUTCOMES.iter().position(|n| *n == "final_latitude_deg"),
            OUTCOMES.iter().position(|n| *n == "final_longitude_deg"),
        );
        let (lat, lon) = (lat?, lon?);
        let pts: Vec<(f64, f64)> = results
            .iter()
            .map(|r| (r.outcome.values[lat], r.outcome.values[lon]))
            .collect();
        footprint(
            &pts,
            crate::units::m_to_km(self.base.world.planet.radius_m),
            sigma,
        )
    }

    /// The per-run table as CSV: index, each dispersed input's deviation, each outcome, the stop.
    pub fn runs_csv(&self, results: &[RunResult]) -> String {
        use std::fmt::Write as _;
        let mut out = String::from("run");
        for (p, _) in &self.dispersions.spreads {
            let _ = write!(out, ",d_{}", p.key());
        }
        for name in OUTCOMES {
            let _ = write!(out, ",{name}");
        }
        out.push_str(",stop_reason\n");
        for r in results {
            let _ = write!(out, "{}", r.index);
            for (_, v) in &r.draw.deviations {
                let _ = write!(out, ",{v}");
            }
            for v in r.outcome.values {
                let _ = write!(out, ",{v}");
            }
            let _ = writeln!(out, ",{}", r.outcome.stop_reason);
        }
        out
    }
}

/// The footprint's size in standard deviations (the 3σ ellipse of landing analyses).
pub const FOOTPRINT_SIGMA: f64 = 3.0;
