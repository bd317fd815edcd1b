//! The app's user interface: the layout, the scenario panel, the equations panel, imports and
//! the share link (the top bar is `top_bar.rs`, the summary strip and the timeline
//! `timeline.rs`, the globe and plots `views.rs`). The same code runs native and in the
//! browser; platform services (files, the address bar) come through [`Platform`].

use egui::{Color32, RichText};

use super::analysis::{comparison_table, terms_at_cursor, theory_table};
use super::equations::equations_ui;
use super::i18n::{Lang, model_in, planet_in, tr, trf};
use super::inputs::Input;
use super::state::AppState;
use super::url::query_of;
use super::views::central;
use crate::render::Theme;
use crate::sim::planet::PLANETS;
use crate::sim::scenario::PRESETS;
use crate::sim::world::PlanetModel;

/// What the app needs from its platform (native window, browser page, or a test harness).
pub trait Platform {
    /// Offers a file to the user (native: written to the working folder; web: a download).
    /// Returns a sentence in `lang` saying where it went.
    fn save(&mut self, name: &str, bytes: &[u8], mime: &str, lang: Lang) -> String;
    /// Renders the current figure as PNG bytes (the offscreen path), if the platform can.
    fn render_png(&mut self, state: &AppState) -> Result<Vec<u8>, String>;
    /// Shows `query` in the address bar (web) so the page is a share link.
    fn set_query(&mut self, _query: &str) {}
    /// Opens a file picker for a scenario file; the file arrives later through
    /// [`Platform::take_import`]. An error (in `lang`) says what to do instead.
    fn pick_toml(&mut self, lang: Lang) -> Result<(), String> {
        Err(tr(lang, "status.no_dialog").into())
    }
    /// A picked or dropped file's name and text (or why it could not be read), once it has
    /// arrived.
    fn take_import(&mut self) -> Option<(String, Result<String, String>)> {
        None
    }
    /// Opens the lessons in `lang` (web: `lessons/<lang>/index.html` beside the app, in a new
    /// tab). Returns a sentence for the status line.
    fn open_lessons(&mut self, lang: Lang) -> String {
        trf(lang, "status.lessons_not_here", &[("lang", &lang.id())])
    }
    /// A file dropped on the page (web: read asynchronously, then handed back by
    /// [`Platform::take_import`]).
    #[cfg(target_arch = "wasm32")]
    fn accept_dropped(&mut self, _name: String, _file: egui::DroppedFileHandle) {}
    /// Whether the platform flies a Monte Carlo or a corridor between frames itself (the page, paced by
    /// [`super::montecarlo::BetweenFrames`]); otherwise the app flies a slice in each frame.
    fn flies_monte_carlo_between_frames(&self) -> bool {
        false
    }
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
    let in_frame = !platform.flies_monte_carlo_between_frames();
    if st.playing || (in_frame && st.step_analysis(super::montecarlo::slice_ms(dt_s))) {
        ui.ctx().request_repaint();
    }
    handle_imports(ui, st, us, platform);
    let width = ui.available_width();
    let narrow = width < 760.0;
    let panel_open = *us
        .panel_open
        .get_or_insert(st.controls.unwrap_or(!(narrow || st.embed)));

    if !st.embed {
        egui::Panel::top("top_bar").show(ui, |ui| super::top_bar::top_bar(ui, st, us, platform));
    }
    egui::Panel::bottom("timeline").show(ui, |ui| {
        super::timeline::summary_strip(ui, st);
        super::timeline::timeline(ui, st);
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
                    equations_ui(ui, st.model, terms.as_ref(), st.lang);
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
                "panel.hide_controls"
            } else {
                "panel.show_controls"
            };
            if ui
                .small_button(tr(st.lang, label))
                .on_hover_text(tr(st.lang, "panel.controls_tip"))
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
        Ok(()) => trf(st.lang, "status.imported", &[("name", &name)]),
        Err(e) => e,
    }
}

