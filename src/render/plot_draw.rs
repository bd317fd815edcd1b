//! Drawing one plot of the catalogue with egui_plot: its title and note, axes with units (log
//! ticks where the values are logarithms), the bands and event lines, the curves, the peak
//! markers, the cursor; the waterfall and the Monte Carlo plots draw their own content.

use egui_plot::{
    AxisHints, Legend, Line, LineStyle, MarkerShape, Plot, PlotPoint, PlotPoints, Points, Text,
    VLine, uniform_grid_spacer,
};

use super::plot_layout;
use super::plot_marks::{draw_bands, draw_events};
use super::plots::{CurveStyle, PlotKind, PlotSpec, log_tick};
use super::theme::Theme;
use crate::sim::units::m_to_km;

/// Draws one plot of `size` (points) into `ui`.
pub fn show_plot(
    ui: &mut egui::Ui,
    id: impl std::hash::Hash + std::fmt::Debug,
    spec: &PlotSpec,
    theme: &Theme,
    size: egui::Vec2,
    interactive: bool,
) -> egui_plot::PlotResponse<()> {
    let title_h = title_height(ui, spec, size.x);
    ui.vertical(|ui| {
        ui.label(
            egui::RichText::new(spec.title_text())
                .strong()
                .color(theme.text),
        );
        if let Some(n) = &spec.note {
            ui.label(egui::RichText::new(n).small().color(theme.text));
        }
        let curve_points = spec.curve_points();
        let extent = DataExtent::of(spec, curve_points);
        let plot_h = (size.y - title_h).max(40.0);
        // The event labels' widths (the plot places them so that neighbours do not overlap).
        let event_px: Vec<f32> = spec
            .events
            .iter()
            .map(|(_, l)| plot_layout::widest_px(ui, std::slice::from_ref(l)))
            .collect();
        let plot = Plot::new(id).width(size.x).height(plot_h);
        let (plot, mut y_includes) = frame_of_kind(plot, spec, extent.y);
        let y_data = y_includes
            .iter()
            .fold(extent.y, |(a, b), &v| (a.min(v), b.max(v)));
        let (plot, axes) = axes_and_grid(ui, plot, spec, extent.x, y_data);
        let plot = with_legend(
            ui,
            plot,
            LegendRoom {
                spec,
                theme,
                size,
                plot_h,
                y_axis_w: axes.y_axis_w,
                curve_points,
                x_range: extent.x,
                y_data,
            },
            &mut y_includes,
        );
        let mut plot = plot;
        for v in y_includes {
            plot = plot.include_y(v);
        }
        plot
            // Tick labels fade in between the spacing bounds: keep them fully opaque.
            .custom_x_axes(vec![axes.x])
            .custom_y_axes(vec![axes.y])
            .allow_drag(interactive)
            .allow_zoom(interactive)
            .allow_scroll(interactive)
            .allow_boxed_zoom(interactive)
            .allow_double_click_reset(interactive)
            .show(ui, |p| {
                if spec.kind == PlotKind::DeltaVBudget {
                    if let Some(b) = &spec.budget {
                        super::waterfall::draw_waterfall(p, b, theme, spec.lang);
                    }
                    return;
                }
                if let Some(d) = &spec.mc {
                    super::montecarlo_view::draw_mc(p, spec.kind, d, theme, spec.lang);
                    return;
                }
                if let Some(d) = &spec.corridor {
                    super::corridor_view::draw_corridor(p, d, theme, spec.lang);
                    return;
                }
                draw_bands(p, spec, theme, extent.y);
                draw_events(p, spec, theme, extent.y, &event_px, size.x - axes.y_axis_w);
                draw_curves(p, spec, theme, curve_points);
                draw_markers(p, spec, curve_points);
                draw_cursor(p, spec, theme);
            })
    })
    .inner
}

