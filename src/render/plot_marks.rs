//! What a time plot draws besides its curves: the phase bands as a strip above the data, and
//! the descent's events as labelled lines.

use egui::Color32;
use egui_plot::{LineStyle, PlotPoint, PlotPoints, Polygon, Text, VLine};

use super::plots::{PlotKind, PlotSpec, time_x};
use super::theme::Theme;
use crate::i18n::tr;

/// The band fill of a phase, by name (so a band keeps its colour whichever bands precede it).
fn band_color(theme: &Theme, name: &str) -> Color32 {
    let k = match name {
        "upper atmosphere" => 0,
        "hypersonic entry" => 1,
        _ => 2,
    };
    theme.bands[k]
}

/// The phase bands of a time plot: a strip above the data (from the highest value to 10 % of
/// the range above it) coloured by phase and labelled when wide enough, and a thin line at each
/// phase boundary. Kept out of the data area, so the curves stay unshaded (and a software
/// rasterizer blends a strip, not the whole plot).
pub(crate) fn draw_bands(
    p: &mut egui_plot::PlotUi<'_>,
    spec: &PlotSpec,
    theme: &Theme,
    y_range: (f64, f64),
) {
    let (Some(first), Some(last)) = (spec.bands.first(), spec.bands.last()) else {
        return;
    };
    if !spec.kind.time_axis() || !y_range.0.is_finite() || !y_range.1.is_finite() {
        return;
    }
    let lo = if spec.kind == PlotKind::Terms {
        y_range.0
    } else {
        y_range.0.min(0.0)
    };
    let hi = y_range.1.max(lo + 1e-9);
    let (bottom, top) = (hi + 0.02 * (hi - lo), hi + 0.12 * (hi - lo));
    let x = |t: f64| time_x(t, spec.log_time);
    let span = (x(last.t1_s) - x(first.t0_s)).max(1e-9);
    for b in &spec.bands {
        let (x0, x1) = (x(b.t0_s), x(b.t1_s));
        let corners = vec![[x0, bottom], [x1, bottom], [x1, top], [x0, top]];
        let fill = band_color(theme, b.name);
        p.polygon(
            Polygon::new("", PlotPoints::from(corners))
                .fill_color(fill.gamma_multiply(4.0))
                .stroke(egui::Stroke::NONE),
        );
        if b.t0_s > first.t0_s {
            p.vline(
                VLine::new("", x0)
                    .color(fill.gamma_multiply(6.0))
                    .width(1.0),
            );
        }
        // A band label needs room: a fifth of a linear axis, more of a log one (whose first
        // bands are compressed towards the right end).
        let room = if spec.log_time { 0.3 } else { 0.22 };
        if x1 - x0 > room * span {
            // Written from the band's outer edge inwards (its left edge in the left half of the
            // axis, its right edge in the right half): a label wider than its band then runs
            // into the neighbouring band, not off the plot.
            let left_half = 0.5 * (x0 + x1) < x(first.t0_s) + 0.5 * span;
            let name = tr(
                spec.lang,
                &format!("figure.phase.{}", b.name.replace(' ', "_")),
            );
            let (at, anchor, text) = if left_half {
                (x0, egui::Align2::LEFT_TOP, format!(" {name}"))
            } else {
                (x1, egui::Align2::RIGHT_TOP, format!("{name} "))
            };
            p.text(
                Text::new("", PlotPoint::new(at, top), text)
                    .anchor(anchor)
                    .color(theme.text.gamma_multiply(0.8)),
            );
        }
    }
}

/// The descent events of a time plot: a thin line at each, labelled just under the top of the
/// data, the labels stepping down so that neighbours do not overwrite each other.
pub(crate) fn draw_events(
    p: &mut egui_plot::PlotUi<'_>,
    spec: &PlotSpec,
    theme: &Theme,
    y_range: (f64, f64),
    label_px: &[f32],
    frame_px: f32,
) {
    if !spec.kind.time_axis() || !y_range.0.is_finite() || !y_range.1.is_finite() {
        return;
    }
    let (lo, hi) = (
        y_range
            .0
            .min(if spec.kind.log_y() { y_range.0 } else { 0.0 }),
        y_range.1,
    );
    let color = theme.text.gamma_multiply(0.55);
    // The first curve's cached points (not recomputed each frame).
    let xs: &[[f64; 2]] = spec.curve_points().first().map_or(&[], Vec::as_slice);
    let (x_lo, x_hi) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), q| {
            (a.min(q[0]), b.max(q[0]))
        });
    // The plot's data units per pixel along x, to know how far a label reaches: the data's
    // span and egui_plot's 5 % margins on each side over the frame's width (the transform
    // itself is the previous frame's, absent in a one-shot render).
    let units_per_px = 1.1 * (x_hi - x_lo) / f64::from(frame_px.max(1.0));
    // Each label goes on the first of five rows where it overlaps no label already there (its
    // measured width); failing that, on the row whose labels end furthest to the left.
    let mut rows: [Vec<(f64, f64)>; 5] = Default::default();
    for (i, (t, label)) in spec.events.iter().enumerate() {
        let x = time_x(*t, spec.log_time);
        let right_anchored = x > x_lo + 0.75 * (x_hi - x_lo);
        let w = f64::from(label_px.get(i).copied().unwrap_or(0.0) + 6.0) * units_per_px;
        let span = if right_anchored {
            (x - w, x)
        } else {
            (x, x + w)
        };
        let free = |r: &Vec<(f64, f64)>| r.iter().all(|&(a, b)| span.1 < a || span.0 > b);
        let k = rows.iter().position(free).unwrap_or_else(|| {
            (0..rows.len())
                .min_by(|&a, &b| {
                    let end = |r: usize| rows[r].iter().map(|q| q.1).fold(f64::MIN, f64::max);
                    end(a).total_cmp(&end(b))
                })
                .unwrap_or(0)
        });
        rows[k].push(span);
        p.vline(
            VLine::new("", x)
                .color(color)
                .width(1.0)
                .style(LineStyle::Dashed { length: 4.0 }),
        );
        let y = hi - (hi - lo) * (0.04 + 0.09 * k as f64);
        // Labels in the right quarter extend to the left, so that they stay inside the plot.
        let (anchor, text) = if right_anchored {
            (egui::Align2::RIGHT_TOP, format!("{label} "))
        } else {
            (egui::Align2::LEFT_TOP, format!(" {label}"))
        };
        p.text(
            Text::new("", PlotPoint::new(x, y), text)
                .anchor(anchor)
                .color(theme.text.gamma_multiply(0.85)),
        );
    }
}
