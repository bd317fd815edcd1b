//! The figure: an egui layout of the globe (a wgpu paint callback) and the four plots, the same
//! picture in a window, a browser canvas or an offscreen PNG.

use crate::i18n::{Lang, model_in, name_in, planet_in, tr, trf};
use crate::words::StopReasonWords;
use std::sync::Arc;

use egui::{Color32, Pos2, Rect, Vec2};

use super::camera::OrbitCamera;
use super::camera_control::CameraPreset;
pub use super::descent_view::duration;
use super::descent_view::{descent_event_lines, descent_markers, descent_note};
use super::path_colour::PathQuantity;
use super::plots::{Curve, CurveStyle, PlotKind, PlotMarker, PlotSpec, Series, show_plot};
use super::scene::GlobeScene;
use super::theme::Theme;
use super::theory_view::{no_closed_form_note, theory_applies, theory_curve, theory_note};
use crate::sim::theory::report::TheoryReport;
use crate::sim::trajectory::{Peak, Sample, Summary, Trajectory};
use crate::sim::units::{j_m2_to_j_cm2, m_to_km, w_m2_to_w_cm2};

/// Which parts the figure shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum View {
    /// The globe alone.
    Globe,
    /// The four plots alone.
    Plots,
    /// Globe and plots side by side.
    #[default]
    All,
}

impl View {
    /// Parses `globe | plots | all`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "globe" => Some(Self::Globe),
            "plots" => Some(Self::Plots),
            "all" => Some(Self::All),
            _ => None,
        }
    }
}

/// Points per curve in the plots (resampled from the continuous output).
const CURVE_POINTS: usize = 300;

/// A figure ready to lay out.
#[derive(Clone)]
pub struct Figure {
    /// Heading: the scenario name.
    pub title: String,
    /// One line of key results.
    pub summary: String,
    /// The globe's content.
    pub scene: Arc<GlobeScene>,
    /// The globe's camera.
    pub camera: OrbitCamera,
    /// The four plots.
    pub plots: Vec<PlotSpec>,
    /// Which parts to show.
    pub view: View,
    /// Colours.
    pub theme: Theme,
    /// The planet's name (for the globe's caption).
    pub planet_name: String,
    /// The camera was framed automatically: widen it for views narrower than they are tall.
    pub auto_framed: bool,
    /// The preset the camera was framed by (the follow view moves with the cursor).
    pub camera_preset: CameraPreset,
    /// The globe's caption, when the view needs another than the planet, exaggeration and grid
    /// (a landing area seen from close by).
    pub globe_caption: Option<String>,
    /// The language of the figure's words.
    pub lang: Lang,
}

impl Figure {
    /// The figure of `traj` (the current run) with `overlays` (label, trajectory) dashed beside
    /// it, and a cursor at `time_s`: the default four plots, no closed form.
    pub fn new(
        traj: &Trajectory,
        overlays: &[(String, &Trajectory)],
        time_s: Option<f64>,
        view: View,
        theme: Theme,
    ) -> Self {
        Self::with_options(
            traj,
            overlays,
            time_s,
            view,
            theme,
            &FigureOptions::default(),
        )
    }

