//! The app's UI driven through its accessibility labels (egui_kittest, no window): choosing a
//! preset and moving a slider change the summary; an invalid combination shows the error inline.

use edla::app::inputs::Input;
use edla::app::{AppState, Platform, UiState, app_ui};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

#[derive(Default)]
struct TestPlatform {
    saved: Vec<(String, Vec<u8>)>,
    query: String,
}

impl Platform for TestPlatform {
    fn save(
        &mut self,
        name: &str,
        bytes: &[u8],
        _mime: &str,
        _lang: edla::app::i18n::Lang,
    ) -> String {
        self.saved.push((name.to_string(), bytes.to_vec()));
        format!("saved {name}")
    }
    fn render_png(&mut self, _st: &AppState) -> Result<Vec<u8>, String> {
        Err("no renderer in the UI tests (tests/render.rs covers it)".into())
    }
    fn set_query(&mut self, q: &str) {
        self.query = q.to_string();
    }
}

struct S {
    st: AppState,
    us: UiState,
    p: TestPlatform,
}

fn harness(preset: &str, size: [f32; 2]) -> Harness<'static, S> {
    let s = S {
        st: AppState::new(preset),
        us: UiState::default(),
        p: TestPlatform::default(),
    };
    let mut h = Harness::builder().with_size(size).build_ui_state(
        |ui, s: &mut S| app_ui(ui, &mut s.st, &mut s.us, &mut s.p, 0.0),
        s,
    );
    h.run();
    h
}

#[test]
fn choosing_a_preset_changes_the_run_and_the_summary() {
    let mut h = harness("fire-ii", [1280.0, 800.0]);
    assert!(
        h.query_by_label_contains("peak 77.4 g").is_some(),
        "FIRE II's summary"
    );
    h.get_by_label("Preset").click();
    h.run();
    h.get_by_label("stardust").click();
    h.run();
    assert_eq!(h.state().st.preset_id, "stardust");
    let g = h.state().st.current.summary.peak_deceleration.value;
    assert!((g - 77.4).abs() > 1.0);
    assert!(
        h.query_by_label_contains(&format!("peak {g:.1} g"))
            .is_some(),
        "the summary strip shows the new peak"
    );
    assert!(
        h.state().p.query.contains("preset=stardust"),
        "the share link follows: {}",
        h.state().p.query
    );
}

#[test]
fn moving_a_slider_with_the_keyboard_re_simulates() {
    let mut h = harness("fire-ii", [1280.0, 800.0]);
    let before_g = h.state().st.current.summary.peak_deceleration.value;
    let before_gamma = h.state().st.input(Input::FlightPath);
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "Flight-path angle (°)")
        .focus();
    h.run();
    for _ in 0..20 {
        h.key_press(egui::Key::ArrowRight);
        h.run();
    }
    let gamma = h.state().st.input(Input::FlightPath);
    assert!(
        gamma > before_gamma,
        "the arrow keys moved the slider: {before_gamma} → {gamma}"
    );
    let g = h.state().st.current.summary.peak_deceleration.value;
    // Shallower entry: lower peak deceleration (Allen–Eggers: ∝ sin|γ|).
    assert!(g < before_g, "peak g {before_g} → {g}");
    assert!(
        h.query_by_label_contains(&format!("peak {g:.1} g"))
            .is_some()
    );
    assert!(
        h.state().p.query.contains("flight_path_deg="),
        "{}",
        h.state().p.query
    );
}

