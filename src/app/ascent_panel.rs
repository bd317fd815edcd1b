//! The ascent in the app: the rocket equations of the notes (3.3) with this run's numbers, the
//! stage table (mass ratio, structural coefficient, ideal Δv, burnout), the Δv budget and the
//! orbit; and the summary strip's ascent figures.

use egui::RichText;

use super::i18n::{tr, trf};
use super::state::AppState;
use crate::sim::ascent::UpperLaw;
use crate::sim::theory::rocket::MassParameters;
use crate::sim::units::{G0_M_S2, m_to_km, rad_to_deg};

/// The ascent's equations and this run's numbers (shown for a launch vehicle).
pub fn ascent_equations(ui: &mut egui::Ui, st: &AppState) {
    let t = &st.current;
    let Some(a) = t.launch_vehicle() else { return };
    let l = st.lang;
    ui.add_space(8.0);
    ui.label(RichText::new(tr(l, "ascent.title")).strong());
    ui.label(RichText::new("Δv = c ln(m0 / m_f),  c = Isp g0").monospace())
        .on_hover_text(tr(l, "ascent.tsiolkovsky_tip"));
    ui.label(RichText::new("T = (dm/dt) c_vac − p_a A_e,  c_vac = Isp_vac g0").monospace())
        .on_hover_text(tr(l, "ascent.thrust_tip"));
    ui.label(RichText::new("dV/dt = T cos α / m − D/m − g sin γ").monospace());
    ui.label(RichText::new("V dγ/dt = T sin α / m − (g − V²/r) cos γ").monospace())
        .on_hover_text(tr(l, "ascent.gravity_turn_tip"));
    if let Some((k, law)) = a.guidance.upper {
        let text = match law {
            UpperLaw::Explicit { target_altitude_m } => trf(
                l,
                "ascent.explicit",
                &[
                    ("stage", &a.stages[k].name),
                    ("h", &format!("{:.0}", m_to_km(target_altitude_m))),
                ],
            ),
            UpperLaw::FixedAttitude { pitch_rad } => trf(
                l,
                "ascent.fixed_pitch",
                &[
                    ("stage", &a.stages[k].name),
                    ("pitch", &format!("{:.1}", rad_to_deg(pitch_rad))),
                ],
            ),
        };
        ui.label(RichText::new(text).monospace())
            .on_hover_text(tr(l, "ascent.upper_law_tip"));
    }
    // The stage table: each stage with everything above it as its payload.
    let burnouts = t.burnouts();
    egui::Grid::new("stages").striped(true).show(ui, |ui| {
        for h in [
            tr(l, "ascent.stage"),
            "n",
            "ε",
            "c ln n",
            tr(l, "ascent.burnout"),
            "km",
            "km/s (i)",
        ] {
            ui.label(RichText::new(h).small().strong());
        }
        ui.end_row();
        for (i, s) in a.stages.iter().enumerate() {
            let above: f64 = a.payload_kg
                + a.fairing.map_or(0.0, |f| f.mass_kg)
                + a.stages[i + 1..].iter().map(|x| x.loaded_kg()).sum::<f64>();
            let m = MassParameters::of(above, s.dry_kg, s.propellant_burned_kg());
            ui.label(&s.name);
            ui.label(format!("{:.2}", m.mass_ratio))
                .on_hover_text(tr(l, "ascent.mass_ratio_tip"));
            ui.label(format!("{:.3}", m.structural_coefficient))
                .on_hover_text(tr(l, "ascent.structural_tip"));
            ui.label(format!(
                "{:.2}",
                m_to_km(s.isp_vacuum_s * G0_M_S2 * m.mass_ratio.ln())
            ))
            .on_hover_text(tr(l, "ascent.stage_dv_tip"));
            match burnouts.iter().find(|b| b.stage == i + 1) {
                Some(b) => {
                    ui.label(format!("{:.1} s", b.sample.t_s));
                    ui.label(format!("{:.1}", m_to_km(b.sample.alt_m)));
                    ui.label(format!("{:.3}", m_to_km(b.inertial_speed_m_s)));
                }
                None => {
                    ui.label("-");
                    ui.label("-");
                    ui.label("-");
                }
            }
            ui.end_row();
        }
    });
    if let Some(b) = &st.delta_v_budget {
        let f0 = |x: f64| format!("{x:.0}");
        ui.label(trf(
            l,
            "ascent.budget",
            &[
                ("ideal", &f0(b.ideal_m_s)),
                ("gravity", &f0(b.gravity_loss_m_s)),
                ("drag", &f0(b.drag_loss_m_s)),
                ("steering", &f0(b.steering_loss_m_s)),
                ("pressure", &f0(b.pressure_loss_m_s)),
                ("achieved", &f0(b.achieved_m_s)),
                ("closure", &format!("{:.2}", b.closure_error_m_s())),
            ],
        ))
        .on_hover_text(trf(
            l,
            "ascent.budget_tip",
            &[
                ("off_airspeed", &f0(b.steering_off_airspeed_m_s)),
                ("pad", &f0(b.start_speed_m_s)),
            ],
        ));
    }
    ui.label(RichText::new(crate::render::ascent_view::ascent_outcome(t, l)).strong());
}

/// The summary strip's ascent figures: max-Q, peak load, the orbit or apogee, the Δv achieved.
pub fn ascent_summary(ui: &mut egui::Ui, st: &AppState) {
    let (t, l) = (&st.current, st.lang);
    let s = &t.summary;
    ui.label(
        RichText::new(trf(
            l,
            "ascent.max_q",
            &[("q", &format!("{:.1}", s.peak_dynamic_pressure.value / 1e3))],
        ))
        .strong(),
    )
    .on_hover_text(trf(
        l,
        "ascent.max_q_tip",
        &[
            ("t", &format!("{:.1}", s.peak_dynamic_pressure.t_s)),
            (
                "h",
                &format!("{:.1}", m_to_km(s.peak_dynamic_pressure.alt_m)),
            ),
        ],
    ));
    ui.separator();
    ui.label(
        RichText::new(trf(
            l,
            "summary.peak_g",
            &[("g", &format!("{:.1}", s.peak_deceleration.value))],
        ))
        .strong(),
    )
    .on_hover_text(tr(l, "ascent.peak_g_tip"));
    ui.separator();
    ui.label(RichText::new(crate::render::ascent_view::ascent_outcome(t, l)).strong())
        .on_hover_text(tr(l, "ascent.outcome_tip"));
    ui.separator();
    if let Some(b) = &st.delta_v_budget {
        ui.label(
            RichText::new(trf(
                l,
                "ascent.achieved",
                &[
                    ("achieved", &format!("{:.0}", b.achieved_m_s)),
                    ("ideal", &format!("{:.0}", b.ideal_m_s)),
                ],
            ))
            .strong(),
        )
        .on_hover_text(tr(l, "ascent.achieved_tip"));
        ui.separator();
    }
}
