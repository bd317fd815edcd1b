//! Where the closed forms apply, and what the report says where they do not: the equilibrium
//! glide's and Allen–Eggers' domains, the glide's bookkeeping (heat load from its start,
//! deceleration at Mach 5), Tauber–Sutton's fitted speeds, and a skip-out that escapes.

use edla_core::Scenario;
use edla_core::theory::report::TheoryReport;

/// A skip-out onto an open orbit says so: at 15 km/s, above Earth's escape speed (11.2 km/s
/// at the surface, less at 120 km), a lifting capsule grazing the top of the air leaves on a
/// hyperbola, with no apogee to write (the JSON's nulls are explained by `escape`).
#[test]
fn a_skip_out_onto_a_hyperbola_is_an_escape() {
    let sc = Scenario::from_toml(
        r#"
planet = "earth"
model = "non-rotating"
[atmosphere]
kind = "us76"
[start]
altitude_km = 120.0
speed_km_s = 15.0
flight_path_deg = -2.0
[vehicle]
mass_kg = 5000.0
reference_area_m2 = 12.0
drag_coefficient = 1.3
lift_to_drag = 0.4
"#,
        None,
    )
    .unwrap();
    let t = sc.run();
    assert_eq!(t.stop_reason.id(), "skip-out");
    let skip = t.first_skip().expect("a skip");
    assert!(skip.escape, "{skip:?}");
    assert_eq!(skip.apogee_altitude_m, None);
    let j = t.summary_json();
    assert_eq!(j["skip"]["escape"], true, "{}", j["skip"]);
    // A skip that stays bound has an apogee and no escape (Apollo's skip preset).
    let a = edla_core::preset("apollo-skip").unwrap().scenario().run();
    let s = a.first_skip().expect("apollo-skip skips");
    assert!(!s.escape && s.apogee_altitude_m.is_some(), "{s:?}");
}

/// Tauber–Sutton's Earth relation was fitted over 10–16 km/s: a light probe entering at
/// 10.2 km/s peaks in radiation at 9.8 km/s, below it, and the theory report says so by key.
#[test]
fn a_radiative_peak_above_the_fitted_speeds_is_noted() {
    let sc = Scenario::from_toml(
        r#"
planet = "earth"
model = "non-rotating"
[atmosphere]
kind = "us76"
[start]
altitude_km = 120.0
speed_km_s = 10.2
flight_path_deg = -12.0
[vehicle]
mass_kg = 50.0
diameter_m = 0.8
drag_coefficient = 1.0
nose_radius_m = 0.5
"#,
        None,
    )
    .unwrap();
    let t = sc.run();
    let p = &t.summary.peak_radiative_heat_flux;
    assert!(
        p.value > 0.0 && p.speed_m_s < 10.0e3,
        "peak at {} m/s",
        p.speed_m_s
    );
    let rep = TheoryReport::of(&t);
    let rad = rep
        .notes
        .iter()
        .find(|n| n.key == "radiative")
        .expect("a radiative note");
    assert!(
        rad.outside.iter().any(|o| o.key == "speed_outside"),
        "{:?}",
        rad.outside
    );
    // FIRE II's radiative peak (11.3 km/s) is inside the fitted speeds.
    let fire = TheoryReport::of(&edla_core::preset("fire-ii").unwrap().scenario().run());
    let rad = fire.notes.iter().find(|n| n.key == "radiative").unwrap();
    assert!(!rad.outside.iter().any(|o| o.key == "speed_outside"));
}

