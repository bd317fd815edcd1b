//! The app's state and its re-simulation: a preset's scenario file with the student's inputs
//! laid over it, the trajectories flown from it, and the figure drawn from those. Pure logic (no
//! window), so it is tested natively and runs unchanged in the browser.

use crate::words::ScenarioErrorWords;

mod scenario_file;
use scenario_file::inputs_of;
use web_time::Instant;

use super::inputs::Input;
use crate::render::camera::OrbitCamera;
use crate::render::camera_control::CameraPreset;
use crate::render::path_colour::PathQuantity;
use crate::render::plots::PlotKind;
use crate::render::{Figure, FigureOptions, Theme, ThemeKind, View};
use crate::sim::scenario::{DEFAULT_PRESET, ScenarioFile, parse_file, preset};
use crate::sim::theory::report::TheoryReport;
use crate::sim::world::PlanetModel;
use crate::sim::{Scenario, Trajectory};

/// Relative tolerance of the quick run used while a slider moves, when a full run would not fit
/// in a frame; the full run follows when the slider is released.
const COARSE_RTOL: f64 = 1e-5;
/// A full run slower than this (ms) makes dragging use the coarse run.
const FRAME_BUDGET_MS: f64 = 8.0;
/// The most integration steps a run in the app takes (the file's `stop.max_steps` is lowered
/// to it): a run the page waits for stays under ~0.3 s in the browser (a 100 000-step RK4
/// orbit), where the command line would fly the file's 200 000 steps or more.
pub const APP_MAX_STEPS: usize = 100_000;

/// Everything the app shows and the student changed.
pub struct AppState {
    /// The preset the scenario came from.
    pub preset_id: String,
    /// The preset's scenario file.
    base: ScenarioFile,
    /// The preset's validated scenario (for C_D and S when β changes).
    base_scenario: Scenario,
    /// Planet id.
    pub planet: String,
    /// Form of the equations.
    pub model: PlanetModel,
    /// Input values, indexed by [`Input`].
    pub inputs: [f64; 12],
    /// Overlay the same scenario flown with the other models.
    pub show_models: bool,
    /// A pinned run to compare against.
    pub pinned: Option<(String, Trajectory)>,
    /// The current run.
    pub current: Trajectory,
    /// The current scenario (validated).
    pub scenario: Scenario,
    /// Overlay the other side of gliding against ballistic.
    pub show_glide: bool,
    /// Fly the entry guidance of a guided preset (`guidance=0`: its nominal's bank, open loop,
    /// [`crate::sim::Scenario::open_loop`]).
    pub guidance: bool,
    /// The target moved by a click on the globe or the link's `target=` (latitude, longitude;
    /// deg), over the file's `[target]`; `None`: the file's.
    pub target_deg: Option<(f64, f64)>,
    /// The overlaid runs (model variants, the glide counterpart), when shown.
    pub variants: Vec<(String, Trajectory)>,
    /// The current inputs' validation error, shown inline (the last good run stays drawn).
    pub error: Option<String>,
    /// The figure of the current run.
    pub figure: Figure,
    /// Cursor time (s).
    pub time_s: f64,
    /// Playing the timeline.
    pub playing: bool,
    /// Playback speed (simulated seconds per real second).
    pub play_speed: f64,
    /// Which parts to show.
    pub view: View,
    /// Light or dark.
    pub theme: ThemeKind,
    /// Embedded in a page: no chrome.
    pub embed: bool,
    /// The globe camera follows each new run until the student moves it.
    pub camera_follows: bool,
    /// Where the globe's camera looks from (`camera=` in the address).
    pub camera_preset: CameraPreset,
    /// What colours the globe's trajectory (`colour=`).
    pub colour_by: PathQuantity,
    /// The globe's altitude exaggeration (`exaggeration=`; `None`: the figure's round factor).
    pub exaggeration: Option<f32>,
    /// Duration of the last re-simulation + figure build (ms).
    pub last_update_ms: f64,
    /// Whether the last run was the coarse one (a refinement is due).
    pub coarse: bool,
    /// Messages about ignored URL parameters and imports.
    pub notices: Vec<String>,
    /// Why the current run stopped short of what its file asks, if it did (the app's step
    /// limit).
    pub run_notice: Option<String>,
    /// The plots chosen, in order; empty: the run's defaults (an entry's four or a descent's).
    pub plots: Vec<PlotKind>,
    /// Time plots on a log axis; `None`: when the run's canopy descent lasts more than twice
    /// its entry.
    pub log_time: Option<bool>,
    /// Overlay the closed form that applies (on by default).
    pub theory: bool,
    /// The closed form of the current run against its numbers.
    pub theory_report: Option<TheoryReport>,
    /// The descent's timeline, burn and landing (with a descent system).
    pub descent_report: Option<crate::sim::descent::DescentReport>,
    /// The ascent's Δv budget (with a launch vehicle), computed once per run.
    pub delta_v_budget: Option<crate::sim::ascent::DeltaVBudget>,
    /// Re-simulations so far (a page's `edla:update` event fires when it changes).
    pub runs: u64,
    /// The interface's language.
    pub lang: super::i18n::Lang,
    /// Open the controls panel at start (`controls=1`), close it (`0`); `None`: open unless
    /// embedded or narrow.
    pub controls: Option<bool>,
    /// A Monte Carlo of the current scenario, in progress or done.
    pub monte_carlo: Option<super::montecarlo::McRun>,
    /// The number of runs the next Monte Carlo flies.
    pub monte_carlo_runs: usize,
    /// Whether the next Monte Carlo of a guided scenario also flies its draws open loop.
    pub monte_carlo_open_loop: bool,
    /// An aerocapture corridor of the current scenario, in progress or done.
    pub corridor: Option<super::corridor::CorridorRun>,
    /// What the next corridor asks for (the panel's fields).
    pub corridor_request: super::corridor::CorridorRequest,
    /// A "solve for" search of the current scenario, in progress or done (it moves an input:
    /// the runs it flies do not end it).
    pub solve: Option<super::solve::SolveRun>,
    /// What the next search asks for (the panel's fields).
    pub solve_request: super::solve::SolveRequest,
    /// Why the last search could not start, shown under the panel's fields.
    pub solve_error: Option<String>,
}