    /// The figure with a choice of plots and the closed form overlaid (`options`).
    pub fn with_options(
        traj: &Trajectory,
        overlays: &[(String, &Trajectory)],
        time_s: Option<f64>,
        view: View,
        theme: Theme,
        options: &FigureOptions,
    ) -> Self {
        let lang = options.lang;
        let mut scene = GlobeScene::with_exaggeration(traj, time_s, options.exaggeration, lang);
        scene.colour_by(traj, options.colour_by, lang);
        let camera = options.camera.camera(&scene.path, scene.vehicle);
        let current = Curve::of(
            trf(
                lang,
                "figure.run_label",
                &[
                    ("name", &name_in(lang, &traj.name)),
                    ("model", &model_in(lang, traj.world.model.id())),
                ],
            ),
            traj,
            CurveStyle::Solid,
            CURVE_POINTS,
        );
        let theory_curve = options
            .theory
            .as_ref()
            .filter(|r| r.closed_form.is_some())
            .map(|r| theory_curve(r, &current, theme.theory, lang));
        let mut curves = vec![current.clone()];
        for (label, t) in overlays {
            curves.push(Curve::of(
                label.clone(),
                t,
                CurveStyle::Dashed,
                CURVE_POINTS,
            ));
        }
        // Fixed colours, so a curve keeps its colour in plots with and without the closed form.
        for (i, c) in curves.iter_mut().enumerate() {
            c.color = Some(theme.curves[i.min(theme.curves.len() - 1)]);
        }
        let s = &traj.summary;
        let cursor_sample = time_s.and_then(|t| traj.sample_at(t.clamp(0.0, s.final_sample.t_s)));
        // The entry's phases mean nothing to an ascent.
        let bands = if traj.world.ascent.is_some() {
            Vec::new()
        } else {
            traj.phase_bands()
        };
        let plots_list = if options.plots.is_empty() {
            PlotKind::defaults_for(traj)
        } else {
            options.plots.clone()
        };
        let log_time = options
            .log_time
            .unwrap_or_else(|| PlotKind::log_time_for(traj));
        let mut events = descent_event_lines(traj, lang);
        events.extend(super::ascent_view::ascent_event_lines(traj, lang));
        events.extend(super::guidance_view::guidance_event_lines(traj, lang));
        let budget = traj.delta_v_budget();
        let descent = (!traj.world.descent.is_empty()).then(|| traj.descent_report());
        // The legend goes on the first plot with curves and room for it (an ascent's mass plot,
        // whose curves fall away from its top right corner).
        let first_overlay_plot = plots_list
            .iter()
            .position(|k| traj.world.ascent.is_some() && *k == PlotKind::Mass)
            .or_else(|| {
                plots_list.iter().position(|k| {
                    !matches!(
                        k,
                        PlotKind::Terms | PlotKind::AltitudeDownrange | PlotKind::DeltaVBudget
                    )
                })
            })
            .unwrap_or(0);
        let v0 = current.start_speed_m_s;
        let point =
            |kind: PlotKind, x: &Sample| kind.point_on(x, &traj.nondimensional(x), v0, log_time);
        let first_theory_plot = plots_list.iter().position(|&k| theory_applies(k));
        let plots = plots_list
            .iter()
            .enumerate()
            .map(|(index, &kind)| {
                let mut markers: Vec<PlotMarker> = plot_peaks(kind, s, &theme, lang)
                    .into_iter()
                    .filter(|(_, p, _)| p.value > 0.0)
                    .filter_map(|(label, p, color)| {
                        let mut at = point(kind, &traj.sample_at(p.t_s)?)?;
                        // A peak at a discontinuity (a burnout) sits on its own value, not on
                        // the sample after the jump.
                        match kind {
                            PlotKind::Deceleration | PlotKind::Acceleration => at[1] = p.value,
                            PlotKind::DynamicPressure => at[1] = p.value / 1e3,
                            _ => {}
                        }
                        Some(PlotMarker { label, at, color })
                    })
                    .collect();
                if let Some(r) = &descent {
                    markers.extend(descent_markers(kind, traj, r, &theme, &point, lang));
                }
                markers.extend(super::ascent_view::ascent_markers(
                    kind, traj, &theme, &point, lang,
                ));
                let mut plot_curves = match kind {
                    PlotKind::Terms => term_curves(&current, &theme, lang),
                    _ => curves.clone(),
                };
                let mut note = None;
                if let (Some(tc), Some(rep)) = (&theory_curve, &options.theory)
                    && theory_applies(kind)
                {
                    plot_curves.insert(1, tc.clone());
                    note = theory_note(rep, kind, lang);
                } else if let Some(rep) = &options.theory
                    && Some(index) == first_theory_plot
                {
                    // Asked for, but outside every closed form's domain: say why, once.
                    note = no_closed_form_note(rep, lang);
                }
                if let Some(r) = &descent
                    && let Some(line) = descent_note(kind, traj, r, lang)
                {
                    note = Some(note.map_or(line.clone(), |n| format!("{n} · {line}")));
                }
                if let Some(line) =
                    super::ascent_view::ascent_note(kind, traj, budget.as_ref(), lang)
                {
                    note = Some(note.map_or(line.clone(), |n| format!("{n} · {line}")));
                }
                if let Some(extra) =
                    super::ascent_view::ascent_series(kind, &current, theme.theory, lang)
                {
                    plot_curves.insert(1, extra);
                }
                if let Some(extra) =
                    super::guidance_view::guidance_series(kind, traj, &current, theme.theory, lang)
                {
                    plot_curves.insert(1, extra);
                }
                if let Some(line) = super::guidance_view::guidance_note(kind, traj, lang) {
                    note = Some(note.map_or(line.clone(), |n| format!("{n} · {line}")));
                }
                if kind == PlotKind::HeatFlux && s.peak_heat_flux_dkr.value > 0.0 {
                    let mut dkr = current.clone();
                    dkr.label = "Detra–Kemp–Riddell".into();
                    dkr.series = Series::DetraKempRiddell;
                    dkr.style = CurveStyle::Dotted;
                    dkr.color = Some(theme.heating);
                    plot_curves.push(dkr);
                    // Named under the title: this plot's own curve is in no other legend.
                    let line = trf(
                        lang,
                        "figure.dkr_note",
                        &[(
                            "q",
                            &format!("{:.0}", w_m2_to_w_cm2(s.peak_heat_flux_dkr.value)),
                        )],
                    );
                    note = Some(note.map_or(line.clone(), |n| format!("{n} · {line}")));
                }
                PlotSpec {
                    lang,
                    kind,
                    curves: plot_curves,
                    markers,
                    cursor: cursor_sample.as_ref().and_then(|x| point(kind, x)),
                    legend: index == first_overlay_plot || kind == PlotKind::Terms,
                    note,
                    bands: if kind.time_axis() {
                        bands.clone()
                    } else {
                        Vec::new()
                    },
                    events: if kind.time_axis() {
                        events.clone()
                    } else {
                        Vec::new()
                    },
                    log_time,
                    budget: (kind == PlotKind::DeltaVBudget).then_some(budget).flatten(),
                    mc: None,
                    corridor: None,
                    points_cache: Default::default(),
                }
            })
            .collect();
        let ending = match traj.touchdown() {
            Some(td) => trf(
                lang,
                "figure.touchdown",
                &[
                    ("place", &super::scene::coordinates(td.lat_rad, td.lon_rad)),
                    ("v", &format!("{:.1}", td.speed_m_s)),
                    ("after", &duration(td.t_s)),
                ],
            ),
            None => traj.stop_reason.describe_in(lang),
        };
        let (planet, model) = (
            planet_in(lang, &traj.world.planet),
            model_in(lang, traj.world.model.id()),
        );
        let summary = if traj.world.ascent.is_some() {
            super::ascent_view::ascent_summary(traj, lang)
        } else if s.peak_heat_flux.value > 0.0 {
            trf(
                lang,
                "figure.summary_entry",
                &[
                    ("planet", &planet),
                    ("model", &model),
                    ("g", &format!("{:.1}", s.peak_deceleration.value)),
                    (
                        "g_alt",
                        &format!("{:.1}", m_to_km(s.peak_deceleration.alt_m)),
                    ),
                    (
                        "q",
                        &format!("{:.0}", w_m2_to_w_cm2(s.peak_heat_flux.value)),
                    ),
                    ("q_alt", &format!("{:.1}", m_to_km(s.peak_heat_flux.alt_m))),
                    ("load", &format!("{:.0}", j_m2_to_j_cm2(s.heat_load_j_m2))),
                    ("ending", &ending),
                ],
            )
        } else {
            // An airless powered descent: no heating to report.
            trf(
                lang,
                "figure.summary_airless",
                &[
                    ("planet", &planet),
                    ("model", &model),
                    ("g", &format!("{:.2}", s.peak_deceleration.value)),
                    ("ending", &ending),
                ],
            )
        };
        Self {
            title: name_in(lang, &traj.name),
            summary,
            scene: Arc::new(scene),
            camera,
            plots,
            view,
            theme,
            auto_framed: true,
            camera_preset: options.camera,
            planet_name: planet_in(lang, &traj.world.planet).to_string(),
            lang,
            globe_caption: None,
        }
    }

