//! The app flies what the command line flies: an untouched preset (an inertial entry state, a
//! bank schedule) gives the bit-identical trajectory, a moved slider replaces only its own value,
//! and the new overlays, plots and the closed form come through the address.

use edla::app::AppState;
use edla::app::inputs::Input;
use edla::app::url::{query_of, state_from_query};
use edla::render::plots::PlotKind;
use edla::sim::preset;

/// The digest compares every sample's bits: the app's run of an untouched preset is the CLI's.
#[test]
fn untouched_presets_fly_as_on_the_command_line() {
    for id in ["stardust", "shuttle", "apollo", "msl", "huygens"] {
        let app = AppState::new(id);
        let cli = preset(id).unwrap().scenario().run();
        assert_eq!(app.current.digest(), cli.digest(), "{id}");
    }
}

/// Moving the speed slider of an inertial-frame preset sets the planet-relative speed the
/// slider shows (it is not converted a second time), keeping the relative heading; the bank
/// slider replaces a schedule with a constant bank.
#[test]
fn moved_sliders_replace_only_their_values() {
    let mut s = AppState::new("stardust");
    let heading = s.scenario.start.heading_rad;
    s.set_input(Input::Speed, 12.0);
    s.resimulate(false);
    assert!(s.error.is_none(), "{:?}", s.error);
    assert!((s.scenario.start.speed_m_s - 12_000.0).abs() < 1e-9);
    assert!((s.scenario.start.heading_rad - heading).abs() < 1e-12);

    let mut sh = AppState::new("shuttle");
    assert!(matches!(
        sh.scenario.world.vehicle.bank,
        edla::sim::vehicle::Bank::ByTime(_)
    ));
    sh.set_input(Input::Bank, 40.0);
    sh.resimulate(false);
    assert_eq!(
        sh.scenario.world.vehicle.bank,
        edla::sim::vehicle::Bank::Constant(40f64.to_radians())
    );
}

/// `glide=1` overlays the other side of gliding against ballistic; `plots=` and `theory=0` set
/// the figure; all three are written back into the share link.
#[test]
fn glide_overlay_plots_and_theory_in_the_address() {
    let s = state_from_query("preset=soyuz&glide=1&models=0&plots=deceleration,terms&theory=0");
    assert!(s.notices.is_empty(), "{:?}", s.notices);
    assert_eq!(s.variants.len(), 1);
    assert_eq!(s.variants[0].0, "ballistic (L/D = 0)");
    assert_eq!(s.plots, vec![PlotKind::Deceleration, PlotKind::Terms]);
    assert!(!s.theory);
    assert_eq!(s.figure.plots.len(), 2);
    let q = query_of(&s);
    for part in [
        "glide=1",
        "models=0",
        "plots=deceleration,terms",
        "theory=0",
    ] {
        assert!(q.contains(part), "{q}");
    }
    // The theory is on by default and overlays the closed form (a dotted curve more).
    let on = state_from_query("preset=fire-ii&models=0");
    assert!(on.theory);
    assert_eq!(on.figure.plots[1].curves.len(), 2);
    let bad = state_from_query("preset=soyuz&plots=deceleration,nope");
    assert!(
        bad.notices
            .iter()
            .any(|n| n.contains("nope") && n.contains("terms"))
    );
}

