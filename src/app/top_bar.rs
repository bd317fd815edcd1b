//! The top bar: view, theme, about, lessons, language, equations, theory, plots, log time, and
//! the exports and import.

use egui::RichText;

use super::i18n::{tr, trf};
use super::state::AppState;
use super::ui::{Platform, UiState};
use crate::render::plots::PlotKind;
use crate::render::{ThemeKind, View};

/// Draws the top bar.
pub(crate) fn top_bar(
    ui: &mut egui::Ui,
    st: &mut AppState,
    us: &mut UiState,
    platform: &mut dyn Platform,
) {
    let l = st.lang;
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("EDLA").strong().size(18.0))
            .on_hover_text(tr(l, "top.app_tip"));
        ui.separator();
        let mut view = st.view;
        ui.label(tr(l, "top.view"));
        for (v, name, tip) in [
            (View::All, "top.view_all", "top.view_all_tip"),
            (View::Globe, "top.view_globe", "top.view_globe_tip"),
            (View::Plots, "top.view_plots", "top.view_plots_tip"),
        ] {
            ui.selectable_value(&mut view, v, tr(l, name))
                .on_hover_text(tr(l, tip));
        }
        if view != st.view {
            st.view = view;
            st.figure.view = view;
        }
        ui.separator();
        let dark = st.theme == ThemeKind::Dark;
        if ui
            .button(tr(
                l,
                if dark {
                    "top.light_theme"
                } else {
                    "top.dark_theme"
                },
            ))
            .on_hover_text(tr(l, "top.theme_tip"))
            .clicked()
        {
            st.theme = if dark {
                ThemeKind::Light
            } else {
                ThemeKind::Dark
            };
            st.rebuild_figure();
        }
        ui.toggle_value(&mut us.about_open, tr(l, "top.about"))
            .on_hover_text(tr(l, "top.about_tip"));
        if ui
            .button(tr(l, "top.lessons"))
            .on_hover_text(tr(l, "top.lessons_tip"))
            .clicked()
        {
            us.status = platform.open_lessons(l);
        }
        egui::ComboBox::from_id_salt("lang")
            .selected_text(l.name())
            .show_ui(ui, |ui| {
                for choice in super::i18n::Lang::ALL {
                    if ui
                        .selectable_value(&mut st.lang, choice, choice.name())
                        .changed()
                    {
                        st.rebuild_figure();
                    }
                }
            })
            .response
            .on_hover_text(tr(l, "language"));
        ui.toggle_value(&mut us.equations_open, tr(l, "top.equations"))
            .on_hover_text(tr(l, "top.equations_tip"));
        if ui
            .toggle_value(&mut st.theory, tr(l, "top.theory"))
            .on_hover_text(tr(l, "top.theory_tip"))
            .changed()
        {
            st.rebuild_figure();
        }
        ui.menu_button(tr(l, "top.choose_plots"), |ui| {
            let mut changed = false;
            let mut plots = st.effective_plots();
            for k in PlotKind::ALL {
                let mut on = plots.contains(&k);
                if ui
                    .checkbox(&mut on, k.title_in(l))
                    .on_hover_text(trf(
                        l,
                        "top.plot_tip",
                        &[("y", &k.axis_labels_in(l).1), ("x", &k.axis_labels_in(l).0)],
                    ))
                    .changed()
                {
                    if on && plots.len() < crate::render::plots::MAX_PLOTS {
                        plots.push(k);
                    } else if !on && plots.len() > 1 {
                        plots.retain(|p| *p != k);
                    }
                    st.plots = plots.clone();
                    changed = true;
                }
            }
            if ui
                .button(tr(l, "top.run_defaults"))
                .on_hover_text(tr(l, "top.run_defaults_tip"))
                .clicked()
            {
                st.plots.clear();
                changed = true;
            }
            ui.label(
                RichText::new(trf(
                    l,
                    "top.plots_count",
                    &[("n", &crate::render::plots::MAX_PLOTS)],
                ))
                .small(),
            );
            if changed {
                st.rebuild_figure();
            }
        })
        .response
        .on_hover_text(trf(
            l,
            "top.choose_plots_tip",
            &[("n", &crate::render::plots::MAX_PLOTS)],
        ));
        let mut log_time = st.effective_log_time();
        if ui
            .toggle_value(&mut log_time, tr(l, "top.log_time"))
            .on_hover_text(tr(l, "top.log_time_tip"))
            .changed()
        {
            st.log_time = Some(log_time);
            st.rebuild_figure();
        }
        ui.separator();
        if ui
            .button(tr(l, "top.png"))
            .on_hover_text(tr(l, "top.png_tip"))
            .clicked()
        {
            us.status = match platform.render_png(st) {
                Ok(png) => {
                    platform.save(&format!("edla-{}.png", st.preset_id), &png, "image/png", l)
                }
                Err(e) => trf(l, "top.png_failed", &[("error", &e)]),
            };
        }
        if ui
            .button(tr(l, "top.csv"))
            .on_hover_text(tr(l, "top.csv_tip"))
            .clicked()
        {
            us.status = platform.save(
                &format!("edla-{}.csv", st.preset_id),
                st.current.to_csv().as_bytes(),
                "text/csv",
                l,
            );
        }
        if ui
            .button(tr(l, "top.toml"))
            .on_hover_text(tr(l, "top.toml_tip"))
            .clicked()
        {
            us.status = platform.save(
                &format!("edla-{}.toml", st.preset_id),
                st.scenario_toml().as_bytes(),
                "application/toml",
                l,
            );
        }
        if ui
            .button(tr(l, "top.import"))
            .on_hover_text(tr(l, "top.import_tip"))
            .clicked()
            && let Err(e) = platform.pick_toml(l)
        {
            us.status = e;
        }
        if !us.status.is_empty() {
            ui.separator();
            ui.label(RichText::new(&us.status).small());
        }
    });
}
