//! The app's user interface: scenario panel, globe, plots with a linked cursor, timeline,
//! summary strip, equations panel, export and import. The same code runs native and in the
//! browser; platform services (files, the address bar) come through [`Platform`].

use egui::{Color32, RichText};

use super::analysis::{comparison_table, terms_at_cursor, theory_table};
use super::equations::equations_ui;
use super::inputs::Input;
use super::state::AppState;
use super::url::query_of;
use super::views::central;
use crate::render::plots::PlotKind;
use crate::render::{Theme, ThemeKind, View};
use crate::sim::planet::PLANETS;
use crate::sim::scenario::PRESETS;
use crate::sim::units::{j_m2_to_j_cm2, m_to_km, w_m2_to_w_cm2};
use crate::sim::world::PlanetModel;

/// What the app needs from its platform (native window, browser page, or a test harness).
pub trait Platform {
    /// Offers a file to the user (native: written to the working folder; web: a download).
    /// Returns a sentence saying where it went.
    fn save(&mut self, name: &str, bytes: &[u8], mime: &str) -> String;
    /// Renders the current figure as PNG bytes (the offscreen path), if the platform can.
    fn render_png(&mut self, state: &AppState) -> Result<Vec<u8>, String>;
    /// Shows `query` in the address bar (web) so the page is a share link.
    fn set_query(&mut self, _query: &str) {}
    /// Opens a file picker for a scenario file; the file arrives later through
    /// [`Platform::take_import`]. An error says what to do instead.
    fn pick_toml(&mut self) -> Result<(), String> {
        Err("no file dialog here: drop a .toml scenario file on the window".into())
    }
    /// A picked or dropped file's name and text (or why it could not be read), once it has
    /// arrived.
    fn take_import(&mut self) -> Option<(String, Result<String, String>)> {
        None
    }
    /// Opens the lessons in `lang` (web: `lessons/<lang>/index.html` beside the app, in a new
    /// tab). Returns a sentence for the status line.
    fn open_lessons(&mut self, lang: super::i18n::Lang) -> String {
        format!(
            "the lessons are web pages: web/build.sh builds them into web/dist/lessons/{}/index.html",
            lang.id()
        )
    }
    /// A file dropped on the page (web: read asynchronously, then handed back by
    /// [`Platform::take_import`]).
    #[cfg(target_arch = "wasm32")]
    fn accept_dropped(&mut self, _name: String, _file: egui::DroppedFileHandle) {}
}

/// Transient UI state (not part of the shareable scenario).
#[derive(Default)]
pub struct UiState {
    /// The scenario panel is open.
    pub panel_open: Option<bool>,
    /// The equations panel is open.
    pub equations_open: bool,
    /// The last status message (export results and errors).
    pub status: String,
    /// The about box is open.
    pub about_open: bool,
    /// The graphics in use: API and adapter (for the about box).
    pub graphics: String,
    /// The query last written to the address bar.
    last_query: String,
    /// When it was written (egui's input time, s); `None` before the first write.
    last_query_time_s: Option<f64>,
    /// The query waiting to be written, and when it is due (egui's input time, s).
    pending_query: Option<(String, f64)>,
}

/// How long the state must stay unchanged before the address bar is rewritten (s). A slider
/// dragged at 60 frames a second would otherwise rewrite it every frame: Chromium throttles
/// (and refuses) more than about 200 history updates in 10 s, and each write costs a
/// millisecond or more of the frame.
const QUERY_SETTLE_S: f64 = 0.25;