/// The ascent sliders: the payload replaces the file's; the thrust-to-weight slider scales the
/// first stage so that the lift-off T/W is the slider's, burning the same propellant (a burn
/// time shrinks); the kick sets the pitch-over angle; all three travel in the address. The
/// untouched preset flies as on the command line.
#[test]
fn ascent_sliders_change_payload_thrust_and_kick() {
    let app = AppState::new("falcon9");
    let cli = preset("falcon9").unwrap().scenario().run();
    assert_eq!(app.current.digest(), cli.digest());
    let mut s = AppState::new("falcon9");
    let burned0 = s.scenario.world.ascent.as_ref().unwrap().stages[0].propellant_burned_kg();
    s.set_input(Input::ThrustToWeight, 1.6);
    s.set_input(Input::Payload, 5000.0);
    s.set_input(Input::PitchOverKick, 1.5);
    s.resimulate(false);
    assert!(s.error.is_none(), "{:?}", s.error);
    let a = s.scenario.world.ascent.as_ref().unwrap();
    assert_eq!(a.payload_kg, 5000.0);
    let tw = a.stages[0].thrust_n(s.scenario.surface_pressure_pa())
        / (a.liftoff_mass_kg() * s.scenario.start_gravity_m_s2());
    assert!((tw - 1.6).abs() < 1e-9, "T/W {tw}");
    assert!((a.stages[0].propellant_burned_kg() - burned0).abs() < 1e-6 * burned0);
    match a.guidance.lower {
        edla::sim::ascent::LowerGuidance::GravityTurn {
            flight_path_rad: Some(g),
            ..
        } => assert!((g.to_degrees() - 88.5).abs() < 1e-9),
        _ => panic!("gravity turn expected"),
    }
    let q = query_of(&s);
    for k in [
        "payload_kg=5000",
        "liftoff_thrust_to_weight=1.6",
        "pitch_over_kick_deg=1.5",
    ] {
        assert!(q.contains(k), "{q}");
    }
    let back = state_from_query(&q);
    assert!(back.notices.is_empty(), "{:?}", back.notices);
    assert_eq!(back.current.digest(), s.current.digest());
    // An entry slider in an ascent's address is reported and ignored.
    let other = state_from_query("preset=falcon9&speed_km_s=7");
    assert!(
        other.notices.iter().any(|n| n.contains("speed_km_s")),
        "{:?}",
        other.notices
    );
}

/// The app's Monte Carlo flies runs in slices (per frame in the window, between frames in the
/// page) and gets the command line's runs (the same streams), shows the Monte Carlo figure when
/// done, travels in the address as `mc=N`, and a moved slider goes back to the single run.
#[test]
fn monte_carlo_in_slices_matches_the_command_line() {
    use edla::render::plots::PlotKind;
    let mut s = AppState::new("fire-ii");
    s.start_monte_carlo(30);
    let mut slices = 0;
    while s.step_monte_carlo(1.0) {
        slices += 1;
        assert!(slices < 1000, "never finished");
    }
    let run = s.monte_carlo.as_ref().unwrap();
    assert!(run.done());
    let cli = run.mc.runs(0..30);
    assert_eq!(run.results, cli);
    assert_eq!(s.figure.plots[0].kind, PlotKind::McFootprint);
    assert!(query_of(&s).contains("mc=30"));
    let back = state_from_query(&query_of(&s));
    assert!(back.monte_carlo.is_some(), "mc= starts one");
    s.set_input(Input::FlightPath, -14.0);
    s.resimulate(false);
    assert!(s.monte_carlo.is_none());
    assert_ne!(s.figure.plots[0].kind, PlotKind::McFootprint);
    let bad = state_from_query("preset=fire-ii&mc=3");
    assert!(
        bad.notices.iter().any(|n| n.contains("mc=")),
        "{:?}",
        bad.notices
    );
}

/// The page's Monte Carlo pacing: after a frame, the runs fly as long as that frame took to
/// draw (at least 100 ms, at most 0.5 s) before the next progress frame is asked for, so a slow
/// rasterizer gets half the time and not all of it; a pause with no frame drawn (input, a
/// timer) changes nothing.
#[test]
fn monte_carlo_between_frames_asks_for_a_frame_when_the_runs_have_had_as_long() {
    use edla::app::montecarlo::{BetweenFrames, PROGRESS_MAX_MS, PROGRESS_MIN_MS};
    // Slices of 20 ms until a frame is asked for, after a frame that took `frame_ms`.
    let slices_until_frame = |frame_ms: f64, pause_without_frame_ms: f64| {
        let mut p = BetweenFrames::default();
        let mut n = 1;
        let mut asked = p.after_slice(true, frame_ms, 20.0);
        while !asked {
            asked = p.after_slice(false, pause_without_frame_ms, 20.0);
            n += 1;
            assert!(n < 1000, "never asks for a frame");
        }
        n
    };
    assert_eq!(
        slices_until_frame(10.0, 0.0),
        (PROGRESS_MIN_MS / 20.0) as usize
    );
    assert_eq!(slices_until_frame(500.0, 0.0), 25);
    assert_eq!(
        slices_until_frame(5000.0, 0.0),
        (PROGRESS_MAX_MS / 20.0) as usize
    );
    assert_eq!(
        slices_until_frame(500.0, 300.0),
        25,
        "a pause without a frame"
    );
    // After asking, the count starts again: the next frame is due after as many slices.
    let mut p = BetweenFrames::default();
    let asks: Vec<bool> = (0..12)
        .map(|i| p.after_slice(i == 0, 100.0, 20.0))
        .collect();
    assert_eq!(asks.iter().filter(|a| **a).count(), 2, "{asks:?}");
    assert!(asks[4] && asks[9], "{asks:?}");
}

