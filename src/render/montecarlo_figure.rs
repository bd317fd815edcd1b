//! The figure of a Monte Carlo: the nominal run's figure, its globe zoomed to the landing area
//! with the dispersed runs drawn faintly and their end points and k-σ ellipse, the four Monte
//! Carlo plots, and the title and summary line of the runs.

use super::View;
use super::camera::OrbitCamera;
use super::figure::Figure;
use super::montecarlo_view::{McCompared, McPlotData, decimals, sigma_text, strongest_input};
use super::plots::{PlotKind, PlotSpec};
use super::theme::Theme;
use crate::i18n::{Lang, name_in, planet_in, tr, trf};
use crate::sim::Trajectory;
use crate::sim::dispersion::{
    Footprint, MonteCarlo, OUTCOMES, RunResult, flown, statistics, tangent_plane_km,
};

/// The column of an outcome in a run's values (0 if it has none).
fn outcome_index(name: &str) -> usize {
    OUTCOMES.iter().position(|n| *n == name).unwrap_or(0)
}

/// The flown runs' end points (latitude, longitude in degrees).
fn end_points_deg(results: &[RunResult]) -> Vec<(f64, f64)> {
    let (ilat, ilon) = (
        outcome_index("final_latitude_deg"),
        outcome_index("final_longitude_deg"),
    );
    flown(results)
        .map(|o| (o.values[ilat], o.values[ilon]))
        .collect()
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
        let ends = end_points_deg(results);
        let fp = mc.footprint(results, mc.footprint_sigma);
        fig.show_landing_area(nominal, mc, fp, &ends, faint, lang);
        fig.plots = mc_plots(nominal, mc, results, fp, &ends, lang);
        fig.title = trf(
            lang,
            "figure.mc.title",
            &[
                ("name", &name_in(lang, &nominal.name)),
                ("n", &results.len()),
            ],
        );
        fig.summary = mc_summary(mc, results, fp, lang);
        fig
    }

    /// [`Self::monte_carlo`] of a guided `mc` with the same draws flown open loop (`open`, its
    /// `open_results`) beside it: the open loop's end points and ellipse on the globe, which
    /// frames both, and on the footprint plot, with the two ellipses' sizes under it.
    #[allow(clippy::too_many_arguments)]
    pub fn monte_carlo_compared(
        nominal: &Trajectory,
        mc: &MonteCarlo,
        results: &[RunResult],
        open: &MonteCarlo,
        open_results: &[RunResult],
        faint: &[Trajectory],
        view: View,
        theme: Theme,
        lang: Lang,
    ) -> Figure {
        let mut fig = Figure::monte_carlo(nominal, mc, results, faint, view, theme, lang);
        let radius_km = nominal.world.planet.radius_m / 1e3;
        let fp = mc.footprint(results, mc.footprint_sigma);
        let open_fp = open.footprint(open_results, mc.footprint_sigma);
        let open_ends = end_points_deg(open_results);
        {
            let scene = std::sync::Arc::make_mut(&mut fig.scene);
            let size = fp.map_or(0.01, |f| (f.semi_major_km / radius_km).to_degrees() * 0.03);
            let outline = open_fp
                .map(|f| f.outline_deg(91, radius_km))
                .unwrap_or_default();
            scene.add_compared_marks(&open_ends, size.max(1e-4), &outline);
        }
        fig.frame_landing_area(nominal, mc, lang);
        let centre = footprint_centre(mc, fp);
        let plane = |pts: &[(f64, f64)]| plane_points_km(pts, centre, radius_km);
        let compared = McCompared {
            points: plane(&open_ends),
            ellipse: open_fp.map_or_else(Vec::new, |f| plane(&f.outline_deg(91, radius_km))),
        };
        let note = match (fp, open_fp) {
            (Some(g), Some(o)) => Some(trf(
                lang,
                "figure.mc.open_loop_note",
                &[
                    ("a", &format!("{:.2}", o.semi_major_km)),
                    ("b", &format!("{:.2}", o.semi_minor_km)),
                    (
                        "ratio",
                        &format!(
                            "{:.0}",
                            o.semi_major_km * o.semi_minor_km / (g.semi_major_km * g.semi_minor_km)
                        ),
                    ),
                ],
            )),
            _ => None,
        };
        if let Some(plot) = fig
            .plots
            .iter_mut()
            .find(|p| p.kind == PlotKind::McFootprint)
        {
            if let Some(d) = plot.mc.as_mut() {
                d.compared = Some(compared);
            }
            if let Some(line) = note {
                plot.note = Some(
                    plot.note
                        .take()
                        .map_or(line.clone(), |n| format!("{n} · {line}")),
                );
            }
        }
        // Beside the two footprints, why they differ: the guided runs' bank histories, each its
        // own answer to its dispersions, about the one schedule every open-loop run flies.
        if let Some(i) = fig
            .plots
            .iter()
            .position(|p| p.kind == PlotKind::McHeatLoad)
        {
            fig.plots[i] = bank_histories(nominal, faint, theme, lang);
        }
        fig.title = trf(
            lang,
            "figure.mc.title_compared",
            &[
                ("name", &name_in(lang, &nominal.name)),
                ("n", &results.len()),
            ],
        );
        fig
    }

    /// The globe of the runs: the faint paths, the end points and the ellipse (`fp`) on the
    /// ground, and the camera zoomed so that they fill the view, with a caption of its width.
    fn show_landing_area(
        &mut self,
        nominal: &Trajectory,
        mc: &MonteCarlo,
        fp: Option<Footprint>,
        ends: &[(f64, f64)],
        faint: &[Trajectory],
        lang: Lang,
    ) {
        let radius_km = nominal.world.planet.radius_m / 1e3;
        {
            let scene = std::sync::Arc::make_mut(&mut self.scene);
            scene.faint_paths = faint.iter().map(|t| scene.lifted_path(t, 150)).collect();
            let size = fp.map_or(0.01, |f| (f.semi_major_km / radius_km).to_degrees() * 0.03);
            let outline = fp.map(|f| f.outline_deg(91, radius_km)).unwrap_or_default();
            scene.add_ground_marks(ends, size.max(1e-4), &outline);
            scene.lower_track_and_end_to_marks();
            scene.drop_lines = false;
        }
        self.frame_landing_area(nominal, mc, lang);
    }

    /// The camera zoomed so that the end points and the ellipses on the ground (both clouds'
    /// when there are two) fill the view, with a caption of its width.
    fn frame_landing_area(&mut self, nominal: &Trajectory, mc: &MonteCarlo, lang: Lang) {
        let radius_km = nominal.world.planet.radius_m / 1e3;
        let area: Vec<glam::Vec3> = self
            .scene
            .ground_marks
            .iter()
            .chain(&self.scene.compared_marks)
            .flat_map(|m| m.iter().copied())
            .collect();
        if !area.is_empty() {
            self.camera = OrbitCamera::framing_landing_area(&area);
            let across_km = 2.0
                * self.camera.distance as f64
                * (0.5 * self.camera.fov_y_rad as f64).tan()
                * radius_km;
            self.globe_caption = Some(trf(
                lang,
                "figure.globe.landing_area",
                &[
                    ("planet", &planet_in(lang, &nominal.world.planet)),
                    ("km", &format!("{across_km:.0}")),
                    ("sigma", &sigma_text(mc.footprint_sigma)),
                ],
            ));
        }
    }
}