impl AppState {
    /// The state of a preset (the default preset if `id` is unknown).
    pub fn new(id: &str) -> Self {
        let p = preset(id)
            .or_else(|| preset(DEFAULT_PRESET))
            .expect("the default preset exists");
        let base = parse_file(p.toml).expect("presets parse (tested)");
        let sc = p.scenario();
        let current = sc.run();
        let theme = ThemeKind::Light;
        let figure = Figure::new(&current, &[], None, View::All, Theme::new(theme));
        let mut s = Self {
            preset_id: p.id.to_string(),
            planet: sc.world.planet.id.to_string(),
            model: sc.world.model,
            inputs: inputs_of(&sc),
            base,
            base_scenario: sc.clone(),
            show_models: true,
            show_glide: false,
            guidance: true,
            target_deg: None,
            pinned: None,
            current,
            scenario: sc,
            variants: Vec::new(),
            error: None,
            figure,
            time_s: 0.0,
            playing: false,
            play_speed: 10.0,
            view: View::All,
            theme,
            embed: false,
            camera_follows: true,
            camera_preset: CameraPreset::Side,
            colour_by: PathQuantity::Plain,
            exaggeration: None,
            last_update_ms: 0.0,
            coarse: false,
            notices: Vec::new(),
            run_notice: None,
            plots: Vec::new(),
            log_time: None,
            theory: true,
            theory_report: None,
            descent_report: None,
            delta_v_budget: None,
            runs: 0,
            lang: super::i18n::Lang::En,
            controls: None,
            monte_carlo: None,
            monte_carlo_runs: 500,
            monte_carlo_open_loop: false,
            corridor: None,
            corridor_request: Default::default(),
            solve: None,
            solve_request: super::solve::SolveRequest::default(),
            solve_error: None,
        };
        s.corridor_request.apoapsis_km = s
            .guidance_apoapsis_km()
            .unwrap_or(super::corridor::DEFAULT_APOAPSIS_KM);
        s.resimulate(false);
        s
    }

    /// Switches to another preset, keeping view, theme and overlay choices.
    pub fn load_preset(&mut self, id: &str) {
        let keep = (
            self.view,
            self.theme,
            self.embed,
            self.show_models,
            self.show_glide,
            self.pinned.take(),
            std::mem::take(&mut self.notices),
            std::mem::take(&mut self.plots),
            self.log_time,
            self.theory,
        );
        let (runs, open_loop) = (self.monte_carlo_runs, self.monte_carlo_open_loop);
        *self = Self::new(id);
        self.monte_carlo_runs = runs;
        self.monte_carlo_open_loop = open_loop;
        (
            self.view,
            self.theme,
            self.embed,
            self.show_models,
            self.show_glide,
            self.pinned,
            self.notices,
            self.plots,
            self.log_time,
            self.theory,
        ) = keep;
        self.resimulate(false);
    }

