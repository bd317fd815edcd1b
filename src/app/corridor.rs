//! The aerocapture corridor in the app: the band of entry flight-path angles from which the
//! current vehicle captures to a target apoapsis, searched and swept a pass at a time (slices
//! per frame in the window, between frames in the page, as the Monte Carlo), with progress
//! and a cancel; when every pass is in, the figure shows the exit apoapsis and the peak g
//! against the entry angle for both limits' configurations, the corridor shaded, and the two
//! limit passes (the `edla corridor --png` figure).

use egui::RichText;
use web_time::Instant;

use super::i18n::{tr, trf};
use super::state::AppState;
use crate::render::{Figure, Theme};
use crate::sim::aerocapture::{
    CorridorError, CorridorMode, CorridorSearch, CorridorSweep, MAX_TARGET_APOAPSIS_M, is_bracket,
};
use crate::sim::units::{deg_to_rad, km_to_m, m_to_km, rad_to_deg};
use crate::sim::world::PlanetModel;

/// The panel's range of the target apoapsis (km): from 1 km up to the core's largest.
pub const APOAPSIS_RANGE_KM: (f64, f64) = (1.0, MAX_TARGET_APOAPSIS_M / 1e3);
/// The panel's range of the bracket's ends (deg): inside the core's open (−90°, 0°) by 0.1°
/// (the request itself is checked by `aerocapture::is_bracket`).
pub const BRACKET_RANGE_DEG: (f64, f64) = (-89.9, -0.1);
/// The drag modulation's β₂/β₁ (of a vehicle with no lift): more than 1, at most 20.
pub const BETA_RATIO_RANGE: (f64, f64) = (1.01, 20.0);
/// The command line's default bracket (deg).
pub const DEFAULT_BRACKET_DEG: (f64, f64) = (-30.0, -2.0);
/// The target apoapsis of a scenario that names none (km): a 2000 km apoapsis, as the Mars
/// aerocapture preset's.
pub const DEFAULT_APOAPSIS_KM: f64 = 2000.0;

/// What the next corridor is asked for (the panel's fields and the address's `corridor=`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CorridorRequest {
    /// The target apoapsis altitude (km).
    pub apoapsis_km: f64,
    /// The bracket searched: steep end, shallow end (deg).
    pub bracket_deg: (f64, f64),
    /// β₂/β₁ of the drag modulation, for a vehicle with no lift.
    pub beta_ratio: f64,
}

impl Default for CorridorRequest {
    fn default() -> Self {
        Self {
            apoapsis_km: DEFAULT_APOAPSIS_KM,
            bracket_deg: DEFAULT_BRACKET_DEG,
            beta_ratio: 3.0,
        }
    }
}

impl CorridorRequest {
    /// The request's fields checked against their ranges: the error, in `lang`, names the
    /// field and its range (the page's address can ask anything).
    pub fn check(&self, lang: super::i18n::Lang) -> Result<(), String> {
        let out_of_range = |key: &str, value: f64, (min, max): (f64, f64), unit: &str| {
            trf(
                lang,
                "notice.out_of_range",
                &[
                    ("key", &key),
                    ("value", &value),
                    ("min", &min),
                    ("max", &max),
                    ("unit", &unit),
                ],
            )
        };
        // The core's range, (0, MAX_TARGET_APOAPSIS_M], as the command line checks it.
        let max_km = MAX_TARGET_APOAPSIS_M / 1e3;
        if !(self.apoapsis_km > 0.0 && self.apoapsis_km <= max_km) {
            return Err(out_of_range(
                "corridor",
                self.apoapsis_km,
                (0.0, max_km),
                "km",
            ));
        }
        let (steep, shallow) = self.bracket_deg;
        if !is_bracket((deg_to_rad(steep), deg_to_rad(shallow))) {
            return Err(trf(
                lang,
                "corridor.bad_bracket",
                &[
                    ("steep", &steep),
                    ("shallow", &shallow),
                    ("min", &-90),
                    ("max", &0),
                ],
            ));
        }
        if !(BETA_RATIO_RANGE.0..=BETA_RATIO_RANGE.1).contains(&self.beta_ratio) {
            return Err(out_of_range(
                "corridor_beta",
                self.beta_ratio,
                BETA_RATIO_RANGE,
                "",
            ));
        }
        Ok(())
    }
}

/// Where a corridor is.
pub enum CorridorStage {
    /// Bisecting its two limits.
    Search(Box<CorridorSearch>),
    /// Sweeping the passes of its figure (done when every pass is in).
    Sweep(Box<CorridorSweep>),
    /// No corridor: why, in words.
    Failed(String),
}

/// A corridor search of the current scenario, in progress or done.
pub struct CorridorRun {
    /// What was asked.
    pub request: CorridorRequest,
    /// What the passes fly: lift modulation, or drag modulation for a vehicle without lift.
    pub mode: CorridorMode,
    /// Where it is.
    pub stage: CorridorStage,
}

