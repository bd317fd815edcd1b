//! Propagation: integrates a scenario from its start until a stop condition, locating events on
//! the continuous output, and summarises the peaks.

use super::breakpoints::{kink_step_cap_s, schedule_step_cap_s};
use super::configuration::Configuration;
use super::dense_output::{flat_peak, locate_peaks};
use super::descent::EngineStatus;
use super::dynamics::{Formulation, Observation};
use super::integrate::{Integrator, Method, Step};
use super::propagation_rhs::KeepingStepEnd;
use super::record::Record;
use super::roots::find_root;
use super::sampling::sample_of;
use super::sequence::{
    Action, EventSpec, Quantity, SINGULARITY_COS, apply, due_now, fixed_specs, sequence_specs,
};
use super::state::{SphericalState, StateVector};
use super::trajectory::{Event, EventKind, Sample, StopReason, Summary, Trajectory};
use super::world::World;

mod formulation_switch;
use crate::math::DetMath;

/// When a run stops (reaching the ground always stops it).
#[derive(Debug, Clone, PartialEq)]
pub struct StopConditions {
    /// Stop when the altitude falls to this value (m).
    pub altitude_m: Option<f64>,
    /// Stop when the speed falls to this value (m/s).
    pub speed_m_s: Option<f64>,
    /// Stop at this time (s).
    pub time_s: f64,
    /// Stop after this many integration steps.
    pub max_steps: usize,
    /// Stop when the vehicle climbs back through the start altitude (entry interface), for
    /// runs that start descending into an atmosphere.
    pub skip_out: bool,
    /// The vehicle is meant to land: reaching the ground is a touchdown, not an impact.
    pub lands: bool,
    /// Under a fully open canopy, once the speed has relaxed to the terminal speed, integrate
    /// the quasi-steady descent ([`Formulation::Terminal`]) instead of the stiff full equations.
    pub quasi_steady_descent: bool,
    /// A launch vehicle's end: at orbit insertion or at the apogee.
    pub at: Option<StopAt>,
    /// Stop when the specific orbital energy v_i²/2 − μ/r falls to this value (J/kg).
    pub energy_j_kg: Option<f64>,
}

/// Where an ascent ends (`[stop] at`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopAt {
    /// At orbit insertion: the explicit law's cutoff, or the last burnout (whether the orbit
    /// is reached or not).
    Orbit,
    /// At the highest point (a sounding rocket).
    Apogee,
}

impl StopAt {
    /// Scenario-file name.
    pub fn id(self) -> &'static str {
        match self {
            Self::Orbit => "orbit",
            Self::Apogee => "apogee",
        }
    }
}

/// The descent rate must be within this fraction of the terminal speed for the quasi-steady
/// descent to take over.
pub const TERMINAL_TOLERANCE: f64 = 1e-3;
/// The quasi-steady descent may take steps this many times the largest step of the entry.
pub const TERMINAL_STEP_CAP_SCALE: f64 = 10.0;
/// And the horizontal speed below this fraction of it. Over a rotating sphere a canopy keeps a
/// small steady drift (the horizontal part of the centrifugal term, ω² r cos φ sin φ ≈ 0.017
/// m/s² at 45°, balanced by drag: ~0.2 % of V_t); the quasi-steady descent leaves it out, a
/// horizontal error of at most 2 % of the height it covers.
pub const TERMINAL_DRIFT_TOLERANCE: f64 = 2e-2;

pub use super::sequence::{DECELERATION_ONSET_G, HYPERSONIC_MACH};

/// Steps and samples a run makes room for at its start.
const INITIAL_CAPACITY: usize = 192;

/// The heat load's typical magnitude (J/m²) for its absolute tolerance: 1 kJ/cm², a tenth of
/// a small entry's load. At 100 J/cm² the load, negligible early on, was the component that
/// limited FIRE II's steps for its first 30 s (4 % more evaluations for the same peaks).
const HEAT_LOAD_SCALE_J_M2: f64 = 1.0e7;

/// Typical magnitudes of the state variables, for absolute tolerances.
fn scales(f: Formulation, world: &World, mass_kg: f64) -> StateVector {
    let r = world.planet.radius_m;
    match f {
        Formulation::Spherical
        | Formulation::Flat
        | Formulation::Terminal { .. }
        | Formulation::HeldPath { .. } => {
            StateVector::from([r, 1.0, 1.0, 1.0e3, 1.0, 1.0, mass_kg, HEAT_LOAD_SCALE_J_M2])
        }
        Formulation::Cartesian | Formulation::FlatCartesian => {
            StateVector::from([r, r, r, 1.0e3, 1.0e3, 1.0e3, mass_kg, HEAT_LOAD_SCALE_J_M2])
        }
    }
}