    /// Loads a scenario file's text (an import); errors are returned for the page to show.
    pub fn load_toml(&mut self, name: &str, text: &str) -> Result<(), String> {
        let lang = self.lang;
        let file = parse_file(text).map_err(|e| format!("{name}: {}", e.describe_in(lang)))?;
        let sc = file
            .validate(None)
            .map_err(|e| format!("{name}: {}", e.describe_in(lang)))?;
        self.base = file;
        self.base_scenario = sc.clone();
        self.preset_id = "imported".into();
        self.planet = sc.world.planet.id.to_string();
        self.model = sc.world.model;
        self.inputs = inputs_of(&sc);
        self.camera_follows = true;
        self.corridor_request.apoapsis_km = self
            .guidance_apoapsis_km()
            .unwrap_or(super::corridor::DEFAULT_APOAPSIS_KM);
        self.resimulate(false);
        Ok(())
    }

    /// The value of an input.
    pub fn input(&self, i: Input) -> f64 {
        self.inputs[i as usize]
    }

    /// Sets an input (clamped to its range).
    pub fn set_input(&mut self, i: Input, v: f64) {
        let s = i.spec();
        self.inputs[i as usize] = v.clamp(s.min, s.max);
    }

    /// Flies the current inputs and rebuilds the figure. `dragging`: a slider is moving, so a
    /// coarse run is used when a full one would not fit in a frame.
    pub fn resimulate(&mut self, dragging: bool) {
        let t0 = Instant::now();
        self.runs += 1;
        // A new run leaves the Monte Carlo and the corridor of the old one.
        self.monte_carlo = None;
        self.corridor = None;
        // A guided preset's reference is its flight computer's load: designed once for the
        // preset, flown whatever the student changes (and nothing is designed per frame); a
        // moved target is a new load, designed for it.
        let reference = self
            .base_scenario
            .world
            .entry_guidance
            .as_ref()
            .filter(|_| self.target_deg.is_none())
            .and_then(|g| g.law.reference().cloned());
        match self
            .scenario_file()
            .validate_with_reference(None, reference.as_ref())
        {
            Err(e) => {
                self.error = Some(e.describe_in(self.lang));
                return;
            }
            Ok(mut sc) => {
                self.error = None;
                if !self.guidance {
                    sc = sc.open_loop();
                }
                let file_max_steps = sc.stop.max_steps;
                sc.stop.max_steps = file_max_steps.min(APP_MAX_STEPS);
                let coarse = dragging && self.last_update_ms > FRAME_BUDGET_MS && !self.coarse;
                if coarse || (dragging && self.coarse) {
                    if let crate::sim::integrate::Method::DormandPrince { rtol, .. } = sc.method {
                        sc.method = sc.method.with_rtol(rtol.max(COARSE_RTOL));
                    }
                    // A numerical guidance law predicts the rest of the flight every cycle:
                    // coarser too (the "coarser predictor while dragging").
                    sc.world.entry_guidance = sc
                        .world
                        .entry_guidance
                        .take()
                        .map(|g| std::sync::Arc::new(g.coarse()));
                    self.coarse = true;
                } else {
                    self.coarse = false;
                }
                self.current = sc.run();
                if self.current.stop_reason == crate::sim::trajectory::StopReason::StepLimit
                    && file_max_steps > APP_MAX_STEPS
                {
                    let notice = crate::i18n::trf(
                        self.lang,
                        "notice.step_limit",
                        &[("limit", &APP_MAX_STEPS), ("file", &file_max_steps)],
                    );
                    self.run_notice = Some(notice);
                } else {
                    self.run_notice = None;
                }
                self.theory_report = Some(TheoryReport::of(&self.current));
                self.descent_report =
                    (!self.current.world.descent.is_empty()).then(|| self.current.descent_report());
                self.delta_v_budget = self.current.delta_v_budget();
                // While a slider moves over a run too slow for a frame, the other models'
                // overlays wait for the release (they would each cost as much again).
                self.variants = if self.show_models && !self.coarse {
                    sc.model_variants()
                } else {
                    Vec::new()
                };
                if self.show_glide {
                    let (label, run) = crate::sim::compare::glide_counterpart(&sc);
                    self.variants.push((
                        crate::words::run_label_in(crate::i18n::Lang::En, &label),
                        run,
                    ));
                }
                self.scenario = sc;
            }
        }
        self.rebuild_figure();
        if !self.coarse {
            self.last_update_ms = t0.elapsed().as_secs_f64() * 1e3;
        }
    }

    /// Whether the preset aims at a `[target]` (a click on the globe moves it).
    pub fn has_target(&self) -> bool {
        self.base_scenario.world.target.is_some()
    }

    /// Moves the target to latitude `lat_deg`, longitude `lon_deg` and flies again: a guided
    /// run re-plans for it (a target out of reach is refused inline, the last run kept).
    pub fn move_target(&mut self, lat_deg: f64, lon_deg: f64) {
        self.target_deg = Some((lat_deg, lon_deg));
        self.resimulate(false);
    }

    /// Whether the preset flies a closed-loop entry guidance (the panel offers to turn it off).
    pub fn has_entry_guidance(&self) -> bool {
        self.base_scenario.world.entry_guidance.is_some()
    }