/// The share link is rewritten at once after a quiet spell, then only once the state has
/// settled for 0.25 s: a drag at 60 frames a second must not rewrite it every frame (Chromium
/// refuses more than ~200 history updates in 10 s).
#[test]
fn the_share_link_waits_for_a_drag_to_settle() {
    let s = S {
        st: AppState::new("fire-ii"),
        us: UiState::default(),
        p: TestPlatform::default(),
    };
    let mut h = Harness::builder()
        .with_size([1280.0, 800.0])
        .with_step_dt(1.0 / 60.0)
        .build_ui_state(
            |ui, s: &mut S| app_ui(ui, &mut s.st, &mut s.us, &mut s.p, 0.0),
            s,
        );
    h.run_steps(30);
    let set = |h: &mut Harness<'static, S>, v: f64| {
        let st = &mut h.state_mut().st;
        st.set_input(Input::FlightPath, v);
        st.resimulate(true);
        h.step();
    };
    set(&mut h, -14.0);
    assert!(
        !h.state().p.query.contains("flight_path_deg=-14"),
        "not in the frame that re-simulates: {}",
        h.state().p.query
    );
    h.step();
    assert!(
        h.state().p.query.contains("flight_path_deg=-14"),
        "the first change is written on the next frame: {}",
        h.state().p.query
    );
    for v in [-14.5, -15.0, -15.5] {
        set(&mut h, v);
        assert!(
            h.state().p.query.contains("flight_path_deg=-14&")
                || h.state().p.query.ends_with("flight_path_deg=-14"),
            "a change 1/60 s after the last is held: {}",
            h.state().p.query
        );
    }
    // 0.2 s unchanged: still held; 0.3 s: written.
    h.run_steps(12);
    assert!(!h.state().p.query.contains("flight_path_deg=-15.5"));
    h.run_steps(6);
    assert!(
        h.state().p.query.contains("flight_path_deg=-15.5"),
        "written once settled: {}",
        h.state().p.query
    );
}

#[test]
fn an_invalid_combination_shows_the_error_inline_and_keeps_the_last_run() {
    let mut h = harness("shuttle-glide", [1280.0, 800.0]);
    let last = h.state().st.current.summary.final_sample.t_s;
    // Entry at 20 km, below the preset's 25 km stop altitude: invalid.
    h.state_mut().st.set_input(Input::Altitude, 20.0);
    h.state_mut().st.resimulate(false);
    h.run();
    let err = h.state().st.error.clone().expect("an error");
    assert!(err.contains("stop.altitude_km"), "{err}");
    assert!(
        h.query_by_label_contains("error: stop.altitude_km")
            .is_some(),
        "shown in the panel"
    );
    assert_eq!(
        h.state().st.current.summary.final_sample.t_s,
        last,
        "the last good run stays"
    );
}

#[test]
fn exports_write_csv_and_a_toml_that_loads_back() {
    let mut h = harness("apollo-skip", [1280.0, 800.0]);
    h.get_by_label("CSV").click();
    h.run();
    h.get_by_label("TOML").click();
    h.run();
    let saved = &h.state().p.saved;
    assert!(
        saved
            .iter()
            .any(|(n, b)| n.ends_with(".csv") && b.starts_with(b"time_s,altitude_km"))
    );
    let toml = saved
        .iter()
        .find(|(n, _)| n.ends_with(".toml"))
        .map(|(_, b)| String::from_utf8(b.clone()).unwrap())
        .unwrap();
    let sc = edla::sim::Scenario::from_toml(&toml, None).unwrap();
    assert_eq!(sc.world.planet.id, "earth");
    let mut st = AppState::new("fire-ii");
    st.load_toml("exported.toml", &toml).unwrap();
    let again = st.current.summary.peak_heat_flux.value;
    let orig = h.state().st.current.summary.peak_heat_flux.value;
    assert!((again - orig).abs() <= 1e-9 * orig, "{again} vs {orig}");
}

#[test]
fn narrow_embed_collapses_the_panel() {
    let mut s = AppState::new("fire-ii");
    s.embed = true;
    let s = S {
        st: s,
        us: UiState::default(),
        p: TestPlatform::default(),
    };
    let mut h = Harness::builder().with_size([480.0, 600.0]).build_ui_state(
        |ui, s: &mut S| app_ui(ui, &mut s.st, &mut s.us, &mut s.p, 0.0),
        s,
    );
    h.run();
    assert!(
        h.query_by_label("Preset").is_none(),
        "controls hidden in a narrow embed"
    );
    h.get_by_label("show controls").click();
    h.run();
    assert!(h.query_by_label("Preset").is_some(), "and shown on request");
}

