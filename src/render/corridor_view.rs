//! The aerocapture corridor's figure (`edla corridor --png`): the exit apoapsis and the peak
//! deceleration against the entry flight-path angle for full lift down and full lift up (or
//! the two drag configurations), the target apoapsis as a line and the corridor shaded between
//! its limits; beside them the two limit passes' altitude against speed and deceleration.

use egui_plot::{HLine, Line, LineStyle, PlotPoints, PlotUi, Polygon, VLine};

use super::figure::{Figure, FigureOptions};
use super::plots::{PlotKind, PlotSpec};
use super::{Theme, View};
use crate::i18n::{Lang, tr, trf};
use crate::sim::aerocapture::{Corridor, CorridorMode, CorridorSweep};
use crate::sim::scenario::Scenario;
use crate::sim::units::{m_to_km, rad_to_deg};

/// What a corridor plot draws (degrees on x).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CorridorPlotData {
    /// The overshoot configuration's curve (full lift down, or the full drag), then the
    /// undershoot one's: (legend label, points); a pass that never leaves breaks the line.
    pub series: Vec<(String, Vec<[f64; 2]>)>,
    /// The target apoapsis (km), drawn as a line on the apoapsis plot.
    pub target: Option<f64>,
    /// The corridor's limits (deg): shaded between.
    pub limits: (f64, f64),
    /// The plot's y range (the band's height).
    pub y_range: (f64, f64),
    /// The plot's x range (deg).
    pub x_range: (f64, f64),
}

/// Draws a corridor plot.
pub fn draw_corridor(p: &mut PlotUi<'_>, d: &CorridorPlotData, theme: &Theme, lang: Lang) {
    let (lo, hi) = (d.limits.0.min(d.limits.1), d.limits.0.max(d.limits.1));
    let (y0, y1) = d.y_range;
    p.polygon(
        Polygon::new(
            tr(lang, "figure.corridor.band"),
            PlotPoints::from(vec![[lo, y0], [hi, y0], [hi, y1], [lo, y1]]),
        )
        .fill_color(theme.curves[2].gamma_multiply(0.18))
        // No outline, but the band's colour for its legend entry (egui_plot's legend takes
        // the stroke's colour, and picks one of its own for a colourless stroke).
        .stroke(egui::Stroke::new(0.0, theme.curves[2])),
    );
    for x in [lo, hi] {
        p.vline(
            VLine::new("", x)
                .color(theme.curves[2])
                .style(LineStyle::Dashed { length: 5.0 })
                .width(1.2),
        );
    }
    if let Some(t) = d.target {
        p.hline(
            HLine::new(tr(lang, "figure.corridor.target"), t)
                .color(theme.stop)
                .style(LineStyle::Dashed { length: 8.0 })
                .width(1.5),
        );
    }
    for (i, (label, pts)) in d.series.iter().enumerate() {
        let colour = theme.curves[if i == 0 { 4 } else { 0 }];
        let stretches = pts.split(|q| q[1].is_nan()).filter(|s| !s.is_empty());
        for (k, s) in stretches.enumerate() {
            p.line(
                Line::new(
                    if k == 0 { label.clone() } else { String::new() },
                    PlotPoints::from(s.to_vec()),
                )
                .color(colour)
                .width(2.2),
            );
        }
    }
}

impl Figure {
    /// The corridor's figure of `base` (its found corridor `c`, searched in `bracket_rad`):
    /// its sweep flown at once (the app flies it in slices and calls [`Figure::corridor_of`]).
    pub fn corridor(
        base: &Scenario,
        c: &Corridor,
        bracket_rad: (f64, f64),
        theme: Theme,
        lang: Lang,
    ) -> Figure {
        let mut s = CorridorSweep::new(base, c, bracket_rad);
        while !s.done() {
            s.step();
        }
        Figure::corridor_of(&base.name, &s, theme, lang)
    }

