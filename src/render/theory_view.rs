//! The closed form on the figure: which plots show it, its curve along the run, and the line
//! under a plot's title with its difference from the numbers.

use crate::words::TheoryWords;
use egui::Color32;

use super::plots::{Curve, CurveStyle, PlotKind};
use crate::i18n::{Lang, tr, trf};
use crate::sim::theory::report::TheoryReport;

/// Plots that show a closed form.
pub(crate) fn theory_applies(kind: PlotKind) -> bool {
    matches!(
        kind,
        PlotKind::AltitudeSpeed
            | PlotKind::Deceleration
            | PlotKind::HeatFlux
            | PlotKind::Nondimensional
    )
}

/// The closed form along the run: at each sample's altitude, its speed, deceleration and
/// convective heat flux (the nondimensional density stays the run's).
pub(crate) fn theory_curve(
    rep: &TheoryReport,
    current: &Curve,
    color: Color32,
    lang: Lang,
) -> Curve {
    let mut c = current.clone();
    c.label = trf(
        lang,
        "figure.closed_form",
        &[("label", &rep.label_in(lang))],
    );
    c.style = CurveStyle::Dotted;
    c.color = Some(color);
    let mut samples = c.samples.to_vec();
    for s in &mut samples {
        if let Some(p) = rep.at(s) {
            s.speed_m_s = p.speed_m_s;
            s.deceleration_g = p.deceleration_g;
            s.heat_flux_w_m2 = p.heat_flux_w_m2;
        }
    }
    c.samples = samples.into();
    c
}

/// The line under a plot's title: the closed form's value and its difference from the numbers.
pub(crate) fn theory_note(rep: &TheoryReport, kind: PlotKind, lang: Lang) -> Option<String> {
    let (q, unit) = match kind {
        PlotKind::Deceleration => match rep.regime {
            "ballistic" => ("peak_deceleration_g", "g"),
            _ => ("hypersonic_end_deceleration_g", "g"),
        },
        PlotKind::HeatFlux => ("peak_heat_flux_w_cm2", "W/cm²"),
        PlotKind::AltitudeSpeed => match rep.regime {
            "ballistic" => ("peak_deceleration_altitude_km", "km"),
            _ => ("range_km", "km"),
        },
        _ => return None,
    };
    let r = rep.row(q)?;
    let what = match q {
        "peak_deceleration_g" | "peak_heat_flux_w_cm2" => "figure.theory.peak",
        "hypersonic_end_deceleration_g" => "figure.theory.at_mach_5",
        "peak_deceleration_altitude_km" => "figure.theory.peak_g_altitude",
        _ => "figure.theory.range",
    };
    Some(trf(
        lang,
        "figure.theory.note",
        &[
            ("form", &rep.label_in(lang)),
            ("what", &tr(lang, what)),
            ("value", &format!("{:.1}", r.closed_form)),
            ("unit", &unit),
            ("diff", &format!("{:+.1}", r.difference_percent)),
        ],
    ))
}

/// The line under the first plot that would show a closed form, when none applies: why, from
/// the report's first remark (a glide that never settles, an ascent, no atmosphere, …).
pub(crate) fn no_closed_form_note(rep: &TheoryReport, lang: Lang) -> Option<String> {
    if rep.closed_form.is_some() {
        return None;
    }
    let why = rep.notes_in(lang).into_iter().next()?;
    Some(trf(lang, "figure.theory.does_not_apply", &[("why", &why)]))
}
