//! Where things go inside a plot so that nothing hides anything: the legend in a corner the
//! data leave free (or, when none is, above the data with room made for it), and axes wide
//! enough for their tick labels.
//!
//! Positions are worked out in the plot's normalised frame: 0 at the left or bottom of the
//! plotted bounds, 1 at the right or top, where the bounds are the data's (with what the plot
//! includes) widened by egui_plot's auto-bounds margin.

use egui_plot::Corner;

/// egui_plot's default margin of its automatic bounds, on each side, as a fraction of the
/// data's span (`Plot::auto_bounds` with the default `margin_fraction`).
pub const AUTO_BOUNDS_MARGIN: f64 = 0.05;

/// The largest share of the plot's height a legend may take: above it, making room would
/// squash the data into a strip, and the least covered corner is used instead.
const MAX_LEGEND_HEIGHT_FRACTION: f64 = 0.6;

/// Where a legend goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegendPlacement {
    /// The corner of the plot.
    pub corner: Corner,
    /// A value the y axis must reach (plot units) so that the data clear a legend at the top;
    /// `None` when the corner is free as it is.
    pub include_y: Option<f64>,
}

/// Whether a legend of `box_fraction` (its width and height as fractions of the plot area) can
/// sit inside the plot: at most 40 % of its height and 60 % of its width, so that the data
/// keep most of the plot when room must be made for it. A larger one goes beside the plot.
pub fn legend_fits_inside(box_fraction: [f64; 2]) -> bool {
    box_fraction[1] <= 0.4 && box_fraction[0] <= 0.6
}

/// The plotted range `[lo, hi]` of data spanning `lo..hi`, with the auto-bounds margin.
pub fn with_margin(lo: f64, hi: f64) -> (f64, f64) {
    let span = (hi - lo).max(f64::EPSILON);
    (
        lo - AUTO_BOUNDS_MARGIN * span,
        hi + AUTO_BOUNDS_MARGIN * span,
    )
}

/// The corner's box in the normalised frame: (x0, x1, y0, y1).
fn corner_box(corner: Corner, w: f64, h: f64) -> (f64, f64, f64, f64) {
    match corner {
        Corner::LeftTop => (0.0, w, 1.0 - h, 1.0),
        Corner::RightTop => (1.0 - w, 1.0, 1.0 - h, 1.0),
        Corner::LeftBottom => (0.0, w, 0.0, h),
        Corner::RightBottom => (1.0 - w, 1.0, 0.0, h),
    }
}