/// Every text the app can show (tooltips, equations, labels) has glyphs in the bundled fonts:
/// kittest panics on a missing glyph instead of drawing tofu, so laying them all out checks it.
#[test]
fn every_text_the_app_shows_has_glyphs() {
    // Every string of every language's table (Italian's accents and guillemets included).
    let mut texts: Vec<String> = edla::app::i18n::Lang::ALL
        .iter()
        .flat_map(|l| l.table().values().cloned())
        .collect();
    texts.extend(edla::app::inputs::INPUTS.iter().map(|s| s.unit.to_string()));
    texts.extend(edla::sim::PRESETS.iter().map(|p| p.scenario().description));
    for k in edla::render::plots::PlotKind::ALL {
        let (x, y) = k.axis_labels();
        texts.extend([k.title().to_string(), x.to_string(), y.to_string()]);
    }
    let mut h = Harness::new_ui(move |ui| {
        for t in &texts {
            ui.label(t);
        }
        for m in edla::sim::world::PlanetModel::ALL {
            for l in edla::app::i18n::Lang::ALL {
                edla::app::equations::equations_ui(ui, m, None, l);
            }
        }
    });
    h.run();
    // With the app itself, in both themes, every panel open.
    let mut h2 = harness("fire-ii", [1400.0, 900.0]);
    h2.state_mut().us.equations_open = true;
    h2.state_mut().st.theme = edla::render::ThemeKind::Dark;
    h2.run();
    assert!(h2.query_by_label_contains("Equations of motion").is_some());
    // And in Italian.
    let mut h3 = harness("fire-ii", [1400.0, 900.0]);
    h3.state_mut().st.lang = edla::app::i18n::Lang::It;
    h3.run();
    assert!(
        h3.query_by_label("Pianeta").is_some(),
        "the panel in Italian"
    );
    assert!(h3.query_all_by_label("Angolo di volo (°)").next().is_some());
}

/// The theory toggle, the plots menu and the gliding-vs-ballistic overlay through their labels:
/// each changes the figure and the share link; the equations panel shows the terms, the closed
/// form and the comparison table.
#[test]
fn theory_toggle_plots_menu_and_comparison() {
    let mut h = harness("fire-ii", [1400.0, 900.0]);
    assert!(h.state().st.theory, "the closed form is on by default");
    let with = h.state().st.figure.plots[1].curves.len();
    h.get_by_label("theory").click();
    h.run();
    assert!(!h.state().st.theory);
    assert_eq!(h.state().st.figure.plots[1].curves.len(), with - 1);
    assert!(
        h.state().p.query.contains("theory=0"),
        "{}",
        h.state().p.query
    );

    h.get_by_label("choose plots").click();
    h.run();
    h.get_by_label("Size of the terms of the equations (log scale)")
        .click();
    h.run();
    assert!(
        h.state()
            .st
            .plots
            .contains(&edla::render::plots::PlotKind::Terms)
    );
    assert_eq!(h.state().st.figure.plots.len(), 5);
    assert!(h.state().p.query.contains("terms"), "{}", h.state().p.query);

    h.get_by_label("gliding vs ballistic (dashed)").click();
    h.run();
    assert!(
        h.state()
            .st
            .variants
            .iter()
            .any(|(l, _)| l.starts_with("gliding"))
    );
    h.get_by_label("equations").click();
    h.run();
    assert!(
        h.query_by_label_contains("Size of each term at t =")
            .is_some()
    );
    assert!(
        h.query_by_label_contains("Closed form: Allen–Eggers")
            .is_some()
    );
    assert!(
        h.query_by_label_contains("Comparison (difference from this run)")
            .is_some()
    );
}

