//! A Monte Carlo on the figure: the dispersed runs drawn faintly behind the nominal one, their
//! end points and 3σ ellipse on the globe, and four plots (the footprint in the local tangent
//! plane, histograms of the peak deceleration and the heat load, the peak deceleration against
//! the input it follows most).

use egui_plot::{
    Bar, BarChart, Line, LineStyle, MarkerShape, PlotPoint, PlotPoints, PlotUi, Points, Text, VLine,
};

use super::View;
use super::camera::OrbitCamera;
use super::figure::Figure;
use super::plots::{PlotKind, PlotSpec};
use super::theme::Theme;
use crate::i18n::{Lang, name_in, planet_in, tr, trf};
use crate::sim::Trajectory;
use crate::sim::dispersion::{
    MonteCarlo, OUTCOMES, Outcome, Parameter, RunResult, ellipse_probability, flown, statistics,
};

/// What a Monte Carlo plot draws.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct McPlotData {
    /// A histogram's values.
    pub values: Vec<f64>,
    /// A scatter's or the footprint's points.
    pub points: Vec<[f64; 2]>,
    /// The footprint's ellipse.
    pub ellipse: Vec<[f64; 2]>,
    /// Its k (standard deviations, a Mahalanobis distance in the plane).
    pub sigma: f64,
    /// The nominal run (its value at x for a histogram).
    pub nominal: [f64; 2],
}

/// The footprint's k as the figure writes it: `3`, or `3.44` when it is not whole.
fn sigma_text(k: f64) -> String {
    if (k - k.round()).abs() < 1e-9 {
        format!("{k:.0}")
    } else {
        format!("{k:.2}")
    }
}

/// Decimals that show a spread of `std` to two significant digits.
fn decimals(std: f64) -> usize {
    if std <= 0.0 || !std.is_finite() {
        return 2;
    }
    (1.0 - std.log10().floor()).clamp(0.0, 6.0) as usize
}

/// Number of histogram bins for `n` values: √n, between 8 and 40.
fn bins_for(n: usize) -> usize {
    ((n as f64).sqrt().round() as usize).clamp(8, 40)
}

/// The histogram of `values`: (bin centre, width, count).
pub fn histogram(values: &[f64]) -> Vec<(f64, f64, usize)> {
    let Some(s) = statistics(values) else {
        return Vec::new();
    };
    let n = bins_for(values.len());
    let span = (s.max - s.min).max(1e-12 * s.max.abs().max(1.0));
    let w = span / n as f64;
    let mut counts = vec![0usize; n];
    for v in values {
        let i = (((v - s.min) / w) as usize).min(n - 1);
        counts[i] += 1;
    }
    counts
        .into_iter()
        .enumerate()
        .map(|(i, c)| (s.min + (i as f64 + 0.5) * w, w, c))
        .collect()
}

/// Draws a Monte Carlo plot.
/// Draws a Monte Carlo plot, its legend in `lang`.
pub fn draw_mc(p: &mut PlotUi<'_>, kind: PlotKind, d: &McPlotData, theme: &Theme, lang: Lang) {
    let (runs, nominal) = (tr(lang, "figure.mc.runs"), tr(lang, "figure.mc.nominal"));
    match kind {
        PlotKind::McPeakG | PlotKind::McHeatLoad => {
            let bars: Vec<Bar> = histogram(&d.values)
                .into_iter()
                .map(|(x, w, c)| {
                    Bar::new(x, c as f64)
                        .width(w * 0.95)
                        .fill(theme.curves[0].gamma_multiply(0.8))
                })
                .collect();
            p.bar_chart(BarChart::new(runs, bars).allow_hover(false));
            p.vline(
                VLine::new(nominal, d.nominal[0])
                    .color(theme.stop)
                    .width(2.0),
            );
            if let Some(s) = statistics(&d.values) {
                for (x, label) in [(s.p01, "p01"), (s.p99, "p99")] {
                    p.vline(
                        VLine::new("", x)
                            .color(theme.heating)
                            .style(LineStyle::Dashed { length: 5.0 })
                            .width(1.5),
                    );
                    p.text(
                        Text::new("", PlotPoint::new(x, 0.0), label)
                            .anchor(egui::Align2::CENTER_BOTTOM)
                            .color(theme.heating),
                    );
                }
            }
        }
        PlotKind::McScatter | PlotKind::McFootprint => {
            p.points(
                Points::new(runs, PlotPoints::from(d.points.clone()))
                    .radius(1.8)
                    .filled(true)
                    .color(theme.curves[0].gamma_multiply(0.7)),
            );
            if !d.ellipse.is_empty() {
                p.line(
                    Line::new(
                        trf(
                            lang,
                            "figure.mc.ellipse",
                            &[
                                ("sigma", &sigma_text(d.sigma)),
                                ("p", &format!("{:.1}", 100.0 * ellipse_probability(d.sigma))),
                            ],
                        ),
                        PlotPoints::from(d.ellipse.clone()),
                    )
                    .color(theme.heating)
                    .width(2.0),
                );
            }
            p.points(
                Points::new(nominal, PlotPoints::from(vec![d.nominal]))
                    .shape(MarkerShape::Diamond)
                    .radius(6.0)
                    .filled(true)
                    .color(theme.stop),
            );
        }
        _ => {}
    }
}

