//! The descent in the app: its equations and the run's timeline, burn and landing beside them,
//! and the event buttons of the timeline.

use crate::words::StopReasonWords;
use egui::RichText;

use super::i18n::{name_in, tr, trf};
use super::state::AppState;
use crate::sim::units::{G0_M_S2, m_to_km};

/// The descent's equations and this run's numbers (shown when the scenario has a descent
/// system).
pub fn descent_equations(ui: &mut egui::Ui, st: &AppState) {
    let Some(r) = &st.descent_report else { return };
    let sys = &st.current.world.descent;
    let l = st.lang;
    ui.add_space(8.0);
    ui.label(RichText::new(tr(l, "descent.title")).strong());
    if !sys.parachutes.is_empty() {
        ui.label(RichText::new("D = ½ρV² (C_D S_body + Σ C_D,i S_i f_i(t)) / m").monospace());
        ui.label(RichText::new(tr(l, "descent.filling")).monospace());
        ui.label(RichText::new("V_terminal = √(2 m g / (ρ C_D S))").monospace());
        egui::Grid::new("chutes").striped(true).show(ui, |ui| {
            for h in [
                tr(l, "descent.parachute"),
                tr(l, "descent.opens_at"),
                "km",
                "m/s",
                tr(l, "descent.opening_g"),
            ] {
                ui.label(RichText::new(h).small().strong());
            }
            ui.end_row();
            for c in &r.parachutes {
                ui.label(&c.name).on_hover_text(&c.trigger);
                match &c.deploy {
                    Some(d) => {
                        ui.label(format!("{:.1} s", d.t_s));
                        ui.label(format!("{:.2}", m_to_km(d.alt_m)));
                        ui.label(format!("{:.1}", d.speed_m_s));
                        ui.label(c.opening_load_g.map_or("-".into(), |g| format!("{g:.2}")));
                    }
                    None => {
                        ui.label(tr(l, "descent.never")).on_hover_text(trf(
                            l,
                            "descent.never_tip",
                            &[("trigger", &c.trigger)],
                        ));
                        ui.label("-");
                        ui.label("-");
                        ui.label("-");
                    }
                }
                ui.end_row();
            }
        });
    }
    if let (Some(e), Some(engine)) = (&r.engine, &sys.engine) {
        ui.label(RichText::new("dm/dt = −T / (Isp g0),  Δv = Isp g0 ln(m0 / m1)").monospace());
        match engine.guidance {
            crate::sim::descent::EngineLaw::GravityTurn => {
                ui.label(RichText::new("T against V, a = sin|γ| (V²/(2h) + g)").monospace())
                    .on_hover_text(tr(l, "descent.suicide_burn_tip"));
            }
            crate::sim::descent::EngineLaw::ConstantThrust => {
                ui.label(RichText::new(tr(l, "descent.solid_motors")).monospace());
            }
            crate::sim::descent::EngineLaw::Apollo(_) => {
                ui.label(
                    RichText::new("a_z = 12 (h_T − h)/t² − 6 (v_T + v_z)/t,  a_x = −v_x / t")
                        .monospace(),
                )
                .on_hover_text(tr(l, "descent.apollo_tip"));
            }
        }
        let c = engine.isp_s * G0_M_S2;
        ui.label(trf(
            l,
            "descent.burn",
            &[
                ("t", &format!("{:.1}", e.burn_time_s)),
                ("used", &format!("{:.0}", e.propellant_used_kg)),
                ("left", &format!("{:.0}", e.propellant_left_kg)),
                ("dv", &format!("{:.1}", e.delta_v_m_s)),
                ("tsiolkovsky", &format!("{:.1}", e.tsiolkovsky_delta_v_m_s)),
                ("c", &format!("{c:.0}")),
            ],
        ));
        if let Some(g) = &r.gate {
            ui.label(trf(
                l,
                "descent.gate",
                &[
                    ("t", &format!("{:.1}", g.t_s)),
                    ("h", &format!("{:.0}", g.alt_m)),
                    ("down", &format!("{:.2}", g.vertical_speed_m_s)),
                    ("across", &format!("{:.2}", g.horizontal_speed_m_s)),
                ],
            ));
        }
    }
    match &r.touchdown {
        Some(td) => {
            ui.label(
                RichText::new(trf(
                    l,
                    "descent.touchdown",
                    &[
                        ("t", &format!("{:.1}", td.t_s)),
                        ("v", &format!("{:.2}", td.speed_m_s)),
                        ("down", &format!("{:.2}", td.vertical_speed_m_s)),
                        ("across", &format!("{:.2}", td.horizontal_speed_m_s)),
                        (
                            "place",
                            &crate::render::scene::coordinates(td.lat_rad, td.lon_rad),
                        ),
                    ],
                ))
                .strong(),
            );
        }
        None => {
            ui.label(trf(
                l,
                "descent.no_touchdown",
                &[("reason", &st.current.stop_reason.describe_in(l))],
            ));
        }
    }
}

/// Buttons under the time slider that move the cursor to each event of the descent or of the
/// ascent (staging, fairing, pitch-over, insertion).
pub fn event_buttons(ui: &mut egui::Ui, st: &mut AppState) {
    if st.current.world.descent.is_empty() && st.current.world.ascent.is_none() {
        return;
    }
    let mut jump = None;
    let l = st.lang;
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(tr(l, "descent.events")).small());
        for e in &st.current.events {
            if !e.kind.is_descent() && !e.kind.is_ascent() {
                continue;
            }
            let kind = tr(l, &format!("event.{}", e.kind.id()));
            let text = match st.current.event_item(e) {
                Some(n) => format!("{kind} ({}) {:.0} s", name_in(l, n), e.t_s),
                None => format!("{kind} {:.0} s", e.t_s),
            };
            if ui
                .small_button(text)
                .on_hover_text(trf(
                    l,
                    "descent.event_tip",
                    &[
                        ("h", &format!("{:.3}", m_to_km(e.alt_m))),
                        ("v", &format!("{:.1}", e.speed_m_s)),
                    ],
                ))
                .clicked()
            {
                jump = Some(e.t_s);
            }
        }
    });
    if let Some(t) = jump {
        st.set_time(t);
    }
}