/// A descent preset shows the descent's plots on a log time axis, its sliders, and the toggle
/// switches the axis (and the link).
#[test]
fn descent_preset_plots_sliders_and_log_time_toggle() {
    use edla::render::plots::PlotKind;
    let mut h = harness("huygens", [1400.0, 900.0]);
    h.run();
    let kinds: Vec<PlotKind> = h.state().st.figure.plots.iter().map(|p| p.kind).collect();
    assert_eq!(kinds, PlotKind::DESCENT.to_vec());
    assert!(h.state().st.figure.plots.iter().all(|p| p.log_time));
    // The label and the slider it names.
    assert!(
        h.query_all_by_label_contains("Last parachute diameter")
            .count()
            > 0
    );
    assert_eq!(
        h.query_all_by_label_contains("Descent engine thrust")
            .count(),
        0
    );
    h.get_by_label("log time").click();
    h.run();
    assert!(h.state().st.figure.plots.iter().all(|p| !p.log_time));
    assert!(
        h.state().p.query.contains("time=linear"),
        "{}",
        h.state().p.query
    );
    // The equations panel's descent part, and the timeline's event buttons (kittest panics on a
    // glyph the fonts lack, so drawing them checks the text too).
    h.get_by_label("equations").click();
    h.run();
    assert!(h.query_by_label_contains("Descent and landing").is_some());
    assert!(h.query_by_label_contains("touchdown at").is_some());
    h.get_by_label_contains("parachute-deploy (main)").click();
    h.run();
    let deploy = h.state().st.current.events.iter().find(|e| {
        e.kind == edla::sim::trajectory::EventKind::ParachuteDeploy && e.index == Some(1)
    });
    assert_eq!(Some(h.state().st.time_s), deploy.map(|e| e.t_s));
    // The powered descent's panel.
    let mut lm = harness("apollo-lm", [1400.0, 900.0]);
    lm.run();
    lm.get_by_label("equations").click();
    lm.run();
    assert!(lm.query_by_label_contains("Tsiolkovsky").is_some());
    assert!(
        lm.query_all_by_label_contains("Descent engine thrust")
            .count()
            > 0
    );
}

/// An ascent preset: its plots, its own sliders (payload, kick, thrust-to-weight) instead of
/// the entry's, the summary strip's ascent figures, the equations panel's rocket equations and
/// stage table, and the staging buttons under the timeline.
#[test]
fn ascent_preset_plots_sliders_panel_and_events() {
    use edla::render::plots::PlotKind;
    let mut h = harness("saturn-v", [1500.0, 950.0]);
    h.run();
    let kinds: Vec<PlotKind> = h.state().st.figure.plots.iter().map(|p| p.kind).collect();
    assert_eq!(kinds, PlotKind::ASCENT.to_vec());
    for label in ["Payload", "Pitch-over kick", "Lift-off thrust-to-weight"] {
        assert!(h.query_all_by_label_contains(label).count() > 0, "{label}");
    }
    for label in ["Entry speed", "Ballistic coefficient", "Nose radius"] {
        assert_eq!(h.query_all_by_label_contains(label).count(), 0, "{label}");
    }
    assert!(h.query_by_label_contains("max-Q").is_some());
    assert!(h.query_all_by_label_contains("orbit 190").count() > 0);
    h.get_by_label("equations").click();
    h.run();
    assert!(h.query_by_label_contains("Launch and ascent").is_some());
    assert!(h.query_by_label_contains("c ln(m0 / m_f)").is_some());
    h.get_by_label_contains("stage-burnout (S-II)").click();
    h.run();
    let b =
        h.state().st.current.events.iter().find(|e| {
            e.kind == edla::sim::trajectory::EventKind::StageBurnout && e.index == Some(1)
        });
    assert_eq!(Some(h.state().st.time_s), b.map(|e| e.t_s));
}

/// The panel's Monte Carlo: "run dispersed" flies the runs over frames with a progress bar,
/// then the footprint and the statistics show; "back to the run" returns.
#[test]
fn monte_carlo_panel_runs_and_returns() {
    let mut h = harness("fire-ii", [1400.0, 900.0]);
    h.state_mut().st.monte_carlo_runs = 40;
    h.get_by_label("run dispersed").click();
    // The app asks for frames while the runs go on: step frame by frame, not `run` (which
    // expects the UI to settle within a few frames).
    h.step();
    for _ in 0..2000 {
        if h.state().st.monte_carlo.as_ref().is_some_and(|r| r.done()) {
            break;
        }
        h.step();
    }
    h.run();
    assert!(h.state().st.monte_carlo.as_ref().unwrap().done());
    assert!(h.query_by_label_contains("footprint 3σ").is_some());
    assert_eq!(
        h.state().st.figure.plots[0].kind,
        edla::render::plots::PlotKind::McFootprint
    );
    h.get_by_label("back to the run").click();
    h.run();
    assert!(h.state().st.monte_carlo.is_none());
}

