//! A figure's plots, built from one run: for each plot kind its curves (the run, the overlays,
//! the closed form and the companions of an ascent or a guided entry), its peak and event
//! markers, the note under its title, its phase bands and its cursor.

use crate::i18n::{Lang, model_in, name_in, tr, trf};

use egui::Color32;

use super::descent_view::{descent_event_lines, descent_markers, descent_note};
use super::figure::FigureOptions;
use super::plots::{Curve, CurveStyle, PlotKind, PlotMarker, PlotSpec, Series};
use super::theme::Theme;
use super::theory_view::{no_closed_form_note, theory_applies, theory_curve, theory_note};
use crate::sim::ascent::DeltaVBudget;
use crate::sim::descent::DescentReport;
use crate::sim::phases::PhaseBand;
use crate::sim::trajectory::{Peak, Sample, Summary, Trajectory};
use crate::sim::units::w_m2_to_w_cm2;

/// Points per curve (the plots resample the run to this many).
const CURVE_POINTS: usize = 300;

/// The plots of a figure of `traj` with `overlays` dashed beside it, the cursor at `time_s`.
pub(super) fn figure_plots(
    traj: &Trajectory,
    overlays: &[(String, &Trajectory)],
    time_s: Option<f64>,
    theme: &Theme,
    options: &FigureOptions,
) -> Vec<PlotSpec> {
    let run = RunPlots::new(traj, overlays, time_s, theme, options);
    run.kinds
        .iter()
        .enumerate()
        .map(|(index, &kind)| run.plot(index, kind))
        .collect()
}

/// What every plot of one figure shares: the run's curves, its events, bands and reports.
struct RunPlots<'a> {
    traj: &'a Trajectory,
    theme: &'a Theme,
    options: &'a FigureOptions,
    lang: Lang,
    /// The plots, in order.
    kinds: Vec<PlotKind>,
    /// The current run's curve (solid).
    current: Curve,
    /// The current run and the overlays, in their fixed colours.
    curves: Vec<Curve>,
    /// The closed form's curve, where the report has one.
    theory_curve: Option<Curve>,
    descent: Option<DescentReport>,
    budget: Option<DeltaVBudget>,
    /// The entry's phases (none for an ascent).
    bands: Vec<PhaseBand>,
    /// The event lines on the time plots (time s, label).
    events: Vec<(f64, String)>,
    cursor_sample: Option<Sample>,
    log_time: bool,
    /// The plot that carries the legend.
    legend_index: usize,
    /// The first plot a closed form could be drawn on (where "no closed form" is said once).
    first_theory_plot: Option<usize>,
}