    /// The corridor's figure from its flown sweep `s` (of the scenario named `name`): the exit
    /// apoapsis about the corridor and the peak g across the bracket, for both limits'
    /// configurations, and the two limit passes' plots.
    pub fn corridor_of(name: &str, s: &CorridorSweep, theme: Theme, lang: Lang) -> Figure {
        let c = &s.corridor;
        let (steep, shallow) = s.bracket_rad;
        let window = s.window_rad;
        let in_window = |x: f64| (window.0..=window.1).contains(&x);
        let (over_label, under_label) = match c.mode {
            CorridorMode::Lift => (
                tr(lang, "figure.corridor.lift_down").to_string(),
                tr(lang, "figure.corridor.lift_up").to_string(),
            ),
            CorridorMode::DragModulation { beta_ratio } => (
                tr(lang, "figure.corridor.beta").to_string(),
                trf(lang, "figure.corridor.beta_ratio", &[("r", &beta_ratio)]),
            ),
        };
        let target_km = m_to_km(c.target_apoapsis_m);
        // Apoapses drawn up to 3 × the target (an escape is off the top).
        let top = 3.0 * target_km;
        let mut apo = Vec::new();
        let mut peak_g = Vec::new();
        for (k, label) in [&over_label, &under_label].into_iter().enumerate() {
            let mut a = Vec::with_capacity(s.passes[k].len());
            let mut g = Vec::with_capacity(s.passes[k].len());
            for pass in &s.passes[k] {
                let x = rad_to_deg(pass.flight_path_rad);
                let y = m_to_km(pass.exit.apoapsis_m());
                if in_window(pass.flight_path_rad) {
                    a.push([
                        x,
                        if y.is_finite() && y <= top {
                            y
                        } else {
                            f64::NAN
                        },
                    ]);
                }
                g.push([x, pass.peak_deceleration_g]);
            }
            apo.push((label.clone(), a));
            peak_g.push((label.clone(), g));
        }
        let limits = (
            rad_to_deg(c.overshoot.flight_path_rad),
            rad_to_deg(c.undershoot.flight_path_rad),
        );
        let g_top = peak_g
            .iter()
            .flat_map(|(_, v)| v.iter().map(|q| q[1]))
            .fold(0.0, f64::max);
        let options = FigureOptions {
            plots: vec![PlotKind::AltitudeSpeed, PlotKind::Deceleration],
            lang,
            ..Default::default()
        };
        let [Some(over), Some(under)] = &s.limit_runs else {
            unreachable!("a corridor figure is drawn from a finished sweep");
        };
        let mut fig = Figure::with_options(
            under,
            &[(format!("{over_label} ({:.3}°)", limits.0), over)],
            None,
            View::Plots,
            theme,
            &options,
        );
        if let Some(first) = fig.plots.first_mut() {
            first.curves[0].label = format!("{under_label} ({:.3}°)", limits.1);
        }
        for p in &mut fig.plots {
            if let Some(c0) = p.curves.first_mut() {
                c0.label = format!("{under_label} ({:.3}°)", limits.1);
            }
        }
        let spec = |kind: PlotKind, data: CorridorPlotData, note: Option<String>| PlotSpec {
            lang,
            kind,
            curves: Vec::new(),
            markers: Vec::new(),
            cursor: None,
            legend: true,
            note,
            bands: Vec::new(),
            events: Vec::new(),
            log_time: false,
            budget: None,
            mc: None,
            corridor: Some(data),
            points_cache: Default::default(),
            title: None,
        };
        let width = rad_to_deg(c.width_rad());
        let mut plots = vec![
            spec(
                PlotKind::CorridorApoapsis,
                CorridorPlotData {
                    series: apo,
                    target: Some(target_km),
                    limits,
                    y_range: (0.0, top),
                    x_range: (rad_to_deg(window.0), rad_to_deg(window.1)),
                },
                Some(trf(
                    lang,
                    "figure.corridor.note",
                    &[
                        ("over", &format!("{:.4}", limits.0)),
                        ("under", &format!("{:.4}", limits.1)),
                        ("width", &format!("{width:.4}")),
                        ("apo", &format!("{target_km:.0}")),
                    ],
                )),
            ),
            spec(
                PlotKind::CorridorPeakG,
                CorridorPlotData {
                    series: peak_g,
                    target: None,
                    limits,
                    y_range: (0.0, 1.1 * g_top),
                    x_range: (rad_to_deg(steep), rad_to_deg(shallow)),
                },
                Some(trf(
                    lang,
                    "figure.corridor.g_note",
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
                )),
            ),
        ];
        plots.append(&mut fig.plots);
        fig.plots = plots;
        fig.title = trf(lang, "figure.corridor.title", &[("name", &name)]);
        fig.summary = trf(
            lang,
            "figure.corridor.summary",
            &[
                ("apo", &format!("{target_km:.0}")),
                ("over", &format!("{:.4}", limits.0)),
                ("under", &format!("{:.4}", limits.1)),
                ("width", &format!("{width:.4}")),
            ],
        );
        fig
    }
}