/// The glide's domain: MSL's steep lifting entry (−15.5°, L/D 0.24) never settles near γ ≈ 0,
/// so no closed form is offered (it was +1284 % on range); the Shuttle's glide keeps one.
#[test]
fn a_closed_form_outside_its_domain_is_not_offered() {
    let msl = TheoryReport::of(&edla_core::preset("msl").unwrap().scenario().run());
    assert_eq!(msl.regime, "none");
    assert_eq!(msl.notes[0].key, "glide_not_settled", "{:?}", msl.notes);
    let gamma: f64 = msl.notes[0].vars[0].1.parse().unwrap();
    assert!(gamma > edla_core::theory::report::GLIDE_MAX_MEDIAN_FLIGHT_PATH_DEG);
    let shuttle = TheoryReport::of(&edla_core::preset("shuttle").unwrap().scenario().run());
    assert_eq!(shuttle.regime, "equilibrium-glide");
    // Its bank programme is noted (the closed form flies the bank at the start).
    assert!(shuttle.notes.iter().any(|n| n.key == "bank_varies"));
    // The heat load is compared from the glide's start: Apollo enters at 1.35 of circular
    // speed, and the load before it slows to circular is not the closed form's.
    let apollo_run = edla_core::preset("apollo").unwrap().scenario().run();
    let apollo = TheoryReport::of(&apollo_run);
    let q = apollo.row("heat_load_j_cm2").unwrap();
    let whole = edla_core::units::j_m2_to_j_cm2(apollo_run.summary.heat_load_j_m2);
    assert!(q.numerical < 0.6 * whole, "{} of {whole}", q.numerical);
    // The deceleration is compared at Mach 5, not under the canopies at splashdown.
    let d = apollo.row("hypersonic_end_deceleration_g").unwrap();
    let m5 = apollo_run
        .event(edla_core::event::EventKind::HypersonicEnd)
        .unwrap();
    let at = apollo_run.sample_at(m5.t_s).unwrap();
    assert!((d.numerical - at.deceleration_g).abs() < 1e-12);
}

/// Allen–Eggers' domain: Soyuz's ballistic mode enters at −1.35° and gravity turns it down to
/// −5.9° at its peak deceleration (4.4×), so the constant-γ closed form is not offered (it was
/// −57 % on peak g); FIRE II's path keeps its angle (0.89×) and keeps its closed form.
#[test]
fn a_ballistic_path_turned_by_gravity_gets_no_allen_eggers() {
    let soyuz = TheoryReport::of(
        &edla_core::preset("soyuz-ballistic")
            .unwrap()
            .scenario()
            .run(),
    );
    assert_eq!(soyuz.regime, "none");
    assert_eq!(
        soyuz.notes[0].key, "ballistic_path_turns",
        "{:?}",
        soyuz.notes
    );
    let fire = TheoryReport::of(&edla_core::preset("fire-ii").unwrap().scenario().run());
    assert_eq!(fire.regime, "ballistic");
    for id in [
        "stardust",
        "hayabusa",
        "pathfinder",
        "galileo",
        "huygens",
        "ballistic-flat",
    ] {
        let r = TheoryReport::of(&edla_core::preset(id).unwrap().scenario().run());
        assert_eq!(r.regime, "ballistic", "{id}: {:?}", r.notes);
    }
}

/// A lifting entry that skips out above circular speed never starts the equilibrium glide: no
/// closed form is offered (its range and time were NaN, its heat load negative), and no row
/// of the report is anything but finite.
#[test]
fn a_skip_out_above_circular_speed_has_no_glide_to_compare() {
    let text = include_str!("../../../scenarios/msl.toml")
        .replace("frame = \"inertial\"\n", "")
        .replace("flight_path_deg = -15.489", "flight_path_deg = -6.6");
    let t = edla_core::scenario::Scenario::from_toml(&text, None)
        .unwrap()
        .run();
    assert_eq!(t.stop_reason, edla_core::trajectory::StopReason::SkipOut);
    let r = TheoryReport::of(&t);
    assert_eq!(r.regime, "none");
    assert!(
        r.notes.iter().any(|n| n.key == "glide_never_starts"),
        "{:?}",
        r.notes
    );
    assert!(
        !r.notes.iter().any(|n| n.key == "above_circular"),
        "{:?}",
        r.notes
    );
    for row in &r.rows {
        assert!(
            row.closed_form.is_finite() && row.numerical.is_finite(),
            "{row:?}"
        );
    }
}
