//! The Monte Carlo in the app: the current scenario flown many times with its inputs dispersed,
//! a slice of runs per frame in the window and slices between frames in the page
//! ([`BetweenFrames`]), so both keep answering, with progress and a cancel; when every run is
//! in, the figure shows the footprint, the histograms and the runs faint behind the nominal one.

use egui::RichText;
use web_time::Instant;

use super::i18n::{tr, trf};
use super::state::AppState;
use crate::render::{Figure, Theme};
use crate::sim::dispersion::{
    Dispersions, FOOTPRINT_SIGMA, MonteCarlo, RunResult, ellipse_probability, statistics,
};

/// Runs drawn faintly behind the nominal one.
const FAINT_RUNS: usize = 20;
/// Largest number of runs the app flies (the command line goes further).
pub const MAX_APP_RUNS: usize = 10_000;
/// Time given to the runs in each frame (ms) at 60 Hz: half the frame, the rest for drawing.
pub const SLICE_MS: f64 = 8.0;
/// Longest slice (ms): the page still answers input at ~10 frames per second.
pub const MAX_SLICE_MS: f64 = 40.0;

/// The slice for a frame that came `dt_s` after the last one: half the frame interval, from
/// [`SLICE_MS`] to [`MAX_SLICE_MS`]. Where drawing is slow (a software rasterizer in the
/// browser, ~10 frames per second), the runs take a larger share so the Monte Carlo still
/// finishes in seconds.
pub fn slice_ms(dt_s: f64) -> f64 {
    (500.0 * dt_s).clamp(SLICE_MS, MAX_SLICE_MS)
}

/// Longest slice (ms) of runs flown between frames (the browser): input waits at most this long.
pub const BETWEEN_FRAMES_SLICE_MS: f64 = 20.0;
/// Least time (ms) the runs fly between two progress frames.
pub const PROGRESS_MIN_MS: f64 = 100.0;
/// Most time (ms) the runs fly between two progress frames, however long a frame takes.
pub const PROGRESS_MAX_MS: f64 = 500.0;

/// Paces a Monte Carlo flown between frames, as the page does: the runs go in slices of
/// [`BETWEEN_FRAMES_SLICE_MS`] from the page's task queue, so a click or a key waits one slice
/// at most, and a frame showing the progress is asked for only once the runs have flown as long
/// as the last frame took to draw (from [`PROGRESS_MIN_MS`] to [`PROGRESS_MAX_MS`]). Where
/// drawing is slow (a software rasterizer takes ~0.5 s for a frame with the globe), the runs
/// still get half the time instead of a slice per frame; where it is fast, progress is drawn
/// ten times a second.
#[derive(Debug, Default, Clone, Copy, PartialEq)]
pub struct BetweenFrames {
    flown_since_frame_ms: f64,
    frame_ms: f64,
}

impl BetweenFrames {
    /// After a slice that flew for `slice_ms`, which started `pause_ms` after the previous one
    /// ended (`frame_drawn`: a frame was drawn in that pause, so the pause is its cost).
    /// Returns whether to ask for a frame now.
    pub fn after_slice(&mut self, frame_drawn: bool, pause_ms: f64, slice_ms: f64) -> bool {
        if frame_drawn {
            self.frame_ms = pause_ms.max(0.0);
            self.flown_since_frame_ms = 0.0;
        }
        self.flown_since_frame_ms += slice_ms.max(0.0);
        let due = self.frame_ms.clamp(PROGRESS_MIN_MS, PROGRESS_MAX_MS);
        if self.flown_since_frame_ms >= due {
            self.flown_since_frame_ms = 0.0;
            true
        } else {
            false
        }
    }
}

/// A Monte Carlo in progress or done.
pub struct McRun {
    /// The runs' definition (the scenario's `[dispersions]`, or the default spread).
    pub mc: MonteCarlo,
    /// The runs flown so far, in order.
    pub results: Vec<RunResult>,
    /// The panel's results, computed once when the last run is in (sorting 10 000 values for
    /// percentiles has no place in every frame).
    pub summary: McSummary,
    /// Beside a guided scenario's runs, the same draws flown open loop (flown after them).
    pub open_loop: Option<OpenLoopRuns>,
}

/// A guided Monte Carlo's draws flown open loop: the guided nominal's bank as a schedule.
pub struct OpenLoopRuns {
    /// The open-loop scenario's runs, with the guided ones' dispersions and seed.
    pub mc: MonteCarlo,
    /// Its runs flown so far, in order.
    pub results: Vec<RunResult>,
}