/// Whether a switch to the Cartesian form (`spec`) is armed in formulation `form`: the
/// spherical form leaves near the vertical and near a pole, the flat form near the vertical
/// only (its "latitude" is a distance, with no pole).
fn switches_in(form: Formulation, spec: &EventSpec) -> bool {
    match form {
        Formulation::Spherical => true,
        Formulation::Flat => spec.quantity == Quantity::CosFlightPath,
        _ => false,
    }
}

/// Integrates from `start` (planet-relative, at t = 0) with `method` until a stop condition.
pub fn propagate(
    name: &str,
    world: &World,
    start: &SphericalState,
    stop: &StopConditions,
    method: Method,
) -> Trajectory {
    let held = starts_held(world, start);
    let form = if held {
        Formulation::HeldPath {
            flat: world.model == crate::world::PlanetModel::Flat,
        }
    } else {
        Formulation::for_model(world.model)
    };
    let cfg = Configuration::initial(world, start, held);
    let mut run = Run {
        world,
        start,
        stop,
        quasi_steady: stop.quasi_steady_descent,
        form,
        cfg,
        t: 0.0,
        y: start.to_vector(),
        ig: Integrator::new(
            method,
            scales(Formulation::for_model(world.model), world, start.mass_kg),
        ),
        fixed: fixed_specs(
            world,
            stop,
            start.r_m - world.planet.radius_m,
            start.flight_path_rad,
        ),
        specs: Vec::new(),
        events: Vec::new(),
    };
    let t_end_tol = 1e-12 * stop.time_s.max(1.0);
    let mut early_stop = run.arm();
    let mut obs = run.observe();
    let mut g_prev: Vec<f64> = run.values(&obs);
    // Room for a typical run's steps (FIRE II takes ~85, a glide entry ~250): growing the
    // vectors of 660-byte segments step by step cost a tenth of a run in copies.
    let mut record = Record::new(
        sample_of(world, run.form, &run.cfg, &obs, start),
        INITIAL_CAPACITY,
    );
    let mut g1: Vec<f64> = Vec::with_capacity(g_prev.len());

    let stop_reason = loop {
        if let Some(r) = early_stop.take() {
            break r;
        }
        if run.t >= stop.time_s - t_end_tol {
            break StopReason::TimeLimit;
        }
        if record.steps() >= stop.max_steps {
            break StopReason::StepLimit;
        }
        let near_vertical = || obs.state.flight_path_rad.dcos().abs() < SINGULARITY_COS;
        let near_pole = || obs.state.lat_rad.dcos().abs() < SINGULARITY_COS;
        let singular = match run.form {
            Formulation::Spherical => near_vertical() || near_pole(),
            Formulation::Flat => near_vertical(),
            _ => false,
        };
        if singular {
            // Already inside the singular region at a step start (e.g. a vertical start).
            run.switch_to_cartesian(&obs);
            obs = run.observe();
            g_prev = run.values(&obs);
        }
        let (form, cfg) = (run.form, run.cfg);
        let rhs = KeepingStepEnd::new(world, form, &cfg);
        let h_max = (stop.time_s - run.t)
            .min(kink_step_cap_s(world, form, &obs, &run.ig))
            .min(schedule_step_cap_s(world, &cfg, run.t, &run.ig));
        let step = match run.ig.step(&rhs, run.t, &run.y, h_max) {
            Ok(s) => s,
            Err(e) => break StopReason::IntegrationFailure(e.to_string()),
        };
        let obs1 = rhs.observation_at_end(&step);
        run.values_into(&obs1, &mut g1);

        // Every crossing in this step, located on the continuous output, earliest first.
        let mut crossings: Vec<(f64, usize)> = Vec::new();
        for (k, spec) in run.specs.iter().enumerate() {
            if matches!(spec.action, Action::SwitchToCartesian) && !switches_in(form, spec) {
                continue;
            }
            if spec.crossed(g_prev[k], g1[k]) {
                let g =
                    |tt: f64| spec.value(world, &world.observe_in(form, &cfg, tt, &step.at(tt)));
                let tol = 1e-13 * step.t1_s().abs().max(1.0);
                if let Some(tr) = find_root(g, step.t0_s, step.t1_s(), tol) {
                    crossings.push((tr, k));
                }
            }
        }
        crossings.sort_by(|a, b| a.0.total_cmp(&b.0));
        // The first crossing that does more than being recorded ends the step there.
        let mut cut = None;
        for &(tr, k) in &crossings {
            let spec = run.specs[k];
            if matches!(spec.action, Action::Record) {
                let o = world.observe_in(form, &cfg, tr, &step.at(tr));
                run.record(&spec, &o);
                continue;
            }
            let (te, ye) = land_on_event(world, form, &cfg, &mut run.ig, &step, &spec, tr);
            cut = Some((spec, te, ye));
            break;
        }
        let Some((spec, te, ye)) = cut else {
            run.t = step.t1_s();
            run.y = step.y1;
            obs = obs1;
            std::mem::swap(&mut g_prev, &mut g1);
            record.push_step(world, form, cfg, step, &obs, start);
            if run.enter_terminal(&obs) {
                obs = run.observe();
                g_prev = run.values(&obs);
            }
            continue;
        };
        run.t = te;
        run.y = ye;
        let o = run.observe();
        record.push_step(world, form, cfg, step, &o, start);
        match spec.action {
            Action::Stop(reason) => {
                run.record(&spec, &o);
                break reason();
            }
            Action::SwitchToCartesian => run.switch_to_cartesian(&o),
            Action::HeldApogee => early_stop = run.held_apogee(&spec, &o),
            _ => early_stop = run.act(&spec, &o),
        }
        if early_stop.is_none() {
            early_stop = run.arm();
        }
        obs = run.observe();
        g_prev = run.values(&obs);
        // An action taken at the ground itself (a retro cutoff as the speed and the height
        // reach zero together) leaves no crossing to find: the run ends there.
        if early_stop.is_none() && obs.alt_m <= world.terrain_altitude_m {
            let ground = run.fixed[0];
            run.record(&ground, &obs);
            if let Action::Stop(reason) = ground.action {
                early_stop = Some(reason());
            }
        }
    };
    run.report_unfired(record.last());
    let stop_reason = match &world.entry_guidance {
        Some(g) if matches!(g.law, crate::guidance::entry::EntryLaw::Aerocapture(_)) => {
            crate::aerocapture::outcome(world, stop_reason, &run.observe().state)
        }
        _ => stop_reason,
    };
    let steps = record.steps();
    let peak_samples = record.peak_samples();
    let Record {
        segments, samples, ..
    } = record;

    let mut traj = Trajectory {
        name: name.to_string(),
        world: world.clone(),
        summary: Summary {
            final_sample: *samples.last().expect("the start sample is always there"),
            peak_deceleration: flat_peak(&samples[0]),
            peak_heat_flux: flat_peak(&samples[0]),
            peak_radiative_heat_flux: flat_peak(&samples[0]),
            peak_total_heat_flux: flat_peak(&samples[0]),
            peak_heat_flux_dkr: flat_peak(&samples[0]),
            peak_dynamic_pressure: flat_peak(&samples[0]),
            heat_load_j_m2: samples.last().map_or(0.0, |s| s.heat_load_j_m2),
            total_heat_load_j_m2: samples.last().map_or(0.0, |s| s.total_heat_load_j_m2()),
        },
        samples,
        events: run.events,
        stop_reason,
        segments,
        evaluations: run.ig.evaluations,
        steps,
    };
    locate_peaks(&mut traj, &peak_samples);
    traj
}

