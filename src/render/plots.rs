//! The trajectory and heating plots (egui_plot, rendered by egui-wgpu): altitude–speed,
//! deceleration, heat flux and heat load against time, each able to overlay several curves.

use egui::Color32;
use egui_plot::{
    AxisHints, Legend, Line, LineStyle, MarkerShape, Plot, PlotPoint, PlotPoints, Points, Text,
    VLine,
};

use super::theme::Theme;
use crate::sim::trajectory::{Sample, Trajectory};
use crate::sim::units::{j_m2_to_j_cm2, m_to_km, w_m2_to_w_cm2};

/// How a curve is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveStyle {
    /// Solid (the current run).
    Solid,
    /// Dashed (a model variant or a pinned run).
    Dashed,
    /// Dotted (a closed form).
    Dotted,
}

/// One curve to overlay: a label and the samples it comes from.
#[derive(Debug, Clone)]
pub struct Curve {
    /// Legend label.
    pub label: String,
    /// Samples (evenly resampled for smooth lines).
    pub samples: Vec<Sample>,
    /// Line style.
    pub style: CurveStyle,
}

impl Curve {
    /// A curve of a trajectory, resampled to `n` points.
    pub fn of(label: impl Into<String>, traj: &Trajectory, style: CurveStyle, n: usize) -> Self {
        Self {
            label: label.into(),
            samples: traj.resample(n),
            style,
        }
    }
}

/// Which quantity a plot shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotKind {
    /// Altitude (km) against speed (km/s).
    AltitudeSpeed,
    /// Sensed deceleration (g) against time (s).
    Deceleration,
    /// Stagnation-point heat flux (W/cm²) against time (s).
    HeatFlux,
    /// Integrated heat load (J/cm²) against time (s).
    HeatLoad,
}

impl PlotKind {
    /// All four, in figure order.
    pub const ALL: [PlotKind; 4] = [
        Self::AltitudeSpeed,
        Self::Deceleration,
        Self::HeatFlux,
        Self::HeatLoad,
    ];

    /// Title above the plot.
    pub fn title(self) -> &'static str {
        match self {
            Self::AltitudeSpeed => "Altitude against speed",
            Self::Deceleration => "Deceleration",
            Self::HeatFlux => "Stagnation-point heat flux (Sutton–Graves)",
            Self::HeatLoad => "Heat load",
        }
    }

    /// Axis labels with units (x, y).
    pub fn axis_labels(self) -> (&'static str, &'static str) {
        match self {
            Self::AltitudeSpeed => ("speed (km/s)", "altitude (km)"),
            Self::Deceleration => ("time (s)", "deceleration (g)"),
            Self::HeatFlux => ("time (s)", "heat flux (W/cm²)"),
            Self::HeatLoad => ("time (s)", "heat load (J/cm²)"),
        }
    }

    /// Where the legend goes: a corner the curves of an entry leave free.
    pub fn legend_corner(self) -> egui_plot::Corner {
        match self {
            Self::AltitudeSpeed => egui_plot::Corner::LeftTop,
            Self::Deceleration | Self::HeatFlux => egui_plot::Corner::RightTop,
            Self::HeatLoad => egui_plot::Corner::RightBottom,
        }
    }

    /// The plotted point of a sample (edge units).
    pub fn point(self, s: &Sample) -> [f64; 2] {
        match self {
            Self::AltitudeSpeed => [m_to_km(s.speed_m_s), m_to_km(s.alt_m)],
            Self::Deceleration => [s.t_s, s.deceleration_g],
            Self::HeatFlux => [s.t_s, w_m2_to_w_cm2(s.heat_flux_w_m2)],
            Self::HeatLoad => [s.t_s, j_m2_to_j_cm2(s.heat_load_j_m2)],
        }
    }
}

/// A labelled point in a plot (a peak).
#[derive(Debug, Clone)]
pub struct PlotMarker {
    /// Label.
    pub label: String,
    /// Position (plot units).
    pub at: [f64; 2],
    /// Colour.
    pub color: Color32,
}