    /// Moves the time cursor to `time_s` on the plots and the globe (`traj` is the figure's
    /// current run), without rebuilding the curves.
    pub fn set_time(&mut self, traj: &Trajectory, time_s: f64) {
        let Some(x) = traj.sample_at(time_s) else {
            return;
        };
        let nd = traj.nondimensional(&x);
        let v0 = traj.samples.first().map_or(1.0, |s| s.speed_m_s);
        for p in &mut self.plots {
            p.cursor = p.kind.point_on(&x, &nd, v0, p.log_time);
        }
        let scene = Arc::make_mut(&mut self.scene);
        scene.set_current(traj, time_s);
        if self.auto_framed && self.camera_preset == CameraPreset::Follow {
            self.camera = CameraPreset::Follow.camera(&scene.path, scene.vehicle);
        }
    }

    /// Lays the figure out in `ui` (its whole available rectangle).
    pub fn ui(&self, ui: &mut egui::Ui) {
        ui.visuals_mut().override_text_color = Some(self.theme.text);
        egui::Panel::top("figure_title").show(ui, |ui| {
            ui.add_space(2.0);
            ui.label(egui::RichText::new(&self.title).heading().strong());
            ui.label(&self.summary);
            ui.add_space(2.0);
        });
        egui::CentralPanel::default().show(ui, |ui| {
            let full = ui.available_rect_before_wrap();
            match self.view {
                View::Globe => self.globe_ui(ui, full),
                View::Plots => self.plots_ui(ui, full),
                View::All => {
                    let split = full.left() + full.width() * 0.48;
                    let (left, right) = (
                        Rect::from_min_max(full.min, Pos2::new(split - 4.0, full.max.y)),
                        Rect::from_min_max(Pos2::new(split + 4.0, full.min.y), full.max),
                    );
                    self.globe_ui(ui, left);
                    self.plots_ui(ui, right);
                }
            }
        });
    }