/// Chooses the legend's corner for the data, the `curves`' points and the `extra` ones
/// (markers; plot units; read in place, as this runs every frame), plotted over `x_data` and
/// `y_data` (the data's ranges with what the plot includes, before the margin), for a legend
/// of `box_fraction` (its width and height as fractions of the plot area). The `preferred`
/// corner wins when it is free; then the others, tops first. When every corner covers data,
/// the legend goes to the top corner whose strip reaches least high, and the y axis is
/// raised so that the data pass below it.
pub fn place_legend(
    curves: &[Vec<[f64; 2]>],
    extra: &[[f64; 2]],
    x_data: (f64, f64),
    y_data: (f64, f64),
    box_fraction: [f64; 2],
    preferred: Corner,
) -> LegendPlacement {
    let (x0, x1) = with_margin(x_data.0, x_data.1);
    let (y0, y1) = with_margin(y_data.0, y_data.1);
    let norm = |p: &[f64; 2]| [(p[0] - x0) / (x1 - x0), (p[1] - y0) / (y1 - y0)];
    let [w, h] = box_fraction;
    let points = || curves.iter().flatten().chain(extra);
    let covered = |corner: Corner| {
        let (bx0, bx1, by0, by1) = corner_box(corner, w, h);
        points()
            .map(norm)
            .filter(|q| q[0] >= bx0 && q[0] <= bx1 && q[1] >= by0 && q[1] <= by1)
            .count()
    };
    let order = [
        preferred,
        Corner::RightTop,
        Corner::LeftTop,
        Corner::RightBottom,
        Corner::LeftBottom,
    ];
    if let Some(&corner) = order.iter().find(|&&c| covered(c) == 0) {
        return LegendPlacement {
            corner,
            include_y: None,
        };
    }
    if h >= MAX_LEGEND_HEIGHT_FRACTION {
        let corner = *order
            .iter()
            .min_by_key(|&&c| covered(c))
            .unwrap_or(&preferred);
        return LegendPlacement {
            corner,
            include_y: None,
        };
    }
    // The highest data point under each top corner's strip.
    let strip_top = |corner: Corner| {
        let (bx0, bx1, _, _) = corner_box(corner, w, h);
        points()
            .filter(|p| {
                let q = norm(p);
                q[0] >= bx0 && q[0] <= bx1
            })
            .map(|p| p[1])
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let (corner, top) = [Corner::RightTop, Corner::LeftTop]
        .into_iter()
        .map(|c| (c, strip_top(c)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((Corner::RightTop, y_data.1));
    // With the data from L to the new top T, the margin m on both sides and the strip's top S
    // a gap g below the box: (S − L + m(T − L)) / ((1 + 2m)(T − L)) = 1 − h − g, so
    // T − L = (S − L) / ((1 + 2m)(1 − h − g) − m).
    let m = AUTO_BOUNDS_MARGIN;
    let g = 0.02;
    let lo = y_data.0;
    let t = lo + (top - lo).max(0.0) / ((1.0 + 2.0 * m) * (1.0 - h - g) - m);
    LegendPlacement {
        corner,
        include_y: Some(t.max(y_data.1)),
    }
}

/// Grid steps (plot units) in the 1–2–5 series for an axis whose thinnest grid lines may be
/// `base_step` apart: the thinnest nice step not below it and two coarser ones, each a
/// multiple of the one before (egui_plot's own spacer steps by powers of ten only, so a 0–1700
/// s axis gets a label every 100 s, touching, or every 1000 s).
pub fn nice_steps(base_step: f64) -> [f64; 3] {
    let base = base_step.abs();
    if !base.is_normal() {
        return [1.0, 10.0, 100.0];
    }
    let decade = 10f64.powf(base.log10().floor());
    let lead = base / decade;
    let (s1, lead) = if lead <= 1.0 + 1e-9 {
        (decade, 1)
    } else if lead <= 2.0 {
        (2.0 * decade, 2)
    } else if lead <= 5.0 {
        (5.0 * decade, 5)
    } else {
        (10.0 * decade, 1)
    };
    match lead {
        5 => [s1, 2.0 * s1, 10.0 * s1],
        _ => [s1, 5.0 * s1, 10.0 * s1],
    }
}

/// A linear axis's tick label: as many decimals as its grid step needs (0.5 → one; egui_plot's
/// default rounds −log₁₀ of the step and writes a 0.5 step with none), and never "-0".
pub fn linear_tick(mark: egui_plot::GridMark, _range: &std::ops::RangeInclusive<f64>) -> String {
    let decimals = (-mark.step_size.log10()).ceil().clamp(0.0, 12.0) as usize;
    let text = format!("{:.decimals$}", mark.value);
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        text.trim_start_matches('-').to_string()
    } else {
        text
    }
}

/// The tick labels an axis over `lo..hi` (plot units) may write, at its ends: `log` for an axis
/// of log₁₀ values labelled with the values themselves, `exponent` for one labelled `1eN`.
pub fn end_labels(lo: f64, hi: f64, log: bool, exponent: bool) -> [String; 2] {
    let span = (hi - lo).abs();
    // egui_plot's default labels: as many decimals as the tick step needs.
    let decimals = if span >= 5.0 {
        0
    } else if span >= 0.5 {
        1
    } else {
        2
    };
    let one = |v: f64| {
        if exponent {
            format!("1e{}", v.round())
        } else if log {
            super::plots::log_tick(v, "")
        } else {
            format!("{v:.decimals$}")
        }
    };
    [one(lo), one(hi)]
}

/// The width (points) of the widest of `labels` in the plot's tick font (egui's body text).
pub fn widest_px(ui: &egui::Ui, labels: &[String]) -> f32 {
    let font = egui::TextStyle::Body.resolve(ui.style());
    labels
        .iter()
        .map(|t| {
            ui.painter()
                .layout_no_wrap(t.clone(), font.clone(), egui::Color32::WHITE)
                .size()
                .x
        })
        .fold(0.0, f32::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A curve like a deceleration pulse: zero, up to 10 at the middle, back to zero.
    fn pulse() -> Vec<[f64; 2]> {
        (0..=200)
            .map(|i| {
                let x = i as f64 / 2.0;
                [x, 10.0 * (-((x - 50.0) / 10.0).powi(2)).exp()]
            })
            .collect()
    }

    fn inside(
        p: &LegendPlacement,
        pts: &[[f64; 2]],
        x: (f64, f64),
        y: (f64, f64),
        f: [f64; 2],
    ) -> usize {
        let y = (y.0, p.include_y.map_or(y.1, |t| t.max(y.1)));
        let (x0, x1) = with_margin(x.0, x.1);
        let (y0, y1) = with_margin(y.0, y.1);
        let (bx0, bx1, by0, by1) = corner_box(p.corner, f[0], f[1]);
        pts.iter()
            .map(|q| [(q[0] - x0) / (x1 - x0), (q[1] - y0) / (y1 - y0)])
            .filter(|q| q[0] >= bx0 && q[0] <= bx1 && q[1] >= by0 && q[1] <= by1)
            .count()
    }

    #[test]
    fn grid_steps_follow_the_one_two_five_series() {
        assert_eq!(nice_steps(39.0), [50.0, 100.0, 500.0]);
        assert_eq!(nice_steps(19.0), [20.0, 100.0, 200.0]);
        assert_eq!(nice_steps(0.8), [1.0, 5.0, 10.0]);
        assert_eq!(nice_steps(7.0), [10.0, 50.0, 100.0]);
        assert_eq!(nice_steps(0.0), [1.0, 10.0, 100.0]);
    }

    #[test]
    fn linear_ticks_have_the_decimals_their_step_needs() {
        let tick =
            |value, step_size| linear_tick(egui_plot::GridMark { value, step_size }, &(0.0..=1.0));
        assert_eq!(tick(1.5, 0.5), "1.5");
        assert_eq!(tick(-0.0, 0.5), "0.0");
        assert_eq!(tick(1700.0, 100.0), "1700");
        assert_eq!(tick(0.4, 0.2), "0.4");
        assert_eq!(tick(0.05, 0.01), "0.05");
    }

    #[test]
    fn end_labels_are_written_as_the_axis_writes_them() {
        assert_eq!(end_labels(0.0, 1700.0, false, false), ["0", "1700"]);
        assert_eq!(end_labels(-0.2, 1.1, false, false), ["-0.2", "1.1"]);
        assert_eq!(end_labels(-3.0, 1.0, false, true), ["1e-3", "1e1"]);
        assert_eq!(end_labels(0.0, 3.0, true, false), ["1.0", "1000"]);
    }

    #[test]
    fn a_free_preferred_corner_is_kept() {
        let pts = pulse();
        let p = place_legend(
            std::slice::from_ref(&pts),
            &[],
            (0.0, 100.0),
            (0.0, 10.0),
            [0.3, 0.3],
            Corner::RightTop,
        );
        assert_eq!(
            p,
            LegendPlacement {
                corner: Corner::RightTop,
                include_y: None
            }
        );
    }

    #[test]
    fn a_covered_corner_gives_way_to_a_free_one() {
        // A curve rising to the top right: the right top corner is covered, the left top free.
        let pts: Vec<[f64; 2]> = (0..=100)
            .map(|i| [i as f64, (i as f64 / 10.0).powi(2)])
            .collect();
        let p = place_legend(
            std::slice::from_ref(&pts),
            &[],
            (0.0, 100.0),
            (0.0, 100.0),
            [0.3, 0.2],
            Corner::RightTop,
        );
        assert_eq!(p.corner, Corner::LeftTop);
        assert_eq!(p.include_y, None);
        assert_eq!(inside(&p, &pts, (0.0, 100.0), (0.0, 100.0), [0.3, 0.2]), 0);
    }

    #[test]
    fn with_every_corner_covered_the_axis_makes_room_above_the_data() {
        // Four curves along all four edges: no corner is free.
        let mut pts = Vec::new();
        for i in 0..=100 {
            let s = i as f64;
            pts.extend([[s, 0.0], [s, 100.0], [0.0, s], [100.0, s]]);
        }
        let f = [0.35, 0.25];
        let p = place_legend(
            std::slice::from_ref(&pts),
            &[],
            (0.0, 100.0),
            (0.0, 100.0),
            f,
            Corner::LeftBottom,
        );
        assert!(
            matches!(p.corner, Corner::RightTop | Corner::LeftTop),
            "{p:?}"
        );
        let t = p.include_y.expect("room made at the top");
        // The data (up to 100) end below the box: 1 − h of the plotted height, margins included.
        assert!(t > 100.0 / 0.75 * 0.9, "{t}");
        assert_eq!(inside(&p, &pts, (0.0, 100.0), (0.0, 100.0), f), 0);
    }

    #[test]
    fn a_legend_too_tall_for_room_takes_the_least_covered_corner() {
        let pts = pulse();
        let mut more = pts.clone();
        more.extend((0..=100).map(|i| [i as f64, 10.0]));
        let p = place_legend(
            std::slice::from_ref(&more),
            &[],
            (0.0, 100.0),
            (0.0, 10.0),
            [0.5, 0.7],
            Corner::LeftTop,
        );
        assert_eq!(p.include_y, None);
    }
}
