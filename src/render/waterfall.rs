//! The Δv budget as a waterfall (lecture notes 3.4.3), read top to bottom: the ideal Δv as a
//! full bar, each loss taken off the running total, and the achieved change of inertial speed
//! at the bottom. The bars are horizontal so that their names read on the axis.

use egui_plot::{Bar, BarChart, PlotPoint, PlotUi, Text};

use super::theme::Theme;
use crate::i18n::{Lang, tr};
use crate::sim::ascent::DeltaVBudget;
use crate::sim::units::m_to_km;

/// Number of bars: ideal, pressure, gravity, drag, steering, achieved.
pub const BARS: usize = 6;

const NAMES: [&str; BARS] = [
    "ideal", "pressure", "gravity", "drag", "steering", "achieved",
];

/// The row of bar `i` (the first at the top).
pub fn bar_row(i: usize) -> f64 {
    (BARS - 1 - i) as f64
}

/// The identifier of the bar on row `y` (`[figure.waterfall]` names it), empty between rows.
pub fn bar_name(y: f64) -> &'static str {
    let r = y.round();
    if (y - r).abs() > 1e-6 || r < 0.0 || r >= BARS as f64 {
        return "";
    }
    NAMES[BARS - 1 - r as usize]
}

/// The grid of the waterfall's rows: one mark per bar.
pub fn bar_ticks(_: egui_plot::GridInput) -> Vec<egui_plot::GridMark> {
    (0..BARS)
        .map(|i| egui_plot::GridMark {
            value: i as f64,
            step_size: 1.0,
        })
        .collect()
}

/// The bars as (name, base, top) in km/s: the losses hang from the running total.
pub fn waterfall_bars(b: &DeltaVBudget) -> [(&'static str, f64, f64); BARS] {
    let ideal = m_to_km(b.ideal_m_s);
    let mut top = ideal;
    let mut step = |loss_m_s: f64| {
        let t = top;
        top -= m_to_km(loss_m_s);
        (top, t)
    };
    let p = step(b.pressure_loss_m_s);
    let g = step(b.gravity_loss_m_s);
    let d = step(b.drag_loss_m_s);
    let s = step(b.steering_loss_m_s);
    [
        (NAMES[0], 0.0, ideal),
        (NAMES[1], p.0, p.1),
        (NAMES[2], g.0, g.1),
        (NAMES[3], d.0, d.1),
        (NAMES[4], s.0, s.1),
        (NAMES[5], 0.0, m_to_km(b.achieved_m_s)),
    ]
}

/// Draws the waterfall of `b` with value labels, the bars named in `lang`.
pub fn draw_waterfall(p: &mut PlotUi<'_>, b: &DeltaVBudget, theme: &Theme, lang: Lang) {
    let bars = waterfall_bars(b);
    let mut chart = Vec::new();
    for (i, (id, base, top)) in bars.iter().enumerate() {
        let name = tr(lang, &format!("figure.waterfall.{id}"));
        let color = match i {
            0 => theme.curves[0],
            5 => theme.curves[1],
            _ => theme.heating,
        };
        chart.push(
            Bar::new(bar_row(i), top - base)
                .base_offset(*base)
                .width(0.65)
                .fill(color.gamma_multiply(0.85))
                .name(name)
                .horizontal(),
        );
        let value = if i == 0 || i == 5 {
            format!("  {:.2} {name}", top - base)
        } else {
            format!("  −{:.2} {name}", top - base)
        };
        p.text(
            Text::new("", PlotPoint::new(*top, bar_row(i)), value)
                .anchor(egui::Align2::LEFT_CENTER)
                .color(theme.text),
        );
    }
    p.bar_chart(BarChart::new("Δv", chart).horizontal().allow_hover(false));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_losses_hang_from_the_running_total_down_to_the_achieved() {
        let b = DeltaVBudget {
            ideal_m_s: 9000.0,
            pressure_loss_m_s: 100.0,
            gravity_loss_m_s: 1000.0,
            drag_loss_m_s: 200.0,
            steering_loss_m_s: 300.0,
            achieved_m_s: 7400.0,
            ..DeltaVBudget::default()
        };
        let bars = waterfall_bars(&b);
        assert_eq!(bars[1], ("pressure", 8.9, 9.0));
        assert!((bars[4].1 - 7.4).abs() < 1e-12, "{:?}", bars[4]);
        assert_eq!(bars[5], ("achieved", 0.0, 7.4));
        assert_eq!(bar_name(bar_row(2)), "gravity");
        assert_eq!(bar_name(5.0), "ideal");
        assert_eq!(bar_name(2.5), "");
    }
}