/// The height (points) the title and the note take in a plot `width` points wide: the lines
/// they wrap to (a long Italian title takes two). The plot gets the rest, so that its x axis
/// is not cut off.
fn title_height(ui: &egui::Ui, spec: &PlotSpec, width: f32) -> f32 {
    let wrapped_h = |text: &str, style: egui::TextStyle| {
        let font = style.resolve(ui.style());
        let galley = ui
            .painter()
            .layout(text.to_string(), font, egui::Color32::WHITE, width);
        galley.size().y + ui.spacing().item_spacing.y
    };
    wrapped_h(spec.title_text(), egui::TextStyle::Body)
        + spec
            .note
            .as_deref()
            .map_or(0.0, |n| wrapped_h(n, egui::TextStyle::Small))
}

/// The range of the curves and the markers on each axis, in plot units.
#[derive(Clone, Copy)]
struct DataExtent {
    x: (f64, f64),
    y: (f64, f64),
}

impl DataExtent {
    fn of(spec: &PlotSpec, curve_points: &[Vec<[f64; 2]>]) -> Self {
        let fold_range = |axis: usize| {
            curve_points
                .iter()
                .flatten()
                .map(|q| q[axis])
                .chain(spec.markers.iter().map(|m| m.at[axis]))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                })
        };
        Self {
            y: fold_range(1),
            x: fold_range(0),
        }
    }
}

/// What the plot's frame includes beyond the data, by kind: the budget's bars, the corridor's
/// box, the Monte Carlo plots' zero or equal aspect; for the others the y values to include
/// (0, room for the peaks' labels), returned for the legend's placement to extend.
fn frame_of_kind<'a>(
    mut plot: Plot<'a>,
    spec: &PlotSpec,
    y_range: (f64, f64),
) -> (Plot<'a>, Vec<f64>) {
    let mut y_includes: Vec<f64> = Vec::new();
    if spec.kind == PlotKind::DeltaVBudget {
        if let Some(b) = &spec.budget {
            plot = plot
                .include_x(0.0)
                .include_x(1.7 * m_to_km(b.ideal_m_s))
                .include_y(-0.5)
                .include_y(super::waterfall::BARS as f64 - 0.5);
        }
    } else if let Some(d) = &spec.corridor {
        plot = plot
            .include_y(d.y_range.0)
            .include_y(d.y_range.1)
            .include_x(d.x_range.0)
            .include_x(d.x_range.1);
    } else if spec.mc.is_some() {
        if spec.kind == PlotKind::McFootprint {
            plot = plot.data_aspect(1.0);
            // Beside the open loop's wide cloud, room above both for the legend.
            if let Some(c) = spec.mc.as_ref().and_then(|d| d.compared.as_ref()) {
                let reach = c.points.iter().map(|q| q[0].abs()).fold(0.0, f64::max);
                plot = plot.include_y(0.7 * reach);
            }
        } else if spec.kind != PlotKind::McScatter {
            plot = plot.include_y(0.0);
        }
    } else if !spec.kind.log_y() && spec.kind != PlotKind::Nondimensional {
        // Room above the highest curve for the peak markers' labels on the ascent's plots.
        if spec.kind.ascent_headroom() && y_range.1 > 0.0 {
            y_includes.push(1.2 * y_range.1);
        }
        y_includes.push(0.0);
        // A quantity that is zero throughout (no radiative relation for the gas, a slow
        // entry) gets a readable 0–1 axis rather than one scaled to rounding.
        if y_range.1 <= 0.0 {
            y_includes.push(1.0);
        }
    }
    (plot, y_includes)
}

/// The plot's two axes and the width (points) of the y one.
struct Axes<'a> {
    x: AxisHints<'a>,
    y: AxisHints<'a>,
    y_axis_w: f32,
}