/// A guided scenario's Monte Carlo also flies its draws open loop when asked (the panel's
/// checkbox, `mc_open_loop=1` in the address): the open-loop runs are the command line's
/// `--compare-open-loop` ones, both clouds are on the figure's globe and footprint, the panel
/// says both ellipses, and the flag travels in the address; a scenario without guidance says so.
#[test]
fn monte_carlo_flies_the_open_loop_beside_the_guided_runs() {
    use edla::sim::dispersion::MonteCarlo;
    let mut s = state_from_query("preset=msl-guided&mc=20&mc_open_loop=1");
    assert!(s.notices.is_empty(), "{:?}", s.notices);
    let mut slices = 0;
    while s.step_monte_carlo(5.0) {
        slices += 1;
        assert!(slices < 10_000, "never finished");
    }
    let run = s.monte_carlo.as_ref().unwrap();
    assert_eq!(run.progress(), (40, 40));
    let open = run.open_loop.as_ref().expect("the open loop flown");
    let cli = MonteCarlo::new(&s.scenario.open_loop(), run.mc.dispersions.clone()).runs(0..20);
    assert_eq!(open.results, cli);
    assert!(!s.figure.scene.compared_marks.is_empty());
    let footprint = s
        .figure
        .plots
        .iter()
        .find(|p| p.kind == PlotKind::McFootprint)
        .unwrap();
    assert!(footprint.mc.as_ref().unwrap().compared.is_some());
    assert!(run.summary.open_loop_footprint_km.is_some());
    assert!(query_of(&s).contains("mc_open_loop=1"));
    let unguided = state_from_query("preset=fire-ii&mc=20&mc_open_loop=1");
    assert!(
        unguided.notices.iter().any(|n| n.contains("mc_open_loop")),
        "{:?}",
        unguided.notices
    );
    assert!(unguided.monte_carlo.unwrap().open_loop.is_none());
}

/// The corridor in the app (`corridor=2000` in the address, or the panel's button): flown in
/// slices, its limits are the command line's `corridor` bit for bit, the figure is the corridor
/// figure (the exit apoapsis and peak-g plots first), and the request travels in the address.
#[test]
fn the_corridor_is_found_in_slices_and_drawn() {
    use edla::sim::aerocapture::{CorridorMode, corridor};
    let mut s = state_from_query("preset=mars-aerocapture&corridor=2000");
    assert!(s.notices.is_empty(), "{:?}", s.notices);
    assert!(s.corridor_under_way());
    let mut slices = 0;
    while s.step_analysis(5.0) {
        slices += 1;
        assert!(slices < 10_000, "never finished");
    }
    // A 5 ms slice holds a few passes: the work was spread over many.
    assert!(slices > 5, "{slices} slices");
    let run = s.corridor.as_ref().unwrap();
    let (n, total, _) = run.progress();
    assert_eq!(n, total);
    let found = &run.sweep().expect("a corridor").corridor;
    let cli = corridor(
        &s.scenario,
        2.0e6,
        ((-30.0f64).to_radians(), (-2.0f64).to_radians()),
        CorridorMode::Lift,
    )
    .unwrap();
    assert_eq!(found, &cli);
    assert_eq!(s.figure.plots[0].kind, PlotKind::CorridorApoapsis);
    assert_eq!(s.figure.plots[1].kind, PlotKind::CorridorPeakG);
    assert!(query_of(&s).contains("corridor=2000"), "{}", query_of(&s));
    // A new run (a slider moved) leaves the corridor of the old one.
    s.resimulate(false);
    assert!(s.corridor.is_none());
    assert_ne!(s.figure.plots[0].kind, PlotKind::CorridorApoapsis);
}

/// A bracket that holds no limit ends the search with a sentence naming the limit and the
/// apoapsis at both ends; a request out of its range is refused in the address, naming the
/// key and the range; a flat world has no corridor.
#[test]
fn a_corridor_that_cannot_be_found_says_why() {
    use edla::app::corridor::CorridorStage;
    let mut s = state_from_query("preset=mars-aerocapture&corridor=2000&corridor_bracket=-8,-2");
    while s.step_analysis(50.0) {}
    let Some(CorridorStage::Failed(why)) = s.corridor.as_ref().map(|r| &r.stage) else {
        panic!("the search should fail");
    };
    assert!(
        why.contains("overshoot") && why.contains("steep end"),
        "{why}"
    );
    let far = state_from_query("preset=mars-aerocapture&corridor=1e9");
    assert!(far.corridor.is_none());
    assert!(
        far.notices
            .iter()
            .any(|n| n.contains("corridor") && n.contains("10000000")),
        "{:?}",
        far.notices
    );
    let flat = state_from_query("preset=ballistic-flat&corridor=2000");
    assert!(flat.corridor.is_none());
    assert!(!flat.notices.is_empty());
}

