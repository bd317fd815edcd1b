//! The analysis side panel: each term of the equations at the cursor time, the closed form
//! against the numbers, and the comparisons (the particular cases, gliding against ballistic).

use crate::words::TheoryWords;
use egui::RichText;

use super::i18n::{tr, trf};
use super::state::AppState;
use crate::sim::compare::Outcome;

/// Each term of the equations at the cursor time, with its value (the notes' 1.4.3).
pub fn terms_at_cursor(ui: &mut egui::Ui, st: &AppState) {
    let Some(x) = st.current.sample_at(st.time_s) else {
        return;
    };
    let l = st.lang;
    ui.add_space(6.0);
    ui.label(RichText::new(trf(l, "analysis.terms", &[("t", &format!("{:.1}", x.t_s))])).strong());
    egui::Grid::new("terms_grid").striped(true).show(ui, |ui| {
        for (name, v) in [
            ("analysis.lift", x.terms.lift_m_s2),
            ("analysis.drag", x.terms.drag_m_s2),
            ("analysis.gravity", x.terms.gravity_m_s2),
            ("analysis.centrifugal", x.terms.centrifugal_m_s2),
            ("analysis.coriolis", x.terms.coriolis_m_s2),
            ("analysis.transport", x.terms.transport_m_s2),
        ] {
            ui.label(tr(l, name));
            ui.label(RichText::new(format!("{v:.3e} m/s²")).monospace());
            ui.end_row();
        }
    });
}

/// The closed form against the numbers (the `edla theory` table).
pub fn theory_table(ui: &mut egui::Ui, st: &AppState) {
    let Some(rep) = &st.theory_report else {
        return;
    };
    ui.add_space(6.0);
    ui.label(
        RichText::new(trf(
            st.lang,
            "analysis.closed_form",
            &[("name", &rep.label_in(st.lang))],
        ))
        .strong(),
    )
    .on_hover_text(rep.assumptions_in(st.lang));
    let l = st.lang;
    egui::Grid::new("theory_grid").striped(true).show(ui, |ui| {
        if !rep.rows.is_empty() {
            for h in [
                "analysis.quantity",
                "analysis.closed",
                "analysis.numbers",
                "analysis.difference",
            ] {
                ui.label(RichText::new(tr(l, h)).small().strong());
            }
            ui.end_row();
        }
        for r in &rep.rows {
            let name = crate::i18n::lookup(l, &format!("analysis.row.{}", r.quantity));
            ui.label(name.unwrap_or(&r.quantity))
                .on_hover_text(&r.quantity);
            ui.label(RichText::new(format!("{:.4}", r.closed_form)).monospace());
            ui.label(RichText::new(format!("{:.4}", r.numerical)).monospace());
            ui.label(RichText::new(format!("{:+.1} %", r.difference_percent)).monospace());
            ui.end_row();
        }
    });
    for n in rep.notes_in(l) {
        ui.label(RichText::new(n).small());
    }
}

/// The overlaid runs against the current one: peak g, heat flux, heat load, range and time, and
/// each overlay's difference in percent (the `edla compare` table).
pub fn comparison_table(ui: &mut egui::Ui, st: &AppState) {
    if st.variants.is_empty() {
        return;
    }
    let l = st.lang;
    let current = Outcome::of(tr(l, "analysis.this_run"), &st.current);
    ui.add_space(6.0);
    ui.label(RichText::new(tr(l, "analysis.comparison")).strong())
        .on_hover_text(tr(l, "analysis.comparison_tip"));
    egui::Grid::new("compare_grid")
        .striped(true)
        .show(ui, |ui| {
            for h in [
                "analysis.run",
                "analysis.peak_g",
                "analysis.peak_q",
                "analysis.heat_load",
                "analysis.range",
                "analysis.time",
            ] {
                ui.label(RichText::new(tr(l, h)).small().strong());
            }
            ui.end_row();
            ui.label(&current.label);
            for (_, v) in current.values() {
                ui.label(RichText::new(format!("{v:.4}")).monospace());
            }
            ui.end_row();
            for (label, t) in &st.variants {
                let o = Outcome::of(crate::words::overlay_label_in(l, label), t);
                ui.label(&o.label);
                for (_, d) in o.differences_percent(&current) {
                    ui.label(RichText::new(format!("{d:+.1} %")).monospace());
                }
                ui.end_row();
            }
        });
}