/// Axes wide enough for their labels, with units, and the grid: the y axis takes its widest
/// tick label (egui_plot sizes it from the last frame's, which cuts the first digit off when
/// labels grow), the x axis spaces its labels a label's width apart.
fn axes_and_grid<'a>(
    ui: &egui::Ui,
    mut plot: Plot<'a>,
    spec: &PlotSpec,
    x_range: (f64, f64),
    y_data: (f64, f64),
) -> (Plot<'a>, Axes<'a>) {
    let (_, yl) = spec.kind.axis_labels_in(spec.lang);
    let xl = spec.kind.x_label_in(spec.log_time, spec.lang);
    let body_h = ui.text_style_height(&egui::TextStyle::Body);
    let (y_log, y_exp) = (
        spec.kind == PlotKind::DescentRate,
        spec.kind == PlotKind::Terms,
    );
    let y_label_w = plot_layout::widest_px(
        ui,
        &plot_layout::end_labels(y_data.0, y_data.1, y_log, y_exp),
    );
    let x_log = spec.log_time && spec.kind.time_axis();
    let x_label_w = plot_layout::widest_px(
        ui,
        &plot_layout::end_labels(x_range.0, x_range.1, x_log, false),
    );
    let y_axis_w = y_label_w + 8.0 + 1.25 * body_h;
    let mut y_axis = AxisHints::new_y()
        .label(yl)
        .label_spacing(20.0..=30.0)
        .min_thickness(y_axis_w)
        .formatter(plot_layout::linear_tick);
    if spec.kind == PlotKind::Terms {
        // The values are log₁₀: label the ticks with the accelerations themselves.
        y_axis = y_axis.formatter(|m, _| format!("1e{}", m.value.round()));
    } else if spec.kind == PlotKind::DescentRate {
        y_axis = y_axis.formatter(|m, _| log_tick(m.value, ""));
    }
    let x_spacing = (x_label_w + 12.0).max(22.0);
    // Room for a row of tick labels and the axis name under it, so that a short plot (the
    // app's 180 px ones) does not write the name over the ticks.
    let mut x_axis = AxisHints::new_x()
        .label(xl)
        .min_thickness(2.0 * body_h + 6.0)
        .label_spacing(x_spacing..=x_spacing + 10.0)
        .formatter(plot_layout::linear_tick);
    if spec.kind == PlotKind::DeltaVBudget {
        // The bars are named beside their values; the rows need no ticks.
        y_axis = AxisHints::new_y().formatter(|_, _| String::new());
        plot = plot.y_grid_spacer(super::waterfall::bar_ticks);
    }
    if x_log {
        x_axis = x_axis.formatter(|m, _| log_tick(m.value, ""));
    } else {
        plot = plot.x_grid_spacer(uniform_grid_spacer(|g| {
            plot_layout::nice_steps(g.base_step_size)
        }));
    }
    if !spec.kind.log_y() && spec.kind != PlotKind::DeltaVBudget {
        plot = plot.y_grid_spacer(uniform_grid_spacer(|g| {
            plot_layout::nice_steps(g.base_step_size)
        }));
    }
    let axes = Axes {
        x: x_axis,
        y: y_axis,
        y_axis_w,
    };
    (plot, axes)
}

/// What the legend's placement looks at: the plot's size and its axis, the curves, the data's
/// range.
struct LegendRoom<'s> {
    spec: &'s PlotSpec,
    theme: &'s Theme,
    size: egui::Vec2,
    plot_h: f32,
    y_axis_w: f32,
    curve_points: &'s [Vec<[f64; 2]>],
    x_range: (f64, f64),
    y_data: (f64, f64),
}