/// Everything one plot shows.
#[derive(Debug, Clone)]
pub struct PlotSpec {
    /// Which plot.
    pub kind: PlotKind,
    /// Curves, the first being the current run.
    pub curves: Vec<Curve>,
    /// Peak markers.
    pub markers: Vec<PlotMarker>,
    /// The current time's point on the first curve (a cursor).
    pub cursor: Option<[f64; 2]>,
    /// Whether this plot carries the legend (the curves are the same in every plot of a
    /// figure, so one legend serves them all).
    pub legend: bool,
}

/// Draws one plot of `size` (points) into `ui`.
pub fn show_plot(
    ui: &mut egui::Ui,
    id: impl std::hash::Hash + std::fmt::Debug,
    spec: &PlotSpec,
    theme: &Theme,
    size: egui::Vec2,
    interactive: bool,
) -> egui_plot::PlotResponse<()> {
    let (xl, yl) = spec.kind.axis_labels();
    let title_h = ui.text_style_height(&egui::TextStyle::Body) + ui.spacing().item_spacing.y;
    ui.vertical(|ui| {
        ui.label(
            egui::RichText::new(spec.kind.title())
                .strong()
                .color(theme.text),
        );
        let mut plot = Plot::new(id)
            .width(size.x)
            .height((size.y - title_h).max(40.0));
        if spec.legend {
            plot = plot.legend(
                Legend::default()
                    .position(spec.kind.legend_corner())
                    .background_alpha(0.85),
            );
        }
        plot
            // Tick labels fade in between the spacing bounds: keep them fully opaque.
            .custom_x_axes(vec![
                AxisHints::new_x().label(xl).label_spacing(22.0..=32.0),
            ])
            .custom_y_axes(vec![
                AxisHints::new_y().label(yl).label_spacing(20.0..=30.0),
            ])
            .include_y(0.0)
            .allow_drag(interactive)
            .allow_zoom(interactive)
            .allow_scroll(interactive)
            .allow_boxed_zoom(interactive)
            .allow_double_click_reset(interactive)
            .show(ui, |p| {
                for (i, c) in spec.curves.iter().enumerate() {
                    let color = theme.curves[i.min(theme.curves.len() - 1)];
                    let pts: Vec<[f64; 2]> = c.samples.iter().map(|s| spec.kind.point(s)).collect();
                    let style = match c.style {
                        CurveStyle::Solid => LineStyle::Solid,
                        CurveStyle::Dashed => LineStyle::Dashed { length: 8.0 },
                        CurveStyle::Dotted => LineStyle::Dotted { spacing: 5.0 },
                    };
                    let width = if i == 0 { 2.5 } else { 1.8 };
                    p.line(
                        Line::new(c.label.clone(), PlotPoints::from(pts))
                            .color(color)
                            .style(style)
                            .width(width),
                    );
                }
                // Labels of markers in the right part of the data extend to the left, so that
                // they stay inside the plot.
                let xs = spec
                    .curves
                    .iter()
                    .flat_map(|c| c.samples.iter().map(|s| spec.kind.point(s)[0]));
                let (x_lo, x_hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                    (lo.min(x), hi.max(x))
                });
                let x_mid = 0.5 * (x_lo + x_hi);
                for m in &spec.markers {
                    // Unnamed: the label is written beside the marker, not in the legend.
                    p.points(
                        Points::new("", PlotPoints::from(vec![m.at]))
                            .shape(MarkerShape::Diamond)
                            .radius(6.0)
                            .filled(true)
                            .color(m.color),
                    );
                    let (anchor, text) = if m.at[0] > x_mid {
                        (egui::Align2::RIGHT_BOTTOM, format!("{}  ", m.label))
                    } else {
                        (egui::Align2::LEFT_BOTTOM, format!("  {}", m.label))
                    };
                    p.text(
                        Text::new("", PlotPoint::new(m.at[0], m.at[1]), text)
                            .anchor(anchor)
                            .color(m.color),
                    );
                }
                if let Some(c) = spec.cursor {
                    if spec.kind != PlotKind::AltitudeSpeed {
                        p.vline(VLine::new("", c[0]).color(theme.current).width(1.5));
                    }
                    p.points(
                        Points::new("", PlotPoints::from(vec![c]))
                            .shape(MarkerShape::Circle)
                            .radius(5.0)
                            .filled(true)
                            .color(theme.current),
                    );
                }
            })
    })
    .inner
}