/// The about box says which graphics the app runs on and credits the planet's map.
#[test]
fn the_about_box_names_the_graphics_and_the_map() {
    let mut h = harness("msl", [1280.0, 800.0]);
    h.state_mut().us.graphics = "WebGL2 · test adapter".into();
    h.get_by_label("about").click();
    h.run();
    assert!(
        h.query_by_label_contains("Graphics: WebGL2 · test adapter")
            .is_some()
    );
    assert!(
        h.query_by_label_contains("Viking colour mosaic").is_some(),
        "Mars's map credited"
    );
}

/// Drags the primary pointer from `from` by `step` points a frame, `moves` times, then lets go.
/// `hover_first`: the pointer rests there for a frame before the press (a mouse); otherwise
/// the press and the first move arrive in one frame with no hover before (a touch from a
/// browser between two frames).
fn drag(
    h: &mut Harness<'static, S>,
    from: egui::Pos2,
    step: egui::Vec2,
    moves: usize,
    hover_first: bool,
) {
    let press = |pos, pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    };
    if hover_first {
        h.input_mut().events.push(egui::Event::PointerMoved(from));
        h.step();
        h.input_mut().events.push(press(from, true));
        h.step();
    } else {
        h.input_mut().events.push(press(from, true));
    }
    for i in 1..=moves {
        let p = from + step * i as f32;
        h.input_mut().events.push(egui::Event::PointerMoved(p));
        h.step();
    }
    h.input_mut()
        .events
        .push(press(from + step * moves as f32, false));
    h.run();
}

/// A press that reaches egui together with its first move, with no hover before it (how a
/// touch arrives from a browser between two frames), still turns the globe about its centre;
/// a drag that begins on the exaggeration slider over the globe moves the slider, not the
/// camera.
#[test]
fn a_touch_like_drag_turns_the_globe_and_a_slider_drag_does_not() {
    let mut h = harness("fire-ii", [1280.0, 800.0]);
    h.get_by_label("globe").click();
    h.run();
    let eye0 = h.state().st.figure.camera.eye();
    drag(
        &mut h,
        egui::pos2(800.0, 420.0),
        egui::vec2(10.0, 2.0),
        12,
        false,
    );
    let eye1 = h.state().st.figure.camera.eye();
    let turned = eye0.angle_between(eye1).to_degrees();
    assert!(turned > 3.0, "the globe turned {turned}°");
    assert!((eye1.length() - eye0.length()).abs() < 1e-3 * eye0.length());

    // The exaggeration slider over the globe: dragging it leaves the camera where it is.
    let slider = h
        .get_all_by_role(egui::accesskit::Role::Slider)
        .map(|n| n.rect())
        .find(|r| r.min.x > 300.0 && r.min.y < 150.0)
        .expect("the exaggeration slider over the globe");
    drag(&mut h, slider.center(), egui::vec2(6.0, 0.0), 8, true);
    let eye2 = h.state().st.figure.camera.eye();
    assert!(eye2.distance(eye1) < 1e-6, "{eye1:?} -> {eye2:?}");
}

/// The panel's "solve for": its button starts the search (the defaults: the flight-path angle
/// for 8 g), the frames fly it, and the summary and the panel's sentence show the answer.
#[test]
fn the_solve_button_finds_the_angle_for_8_g() {
    let mut h = harness("fire-ii", [1280.0, 1400.0]);
    h.get_by_label("solve").click();
    for _ in 0..200 {
        h.step();
        if !h.state().st.solve_under_way() {
            break;
        }
    }
    h.run();
    assert!(!h.state().st.solve_under_way(), "the search never ended");
    assert!(
        h.query_by_label_contains("peak 8.0 g").is_some(),
        "the summary shows 8 g"
    );
    assert!(
        h.query_by_label_contains("gives peak_deceleration_g = 8.00000")
            .is_some(),
        "the panel's sentence"
    );
}