impl CorridorRun {
    /// Whether every pass is in (or the search failed).
    pub fn done(&self) -> bool {
        match &self.stage {
            CorridorStage::Search(_) => false,
            CorridorStage::Sweep(s) => s.done(),
            CorridorStage::Failed(_) => true,
        }
    }

    /// Passes flown and passes to fly in the current stage, and the stage's key.
    pub fn progress(&self) -> (usize, usize, &'static str) {
        match &self.stage {
            CorridorStage::Search(s) => (s.passes_flown(), s.passes_expected(), "search"),
            CorridorStage::Sweep(s) => {
                let (n, total) = s.progress();
                (n, total, "sweep")
            }
            CorridorStage::Failed(_) => (0, 1, "failed"),
        }
    }

    /// The corridor found, once its limits are in.
    pub fn sweep(&self) -> Option<&CorridorSweep> {
        match &self.stage {
            CorridorStage::Sweep(s) => Some(s),
            _ => None,
        }
    }
}

/// Why a corridor could not be found, in words.
fn failure_words(e: &CorridorError, st: &AppState) -> String {
    match e {
        CorridorError::NoLimitInBracket { limit, apoapsis_m } => {
            let apo = |m: f64| {
                if m == f64::INFINITY {
                    tr(st.lang, "corridor.escape").to_string()
                } else if m == f64::NEG_INFINITY {
                    tr(st.lang, "corridor.stays_in").to_string()
                } else {
                    format!("{:.0} km", m_to_km(m))
                }
            };
            trf(
                st.lang,
                "corridor.no_limit",
                &[
                    ("limit", &tr(st.lang, &format!("corridor.{limit}"))),
                    ("steep", &apo(apoapsis_m.0)),
                    ("shallow", &apo(apoapsis_m.1)),
                ],
            )
        }
    }
}

impl AppState {
    /// Whether the current scenario can have a corridor: an apoapsis needs a sphere.
    pub fn corridor_applies(&self) -> bool {
        self.scenario.world.model != PlanetModel::Flat
    }

    /// The target apoapsis of the current scenario's aerocapture guidance (km), if it has one.
    pub fn guidance_apoapsis_km(&self) -> Option<f64> {
        use crate::sim::guidance::entry::EntryLaw;
        match &self.scenario.world.entry_guidance.as_ref()?.law {
            EntryLaw::Aerocapture(a) => Some(m_to_km(a.target_apoapsis_m)),
            _ => None,
        }
    }

    /// Starts the corridor search of `request` over the current scenario (the Monte Carlo
    /// goes: one analysis at a time). A request out of its ranges, or a flat world, is refused
    /// with the reason on the panel.
    pub fn start_corridor(&mut self, request: CorridorRequest) {
        self.monte_carlo = None;
        self.corridor_request = request;
        let v = &self.scenario.world.vehicle;
        let mode = if v.lift_to_drag > 0.0 {
            CorridorMode::Lift
        } else {
            CorridorMode::DragModulation {
                beta_ratio: request.beta_ratio,
            }
        };
        let stage = match (request.check(self.lang), self.corridor_applies()) {
            (Err(e), _) => CorridorStage::Failed(e),
            (Ok(()), false) => CorridorStage::Failed(tr(self.lang, "corridor.flat").to_string()),
            (Ok(()), true) => CorridorStage::Search(Box::new(CorridorSearch::new(
                &self.scenario,
                km_to_m(request.apoapsis_km),
                (
                    deg_to_rad(request.bracket_deg.0),
                    deg_to_rad(request.bracket_deg.1),
                ),
                mode,
            ))),
        };
        self.corridor = Some(CorridorRun {
            request,
            mode,
            stage,
        });
        self.playing = false;
        self.rebuild_figure();
    }

    /// Flies corridor passes for up to `budget_ms`; builds the figure when the last one is in.
    /// Returns whether passes remain.
    pub fn step_corridor(&mut self, budget_ms: f64) -> bool {
        let Some(run) = &mut self.corridor else {
            return false;
        };
        if run.done() {
            return false;
        }
        let t0 = Instant::now();
        let mut failed = None;
        while !run.done() && failed.is_none() && t0.elapsed().as_secs_f64() * 1e3 < budget_ms {
            match &mut run.stage {
                CorridorStage::Search(s) => match s.step() {
                    None => {}
                    Some(Ok(c)) => {
                        let bracket = (
                            deg_to_rad(run.request.bracket_deg.0),
                            deg_to_rad(run.request.bracket_deg.1),
                        );
                        run.stage = CorridorStage::Sweep(Box::new(CorridorSweep::new(
                            &self.scenario,
                            &c,
                            bracket,
                        )));
                    }
                    Some(Err(e)) => failed = Some(e),
                },
                CorridorStage::Sweep(s) => s.step(),
                CorridorStage::Failed(_) => {}
            }
        }
        if let Some(e) = failed {
            let words = failure_words(&e, self);
            if let Some(run) = &mut self.corridor {
                run.stage = CorridorStage::Failed(words);
            }
        }
        if self.corridor.as_ref().is_some_and(CorridorRun::done) {
            self.rebuild_figure();
            return false;
        }
        true
    }