/// Whether a run starts on a held path: a launch vehicle from rest, or one whose guidance holds
/// the start path until a pitch-over.
fn starts_held(world: &World, start: &SphericalState) -> bool {
    world.ascent.as_ref().is_some_and(|a| {
        start.speed_m_s == 0.0
            || !matches!(
                a.guidance.lower,
                crate::ascent::LowerGuidance::AlongVelocity
            )
    })
}

/// The integration's moving parts: formulation, configuration, state, integrator, armed events
/// and the events recorded so far.
struct Run<'a> {
    world: &'a World,
    start: &'a SphericalState,
    stop: &'a StopConditions,
    /// The quasi-steady terminal descent is allowed.
    quasi_steady: bool,
    form: Formulation,
    cfg: Configuration,
    t: f64,
    y: StateVector,
    ig: Integrator,
    /// Events that do not depend on the configuration.
    fixed: Vec<EventSpec>,
    /// All armed events: the fixed ones and the descent sequence's.
    specs: Vec<EventSpec>,
    events: Vec<Event>,
}

impl Run<'_> {
    fn observe(&self) -> Observation {
        self.world.observe_in(self.form, &self.cfg, self.t, &self.y)
    }

    fn values(&self, o: &Observation) -> Vec<f64> {
        self.specs.iter().map(|s| s.value(self.world, o)).collect()
    }

    /// [`Self::values`] into a buffer kept between steps.
    fn values_into(&self, o: &Observation, out: &mut Vec<f64>) {
        out.clear();
        out.extend(self.specs.iter().map(|s| s.value(self.world, o)));
    }

    fn record(&mut self, spec: &EventSpec, o: &Observation) {
        self.events.push(Event {
            kind: spec.kind,
            t_s: o.t_s,
            alt_m: o.alt_m,
            speed_m_s: o.state.speed_m_s,
            index: spec.index,
        });
    }

    /// Arms the events of the current configuration and fires at once those already due
    /// (repeating: one may arm the next). Returns a stop if one of them ends the run.
    fn arm(&mut self) -> Option<StopReason> {
        loop {
            self.specs = self.fixed.clone();
            self.specs.extend(sequence_specs(self.world, &self.cfg));
            if matches!(self.form, Formulation::HeldPath { .. }) {
                // The top of a vertical flight: the speed along the held path falls to zero.
                self.specs.push(EventSpec::held_apogee());
            }
            let o = self.observe();
            let due = due_now(self.world, &self.specs, &o)?;
            if let Some(r) = self.act(&due, &o) {
                return Some(r);
            }
        }
    }

    /// Records a descent-sequence event at `o` and applies its action.
    fn act(&mut self, spec: &EventSpec, o: &Observation) -> Option<StopReason> {
        self.leave_terminal(o);
        // A guidance cycle is not an event of the flight (one a second); a reversal it
        // commands is (below).
        if !matches!(spec.action, Action::GuidanceCycle) {
            self.record(spec, o);
        }
        let applied = apply(self.world, spec.action, o, &mut self.cfg);
        if let Some(kind) = applied.also {
            let mut also = *spec;
            also.kind = kind;
            self.record(&also, o);
        }
        if applied.drop_mass_kg > 0.0 {
            self.y[6] -= applied.drop_mass_kg;
        }
        if let Some(kick) = applied.leave_held {
            self.leave_held(o, kick);
        }
        self.ig
            .reset(scales(self.form, self.world, self.start.mass_kg));
        if applied.stop.is_some() {
            return applied.stop;
        }
        if applied.last_burn_over && self.stop.at == Some(StopAt::Orbit) {
            let mut s = o.state;
            s.mass_kg = self.y[6];
            let reached = self
                .world
                .osculating_orbit(&s)
                .is_some_and(|e| e.is_orbit(self.world));
            return Some(if reached {
                StopReason::OrbitInsertion
            } else {
                StopReason::OrbitNotReached
            });
        }
        None
    }

    /// Parachutes that never deployed and an engine never lit are events at the end of the run.
    fn report_unfired(&mut self, end: &Sample) {
        let at_end = |kind, index| Event {
            kind,
            t_s: end.t_s,
            alt_m: end.alt_m,
            speed_m_s: end.speed_m_s,
            index,
        };
        for i in 0..self.world.descent.parachutes.len() {
            if self.cfg.chutes[i].deployed_s.is_none() {
                self.events
                    .push(at_end(EventKind::ParachuteNotDeployed, Some(i)));
            }
        }
        if self.world.descent.engine.is_some() && self.cfg.engine == EngineStatus::Off {
            self.events.push(at_end(EventKind::EngineNotIgnited, None));
        }
    }
}