/// Draws the whole app into `ui`; `dt_s` is the real time since the last frame.
pub fn app_ui(
    ui: &mut egui::Ui,
    st: &mut AppState,
    us: &mut UiState,
    platform: &mut dyn Platform,
    dt_s: f64,
) {
    let theme = Theme::new(st.theme);
    ui.ctx().set_visuals(theme.visuals());
    st.advance(dt_s);
    if st.playing || st.step_monte_carlo(super::montecarlo::slice_ms(dt_s)) {
        ui.ctx().request_repaint();
    }
    handle_imports(ui, st, us, platform);
    let width = ui.available_width();
    let narrow = width < 760.0;
    let panel_open = *us
        .panel_open
        .get_or_insert(st.controls.unwrap_or(!(narrow || st.embed)));

    if !st.embed {
        egui::Panel::top("top_bar").show(ui, |ui| top_bar(ui, st, us, platform));
    }
    egui::Panel::bottom("timeline").show(ui, |ui| {
        summary_strip(ui, st);
        timeline(ui, st);
    });
    if panel_open {
        egui::Panel::left("scenario_panel")
            .resizable(false)
            .exact_size(if narrow { width.min(300.0) } else { 290.0 })
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| scenario_panel(ui, st, us));
            });
    }
    if us.equations_open && !narrow {
        egui::Panel::right("equations_panel")
            .exact_size(360.0)
            .show(ui, |ui| {
                // The tables are wider than the panel: scroll sideways rather than clip.
                egui::ScrollArea::both().show(ui, |ui| {
                    let terms = st.current.equation_terms_at(st.time_s);
                    equations_ui(ui, st.model, terms.as_ref());
                    terms_at_cursor(ui, st);
                    theory_table(ui, st);
                    comparison_table(ui, st);
                    super::descent_panel::descent_equations(ui, st);
                    super::ascent_panel::ascent_equations(ui, st);
                })
            });
    }
    egui::CentralPanel::default().show(ui, |ui| {
        if st.embed || narrow {
            let label = if panel_open {
                "hide controls"
            } else {
                "show controls"
            };
            if ui
                .small_button(label)
                .on_hover_text("Show or hide the scenario panel")
                .clicked()
            {
                us.panel_open = Some(!panel_open);
            }
        }
        central(ui, st, narrow);
    });

    super::about::about_box(ui, st, us);
    write_query(ui, st, us, platform);
}

/// Keeps the address bar (the share link) on the state. A change is written on the next
/// frame, not in the frame that re-simulates (a history update costs milliseconds in
/// Chromium): at once after a quiet [`QUERY_SETTLE_S`] (a click, a key press, the start of a
/// drag), otherwise once the state has stayed the same that long (on a frame asked for then),
/// so a slider's drag writes the address bar when it starts and when it stops.
fn write_query(ui: &egui::Ui, st: &AppState, us: &mut UiState, platform: &mut dyn Platform) {
    let q = query_of(st);
    if q == us.last_query {
        us.pending_query = None;
        return;
    }
    let now = ui.ctx().input(|i| i.time);
    let due_s = match &us.pending_query {
        Some((p, due_s)) if *p == q => *due_s,
        _ => {
            let quiet = us.pending_query.is_none()
                && us
                    .last_query_time_s
                    .is_none_or(|t| now - t >= QUERY_SETTLE_S);
            let due_s = if quiet { now } else { now + QUERY_SETTLE_S };
            us.pending_query = Some((q, due_s));
            ui.ctx().request_repaint_after_secs((due_s - now) as f32);
            return;
        }
    };
    if now >= due_s {
        platform.set_query(&q);
        us.last_query = q;
        us.last_query_time_s = Some(now);
        us.pending_query = None;
    } else {
        ui.ctx().request_repaint_after_secs((due_s - now) as f32);
    }
}

fn handle_imports(
    ui: &mut egui::Ui,
    st: &mut AppState,
    us: &mut UiState,
    platform: &mut dyn Platform,
) {
    let dropped = ui.ctx().input(|i| i.raw.dropped_files.clone());
    for f in dropped {
        let name = f.path().display().to_string();
        #[cfg(not(target_arch = "wasm32"))]
        {
            us.status = match super::import::dropped_text(&name, &*f) {
                Ok(text) => import(st, &name, &text),
                Err(e) => e,
            };
        }
        #[cfg(target_arch = "wasm32")]
        platform.accept_dropped(name, f);
    }
    while let Some((name, text)) = platform.take_import() {
        us.status = match text {
            Ok(text) => import(st, &name, &text),
            Err(e) => e,
        };
    }
}

fn import(st: &mut AppState, name: &str, text: &str) -> String {
    match st.load_toml(name, text) {
        Ok(()) => format!("imported {name}"),
        Err(e) => e,
    }
}