    /// Whether an analysis of many runs is under way: a Monte Carlo or a corridor (the page
    /// flies either between frames).
    pub fn analysis_under_way(&self) -> bool {
        self.monte_carlo_under_way() || self.corridor_under_way() || self.solve_under_way()
    }

    /// Whether an analysis was started (under way or done).
    pub fn analysis_started(&self) -> bool {
        self.monte_carlo.is_some() || self.corridor.is_some() || self.solve.is_some()
    }

    /// Flies the analysis under way for up to `budget_ms`. Returns whether work remains.
    pub fn step_analysis(&mut self, budget_ms: f64) -> bool {
        if self.monte_carlo_under_way() {
            self.step_monte_carlo(budget_ms)
        } else if self.solve_under_way() {
            self.step_solve(budget_ms)
        } else {
            self.step_corridor(budget_ms)
        }
    }

    /// The plots on screen: the chosen ones, or the run's defaults.
    pub fn effective_plots(&self) -> Vec<PlotKind> {
        if self.plots.is_empty() {
            PlotKind::defaults_for(&self.current)
        } else {
            self.plots.clone()
        }
    }

    /// Whether the time plots are on a log axis now.
    pub fn effective_log_time(&self) -> bool {
        self.log_time
            .unwrap_or_else(|| PlotKind::log_time_for(&self.current))
    }

    /// Rebuilds the figure from the runs (after a change of runs, overlays or theme).
    pub fn rebuild_figure(&mut self) {
        if let Some(f) = self.corridor_figure() {
            self.figure = f;
            return;
        }
        if let Some(f) = self.monte_carlo_figure() {
            self.figure = f;
            return;
        }
        let lang = self.lang;
        let mut overlays: Vec<(String, &Trajectory)> = self
            .variants
            .iter()
            .map(|(l, t)| (crate::words::overlay_label_in(lang, l), t))
            .collect();
        if let Some((l, t)) = &self.pinned {
            let label = crate::i18n::trf(lang, "figure.pinned", &[("label", l)]);
            overlays.push((label, t));
        }
        let end = self.current.summary.final_sample.t_s;
        self.time_s = self.time_s.clamp(0.0, end);
        let camera = self.figure.camera;
        let options = FigureOptions {
            camera: self.camera_preset,
            colour_by: self.colour_by,
            exaggeration: self.exaggeration,
            lang: self.lang,
            plots: self.plots.clone(),
            log_time: self.log_time,
            theory: if self.theory {
                self.theory_report.clone()
            } else {
                None
            },
        };
        self.figure = Figure::with_options(
            &self.current,
            &overlays,
            Some(self.time_s),
            self.view,
            Theme::new(self.theme),
            &options,
        );
        if !self.camera_follows {
            self.figure.camera = camera;
            self.figure.auto_framed = false;
        }
    }

    /// Moves the time cursor (clamped to the run) and updates the figure's markers.
    pub fn set_time(&mut self, t_s: f64) {
        let end = self.current.summary.final_sample.t_s;
        let t = if t_s.is_finite() {
            t_s.clamp(0.0, end)
        } else {
            0.0
        };
        if t != self.time_s {
            self.time_s = t;
            self.figure.set_time(&self.current, t);
        }
    }

    /// Advances playback by `dt_s` real seconds; stops at the end.
    pub fn advance(&mut self, dt_s: f64) {
        if !self.playing {
            return;
        }
        let end = self.current.summary.final_sample.t_s;
        let t = self.time_s + dt_s * self.play_speed;
        if t >= end {
            self.playing = false;
        }
        self.set_time(t.min(end));
    }

    /// Pins the current run for comparison.
    pub fn pin(&mut self) {
        let label = format!(
            "{} V={:.2} km/s γ={:.1}°",
            self.scenario.name,
            self.input(Input::Speed),
            self.input(Input::FlightPath)
        );
        self.pinned = Some((label, self.current.clone()));
        self.rebuild_figure();
    }

    /// Forgets the pinned run.
    pub fn unpin(&mut self) {
        self.pinned = None;
        self.rebuild_figure();
    }

    /// The camera (the figure's).
    pub fn camera_mut(&mut self) -> &mut OrbitCamera {
        self.camera_follows = false;
        self.figure.auto_framed = false;
        &mut self.figure.camera
    }

    /// The preset's planet id.
    pub fn preset_planet(&self) -> &str {
        self.base_scenario.world.planet.id
    }

    /// The preset's model.
    pub fn preset_model(&self) -> PlanetModel {
        self.base_scenario.world.model
    }

    /// The inputs of the preset, to compare with (the URL only carries what differs).
    pub fn preset_inputs(&self) -> [f64; 12] {
        inputs_of(&self.base_scenario)
    }
}