fn scenario_panel(ui: &mut egui::Ui, st: &mut AppState, _us: &mut UiState) {
    let l = st.lang;
    ui.heading(tr(l, "panel.scenario"));
    let mut preset_id = st.preset_id.clone();
    egui::ComboBox::from_label(tr(l, "panel.preset"))
        .selected_text(&preset_id)
        .show_ui(ui, |ui| {
            for p in PRESETS {
                ui.selectable_value(&mut preset_id, p.id.to_string(), p.id)
                    .on_hover_ui(|ui| {
                        let sc = p.scenario();
                        ui.strong(crate::i18n::name_in(l, &sc.name));
                        let own = crate::i18n::lookup(l, &format!("preset.{}", p.id));
                        ui.label(own.unwrap_or(&sc.description));
                    });
            }
        })
        .response
        .on_hover_text(tr(l, "panel.preset_tip"));
    if preset_id != st.preset_id {
        st.load_preset(&preset_id);
    }
    let mut changed = false;
    let mut planet = st.planet.clone();
    let planet_shown = PLANETS
        .iter()
        .find(|p| p.id == planet)
        .map_or(planet.clone(), |p| planet_in(l, p).to_string());
    egui::ComboBox::from_label(tr(l, "panel.planet"))
        .selected_text(planet_shown)
        .show_ui(ui, |ui| {
            for p in PLANETS {
                ui.selectable_value(&mut planet, p.id.to_string(), planet_in(l, p));
            }
        })
        .response
        .on_hover_text(tr(l, "panel.planet_tip"));
    if planet != st.planet {
        st.planet = planet;
        changed = true;
    }
    ui.horizontal_wrapped(|ui| {
        ui.label(tr(l, "panel.model"))
            .on_hover_text(tr(l, "panel.model_tip"));
        for (m, tip) in [
            (PlanetModel::Rotating, "panel.model_rotating_tip"),
            (PlanetModel::NonRotating, "panel.model_non_rotating_tip"),
            (PlanetModel::Flat, "panel.model_flat_tip"),
        ] {
            if ui
                .radio_value(&mut st.model, m, model_in(l, m.id()))
                .on_hover_text(tr(l, tip))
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
            i.label(l),
            if s.unit.is_empty() { "-" } else { s.unit }
        );
        ui.label(&title).on_hover_text(i.help(l));
        ui.spacing_mut().slider_width = (ui.available_width() - 80.0).max(60.0);
        let r = ui
            .add(
                egui::Slider::new(&mut v, s.min..=s.max)
                    .logarithmic(s.logarithmic)
                    .max_decimals(6),
            )
            .on_hover_text(i.help(l));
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
        RichText::new(trf(
            l,
            "panel.vehicle",
            &[
                ("mass", &format!("{:.1}", bv.mass_kg)),
                ("cd", &format!("{:.3}", bv.drag_coefficient(20.0))),
                ("area", &format!("{:.3}", bv.reference_area_m2)),
            ],
        ))
        .small(),
    )
    .on_hover_text(tr(l, "panel.vehicle_tip"));
    if let Some(e) = &st.error {
        ui.colored_label(
            Color32::from_rgb(200, 30, 30),
            trf(l, "panel.error", &[("error", e)]),
        );
    }
    if st.has_entry_guidance()
        && ui
            .checkbox(&mut st.guidance, tr(l, "panel.guidance"))
            .on_hover_text(tr(l, "panel.guidance_tip"))
            .changed()
    {
        changed = true;
    }
    ui.add_space(6.0);
    ui.label(RichText::new(tr(l, "panel.compare")).strong());
    if ui
        .checkbox(&mut st.show_models, tr(l, "panel.other_models"))
        .on_hover_text(tr(l, "panel.other_models_tip"))
        .changed()
    {
        changed = true;
    }
    if ui
        .checkbox(&mut st.show_glide, tr(l, "panel.glide"))
        .on_hover_text(tr(l, "panel.glide_tip"))
        .changed()
    {
        changed = true;
    }
    ui.horizontal(|ui| {
        if ui
            .button(tr(l, "panel.pin"))
            .on_hover_text(tr(l, "panel.pin_tip"))
            .clicked()
        {
            st.pin();
        }
        if st.pinned.is_some() && ui.button(tr(l, "panel.unpin")).clicked() {
            st.unpin();
        }
    });
    if changed {
        st.resimulate(dragging);
    }
    super::montecarlo::monte_carlo_panel(ui, st);
    super::corridor::corridor_panel(ui, st);
    super::solve::solve_panel(ui, st);
    for n in st.notices.iter().chain(&st.run_notice) {
        ui.colored_label(Color32::from_rgb(190, 120, 0), n);
    }
    ui.add_space(6.0);
    ui.label(
        RichText::new(trf(
            l,
            if st.coarse {
                "panel.timing_coarse"
            } else {
                "panel.timing"
            },
            &[("ms", &format!("{:.2}", st.last_update_ms))],
        ))
        .small(),
    );
}
