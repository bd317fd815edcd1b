//! The equations of motion of the selected model, with the terms the lecture notes' particular
//! cases drop shown struck through.

use egui::{Color32, RichText};

use crate::app::i18n::{Lang, tr, trf};
use crate::sim::equation_terms::{EquationTerms, sum};
use crate::sim::world::PlanetModel;

/// What a term belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Term {
    /// Always there.
    Core,
    /// Planet rotation (Coriolis ω, centrifugal ω²): dropped by the non-rotating and flat models.
    Rotation,
    /// Curvature (V²/r and 1/r): dropped or replaced by the flat model.
    Curvature,
}

use Term::{Core, Curvature, Rotation};

/// The system, term by term (DESIGN.md's form).
const EQUATIONS: &[&[(&str, Term)]] = &[
    &[("dr/dt = V sin γ", Core)],
    &[("dλ/dt = V cos γ sin ψ / ", Core), ("(r cos φ)", Curvature)],
    &[("dφ/dt = V cos γ cos ψ / ", Core), ("r", Curvature)],
    &[
        ("dV/dt = T_V − D − g sin γ", Core),
        (" + ω² r cos φ (sin γ cos φ − cos γ sin φ cos ψ)", Rotation),
    ],
    &[
        ("dγ/dt = [L cos σ + T_n − g cos γ", Core),
        (" + (V²/r) cos γ", Curvature),
        ("] / V", Core),
        (
            " + 2ω cos φ sin ψ + ω² r cos φ (cos γ cos φ + sin γ sin φ cos ψ) / V",
            Rotation,
        ),
    ],
    &[
        ("dψ/dt = [(L sin σ + T_s) / cos γ", Core),
        (" + (V²/r) cos γ sin ψ tan φ", Curvature),
        ("] / V", Core),
        (
            " − 2ω (tan γ cos φ cos ψ − sin φ) + ω² r sin φ cos φ sin ψ / (V cos γ)",
            Rotation,
        ),
    ],
    &[("dm/dt = −T / (Isp g0)", Core)],
];

fn dropped(model: PlanetModel, t: Term) -> bool {
    match (model, t) {
        (_, Core) => false,
        (PlanetModel::Rotating, _) => false,
        (PlanetModel::NonRotating, Rotation) => true,
        (PlanetModel::NonRotating, Curvature) => false,
        (PlanetModel::Flat, _) => true,
    }
}

/// Draws the equations of `model`.
/// Draws the equations of `model`; with `terms` (the values at the cursor time) each dynamic
/// equation is followed by the value of each of its terms.
pub fn equations_ui(ui: &mut egui::Ui, model: PlanetModel, terms: Option<&EquationTerms>, l: Lang) {
    ui.label(RichText::new(trf(l, "equations.title", &[("model", &model.id())])).strong());
    ui.label(tr(
        l,
        match model {
            PlanetModel::Rotating => "equations.rotating",
            PlanetModel::NonRotating => "equations.non_rotating",
            PlanetModel::Flat => "equations.flat",
        },
    ));
    ui.add_space(4.0);
    let weak = ui.visuals().weak_text_color();
    for (row, eq) in EQUATIONS.iter().enumerate() {
        ui.horizontal_wrapped(|ui| {
            ui.spacing_mut().item_spacing.x = 0.0;
            for &(text, term) in *eq {
                let mut t = RichText::new(text).monospace();
                if dropped(model, term) {
                    t = t.strikethrough().color(weak);
                } else if term != Core {
                    t = t.color(match term {
                        Rotation => Color32::from_rgb(200, 110, 20),
                        _ => Color32::from_rgb(40, 130, 200),
                    });
                }
                ui.label(t);
            }
        });
        let values = terms.and_then(|t| match row {
            3 => Some(("dV/dt", &t.speed)),
            4 => Some(("V dγ/dt", &t.flight_path)),
            5 => Some(("V cos γ dψ/dt", &t.heading)),
            _ => None,
        });
        if let Some((lhs, list)) = values {
            let parts: Vec<String> = list
                .iter()
                .map(|(name, v)| format!("{name} = {v:+.3e}"))
                .collect();
            ui.label(
                RichText::new(format!(
                    "  {lhs} = {:+.3e} m/s²: {}",
                    sum(list),
                    parts.join(" · ")
                ))
                .small()
                .color(weak),
            );
        }
    }
    ui.add_space(4.0);
    ui.label(RichText::new("D = ½ρV²S C_D / m,  L = (L/D) D,  g = μ/r²,  β = m/(C_D S)").small());
    ui.label(RichText::new(tr(l, "equations.thrust")).small());
    ui.label(RichText::new(tr(l, "equations.legend")).small());
}