    /// The 2×2 grid of plots in `rect`.
    fn plots_ui(&self, ui: &mut egui::Ui, rect: Rect) {
        let gap = 10.0;
        let n = self.plots.len().max(1);
        let cols = if n == 1 { 1 } else { 2 };
        let rows = n.div_ceil(cols);
        let cell = Vec2::new(
            (rect.width() - gap * (cols - 1) as f32) / cols as f32,
            (rect.height() - gap * (rows - 1) as f32) / rows as f32,
        );
        for (i, spec) in self.plots.iter().enumerate() {
            let (row, col) = (i / cols, i % cols);
            let min =
                rect.min + Vec2::new(col as f32 * (cell.x + gap), row as f32 * (cell.y + gap));
            let r = Rect::from_min_size(min, cell);
            let mut child = ui.new_child(egui::UiBuilder::new().max_rect(r));
            show_plot(
                &mut child,
                ("figure_plot", i),
                spec,
                &self.theme,
                cell,
                false,
            );
        }
    }
}

/// What the figure shows besides the runs: which plots and the closed form.
#[derive(Debug, Clone, Default)]
pub struct FigureOptions {
    /// The plots, in order (empty: the default four).
    pub plots: Vec<PlotKind>,
    /// The closed form to overlay (dotted), with its difference written on the plot.
    pub theory: Option<TheoryReport>,
    /// Time plots on a log time axis; `None`: when the run's canopy descent lasts more than
    /// twice its entry.
    pub log_time: Option<bool>,
    /// Where the globe's camera looks from.
    pub camera: CameraPreset,
    /// What colours the trajectory on the globe (with a colour bar).
    pub colour_by: PathQuantity,
    /// The altitude exaggeration of the globe's trajectory (`None`: a round factor chosen
    /// for the flight, written on the figure either way).
    pub exaggeration: Option<f32>,
    /// The language of the figure's words (titles, axes, markers, bands, the summary line).
    pub lang: Lang,
}

/// The peaks marked on a plot of `kind`: label, peak, colour.
fn plot_peaks<'a>(
    kind: PlotKind,
    s: &'a Summary,
    theme: &Theme,
    lang: Lang,
) -> Vec<(String, &'a Peak, Color32)> {
    let flux = |p: &Peak| {
        trf(
            lang,
            "figure.peak_q",
            &[("q", &format!("{:.0}", w_m2_to_w_cm2(p.value)))],
        )
    };
    let g = || {
        (
            trf(
                lang,
                "figure.peak_g",
                &[("g", &format!("{:.1}", s.peak_deceleration.value))],
            ),
            &s.peak_deceleration,
            theme.deceleration,
        )
    };
    let q = |p: &'a Peak| (flux(p), p, theme.heating);
    match kind {
        PlotKind::AltitudeSpeed => vec![q(&s.peak_heat_flux), g()],
        PlotKind::Deceleration | PlotKind::Acceleration => vec![g()],
        PlotKind::HeatFlux => vec![q(&s.peak_heat_flux)],
        PlotKind::RadiativeHeatFlux => vec![q(&s.peak_radiative_heat_flux)],
        PlotKind::TotalHeatFlux => vec![q(&s.peak_total_heat_flux)],
        PlotKind::DynamicPressure => vec![(
            trf(
                lang,
                "figure.max_q",
                &[("q", &format!("{:.1}", s.peak_dynamic_pressure.value / 1e3))],
            ),
            &s.peak_dynamic_pressure,
            theme.deceleration,
        )],
        _ => Vec::new(),
    }
}

/// One curve per acceleration term of the current run.
fn term_curves(current: &Curve, theme: &Theme, lang: Lang) -> Vec<Curve> {
    let names = [
        "figure.term.lift",
        "figure.term.drag",
        "figure.term.gravity",
        "figure.term.centrifugal",
        "figure.term.coriolis",
        "figure.term.transport",
    ]
    .map(|k| tr(lang, k));
    let colors = [
        theme.curves[0],
        theme.heating,
        theme.curves[2],
        theme.curves[1],
        theme.deceleration,
        theme.theory,
    ];
    (0..6)
        .map(|i| {
            let mut c = current.clone();
            c.label = names[i].to_string();
            c.series = Series::Term(i);
            c.color = Some(colors[i]);
            c.style = CurveStyle::Solid;
            c
        })
        .collect()
}