/// The centre of the footprint plot's tangent plane: the ellipse's centre, or the nominal end
/// without an ellipse (degrees).
fn footprint_centre(mc: &MonteCarlo, fp: Option<Footprint>) -> (f64, f64) {
    let (ilat, ilon) = (
        outcome_index("final_latitude_deg"),
        outcome_index("final_longitude_deg"),
    );
    fp.map_or((mc.nominal.values[ilat], mc.nominal.values[ilon]), |f| {
        (f.center_latitude_deg, f.center_longitude_deg)
    })
}

/// Ground points (latitude, longitude in degrees) as the footprint plot's points: east and
/// north (km) in the tangent plane at `centre`.
fn plane_points_km(pts: &[(f64, f64)], centre: (f64, f64), radius_km: f64) -> Vec<[f64; 2]> {
    tangent_plane_km(pts, centre, radius_km)
        .into_iter()
        .map(|(e, n)| [e, n])
        .collect()
}

/// A Monte Carlo plot of `kind` drawing `data`, with its note.
fn mc_spec(
    lang: Lang,
    kind: PlotKind,
    data: McPlotData,
    note: Option<String>,
    legend: bool,
) -> PlotSpec {
    PlotSpec {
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
        title: None,
    }
}

/// "mean ± σ unit, 1st–99th percentiles" of `v`, to the decimals its spread shows.
fn stat_note(v: &[f64], unit: &str, lang: Lang) -> Option<String> {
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
}