    /// Whether a corridor is being searched or swept.
    pub fn corridor_under_way(&self) -> bool {
        self.corridor.as_ref().is_some_and(|r| !r.done())
    }

    /// Stops the corridor and goes back to the single run.
    pub fn cancel_corridor(&mut self) {
        if self.corridor.take().is_some() {
            self.rebuild_figure();
        }
    }

    /// The corridor's figure, when every pass is in.
    pub(crate) fn corridor_figure(&self) -> Option<Figure> {
        let run = self.corridor.as_ref().filter(|r| r.done())?;
        let s = run.sweep()?;
        Some(Figure::corridor_of(
            &self.scenario.name,
            s,
            Theme::new(self.theme),
            self.lang,
        ))
    }
}

/// The corridor's limits and width in words, once found.
fn result_lines(run: &CorridorRun, l: super::i18n::Lang) -> Vec<String> {
    match &run.stage {
        CorridorStage::Failed(why) => vec![why.clone()],
        CorridorStage::Sweep(s) => {
            let c = &s.corridor;
            vec![
                trf(
                    l,
                    "corridor.limits",
                    &[
                        (
                            "over",
                            &format!("{:.4}", rad_to_deg(c.overshoot.flight_path_rad)),
                        ),
                        (
                            "under",
                            &format!("{:.4}", rad_to_deg(c.undershoot.flight_path_rad)),
                        ),
                        ("width", &format!("{:.4}", rad_to_deg(c.width_rad()))),
                    ],
                ),
                trf(
                    l,
                    "corridor.loads",
                    &[
                        (
                            "over",
                            &format!("{:.2}", c.overshoot.pass.peak_deceleration_g),
                        ),
                        (
                            "under",
                            &format!("{:.2}", c.undershoot.pass.peak_deceleration_g),
                        ),
                    ],
                ),
            ]
        }
        CorridorStage::Search(_) => Vec::new(),
    }
}

/// The panel's corridor section: the target apoapsis and the bracket, start, progress, cancel,
/// the limits found and the equations the search solves.
pub fn corridor_panel(ui: &mut egui::Ui, st: &mut AppState) {
    if !st.corridor_applies() {
        return;
    }
    let l = st.lang;
    ui.add_space(6.0);
    ui.label(RichText::new(tr(l, "corridor.title")).strong())
        .on_hover_text(tr(l, "corridor.title_tip"));
    if st.corridor_under_way() {
        if let Some(run) = &st.corridor {
            let (n, total, stage) = run.progress();
            ui.add(
                egui::ProgressBar::new(n as f32 / total.max(1) as f32).text(trf(
                    l,
                    &format!("corridor.progress_{stage}"),
                    &[("n", &n), ("total", &total)],
                )),
            );
        }
        if ui
            .button(tr(l, "corridor.cancel"))
            .on_hover_text(tr(l, "corridor.cancel_tip"))
            .clicked()
        {
            st.cancel_corridor();
        }
        return;
    }
    let mut req = st.corridor_request;
    ui.horizontal(|ui| {
        ui.label(tr(l, "corridor.apoapsis"));
        ui.add(
            egui::DragValue::new(&mut req.apoapsis_km)
                .range(APOAPSIS_RANGE_KM.0..=APOAPSIS_RANGE_KM.1)
                .speed(10.0)
                .suffix(" km"),
        )
        .on_hover_text(tr(l, "corridor.apoapsis_tip"));
    });
    ui.horizontal(|ui| {
        ui.label(tr(l, "corridor.bracket"));
        let (lo, hi) = BRACKET_RANGE_DEG;
        for end in [&mut req.bracket_deg.0, &mut req.bracket_deg.1] {
            ui.add(
                egui::DragValue::new(end)
                    .range(lo..=hi)
                    .speed(0.1)
                    .suffix("°"),
            )
            .on_hover_text(tr(l, "corridor.bracket_tip"));
        }
    });
    if st.scenario.world.vehicle.lift_to_drag <= 0.0 {
        ui.horizontal(|ui| {
            ui.label(tr(l, "corridor.beta_ratio"));
            ui.add(
                egui::DragValue::new(&mut req.beta_ratio)
                    .range(BETA_RATIO_RANGE.0..=BETA_RATIO_RANGE.1)
                    .speed(0.05),
            )
            .on_hover_text(tr(l, "corridor.beta_ratio_tip"));
        });
    }
    st.corridor_request = req;
    if ui
        .button(tr(l, "corridor.start"))
        .on_hover_text(tr(l, "corridor.start_tip"))
        .clicked()
    {
        st.start_corridor(req);
    }
    if let Some(run) = &st.corridor {
        for line in result_lines(run, l) {
            ui.label(line);
        }
        ui.collapsing(tr(l, "corridor.equations"), |ui| {
            for line in tr(l, "corridor.equations_text").lines() {
                ui.label(RichText::new(line).monospace().small());
            }
        });
        if ui
            .button(tr(l, "corridor.back"))
            .on_hover_text(tr(l, "corridor.back_tip"))
            .clicked()
        {
            st.cancel_corridor();
        }
    }
}