fn top_bar(ui: &mut egui::Ui, st: &mut AppState, us: &mut UiState, platform: &mut dyn Platform) {
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("EDLA").strong().size(18.0))
            .on_hover_text("Entry, Descent, Landing and Ascent: a teaching simulator");
        ui.separator();
        let mut view = st.view;
        ui.label("View");
        for (v, name, tip) in [
            (View::All, "all", "Globe and plots"),
            (View::Globe, "globe", "The globe alone"),
            (View::Plots, "plots", "The plots alone"),
        ] {
            ui.selectable_value(&mut view, v, name).on_hover_text(tip);
        }
        if view != st.view {
            st.view = view;
            st.figure.view = view;
        }
        ui.separator();
        let dark = st.theme == ThemeKind::Dark;
        if ui
            .button(if dark { "light theme" } else { "dark theme" })
            .on_hover_text("Switch the colour theme (light is the figure theme for lecture notes)")
            .clicked()
        {
            st.theme = if dark {
                ThemeKind::Light
            } else {
                ThemeKind::Dark
            };
            st.rebuild_figure();
        }
        ui.toggle_value(&mut us.about_open, "about")
            .on_hover_text("What EDLA is, the graphics it runs on, the sources of its maps");
        let lang = st.lang;
        if ui
            .button(super::i18n::tr(lang, "lessons"))
            .on_hover_text("One page per section of the notes, with the simulator in it and predict-then-check tasks")
            .clicked()
        {
            us.status = platform.open_lessons(lang);
        }
        egui::ComboBox::from_id_salt("lang")
            .selected_text(lang.name())
            .show_ui(ui, |ui| {
                for l in super::i18n::Lang::ALL {
                    ui.selectable_value(&mut st.lang, l, l.name());
                }
            })
            .response
            .on_hover_text(super::i18n::tr(lang, "language"));
        ui.toggle_value(&mut us.equations_open, "equations")
            .on_hover_text("Show the equations of motion of the selected model, with each term's value at the cursor");
        if ui
            .toggle_value(&mut st.theory, "theory")
            .on_hover_text("Overlay the closed form that applies (dotted): Allen–Eggers for a ballistic entry, the equilibrium glide for a lifting one, with its difference from the numbers")
            .changed()
        {
            st.rebuild_figure();
        }
        ui.menu_button("choose plots", |ui| {
            let mut changed = false;
            let mut plots = st.effective_plots();
            for k in PlotKind::ALL {
                let mut on = plots.contains(&k);
                if ui
                    .checkbox(&mut on, k.title())
                    .on_hover_text(format!("{} against {}", k.axis_labels().1, k.axis_labels().0))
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
                .button("the run's defaults")
                .on_hover_text("An entry's four plots, or a descent's (altitude, descent rate, loads; or thrust and propellant for a powered descent)")
                .clicked()
            {
                st.plots.clear();
                changed = true;
            }
            ui.label(RichText::new(format!("1 to {} plots", crate::render::plots::MAX_PLOTS)).small());
            if changed {
                st.rebuild_figure();
            }
        })
        .response
        .on_hover_text(format!("Choose the plots (1 to {})", crate::render::plots::MAX_PLOTS));
        let mut log_time = st.effective_log_time();
        if ui
            .toggle_value(&mut log_time, "log time")
            .on_hover_text("Time plots on a log time axis: the entry's minute and the hour under a canopy both readable (on by default for a parachute descent)")
            .changed()
        {
            st.log_time = Some(log_time);
            st.rebuild_figure();
        }
        ui.separator();
        if ui
            .button("PNG")
            .on_hover_text("Export the current figure as a PNG image (1600×900)")
            .clicked()
        {
            us.status = match platform.render_png(st) {
                Ok(png) => platform.save(&format!("edla-{}.png", st.preset_id), &png, "image/png"),
                Err(e) => format!("PNG export failed: {e}"),
            };
        }
        if ui
            .button("CSV")
            .on_hover_text("Export the trajectory samples as CSV (units in the column names)")
            .clicked()
        {
            us.status = platform.save(
                &format!("edla-{}.csv", st.preset_id),
                st.current.to_csv().as_bytes(),
                "text/csv",
            );
        }
        if ui
            .button("TOML")
            .on_hover_text("Export the scenario (with your changes) as a scenario file")
            .clicked()
        {
            us.status = platform.save(
                &format!("edla-{}.toml", st.preset_id),
                st.scenario_toml().as_bytes(),
                "application/toml",
            );
        }
        if ui
            .button("Import…")
            .on_hover_text("Load a scenario file (TOML); you can also drop one on the window")
            .clicked()
            && let Err(e) = platform.pick_toml()
        {
            us.status = e;
        }
        if !us.status.is_empty() {
            ui.separator();
            ui.label(RichText::new(&us.status).small());
        }
    });
}