/// What the panel says of a finished Monte Carlo.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct McSummary {
    /// Runs in (flown or refused).
    pub runs: usize,
    /// Peak g's mean, σ and 99th percentile.
    pub peak_g: Option<(f64, f64, f64)>,
    /// The footprint ellipse's semi-axes (km) at the panel's σ.
    pub footprint_km: Option<(f64, f64)>,
    /// The open loop's ellipse (km), when the same draws were flown open loop.
    pub open_loop_footprint_km: Option<(f64, f64)>,
    /// Runs refused (a dispersed value out of its key's range).
    pub refused: usize,
    /// The keys that refused them.
    pub refused_keys: Vec<String>,
}

impl McRun {
    /// Whether every run is in (the open-loop ones too).
    pub fn done(&self) -> bool {
        self.guided_done()
            && self
                .open_loop
                .as_ref()
                .is_none_or(|o| o.results.len() >= self.mc.dispersions.runs)
    }

    fn guided_done(&self) -> bool {
        self.results.len() >= self.mc.dispersions.runs
    }

    /// Runs flown and runs to fly (twice the draws with the open loop).
    pub fn progress(&self) -> (usize, usize) {
        let open = self.open_loop.as_ref();
        (
            self.results.len() + open.map_or(0, |o| o.results.len()),
            self.mc.dispersions.runs * if open.is_some() { 2 } else { 1 },
        )
    }

    /// Flies the next run: a guided one, then, when they are all in, an open-loop one.
    fn fly_next(&mut self) {
        if !self.guided_done() {
            let i = self.results.len();
            self.results.push(self.mc.run(i));
        } else if let Some(o) = &mut self.open_loop {
            let i = o.results.len();
            o.results.push(o.mc.run(i));
        }
    }
}

impl AppState {
    /// Starts a Monte Carlo of `runs` runs of the current scenario.
    pub fn start_monte_carlo(&mut self, runs: usize) {
        let mut d = Dispersions::of(&self.scenario);
        d.runs = runs.clamp(1, MAX_APP_RUNS);
        let open_loop = (self.monte_carlo_open_loop
            && self.scenario.world.entry_guidance.is_some())
        .then(|| OpenLoopRuns {
            mc: MonteCarlo::new(&self.scenario.open_loop(), d.clone()),
            results: Vec::new(),
        });
        // One analysis at a time: the corridor goes.
        self.corridor = None;
        self.monte_carlo = Some(McRun {
            mc: MonteCarlo::new(&self.scenario, d),
            results: Vec::new(),
            summary: McSummary::default(),
            open_loop,
        });
        self.playing = false;
    }

    /// Flies runs for up to `budget_ms`; builds the figure when the last one is in. Returns
    /// whether runs remain.
    pub fn step_monte_carlo(&mut self, budget_ms: f64) -> bool {
        let Some(run) = &mut self.monte_carlo else {
            return false;
        };
        if run.done() {
            return false;
        }
        let t0 = Instant::now();
        while !run.done() && t0.elapsed().as_secs_f64() * 1e3 < budget_ms {
            run.fly_next();
        }
        if run.done() {
            run.summary = summary_lines(run);
            self.rebuild_figure();
            return false;
        }
        true
    }

    /// Whether a Monte Carlo is under way (started, not every run in).
    pub fn monte_carlo_under_way(&self) -> bool {
        self.monte_carlo.as_ref().is_some_and(|r| !r.done())
    }

    /// Stops a Monte Carlo and goes back to the single run.
    pub fn cancel_monte_carlo(&mut self) {
        if self.monte_carlo.take().is_some() {
            self.rebuild_figure();
        }
    }

    /// The Monte Carlo figure, when every run is in.
    pub(crate) fn monte_carlo_figure(&self) -> Option<Figure> {
        let run = self.monte_carlo.as_ref().filter(|r| r.done())?;
        let faint: Vec<_> = (0..run.results.len().min(FAINT_RUNS))
            .filter_map(|i| run.mc.trajectory(i))
            .collect();
        let theme = Theme::new(self.theme);
        Some(match &run.open_loop {
            Some(o) => Figure::monte_carlo_compared(
                &self.current,
                &run.mc,
                &run.results,
                &o.mc,
                &o.results,
                &faint,
                self.view,
                theme,
                self.lang,
            ),
            None => Figure::monte_carlo(
                &self.current,
                &run.mc,
                &run.results,
                &faint,
                self.view,
                theme,
                self.lang,
            ),
        })
    }
}