/// Lands exactly on a stopping event inside `step`: starting from the root `t_root` found on
/// the continuous output, Newton iterations on states computed by the method's own formula from
/// the step's start (not the interpolant), so the event holds to rounding in the integrated
/// state. Returns the event time and state.
fn land_on_event(
    world: &World,
    form: Formulation,
    cfg: &Configuration,
    ig: &mut Integrator,
    step: &Step,
    spec: &EventSpec,
    t_root: f64,
) -> (f64, StateVector) {
    let rhs = |tt: f64, yy: &StateVector| world.derivative_in(form, cfg, tt, yy);
    let g_dense = |tt: f64| spec.value(world, &world.observe_in(form, cfg, tt, &step.at(tt)));
    let mut te = t_root;
    let mut ye = ig.exact_step(&rhs, step.t0_s, &step.y0, te - step.t0_s);
    let delta = 1e-6 * step.h_s;
    for _ in 0..6 {
        let ge = spec.value(world, &world.observe_in(form, cfg, te, &ye));
        let slope = (g_dense(te + delta) - g_dense(te - delta)) / (2.0 * delta);
        if ge == 0.0 || slope == 0.0 || !slope.is_finite() {
            break;
        }
        let dt = -ge / slope;
        te = (te + dt).clamp(step.t0_s, step.t1_s());
        ye = ig.exact_step(&rhs, step.t0_s, &step.y0, te - step.t0_s);
        if dt.abs() <= 1e-14 * te.abs().max(1.0) {
            break;
        }
    }
    (te, ye)
}