fn scenario_panel(ui: &mut egui::Ui, st: &mut AppState, _us: &mut UiState) {
    ui.heading("Scenario");
    let mut preset_id = st.preset_id.clone();
    egui::ComboBox::from_label("Preset")
        .selected_text(&preset_id)
        .show_ui(ui, |ui| {
            for p in PRESETS {
                ui.selectable_value(&mut preset_id, p.id.to_string(), p.id);
            }
        })
        .response
        .on_hover_text("A built-in scenario: FIRE II, Apollo, Stardust, Shuttle, Mars Pathfinder, the Allen–Eggers world");
    if preset_id != st.preset_id {
        st.load_preset(&preset_id);
    }
    let mut changed = false;
    let mut planet = st.planet.clone();
    egui::ComboBox::from_label("Planet")
        .selected_text(&planet)
        .show_ui(ui, |ui| {
            for p in PLANETS {
                ui.selectable_value(&mut planet, p.id.to_string(), p.name);
            }
        })
        .response
        .on_hover_text("The planet: radius, gravity μ, rotation ω and its default atmosphere");
    if planet != st.planet {
        st.planet = planet;
        changed = true;
    }
    ui.horizontal(|ui| {
        ui.label("Model").on_hover_text(
            "The form of the equations: the full system or the lecture notes' particular cases",
        );
        for (m, tip) in [
            (
                PlanetModel::Rotating,
                "Spherical planet rotating at ω (Coriolis and centrifugal terms)",
            ),
            (PlanetModel::NonRotating, "Spherical planet with ω = 0"),
            (PlanetModel::Flat, "Flat, non-rotating planet: no V²/r"),
        ] {
            if ui
                .radio_value(&mut st.model, m, m.id())
                .on_hover_text(tip)
                .changed()
            {
                changed = true;
            }
        }
    });
    ui.add_space(6.0);
    let mut dragging = false;
    for i in Input::ALL {
        if !i.applies(&st.scenario) {
            continue;
        }
        let s = i.spec();
        let mut v = st.input(i);
        let title = format!(
            "{} ({})",
            s.label,
            if s.unit.is_empty() { "-" } else { s.unit }
        );
        ui.label(&title).on_hover_text(s.help);
        ui.spacing_mut().slider_width = (ui.available_width() - 80.0).max(60.0);
        let r = ui
            .add(
                egui::Slider::new(&mut v, s.min..=s.max)
                    .logarithmic(s.logarithmic)
                    .max_decimals(6),
            )
            .on_hover_text(s.help);
        // The slider carries the label for screen readers and keyboard users.
        r.widget_info(|| egui::WidgetInfo::slider(true, v, &title));
        // Ignore the slider's own re-rounding of a value nobody moved.
        if r.changed() && (v - st.input(i)).abs() > 1e-6 * st.input(i).abs().max(1e-9) {
            st.set_input(i, v);
            changed = true;
            dragging |= r.dragged();
        }
        if r.drag_stopped() && st.coarse {
            changed = true;
        }
    }
    let bv = &st.scenario.world.vehicle;
    ui.label(
        RichText::new(format!(
            "mass {:.1} kg · C_D {:.3} · S {:.3} m²",
            bv.mass_kg,
            bv.drag_coefficient(20.0),
            bv.reference_area_m2
        ))
        .small(),
    )
    .on_hover_text(
        "β = m / (C_D S): the mass follows the ballistic coefficient, C_D and S stay the preset's",
    );
    if let Some(e) = &st.error {
        ui.colored_label(Color32::from_rgb(200, 30, 30), format!("error: {e}"));
    }
    ui.add_space(6.0);
    ui.label(RichText::new("Compare").strong());
    if ui
        .checkbox(&mut st.show_models, "other models (dashed)")
        .on_hover_text("Overlay the same scenario flown with the other forms of the equations")
        .changed()
    {
        changed = true;
    }
    if ui
        .checkbox(&mut st.show_glide, "gliding vs ballistic (dashed)")
        .on_hover_text("Overlay the other side of the notes' 2.8: the ballistic version of a lifting vehicle (L/D = 0), or a gliding version of a ballistic one (L/D = 0.3, lift up). The table is in the equations panel.")
        .changed()
    {
        changed = true;
    }
    ui.horizontal(|ui| {
        if ui
            .button("pin this run")
            .on_hover_text("Keep the current run on the plots to compare with the next ones")
            .clicked()
        {
            st.pin();
        }
        if st.pinned.is_some() && ui.button("unpin").clicked() {
            st.unpin();
        }
    });
    if changed {
        st.resimulate(dragging);
    }
    super::montecarlo::monte_carlo_panel(ui, st);
    for n in st.notices.iter().chain(&st.run_notice) {
        ui.colored_label(Color32::from_rgb(190, 120, 0), n);
    }
    ui.add_space(6.0);
    ui.label(
        RichText::new(format!(
            "re-simulation + figure: {:.2} ms{}",
            st.last_update_ms,
            if st.coarse {
                " (coarse while dragging)"
            } else {
                ""
            }
        ))
        .small(),
    );
}