/// The dispersed input whose deviations correlate most with the peak deceleration, and r.
fn strongest_input(mc: &MonteCarlo, results: &[RunResult]) -> Option<(Parameter, f64)> {
    // The runs that flew (a refused run has no outcome to correlate).
    let results: Vec<(&RunResult, &Outcome)> = results
        .iter()
        .filter_map(|r| r.flown().map(|o| (r, o)))
        .collect();
    let g: Vec<f64> = results.iter().map(|(_, o)| o.values[0]).collect();
    let sg = statistics(&g)?;
    mc.dispersions
        .spreads
        .iter()
        .filter_map(|(p, _)| {
            let x: Vec<f64> = results.iter().map(|(r, _)| r.draw.of(*p)).collect();
            let sx = statistics(&x)?;
            if sx.std == 0.0 || sg.std == 0.0 {
                return None;
            }
            let n = x.len() as f64;
            let cov = x
                .iter()
                .zip(&g)
                .map(|(a, b)| (a - sx.mean) * (b - sg.mean))
                .sum::<f64>()
                / (n - 1.0);
            Some((*p, cov / (sx.std * sg.std)))
        })
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
}

impl Figure {
    /// The figure of a Monte Carlo: `nominal` with `faint` runs behind it on the globe, the
    /// end points and their 3σ ellipse, and the four Monte Carlo plots of `results`.
    pub fn monte_carlo(
        nominal: &Trajectory,
        mc: &MonteCarlo,
        results: &[RunResult],
        faint: &[Trajectory],
        view: View,
        theme: Theme,
        lang: Lang,
    ) -> Figure {
        let options = super::figure::FigureOptions {
            lang,
            ..Default::default()
        };
        let mut fig = Figure::with_options(nominal, &[], None, view, theme, &options);
        let radius_km = nominal.world.planet.radius_m / 1e3;
        let idx = |name: &str| OUTCOMES.iter().position(|n| *n == name).unwrap_or(0);
        let (ilat, ilon) = (idx("final_latitude_deg"), idx("final_longitude_deg"));
        let ends: Vec<(f64, f64)> = flown(results)
            .map(|o| (o.values[ilat], o.values[ilon]))
            .collect();
        let fp = mc.footprint(results, mc.footprint_sigma);
        {
            let scene = std::sync::Arc::make_mut(&mut fig.scene);
            scene.faint_paths = faint.iter().map(|t| scene.lifted_path(t, 150)).collect();
            let size = fp.map_or(0.01, |f| (f.semi_major_km / radius_km).to_degrees() * 0.03);
            let outline = fp.map(|f| f.outline_deg(91, radius_km)).unwrap_or_default();
            scene.add_ground_marks(&ends, size.max(1e-4), &outline);
            scene.lower_track_and_end_to_marks();
            scene.drop_lines = false;
        }
        // The globe zoomed to the landing area: the end points and the ellipse fill the view.
        let area: Vec<glam::Vec3> = fig
            .scene
            .ground_marks
            .iter()
            .flat_map(|m| m.iter().copied())
            .collect();
        if !area.is_empty() {
            fig.camera = OrbitCamera::framing_landing_area(&area);
            let across_km = 2.0
                * fig.camera.distance as f64
                * (0.5 * fig.camera.fov_y_rad as f64).tan()
                * radius_km;
            fig.globe_caption = Some(trf(
                lang,
                "figure.globe.landing_area",
                &[
                    ("planet", &planet_in(lang, &nominal.world.planet)),
                    ("km", &format!("{across_km:.0}")),
                    ("sigma", &sigma_text(mc.footprint_sigma)),
                ],
            ));
        }
        let centre = fp.map_or((mc.nominal.values[ilat], mc.nominal.values[ilon]), |f| {
            (f.center_latitude_deg, f.center_longitude_deg)
        });
        let plane = |pts: &[(f64, f64)]| -> Vec<[f64; 2]> {
            crate::sim::dispersion::tangent_plane_km(pts, centre, radius_km)
                .into_iter()
                .map(|(e, n)| [e, n])
                .collect()
        };
        let nominal_end = plane(&[(mc.nominal.values[ilat], mc.nominal.values[ilon])])[0];
        let column = |k: usize| flown(results).map(|o| o.values[k]).collect::<Vec<_>>();
        let g = column(0);
        let q = column(idx("heat_load_j_cm2"));
        let strongest = strongest_input(mc, results);
        let scatter: Vec<[f64; 2]> = strongest.map_or_else(Vec::new, |(p, _)| {
            results
                .iter()
                .filter_map(|r| r.flown().map(|o| [r.draw.of(p), o.values[0]]))
                .collect()
        });
        let spec =
            |kind: PlotKind, data: McPlotData, note: Option<String>, legend: bool| PlotSpec {
                lang,
                kind,
                curves: Vec::new(),
                markers: Vec::new(),
                cursor: None,
                legend,
                note,
                bands: Vec::new(),
                events: Vec::new(),
                log_time: false,
                budget: None,
                mc: Some(data),
                corridor: None,
                points_cache: Default::default(),
            };
        let stat_note = |v: &[f64], unit: &str| {
            statistics(v).map(|s| {
                let d = decimals(s.std);
                let f = |v: f64| format!("{v:.d$}");
                trf(
                    lang,
                    "figure.mc.stats",
                    &[
                        ("mean", &f(s.mean)),
                        ("sd", &f(s.std)),
                        ("unit", &unit),
                        ("p01", &f(s.p01)),
                        ("p99", &f(s.p99)),
                    ],
                )
            })
        };
        fig.plots = vec![
            spec(
                PlotKind::McFootprint,
                McPlotData {
                    points: plane(&ends),
                    ellipse: fp.map_or_else(Vec::new, |f| {
                        f.outline_km(91).into_iter().map(|(e, n)| [e, n]).collect()
                    }),
                    sigma: fp.map_or(0.0, |f| f.sigma),
                    nominal: nominal_end,
                    ..Default::default()
                },
                fp.map(|f| {
                    trf(
                        lang,
                        "figure.mc.footprint_note",
                        &[
                            ("sigma", &sigma_text(f.sigma)),
                            ("p", &format!("{:.1}", 100.0 * f.probability)),
                            ("a", &format!("{:.2}", f.semi_major_km)),
                            ("b", &format!("{:.2}", f.semi_minor_km)),
                            ("angle", &format!("{:.0}", f.orientation_deg)),
                        ],
                    )
                }),
                true,
            ),
            spec(
                PlotKind::McPeakG,
                McPlotData {
                    values: g.clone(),
                    nominal: [mc.nominal.values[0], 0.0],
                    ..Default::default()
                },
                stat_note(&g, "g"),
                false,
            ),
            spec(
                PlotKind::McHeatLoad,
                McPlotData {
                    values: q.clone(),
                    nominal: [mc.nominal.values[idx("heat_load_j_cm2")], 0.0],
                    ..Default::default()
                },
                stat_note(&q, "J/cm²"),
                false,
            ),
            spec(
                PlotKind::McScatter,
                McPlotData {
                    points: scatter,
                    nominal: [0.0, mc.nominal.values[0]],
                    ..Default::default()
                },
                strongest.map(|(p, r)| {
                    trf(
                        lang,
                        "figure.mc.against",
                        &[("key", &p.key()), ("r", &format!("{r:.2}"))],
                    )
                }),
                false,
            ),
        ];
        let sg = statistics(&g);
        fig.title = trf(
            lang,
            "figure.mc.title",
            &[
                ("name", &name_in(lang, &nominal.name)),
                ("n", &results.len()),
            ],
        );
        let peak_g = sg.map_or("-".into(), |s| {
            let f = |v: f64| format!("{v:.2}");
            trf(
                lang,
                "figure.mc.peak_g",
                &[("mean", &f(s.mean)), ("sd", &f(s.std)), ("p99", &f(s.p99))],
            )
        });
        let footprint = fp.map_or_else(
            || tr(lang, "figure.mc.no_footprint").to_string(),
            |f| {
                let place = super::scene::coordinates(
                    f.center_latitude_deg.to_radians(),
                    f.center_longitude_deg.to_radians(),
                );
                trf(
                    lang,
                    "figure.mc.footprint",
                    &[
                        ("sigma", &sigma_text(f.sigma)),
                        ("p", &format!("{:.1}", 100.0 * f.probability)),
                        ("a", &format!("{:.1}", f.semi_major_km)),
                        ("b", &format!("{:.1}", f.semi_minor_km)),
                        ("place", &place),
                    ],
                )
            },
        );
        fig.summary = trf(
            lang,
            "figure.mc.summary",
            &[
                ("seed", &mc.dispersions.seed),
                ("g", &peak_g),
                ("footprint", &footprint),
            ],
        );
        fig
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn histogram_counts_every_value_once() {
        let v: Vec<f64> = (0..100).map(f64::from).collect();
        let h = histogram(&v);
        assert_eq!(h.len(), 10);
        assert_eq!(h.iter().map(|b| b.2).sum::<usize>(), 100);
        assert!(h.iter().all(|b| b.2 == 10));
    }
}
