//! The plots' curves as the figure draws them (no GPU needed): where a curve cannot be drawn.

/// Where a log plot cannot draw its quantity (Apollo climbs between two dips of its lifting
/// entry: a negative descent rate), the line breaks instead of joining the two sides with a
/// segment (whose sharp turn egui drew as a filled spike).
#[test]
fn a_log_plot_breaks_its_line_where_the_quantity_cannot_be_drawn() {
    use edla::render::plots::{Curve, CurveStyle, GAP, PlotKind};
    let traj = edla::sim::preset("apollo").unwrap().scenario().run();
    let climbing: Vec<f64> = traj
        .samples
        .iter()
        .filter(|s| s.vertical_speed_m_s() > 0.0)
        .map(|s| s.t_s)
        .collect();
    assert!(!climbing.is_empty(), "Apollo climbs during its entry");
    let c = Curve::of(String::new(), &traj, CurveStyle::Solid, 1000);
    let pts = c.points(PlotKind::DescentRate, false);
    let gaps = pts.iter().filter(|q| q[0].is_nan()).count();
    assert!(gaps >= 1, "no break in the line");
    assert!(!pts.first().unwrap()[0].is_nan() && !pts.last().unwrap()[0].is_nan());
    // No two breaks in a row, and every drawn point is a descent.
    assert!(
        pts.windows(2)
            .all(|w| !(w[0][0].is_nan() && w[1][0].is_nan()))
    );
    assert!(pts.iter().all(|q| q[0].is_nan() || q[1].is_finite()));
    assert!(GAP[0].is_nan());
    // The altitude is drawable everywhere: no break.
    assert!(
        c.points(PlotKind::Altitude, false)
            .iter()
            .all(|q| !q[0].is_nan())
    );
}
