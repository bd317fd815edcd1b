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
mod report;
mod statistics;

pub use outcome::{
    CAPTURE_OUTCOMES, MISS_OUTCOMES, OUTCOMES, Outcome, RunResult, count_by, flown, refused_by_key,
};
pub use statistics::{
    Footprint, Statistics, ellipse_probability, ellipse_sigma_for, footprint, statistics,
    tangent_plane_km,
};

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::math::DetMath;

use super::scenario::{Scenario, ScenarioError};
use super::vehicle::{Bank, Drag};

/// At most this many runs in one Monte Carlo.
pub const MAX_RUNS: usize = 1_000_000;

/// The most worker threads a Monte Carlo is flown on (the command line's `--threads`, the
/// Python package's `threads`).
pub const MAX_THREADS: usize = 256;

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
    /// The Monte Carlo of `sc`: its `[dispersions]`, or the default spread ([`Dispersions::default_for`]).
    pub fn of(sc: &Scenario) -> Self {
        sc.dispersions
            .clone()
            .unwrap_or_else(|| Self::default_for(sc))
    }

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
    /// 10 m/s in speed (none for a launch vehicle, which starts from rest), 0.1° in flight-path angle and heading, 1 % in mass, 3 % in C_D, 5 % in
    /// density (the spread of the density about a standard atmosphere at entry altitudes), and for
    /// a lifting vehicle 0.01 in L/D and 2° in bank.
    pub fn default_for(sc: &Scenario) -> Self {
        let v = &sc.world.vehicle;
        // A launch vehicle starts from rest on its pad: no speed to disperse (a drawn negative
        // speed would be refused, as a file's would).
        let speed = (sc.world.ascent.is_none()).then_some((Parameter::Speed, Spread::Normal(0.01)));
        let mut spreads: Vec<(Parameter, Spread)> = speed.into_iter().collect();
        spreads.extend([
            (Parameter::FlightPath, Spread::Normal(0.1)),
            (Parameter::Heading, Spread::Normal(0.1)),
            (Parameter::Mass, Spread::Normal(0.01 * v.mass_kg)),
            (Parameter::DragCoefficient, Spread::Normal(0.03)),
        ]);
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
    /// parameters' edge units and converted here), validated like a file: a dispersed value
    /// outside its key's range in the parameter table is an error naming the key, never
    /// clamped (the run is refused and counted as such).
    pub fn dispersed(&self, d: &Draw) -> Result<Scenario, ScenarioError> {
        use crate::params as P;
        use crate::units::{deg_to_rad, km_to_m};
        let mut s = self.clone();
        s.name = self.name.clone();
        let given = |p: Parameter| d.deviations.iter().any(|(q, _)| *q == p);
        let st = &mut s.start;
        st.speed_m_s += km_to_m(d.of(Parameter::Speed));
        st.flight_path_rad += deg_to_rad(d.of(Parameter::FlightPath));
        st.heading_rad += deg_to_rad(d.of(Parameter::Heading));
        st.lat_rad += deg_to_rad(d.of(Parameter::Latitude));
        st.lon_rad += deg_to_rad(d.of(Parameter::Longitude));
        if given(Parameter::Speed) {
            P::check_range(
                P::START_SPEED.key,
                crate::units::m_to_km(st.speed_m_s),
                P::start_speed_range(s.world.ascent.is_some()),
                P::START_SPEED.unit,
            )?;
        }
        for (p, v) in [
            (Parameter::FlightPath, st.flight_path_rad),
            (Parameter::Heading, st.heading_rad),
            (Parameter::Latitude, st.lat_rad),
            (Parameter::Longitude, st.lon_rad),
        ] {
            if given(p) {
                p.param().check_si_at(p.param().key, v)?;
            }
        }
        let v = &mut s.world.vehicle;
        let dm = d.of(Parameter::Mass);
        if dm != 0.0 {
            let m = P::VEHICLE_MASS.check(v.mass_kg + dm)?;
            v.mass_kg = m;
            s.start.mass_kg = m;
        }
        let x = d.of(Parameter::DragCoefficient);
        if x != 0.0 {
            let f = 1.0 + P::DISPERSED_DRAG_COEFFICIENT_FACTOR.check(x)?;
            v.drag = match &v.drag {
                Drag::Constant(cd) => Drag::Constant(P::VEHICLE_DRAG_COEFFICIENT.check(cd * f)?),
                Drag::MachTable(t) => {
                    let mut t = t.clone();
                    for y in t.y.iter_mut() {
                        *y = P::VEHICLE_DRAG_MACH_TABLE_DRAG_COEFFICIENT
                            .check_at("vehicle.drag_mach_table", *y * f)?;
                    }
                    Drag::MachTable(t)
                }
            };
        }
        if given(Parameter::LiftToDrag) {
            v.lift_to_drag =
                P::VEHICLE_LIFT_TO_DRAG.check(v.lift_to_drag + d.of(Parameter::LiftToDrag))?;
        }
        let db = deg_to_rad(d.of(Parameter::Bank));
        if db != 0.0 {
            let bank = |b: f64| P::VEHICLE_BANK.check_si_at(P::VEHICLE_BANK.key, b + db);
            v.bank = match &v.bank {
                Bank::Constant(b) => Bank::Constant(bank(*b)?),
                Bank::ByTime(t) => {
                    let mut t = t.clone();
                    for y in t.y.iter_mut() {
                        *y = bank(*y)?;
                    }
                    Bank::ByTime(t)
                }
                Bank::Guided { start_rad } => Bank::Guided {
                    start_rad: *start_rad,
                },
                Bank::BySpeed(t) => {
                    let mut t = t.clone();
                    for y in t.y.iter_mut() {
                        *y = bank(*y)?;
                    }
                    Bank::BySpeed(t)
                }
            };
        }
        if given(Parameter::NoseRadius) {
            v.nose_radius_m =
                P::VEHICLE_NOSE_RADIUS.check(v.nose_radius_m + d.of(Parameter::NoseRadius))?;
        }
        s.world.density_scale = crate::world::DensityScale {
            factor: 1.0 + P::DISPERSED_DENSITY_FACTOR.check(d.of(Parameter::DensityFactor))?,
            per_m: P::DISPERSED_DENSITY_GRADIENT.check(d.of(Parameter::DensityGradient))? / 100.0e3,
        };
        Ok(s)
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
    /// k of the footprint ellipse the summary reports ([`FOOTPRINT_SIGMA`] unless set by
    /// [`MonteCarlo::with_footprint_probability`]).
    pub footprint_sigma: f64,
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
            footprint_sigma: FOOTPRINT_SIGMA,
        }
    }

    /// The same Monte Carlo with its summary's footprint the ellipse that holds the fraction
    /// `p` of a 2-D Gaussian cloud (k = √(−2 ln(1 − p))); `p` in (0, 1), else an error naming
    /// the range.
    pub fn with_footprint_probability(mut self, p: f64) -> Result<Self, String> {
        let range = crate::params::Range {
            lo: 0.0,
            lo_open: true,
            hi: 1.0 - 1e-12,
        };
        if !range.contains(p) {
            return Err(format!("{p} is out of range: allowed (0, 1)"));
        }
        self.footprint_sigma = ellipse_sigma_for(p);
        Ok(self)
    }

    /// Run `index`: its draw, its flight, its outcomes.
    pub fn run(&self, index: usize) -> RunResult {
        let draw = self.dispersions.draw(index);
        let outcome = self
            .base
            .dispersed(&draw)
            .map(|sc| Outcome::of(&sc.run(), self.reference, self.base.world.planet.radius_m));
        RunResult {
            index,
            outcome,
            draw,
        }
    }

    /// The trajectory of run `index` (for drawing); `None` for a refused run.
    pub fn trajectory(&self, index: usize) -> Option<crate::Trajectory> {
        self.base
            .dispersed(&self.dispersions.draw(index))
            .ok()
            .map(|sc| sc.run())
    }

    /// The runs of `range`, in order.
    pub fn runs(&self, range: std::ops::Range<usize>) -> Vec<RunResult> {
        range.map(|i| self.run(i)).collect()
    }

    /// The `sigma`-σ ellipse of the end points of the runs that landed or reached the stop
    /// condition (a skip-out, a time or step limit, a failed integration ends nowhere a
    /// footprint means; they are counted apart, `footprint_excluded`).
    pub fn footprint(&self, results: &[RunResult], sigma: f64) -> Option<Footprint> {
        let (lat, lon) = (
            OUTCOMES.iter().position(|n| *n == "final_latitude_deg"),
            OUTCOMES.iter().position(|n| *n == "final_longitude_deg"),
        );
        let (lat, lon) = (lat?, lon?);
        let pts: Vec<(f64, f64)> = flown(results)
            .filter(|o| in_footprint(o))
            .map(|o| (o.values[lat], o.values[lon]))
            .collect();
        footprint(
            &pts,
            crate::units::m_to_km(self.base.world.planet.radius_m),
            sigma,
        )
    }
}

/// The footprint's size in standard deviations: the 3σ ellipse of landing analyses, which in
/// the plane holds 98.9 % of a Gaussian cloud ([`ellipse_probability`]).
pub const FOOTPRINT_SIGMA: f64 = 3.0;

/// The stops that end nowhere a footprint means: their runs are left out of it.
pub const FOOTPRINT_EXCLUDED_STOPS: [&str; 7] = [
    "captured",
    "escaped",
    "fell-in",
    "skip-out",
    "time-limit",
    "step-limit",
    "integration-failure",
];

/// Whether a run's end point belongs in the footprint (it landed or reached the stop).
pub fn in_footprint(o: &Outcome) -> bool {
    !FOOTPRINT_EXCLUDED_STOPS.contains(&o.stop_reason)
}