/// The four Monte Carlo plots: the footprint in the local tangent plane (km, centred on the
/// ellipse or the nominal end), histograms of the peak deceleration and the heat load, and
/// the peak deceleration against the input it follows most.
fn mc_plots(
    nominal: &Trajectory,
    mc: &MonteCarlo,
    results: &[RunResult],
    fp: Option<Footprint>,
    ends: &[(f64, f64)],
    lang: Lang,
) -> Vec<PlotSpec> {
    let radius_km = nominal.world.planet.radius_m / 1e3;
    let (ilat, ilon) = (
        outcome_index("final_latitude_deg"),
        outcome_index("final_longitude_deg"),
    );
    let iq = outcome_index("heat_load_j_cm2");
    let centre = footprint_centre(mc, fp);
    let plane = |pts: &[(f64, f64)]| plane_points_km(pts, centre, radius_km);
    let nominal_end = plane(&[(mc.nominal.values[ilat], mc.nominal.values[ilon])])[0];
    let column = |k: usize| flown(results).map(|o| o.values[k]).collect::<Vec<_>>();
    let g = column(0);
    let q = column(iq);
    let strongest = strongest_input(mc, results);
    let scatter: Vec<[f64; 2]> = strongest.map_or_else(Vec::new, |(p, _)| {
        results
            .iter()
            .filter_map(|r| r.flown().map(|o| [r.draw.of(p), o.values[0]]))
            .collect()
    });
    let footprint_note = fp.map(|f| {
        let angle = format!("{:.0}", f.orientation_deg);
        ellipse_text(lang, "figure.mc.footprint_note", &f, 2, ("angle", &angle))
    });
    let footprint = McPlotData {
        points: plane(ends),
        ellipse: fp.map_or_else(Vec::new, |f| {
            f.outline_km(91).into_iter().map(|(e, n)| [e, n]).collect()
        }),
        sigma: fp.map_or(0.0, |f| f.sigma),
        nominal: nominal_end,
        ..Default::default()
    };
    let against_note = strongest.map(|(p, r)| {
        trf(
            lang,
            "figure.mc.against",
            &[("key", &p.key()), ("r", &format!("{r:.2}"))],
        )
    });
    vec![
        mc_spec(lang, PlotKind::McFootprint, footprint, footprint_note, true),
        mc_spec(
            lang,
            PlotKind::McPeakG,
            McPlotData {
                values: g.clone(),
                nominal: [mc.nominal.values[0], 0.0],
                ..Default::default()
            },
            stat_note(&g, "g", lang),
            false,
        ),
        mc_spec(
            lang,
            PlotKind::McHeatLoad,
            McPlotData {
                values: q.clone(),
                nominal: [mc.nominal.values[iq], 0.0],
                ..Default::default()
            },
            stat_note(&q, "J/cm²", lang),
            false,
        ),
        mc_spec(
            lang,
            PlotKind::McScatter,
            McPlotData {
                points: scatter,
                nominal: [0.0, mc.nominal.values[0]],
                ..Default::default()
            },
            against_note,
            false,
        ),
    ]
}

/// The summary line of the runs: the seed, the peak deceleration's mean, σ and 99th
/// percentile, and the footprint's ellipse and centre.
fn mc_summary(mc: &MonteCarlo, results: &[RunResult], fp: Option<Footprint>, lang: Lang) -> String {
    let g: Vec<f64> = flown(results).map(|o| o.values[0]).collect();
    let peak_g = statistics(&g).map_or("-".into(), |s| {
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
            ellipse_text(lang, "figure.mc.footprint", &f, 1, ("place", &place))
        },
    );
    trf(
        lang,
        "figure.mc.summary",
        &[
            ("seed", &mc.dispersions.seed),
            ("g", &peak_g),
            ("footprint", &footprint),
        ],
    )
}

/// The sentence `key` of a footprint ellipse: its k, the share of a Gaussian cloud it holds, its
/// semi-axes (km, to `decimals`), and one more placeholder (`last`: its orientation or place).
fn ellipse_text(
    lang: Lang,
    key: &str,
    f: &Footprint,
    decimals: usize,
    last: (&str, &str),
) -> String {
    trf(
        lang,
        key,
        &[
            ("sigma", &sigma_text(f.sigma)),
            ("p", &format!("{:.1}", 100.0 * f.probability)),
            ("a", &format!("{:.decimals$}", f.semi_major_km)),
            ("b", &format!("{:.decimals$}", f.semi_minor_km)),
            (last.0, &last.1),
        ],
    )
}

/// The bank plot of a guided Monte Carlo beside its open loop: the `faint` guided runs' bank
/// histories, faint, and on top the nominal's, which is the schedule every open-loop run flies.
fn bank_histories(
    nominal: &Trajectory,
    faint: &[Trajectory],
    theme: Theme,
    lang: Lang,
) -> PlotSpec {
    let guided = tr(lang, "figure.mc.guided_banks");
    let overlays: Vec<(String, &Trajectory)> = faint
        .iter()
        .enumerate()
        .map(|(i, t)| {
            (
                if i == 0 {
                    guided.to_string()
                } else {
                    String::new()
                },
                t,
            )
        })
        .collect();
    let options = super::figure::FigureOptions {
        plots: vec![PlotKind::Bank],
        lang,
        ..Default::default()
    };
    let fig = Figure::with_options(nominal, &overlays, None, View::Plots, theme, &options);
    let mut spec = fig
        .plots
        .into_iter()
        .next()
        .expect("the bank plot asked for");
    // The bank flown only: no commanded companions.
    spec.curves
        .retain(|c| c.series == super::plots::Series::Quantity);
    let faint_colour = theme.curves[0].gamma_multiply(0.35);
    for c in spec.curves.iter_mut().skip(1) {
        c.style = super::plots::CurveStyle::Solid;
        c.color = Some(faint_colour);
    }
    if !spec.curves.is_empty() {
        let mut schedule = spec.curves.remove(0);
        schedule.label = tr(lang, "figure.mc.open_loop_schedule").to_string();
        schedule.color = Some(theme.text);
        spec.curves.push(schedule);
    }
    spec.markers.clear();
    spec.events.clear();
    spec.note = Some(trf(lang, "figure.mc.bank_note", &[("n", &faint.len())]));
    spec.title = Some(tr(lang, "figure.mc.bank_title").to_string());
    spec
}
