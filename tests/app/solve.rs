//! "Solve for" in the app: the search flown a run at a time, its answer the command line's
//! `target` (the same search), the request in the address, a target out of reach stated, and
//! the panel's button driving it.

use edla::app::AppState;
use edla::app::inputs::Input;
use edla::app::solve::{SolveOutcome, SolveRequest};
use edla::app::url::{query_of, state_from_query};

fn solve_to_the_end(s: &mut AppState) -> usize {
    let mut slices = 0;
    while s.step_analysis(0.0) {
        slices += 1;
        assert!(slices < 1000, "never finished");
    }
    slices
}

#[test]
fn the_flight_path_angle_for_8_g_is_found_a_run_at_a_time() {
    let mut s = AppState::new("fire-ii");
    s.start_solve(SolveRequest {
        input: Input::FlightPath,
        output: "peak_deceleration_g",
        target: 8.0,
    })
    .unwrap();
    assert!(s.analysis_under_way());
    // A zero budget flies one run per slice: the student sees each one.
    let slices = solve_to_the_end(&mut s);
    let run = s.solve.as_ref().unwrap();
    let Some(SolveOutcome::Solved { value, output }) = run.outcome.clone() else {
        panic!("{:?}", run.outcome)
    };
    let (iterations, flights) = run.progress();
    assert!(
        slices + 1 >= flights && flights >= 2 * iterations,
        "{slices} {flights}"
    );
    // The command line's `target` on the same preset finds −6.03133258° (its test flies that
    // again to 8 g within 8e-6 g); the app's run is built from its sliders, so the two agree to
    // the tolerance of the search, not to the bit.
    assert!((value - (-6.031_332_584)).abs() < 1e-5, "{value}");
    assert!((output - 8.0).abs() <= 8e-6, "{output}");
    // The run shown is the answer's.
    assert_eq!(s.input(Input::FlightPath), value);
    assert!((s.current.summary.peak_deceleration.value - 8.0).abs() <= 8e-6);
    let q = query_of(&s);
    assert!(
        q.contains("solve=flight_path_deg,peak_deceleration_g,8"),
        "{q}"
    );
}

#[test]
fn the_address_starts_a_search_and_a_bad_one_is_refused() {
    // (Not 20 g: near −7.2° FIRE II's deceleration has two humps of nearly equal height and the
    // peak jumps from one to the other, by 0.014 g, as the angle steepens; the search then
    // stops at the closest run, 19.996 g, as the command line's does.)
    let mut s = state_from_query("preset=fire-ii&solve=flight_path_deg,peak_deceleration_g,30");
    assert!(s.notices.is_empty(), "{:?}", s.notices);
    assert!(s.solve_under_way());
    solve_to_the_end(&mut s);
    assert!(
        (s.current.summary.peak_deceleration.value - 30.0).abs() <= 30e-6,
        "{:?} {}",
        s.solve.as_ref().map(|r| r.outcome.clone()),
        s.current.summary.peak_deceleration.value
    );
    for bad in [
        "solve=flight_path_deg,peak_deceleration_g",
        "solve=flight_path,peak_deceleration_g,8",
        "solve=flight_path_deg,peak_g,8",
        "solve=flight_path_deg,peak_deceleration_g,inf",
    ] {
        let s = state_from_query(&format!("preset=fire-ii&{bad}"));
        assert_eq!(s.notices.len(), 1, "{bad}: {:?}", s.notices);
        assert!(
            s.notices[0].contains("INPUT,OUTPUT,VALUE"),
            "{:?}",
            s.notices
        );
        assert!(s.solve.is_none());
    }
}

#[test]
fn a_target_out_of_reach_gives_the_closest_run_at_the_sliders_end() {
    let mut s = AppState::new("fire-ii");
    s.start_solve(SolveRequest {
        input: Input::FlightPath,
        output: "peak_deceleration_g",
        target: 1000.0,
    })
    .unwrap();
    solve_to_the_end(&mut s);
    let run = s.solve.as_ref().unwrap();
    let Some(SolveOutcome::OutOfReach { value, output }) = run.outcome.clone() else {
        panic!("{:?}", run.outcome)
    };
    let steepest = Input::FlightPath.spec().min;
    assert_eq!(value, steepest);
    assert!(output < 1000.0);
    assert_eq!(s.input(Input::FlightPath), steepest);
}

#[test]
fn an_output_the_run_has_not_is_refused_and_cancel_puts_the_slider_back() {
    let mut s = AppState::new("fire-ii");
    let e = s
        .start_solve(SolveRequest {
            input: Input::FlightPath,
            output: "orbit_perigee_km",
            target: 200.0,
        })
        .unwrap_err();
    assert!(e.contains("orbit_perigee_km"), "{e}");
    let before = s.input(Input::FlightPath);
    s.start_solve(SolveRequest::default()).unwrap();
    s.step_analysis(0.0);
    s.step_analysis(0.0);
    s.cancel_solve();
    assert!(s.solve.is_none());
    assert_eq!(s.input(Input::FlightPath), before);
}