/// The results: peak g's mean, σ and 99th percentile, the footprint's axes.
fn summary_lines(run: &McRun) -> McSummary {
    let g: Vec<f64> = crate::sim::dispersion::flown(&run.results)
        .map(|o| o.values[0])
        .collect();
    McSummary {
        runs: run.results.len(),
        peak_g: statistics(&g).map(|s| (s.mean, s.std, s.p99)),
        footprint_km: run
            .mc
            .footprint(&run.results, crate::sim::dispersion::FOOTPRINT_SIGMA)
            .map(|f| (f.semi_major_km, f.semi_minor_km)),
        open_loop_footprint_km: run.open_loop.as_ref().and_then(|o| {
            o.mc.footprint(&o.results, crate::sim::dispersion::FOOTPRINT_SIGMA)
                .map(|f| (f.semi_major_km, f.semi_minor_km))
        }),
        refused: run.results.iter().filter(|r| r.flown().is_none()).count(),
        refused_keys: crate::sim::dispersion::refused_by_key(&run.results)
            .into_iter()
            .map(|(k, _)| k)
            .collect(),
    }
}

/// The results' lines, in `l`.
fn summary_text(s: &McSummary, l: super::i18n::Lang) -> Vec<String> {
    let mut out = Vec::new();
    if let Some((mean, std, p99)) = s.peak_g {
        out.push(trf(
            l,
            "montecarlo.peak_g",
            &[
                ("runs", &s.runs),
                ("mean", &format!("{mean:.2}")),
                ("std", &format!("{std:.2}")),
                ("p99", &format!("{p99:.2}")),
            ],
        ));
    }
    if let Some((a, b)) = s.footprint_km {
        out.push(trf(
            l,
            "montecarlo.footprint",
            &[
                ("sigma", &format!("{FOOTPRINT_SIGMA:.0}")),
                (
                    "p",
                    &format!("{:.1}", 100.0 * ellipse_probability(FOOTPRINT_SIGMA)),
                ),
                ("a", &format!("{a:.1}")),
                ("b", &format!("{b:.1}")),
            ],
        ));
    }
    if let (Some((a, b)), Some((ga, gb))) = (s.open_loop_footprint_km, s.footprint_km) {
        out.push(trf(
            l,
            "montecarlo.open_loop_footprint",
            &[
                ("a", &format!("{a:.1}")),
                ("b", &format!("{b:.1}")),
                ("ratio", &format!("{:.0}", a * b / (ga * gb))),
            ],
        ));
    }
    if s.refused > 0 {
        out.push(trf(
            l,
            "montecarlo.refused",
            &[("n", &s.refused), ("keys", &s.refused_keys.join(", "))],
        ));
    }
    out
}

/// The panel's Monte Carlo section: the number of runs, start, progress, cancel, the results.
pub fn monte_carlo_panel(ui: &mut egui::Ui, st: &mut AppState) {
    let l = st.lang;
    ui.add_space(6.0);
    ui.label(RichText::new(tr(l, "montecarlo.title")).strong())
        .on_hover_text(tr(l, "montecarlo.title_tip"));
    if st.monte_carlo_under_way() {
        let (n, total) = st.monte_carlo.as_ref().map_or((0, 1), McRun::progress);
        ui.add(egui::ProgressBar::new(n as f32 / total as f32).text(trf(
            l,
            "montecarlo.progress",
            &[("n", &n), ("total", &total)],
        )));
        if ui
            .button(tr(l, "montecarlo.cancel"))
            .on_hover_text(tr(l, "montecarlo.cancel_tip"))
            .clicked()
        {
            st.cancel_monte_carlo();
        }
        return;
    }
    ui.horizontal(|ui| {
        ui.add(
            egui::DragValue::new(&mut st.monte_carlo_runs)
                .range(10..=MAX_APP_RUNS)
                .speed(10.0),
        )
        .on_hover_text(trf(l, "montecarlo.runs_tip", &[("max", &MAX_APP_RUNS)]));
        if ui
            .button(tr(l, "montecarlo.start"))
            .on_hover_text(tr(l, "montecarlo.start_tip"))
            .clicked()
        {
            st.start_monte_carlo(st.monte_carlo_runs);
        }
    });
    if st.has_entry_guidance() && st.guidance {
        ui.checkbox(&mut st.monte_carlo_open_loop, tr(l, "montecarlo.open_loop"))
            .on_hover_text(tr(l, "montecarlo.open_loop_tip"));
    }
    if let Some(run) = &st.monte_carlo {
        for line in summary_text(&run.summary, l) {
            ui.label(line);
        }
        if ui
            .button(tr(l, "montecarlo.back"))
            .on_hover_text(tr(l, "montecarlo.back_tip"))
            .clicked()
        {
            st.cancel_monte_carlo();
        }
    }
}
