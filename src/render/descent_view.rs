//! The descent on the figure: its events as lines on the time plots, the gate and touchdown
//! markers, the notes under the plot titles, and durations as people say them.

use super::plots::{PlotKind, PlotMarker};
use super::theme::Theme;
use crate::i18n::{Lang, name_in, tr, trf};
use crate::sim::descent::DescentReport;
use crate::sim::trajectory::{EventKind, Sample, Trajectory};
use crate::sim::units::m_to_km;

/// A duration as people say it: 52 s, 13.5 min, 2 h 30 min.
pub fn duration(t_s: f64) -> String {
    if t_s < 120.0 {
        format!("{t_s:.0} s")
    } else if t_s < 3600.0 {
        format!("{:.1} min", t_s / 60.0)
    } else {
        let m = (t_s / 60.0).round() as u64;
        format!("{} h {} min", m / 60, m % 60)
    }
}

/// The descent events drawn on the time plots: deploys, jettisons, releases, ignition, gate,
/// burnout (full inflation and touchdown are left to the curves).
pub(crate) fn descent_event_lines(traj: &Trajectory, lang: Lang) -> Vec<(f64, String)> {
    traj.events
        .iter()
        .filter_map(|e| {
            let name = name_in(lang, traj.event_item(e).unwrap_or(""));
            let word = |key: &str| tr(lang, key).to_string();
            let label = match e.kind {
                EventKind::ParachuteDeploy => name,
                EventKind::Jettison => word("figure.event.jettison"),
                EventKind::ParachuteRelease => trf(lang, "figure.event.cut", &[("name", &name)]),
                EventKind::EngineIgnition => word("figure.event.ignition"),
                EventKind::EngineBurnout => word("figure.event.burnout"),
                EventKind::EngineCutoff => word("figure.event.cutoff"),
                EventKind::Gate => word("figure.event.gate"),
                _ => return None,
            };
            Some((e.t_s, label))
        })
        .collect()
}

/// Markers of the descent on a plot: the gate on the profile, the touchdown where its speed
/// reads.
pub(crate) fn descent_markers(
    kind: PlotKind,
    traj: &Trajectory,
    r: &DescentReport,
    theme: &Theme,
    point: &dyn Fn(PlotKind, &Sample) -> Option<[f64; 2]>,
    lang: Lang,
) -> Vec<PlotMarker> {
    let mut out = Vec::new();
    let at = |t: f64| traj.sample_at(t).and_then(|x| point(kind, &x));
    if let Some(g) = &r.gate
        && matches!(kind, PlotKind::DescentProfile | PlotKind::DescentRate)
        && let Some(p) = at(g.t_s)
    {
        out.push(PlotMarker {
            label: trf(
                lang,
                "figure.descent.gate",
                &[
                    ("alt", &format!("{:.0}", g.alt_m)),
                    ("v", &format!("{:.1}", g.vertical_speed_m_s)),
                ],
            ),
            at: p,
            color: theme.deceleration,
        });
    }
    // On the profile the touchdown lies under the gate's vertical descent: the gate alone.
    if let Some(td) = &r.touchdown
        && kind == PlotKind::DescentRate
        && let Some(p) = at(td.t_s)
    {
        out.push(PlotMarker {
            label: trf(
                lang,
                "figure.descent.touchdown",
                &[("v", &format!("{:.1}", td.speed_m_s))],
            ),
            at: p,
            color: theme.stop,
        });
    }
    out
}

/// The line under a descent plot's title.
pub(crate) fn descent_note(
    kind: PlotKind,
    traj: &Trajectory,
    r: &DescentReport,
    lang: Lang,
) -> Option<String> {
    let e = r.engine.as_ref();
    let f = |v: f64, d: usize| format!("{v:.d$}");
    match kind {
        PlotKind::Throttle => {
            let full = traj.world.descent.engine.as_ref()?.max_thrust_n / 1e3;
            let e = e?;
            Some(trf(
                lang,
                "figure.descent.engine",
                &[
                    ("thrust", &f(full, 1)),
                    (
                        "guidance",
                        &crate::i18n::lookup(lang, &format!("figure.guidance.{}", e.guidance))
                            .unwrap_or(e.guidance),
                    ),
                    ("t", &f(e.burn_time_s, 0)),
                ],
            ))
        }
        PlotKind::Propellant => e.map(|e| {
            trf(
                lang,
                "figure.descent.propellant",
                &[
                    ("used", &f(e.propellant_used_kg, 0)),
                    ("dv", &f(e.delta_v_m_s, 0)),
                    ("left", &f(e.propellant_left_kg, 0)),
                ],
            )
        }),
        PlotKind::Altitude => {
            let opens: Vec<String> = r
                .parachutes
                .iter()
                .filter_map(|c| {
                    c.deploy
                        .map(|d| format!("{} {:.1} km", name_in(lang, &c.name), m_to_km(d.alt_m)))
                })
                .collect();
            let list = opens.join(" · ");
            (!opens.is_empty()).then(|| trf(lang, "figure.descent.opens", &[("list", &list)]))
        }
        PlotKind::Deceleration if !r.parachutes.is_empty() => {
            let loads: Vec<String> = r
                .parachutes
                .iter()
                .filter_map(|c| {
                    c.opening_load_g
                        .map(|g| format!("{} {g:.1} g", name_in(lang, &c.name)))
                })
                .collect();
            let list = loads.join(" · ");
            (!loads.is_empty())
                .then(|| trf(lang, "figure.descent.opening_loads", &[("list", &list)]))
        }
        _ => None,
    }
}