impl<'a> RunPlots<'a> {
    fn new(
        traj: &'a Trajectory,
        overlays: &[(String, &Trajectory)],
        time_s: Option<f64>,
        theme: &'a Theme,
        options: &'a FigureOptions,
    ) -> Self {
        let lang = options.lang;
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
        let kinds = if options.plots.is_empty() {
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
        let legend_index = legend_plot(traj, &kinds);
        let first_theory_plot = kinds.iter().position(|&k| theory_applies(k));
        Self {
            traj,
            theme,
            options,
            lang,
            current,
            curves,
            theory_curve,
            descent: (!traj.world.descent.is_empty()).then(|| traj.descent_report()),
            budget: traj.delta_v_budget(),
            bands,
            events,
            cursor_sample,
            log_time,
            legend_index,
            first_theory_plot,
            kinds,
        }
    }

    /// A sample's point on a plot of `kind`.
    fn point(&self, kind: PlotKind, x: &Sample) -> Option<[f64; 2]> {
        kind.point_on(
            x,
            &self.traj.nondimensional(x),
            self.current.start_speed_m_s,
            self.log_time,
        )
    }

    /// The plot at `index`, of `kind`.
    fn plot(&self, index: usize, kind: PlotKind) -> PlotSpec {
        let (curves, note) = self.curves_and_note(index, kind);
        let on_time_axis = kind.time_axis();
        PlotSpec {
            lang: self.lang,
            kind,
            curves,
            markers: self.markers(kind),
            cursor: self
                .cursor_sample
                .as_ref()
                .and_then(|x| self.point(kind, x)),
            legend: index == self.legend_index || kind == PlotKind::Terms,
            note,
            bands: if on_time_axis {
                self.bands.clone()
            } else {
                Vec::new()
            },
            events: if on_time_axis {
                self.events.clone()
            } else {
                Vec::new()
            },
            log_time: self.log_time,
            budget: (kind == PlotKind::DeltaVBudget)
                .then_some(self.budget)
                .flatten(),
            mc: None,
            corridor: None,
            points_cache: Default::default(),
            title: None,
        }
    }

    /// The peaks, the descent's and the ascent's markers on a plot of `kind`.
    fn markers(&self, kind: PlotKind) -> Vec<PlotMarker> {
        let (traj, theme, lang) = (self.traj, self.theme, self.lang);
        let point = |k: PlotKind, x: &Sample| self.point(k, x);
        let mut markers: Vec<PlotMarker> = plot_peaks(kind, &traj.summary, theme, lang)
            .into_iter()
            .filter(|(_, p, _)| p.value > 0.0)
            .filter_map(|(label, p, color)| {
                let mut at = point(kind, &traj.sample_at(p.t_s)?)?;
                // A peak at a discontinuity (a burnout) sits on its own value, not on the
                // sample after the jump.
                match kind {
                    PlotKind::Deceleration | PlotKind::Acceleration => at[1] = p.value,
                    PlotKind::DynamicPressure => at[1] = p.value / 1e3,
                    _ => {}
                }
                Some(PlotMarker { label, at, color })
            })
            .collect();
        if let Some(r) = &self.descent {
            markers.extend(descent_markers(kind, traj, r, theme, &point, lang));
        }
        markers.extend(super::ascent_view::ascent_markers(
            kind, traj, theme, &point, lang,
        ));
        markers
    }

    /// The curves of a plot of `kind` (the run, the closed form and the companions in second
    /// place, the Detra–Kemp–Riddell flux last) and the note under its title.
    fn curves_and_note(&self, index: usize, kind: PlotKind) -> (Vec<Curve>, Option<String>) {
        let (traj, theme, lang) = (self.traj, self.theme, self.lang);
        let mut plot_curves = match kind {
            PlotKind::Terms => term_curves(&self.current, theme, lang),
            _ => self.curves.clone(),
        };
        let mut note = None;
        let mut add_note = |line: String| {
            note = Some(
                note.take()
                    .map_or(line.clone(), |n| format!("{n} · {line}")),
            );
        };
        if let (Some(tc), Some(rep)) = (&self.theory_curve, &self.options.theory)
            && theory_applies(kind)
        {
            plot_curves.insert(1, tc.clone());
            if let Some(line) = theory_note(rep, kind, lang) {
                add_note(line);
            }
        } else if let Some(rep) = &self.options.theory
            && Some(index) == self.first_theory_plot
        {
            // Asked for, but outside every closed form's domain: say why, once.
            if let Some(line) = no_closed_form_note(rep, lang) {
                add_note(line);
            }
        }
        if let Some(r) = &self.descent
            && let Some(line) = descent_note(kind, traj, r, lang)
        {
            add_note(line);
        }
        if let Some(line) = super::ascent_view::ascent_note(kind, traj, self.budget.as_ref(), lang)
        {
            add_note(line);
        }
        if let Some(extra) =
            super::ascent_view::ascent_series(kind, &self.current, theme.theory, lang)
        {
            plot_curves.insert(1, extra);
        }
        if let Some(extra) =
            super::guidance_view::guidance_series(kind, traj, &self.current, theme.theory, lang)
        {
            plot_curves.insert(1, extra);
        }
        if let Some(line) = super::guidance_view::guidance_note(kind, traj, lang) {
            add_note(line);
        }
        let s = &traj.summary;
        if kind == PlotKind::HeatFlux && s.peak_heat_flux_dkr.value > 0.0 {
            let mut dkr = self.current.clone();
            dkr.label = "Detra–Kemp–Riddell".into();
            dkr.series = Series::DetraKempRiddell;
            dkr.style = CurveStyle::Dotted;
            dkr.color = Some(theme.heating);
            plot_curves.push(dkr);
            // Named under the title: this plot's own curve is in no other legend.
            add_note(trf(
                lang,
                "figure.dkr_note",
                &[(
                    "q",
                    &format!("{:.0}", w_m2_to_w_cm2(s.peak_heat_flux_dkr.value)),
                )],
            ));
        }
        (plot_curves, note)
    }
}

/// The plot that carries the legend: the first with curves and room for it (an ascent's mass
/// plot, whose curves fall away from its top right corner).
fn legend_plot(traj: &Trajectory, kinds: &[PlotKind]) -> usize {
    kinds
        .iter()
        .position(|k| traj.world.ascent.is_some() && *k == PlotKind::Mass)
        .or_else(|| {
            kinds.iter().position(|k| {
                !matches!(
                    k,
                    PlotKind::Terms | PlotKind::AltitudeDownrange | PlotKind::DeltaVBudget
                )
            })
        })
        .unwrap_or(0)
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