/// The legend, where the curves leave it room: inside the plot in the corner that hides the
/// least (extending the y range in `y_includes` if it must), or on a line of its own above a
/// short or narrow plot.
fn with_legend<'a>(
    ui: &mut egui::Ui,
    mut plot: Plot<'a>,
    room: LegendRoom<'_>,
    y_includes: &mut Vec<f64>,
) -> Plot<'a> {
    let LegendRoom {
        spec,
        theme,
        size,
        plot_h,
        y_axis_w,
        curve_points,
        x_range,
        y_data,
    } = room;
    if !spec.legend {
        return plot;
    }
    let body_h = ui.text_style_height(&egui::TextStyle::Body);
    let mut corner = spec.kind.legend_corner();
    let mut in_plot = true;
    if spec.mc.is_none()
        && spec.corridor.is_none()
        && spec.kind != PlotKind::DeltaVBudget
        && x_range.0 < x_range.1
    {
        // The legend's box: one row per named curve (egui_plot's legend frame).
        let mut named: Vec<(String, egui::Color32)> = Vec::new();
        for (i, c) in spec.curves.iter().enumerate() {
            if !c.label.is_empty() && !named.iter().any(|(n, _)| *n == c.label) {
                let colour = c
                    .color
                    .unwrap_or(theme.curves[i.min(theme.curves.len() - 1)]);
                named.push((c.label.clone(), colour));
            }
        }
        let names: Vec<String> = named.iter().map(|(n, _)| n.clone()).collect();
        let box_w = plot_layout::widest_px(ui, &names) + body_h + 28.0;
        let box_h = names.len() as f32 * (body_h + 4.0) + 18.0;
        let area_w = (size.x - y_axis_w).max(40.0);
        let area_h = (plot_h - 2.25 * body_h).max(30.0);
        let fraction = [f64::from(box_w / area_w), f64::from(box_h / area_h)];
        if !plot_layout::legend_fits_inside(fraction) {
            // A short or narrow plot: the legend goes above it, on a line of its own.
            let row_h = ui
                .horizontal_wrapped(|ui| {
                    for (name, colour) in &named {
                        let (dot, _) = ui.allocate_exact_size(
                            egui::vec2(body_h * 0.7, body_h),
                            egui::Sense::hover(),
                        );
                        ui.painter()
                            .circle_filled(dot.center(), body_h * 0.3, *colour);
                        ui.label(egui::RichText::new(name).small().color(theme.text));
                    }
                })
                .response
                .rect
                .height();
            plot = plot.height((plot_h - row_h - ui.spacing().item_spacing.y).max(40.0));
            in_plot = false;
        } else {
            let markers: Vec<[f64; 2]> = spec.markers.iter().map(|m| m.at).collect();
            let placed = plot_layout::place_legend(
                curve_points,
                &markers,
                x_range,
                y_data,
                fraction,
                corner,
            );
            corner = placed.corner;
            y_includes.extend(placed.include_y);
        }
    }
    if in_plot {
        plot = plot.legend(Legend::default().position(corner).background_alpha(0.85));
    }
    plot
}

/// The curves, one line per drawable stretch (a NaN breaks a curve); the first carries the
/// legend's name.
fn draw_curves(
    p: &mut egui_plot::PlotUi<'_>,
    spec: &PlotSpec,
    theme: &Theme,
    curve_points: &[Vec<[f64; 2]>],
) {
    for (i, c) in spec.curves.iter().enumerate() {
        let color = c
            .color
            .unwrap_or(theme.curves[i.min(theme.curves.len() - 1)]);
        let pts = &curve_points[i];
        let style = match c.style {
            CurveStyle::Solid => LineStyle::Solid,
            CurveStyle::Dashed => LineStyle::Dashed { length: 8.0 },
            CurveStyle::Dotted => LineStyle::Dotted { spacing: 5.0 },
        };
        let width = if i == 0 { 2.5 } else { 1.8 };
        let stretches = pts.split(|q| q[0].is_nan()).filter(|s| !s.is_empty());
        for (k, stretch) in stretches.enumerate() {
            let name = if k == 0 {
                c.label.clone()
            } else {
                String::new()
            };
            p.line(
                Line::new(name, PlotPoints::from(stretch.to_vec()))
                    .color(color)
                    .style(style)
                    .width(width),
            );
        }
    }
}

/// The peak markers with their labels beside them (not in the legend). Labels of markers in
/// the right part of the data extend to the left, so that they stay inside the plot.
fn draw_markers(p: &mut egui_plot::PlotUi<'_>, spec: &PlotSpec, curve_points: &[Vec<[f64; 2]>]) {
    let xs = curve_points.iter().flatten().map(|q| q[0]);
    let (x_lo, x_hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
        (lo.min(x), hi.max(x))
    });
    let x_mid = 0.5 * (x_lo + x_hi);
    for m in &spec.markers {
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
}

/// The cursor: the current sample, with a vertical line on a time axis.
fn draw_cursor(p: &mut egui_plot::PlotUi<'_>, spec: &PlotSpec, theme: &Theme) {
    if let Some(c) = spec.cursor {
        if spec.kind.time_axis() {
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
}