/// What the aerocapture lesson says of its corridor (`[lessons.aerocapture] corridor` and
/// `corridor_after`): −9.32° … −10.79°, 1.47° wide at the preset's L/D of 0.24, about 1.88° at
/// 0.30 and 1.08° at 0.18, the steep edge's peak g 3.1 and 3.5 g. The sentences round to the
/// hundredth of a degree and the tenth of a g.
#[test]
fn the_lessons_corridor_widths_are_the_apps() {
    for (ld, width_deg, steep_g) in [
        (None, 1.47, 3.1),
        (Some(0.30), 1.88, 3.5),
        (Some(0.18), 1.08, 2.7),
    ] {
        let q = match ld {
            Some(v) => format!("preset=mars-aerocapture&lift_to_drag={v}&corridor=2000"),
            None => "preset=mars-aerocapture&corridor=2000".to_string(),
        };
        let mut s = state_from_query(&q);
        assert!(s.notices.is_empty(), "{:?}", s.notices);
        // The limits are in once the search hands over to the figure's sweep.
        while s.corridor.as_ref().unwrap().sweep().is_none() {
            assert!(s.step_analysis(0.5), "the search ended without a corridor");
        }
        let c = &s
            .corridor
            .as_ref()
            .unwrap()
            .sweep()
            .expect("found")
            .corridor;
        let w = c.width_rad().to_degrees();
        assert!((w - width_deg).abs() < 0.005, "L/D {ld:?}: {w:.4}° wide");
        let g = c.undershoot.pass.peak_deceleration_g;
        assert!(
            (g - steep_g).abs() < 0.05,
            "L/D {ld:?}: {g:.3} g at the steep edge"
        );
        if ld.is_none() {
            let (over, under) = (
                c.overshoot.flight_path_rad.to_degrees(),
                c.undershoot.flight_path_rad.to_degrees(),
            );
            assert!(
                (over + 9.32).abs() < 0.005 && (under + 10.79).abs() < 0.005,
                "{over} {under}"
            );
        }
    }
}

/// While a slider moves over a guided aerocapture whose full run would not fit a frame, the
/// app flies a coarser guidance (cycle and predictor step twice as long) that still captures
/// near the target, without the other models' overlays; on release it flies the exact one, the
/// command line's run bit for bit, and the overlays again.
#[test]
fn dragging_flies_a_coarser_predictor_and_release_the_exact_one() {
    for id in ["titan-aerocapture", "mars-aerocapture"] {
        let mut st = AppState::new(id);
        // As if the last full run had taken longer than a frame's budget.
        st.last_update_ms = 1000.0;
        let gamma = st.input(Input::FlightPath);
        st.set_input(Input::FlightPath, gamma - 0.01);
        st.resimulate(true);
        assert!(st.coarse, "{id}: dragging should use the coarse run");
        // The other models' overlays wait for the release.
        assert!(st.variants.is_empty(), "{id}");
        let g = st.scenario.world.entry_guidance.as_ref().unwrap();
        let exact = preset(id).unwrap().scenario();
        let g0 = exact.world.entry_guidance.as_ref().unwrap();
        assert_eq!(g.cycle_s, 2.0 * g0.cycle_s, "{id}");
        assert_eq!(st.current.stop_reason.id(), "captured", "{id}");
        let a = st.current.aerocapture_report().unwrap();
        let err_km = a.apoapsis_error_m.unwrap() / 1e3;
        // Within 2 % of the target apoapsis while dragging (the exact guidance: ~0.2 %).
        assert!(
            err_km.abs() < 0.02 * a.target_apoapsis_m / 1e3,
            "{id}: {err_km:.1} km"
        );
        st.set_input(Input::FlightPath, gamma);
        st.resimulate(false);
        assert!(!st.coarse);
        assert!(!st.variants.is_empty(), "{id}: the overlays are back");
        assert_eq!(st.current.digest(), exact.run().digest(), "{id}");
    }
}
