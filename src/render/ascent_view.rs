//! The ascent on the figure: its events as lines on the time plots (pitch-over, each burnout,
//! fairing, insertion), the burnouts on the profile, the notes under the plot titles, the extra
//! series (inertial speed, flight-path angle) and the summary line.

use crate::words::StopReasonWords;
use egui::Color32;

use super::plots::{Curve, PlotKind, PlotMarker, Series};
use super::theme::Theme;
use crate::i18n::{Lang, model_in, name_in, planet_in, tr, trf};
use crate::sim::trajectory::{EventKind, Sample, Trajectory};
use crate::sim::units::{m_to_km, rad_to_deg};

/// The ascent's events drawn on the time plots.
pub(crate) fn ascent_event_lines(traj: &Trajectory, lang: Lang) -> Vec<(f64, String)> {
    let Some(a) = traj.launch_vehicle() else {
        return Vec::new();
    };
    traj.events
        .iter()
        .filter_map(|e| {
            let stage = e.index.and_then(|i| a.stages.get(i)).map_or_else(
                || tr(lang, "figure.event.stage").into(),
                |s| name_in(lang, &s.name),
            );
            let label = match e.kind {
                EventKind::StageBurnout => {
                    trf(lang, "figure.event.stage_out", &[("stage", &stage)])
                }
                EventKind::OrbitInsertion => tr(lang, "figure.event.insertion").into(),
                _ => return None,
            };
            Some((e.t_s, label))
        })
        .collect()
}

/// Markers of the ascent on a plot: each burnout on the profile.
pub(crate) fn ascent_markers(
    kind: PlotKind,
    traj: &Trajectory,
    theme: &Theme,
    point: &dyn Fn(PlotKind, &Sample) -> Option<[f64; 2]>,
    lang: Lang,
) -> Vec<PlotMarker> {
    if kind != PlotKind::AltitudeDownrange {
        return Vec::new();
    }
    traj.burnouts()
        .iter()
        .filter_map(|b| {
            Some(PlotMarker {
                label: name_in(lang, &b.name),
                at: point(kind, &b.sample)?,
                color: theme.deceleration,
            })
        })
        .collect()
}

/// What the run reached, in `lang`: the orbit (perigee × apogee, inclination) or the highest
/// point.
pub fn ascent_outcome(traj: &Trajectory, lang: Lang) -> String {
    match traj.final_orbit() {
        Some(o) if o.is_orbit(&traj.world) => trf(
            lang,
            "figure.ascent.orbit",
            &[
                ("perigee", &format!("{:.0}", m_to_km(o.perigee_alt_m))),
                ("apogee", &format!("{:.0}", m_to_km(o.apogee_alt_m))),
                ("i", &format!("{:.2}", rad_to_deg(o.inclination_rad))),
            ],
        ),
        _ => trf(
            lang,
            "figure.ascent.apogee",
            &[("km", &format!("{:.1}", m_to_km(traj.max_altitude_m())))],
        ),
    }
}

/// The line under an ascent plot's title; `budget` is the run's Δv budget (computed once by
/// the figure).
pub(crate) fn ascent_note(
    kind: PlotKind,
    traj: &Trajectory,
    budget: Option<&crate::sim::ascent::DeltaVBudget>,
    lang: Lang,
) -> Option<String> {
    let a = traj.launch_vehicle()?;
    let f = |v: f64, d: usize| format!("{v:.d$}");
    match kind {
        PlotKind::AltitudeDownrange => Some(ascent_outcome(traj, lang)),
        PlotKind::Mass => {
            let m0 = a.liftoff_mass_kg();
            Some(trf(
                lang,
                "figure.ascent.mass",
                &[
                    ("m0", &f(m0 / 1e3, 1)),
                    ("payload", &f(a.payload_kg / 1e3, 2)),
                    ("fraction", &f(100.0 * a.payload_kg / m0, 2)),
                ],
            ))
        }
        PlotKind::DeltaVBudget => budget.map(|b| {
            trf(
                lang,
                "figure.ascent.budget",
                &[
                    ("from", &f(m_to_km(b.start_speed_m_s), 2)),
                    ("to", &f(m_to_km(b.start_speed_m_s + b.achieved_m_s), 2)),
                    ("steering", &f(m_to_km(b.steering_loss_m_s), 2)),
                    ("off", &f(m_to_km(b.steering_off_airspeed_m_s), 2)),
                ],
            )
        }),
        PlotKind::Speed => traj.burnouts().last().map(|b| {
            trf(
                lang,
                "figure.ascent.last_burnout",
                &[
                    ("v", &f(m_to_km(b.inertial_speed_m_s), 3)),
                    ("t", &f(b.sample.t_s, 0)),
                ],
            )
        }),
        _ => None,
    }
}

/// The extra series of an ascent plot, drawn for the current run: the inertial speed beside
/// the planet-relative one, the flight-path angle beside the thrust pitch.
pub(crate) fn ascent_series(
    kind: PlotKind,
    current: &Curve,
    color: Color32,
    lang: Lang,
) -> Option<Curve> {
    let (label, series) = match kind {
        PlotKind::Speed => ("figure.ascent.inertial", Series::InertialSpeed),
        PlotKind::Pitch => ("figure.ascent.flight_path", Series::FlightPath),
        _ => return None,
    };
    Some(current.companion(tr(lang, label), series, color))
}

/// The figure's summary line of an ascent, in `lang`.
pub(crate) fn ascent_summary(traj: &Trajectory, lang: Lang) -> String {
    let s = &traj.summary;
    let f = |v: f64| format!("{v:.1}");
    trf(
        lang,
        "figure.ascent.summary",
        &[
            ("planet", &planet_in(lang, &traj.world.planet)),
            ("model", &model_in(lang, traj.world.model.id())),
            ("q", &f(s.peak_dynamic_pressure.value / 1e3)),
            ("q_alt", &f(m_to_km(s.peak_dynamic_pressure.alt_m))),
            ("g", &f(s.peak_deceleration.value)),
            ("outcome", &ascent_outcome(traj, lang)),
            ("ending", &traj.stop_reason.describe_in(lang)),
        ],
    )
}