fn summary_strip(ui: &mut egui::Ui, st: &AppState) {
    let s = &st.current.summary;
    if st.current.world.ascent.is_some() {
        ui.horizontal_wrapped(|ui| {
            super::ascent_panel::ascent_summary(ui, st);
            ui.label(format!("stop: {}", st.current.stop_reason.describe()))
                .on_hover_text("Why the run ended");
        });
        return;
    }
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(format!("peak {:.1} g", s.peak_deceleration.value)).strong())
            .on_hover_text(format!("Peak sensed deceleration |D + L| / g0 at {:.1} km, {:.2} km/s. Allen–Eggers: a_max = V_E² sin|γ| / (2 e H)", m_to_km(s.peak_deceleration.alt_m), m_to_km(s.peak_deceleration.speed_m_s)));
        ui.separator();
        ui.label(RichText::new(format!("peak {:.0} W/cm²", w_m2_to_w_cm2(s.peak_heat_flux.value))).strong())
            .on_hover_text(format!("Peak stagnation-point convective heat flux (Sutton–Graves q = k √(ρ/R_n) V³) at {:.1} km", m_to_km(s.peak_heat_flux.alt_m)));
        ui.separator();
        ui.label(RichText::new(format!("heat load {:.0} J/cm²", j_m2_to_j_cm2(s.heat_load_j_m2))).strong()).on_hover_text("Integrated stagnation-point heat load Q = ∫ q dt");
        ui.separator();
        ui.label(RichText::new(format!("peak dyn. pressure {:.1} kPa", s.peak_dynamic_pressure.value / 1e3)).strong()).on_hover_text("Peak dynamic pressure ½ρV²");
        ui.separator();
        if let Some(r) = &st.descent_report {
            if let Some(td) = &r.touchdown {
                ui.label(RichText::new(format!("touchdown {:.2} m/s at {:.0} s", td.speed_m_s, td.t_s)).strong())
                    .on_hover_text(format!("Speed at the ground: {:.2} m/s down, {:.2} m/s across, at {}", td.vertical_speed_m_s, td.horizontal_speed_m_s, crate::render::scene::coordinates(td.lat_rad, td.lon_rad)));
                ui.separator();
            }
            if let Some(e) = &r.engine {
                ui.label(RichText::new(format!("propellant {:.0} kg used, Δv {:.0} m/s", e.propellant_used_kg, e.delta_v_m_s)).strong())
                    .on_hover_text("Propellant burnt by the descent engine and the Δv spent, ∫ T/m dt = Isp g0 ln(m0/m1)");
                ui.separator();
            }
        }
        ui.label(format!("stop: {}", st.current.stop_reason.describe())).on_hover_text("Why the run ended");
    });
}

fn timeline(ui: &mut egui::Ui, st: &mut AppState) {
    let end = st.current.summary.final_sample.t_s;
    ui.horizontal(|ui| {
        let label = if st.playing { "pause" } else { "play" };
        if ui
            .button(label)
            .on_hover_text("Play the flight in time (the vehicle marker moves on the globe)")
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
            .on_hover_text("Playback speed: simulated seconds per second");
        let mut t = st.time_s;
        ui.spacing_mut().slider_width = (ui.available_width() - 140.0).max(80.0);
        if ui
            .add(
                egui::Slider::new(&mut t, 0.0..=end.max(1e-3))
                    .text("time (s)")
                    .max_decimals(1),
            )
            .on_hover_text("Scrub through the flight")
            .changed()
            // Not the slider's own rounding to 0.1 s of a time set elsewhere (an event button).
            && (t - (st.time_s * 10.0).round() / 10.0).abs() > 1e-9
        {
            st.set_time(t);
        }
    });
    super::descent_panel::event_buttons(ui, st);
}
