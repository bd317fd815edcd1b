//! The bottom of the window: the summary strip (peaks, loads, touchdown, why the run ended) and
//! the timeline (play, speed, the time slider, the event buttons).

use crate::words::StopReasonWords;
use egui::RichText;

use super::i18n::{tr, trf};
use super::state::AppState;
use crate::sim::units::{j_m2_to_j_cm2, m_to_km, w_m2_to_w_cm2};

/// The summary strip.
pub(crate) fn summary_strip(ui: &mut egui::Ui, st: &AppState) {
    let l = st.lang;
    let s = &st.current.summary;
    if st.current.world.ascent.is_some() {
        ui.horizontal_wrapped(|ui| {
            super::ascent_panel::ascent_summary(ui, st);
            ui.label(trf(
                l,
                "summary.stop",
                &[("reason", &st.current.stop_reason.describe_in(l))],
            ))
            .on_hover_text(tr(l, "summary.stop_tip"));
        });
        return;
    }
    ui.horizontal_wrapped(|ui| {
        ui.label(
            RichText::new(trf(
                l,
                "summary.peak_g",
                &[("g", &format!("{:.1}", s.peak_deceleration.value))],
            ))
            .strong(),
        )
        .on_hover_text(trf(
            l,
            "summary.peak_g_tip",
            &[
                ("alt", &format!("{:.1}", m_to_km(s.peak_deceleration.alt_m))),
                (
                    "speed",
                    &format!("{:.2}", m_to_km(s.peak_deceleration.speed_m_s)),
                ),
            ],
        ));
        ui.separator();
        ui.label(
            RichText::new(trf(
                l,
                "summary.peak_q",
                &[(
                    "q",
                    &format!("{:.0}", w_m2_to_w_cm2(s.peak_heat_flux.value)),
                )],
            ))
            .strong(),
        )
        .on_hover_text(trf(
            l,
            "summary.peak_q_tip",
            &[("alt", &format!("{:.1}", m_to_km(s.peak_heat_flux.alt_m)))],
        ));
        ui.separator();
        ui.label(
            RichText::new(trf(
                l,
                "summary.heat_load",
                &[("q", &format!("{:.0}", j_m2_to_j_cm2(s.heat_load_j_m2)))],
            ))
            .strong(),
        )
        .on_hover_text(tr(l, "summary.heat_load_tip"));
        ui.separator();
        ui.label(
            RichText::new(trf(
                l,
                "summary.peak_dynamic_pressure",
                &[("p", &format!("{:.1}", s.peak_dynamic_pressure.value / 1e3))],
            ))
            .strong(),
        )
        .on_hover_text(tr(l, "summary.peak_dynamic_pressure_tip"));
        ui.separator();
        if let Some(r) = &st.descent_report {
            if let Some(td) = &r.touchdown {
                ui.label(
                    RichText::new(trf(
                        l,
                        "summary.touchdown",
                        &[
                            ("v", &format!("{:.2}", td.speed_m_s)),
                            ("t", &format!("{:.0}", td.t_s)),
                        ],
                    ))
                    .strong(),
                )
                .on_hover_text(trf(
                    l,
                    "summary.touchdown_tip",
                    &[
                        ("down", &format!("{:.2}", td.vertical_speed_m_s)),
                        ("across", &format!("{:.2}", td.horizontal_speed_m_s)),
                        (
                            "place",
                            &crate::render::scene::coordinates(td.lat_rad, td.lon_rad),
                        ),
                    ],
                ));
                ui.separator();
            }
            if let Some(e) = &r.engine {
                ui.label(
                    RichText::new(trf(
                        l,
                        "summary.propellant",
                        &[
                            ("kg", &format!("{:.0}", e.propellant_used_kg)),
                            ("dv", &format!("{:.0}", e.delta_v_m_s)),
                        ],
                    ))
                    .strong(),
                )
                .on_hover_text(tr(l, "summary.propellant_tip"));
                ui.separator();
            }
        }
        ui.label(trf(
            l,
            "summary.stop",
            &[("reason", &st.current.stop_reason.describe_in(l))],
        ))
        .on_hover_text(tr(l, "summary.stop_tip"));
    });
}

/// The timeline.
pub(crate) fn timeline(ui: &mut egui::Ui, st: &mut AppState) {
    let end = st.current.summary.final_sample.t_s;
    ui.horizontal(|ui| {
        let l = st.lang;
        let label = if st.playing {
            "timeline.pause"
        } else {
            "timeline.play"
        };
        if ui
            .button(tr(l, label))
            .on_hover_text(tr(l, "timeline.play_tip"))
            .clicked()
        {
            if !st.playing && st.time_s >= end {
                st.set_time(0.0);
            }
            st.playing = !st.playing;
        }
        egui::ComboBox::from_id_salt("speed")
            .selected_text(format!("×{}", st.play_speed))
            .width(60.0)
            .show_ui(ui, |ui| {
                for v in [1.0, 5.0, 10.0, 30.0, 100.0, 300.0, 1000.0] {
                    ui.selectable_value(&mut st.play_speed, v, format!("×{v}"));
                }
            })
            .response
            .on_hover_text(tr(l, "timeline.speed_tip"));
        let mut t = st.time_s;
        ui.spacing_mut().slider_width = (ui.available_width() - 140.0).max(80.0);
        if ui
            .add(
                egui::Slider::new(&mut t, 0.0..=end.max(1e-3))
                    .text(tr(l, "timeline.time"))
                    .max_decimals(1),
            )
            .on_hover_text(tr(l, "timeline.time_tip"))
            .changed()
            // Not the slider's own rounding to 0.1 s of a time set elsewhere (an event button).
            && (t - (st.time_s * 10.0).round() / 10.0).abs() > 1e-9
        {
            st.set_time(t);
        }
    });
    super::descent_panel::event_buttons(ui, st);
}
