//! Events located on the continuous output, against a closed form: a projectile in vacuum over
//! a flat planet with constant gravity follows h(t) = h0 + v0 sin γ0 t − ½ g t².

use edla_core::Scenario;
use edla_core::planet::EARTH;
use edla_core::trajectory::EventKind;

const H0_M: f64 = 10_000.0;
const V0_M_S: f64 = 300.0;
const GAMMA0_DEG: f64 = 30.0;
const H_STOP_M: f64 = 2_345.678;

fn projectile(integrator: &str) -> Scenario {
    Scenario::from_toml(
        &format!(
            r#"
planet = "earth"
model = "flat"
gravity = "constant"
[atmosphere]
kind = "none"
[start]
altitude_km = {}
speed_km_s = {}
flight_path_deg = {GAMMA0_DEG}
[vehicle]
mass_kg = 1.0
reference_area_m2 = 1.0
drag_coefficient = 1.0
[stop]
altitude_km = {}
{integrator}
"#,
            H0_M / 1e3,
            V0_M_S / 1e3,
            H_STOP_M / 1e3
        ),
        None,
    )
    .unwrap()
}

fn g() -> f64 {
    EARTH.surface_gravity_m_s2()
}

fn analytic_altitude(t: f64) -> f64 {
    H0_M + V0_M_S * GAMMA0_DEG.to_radians().sin() * t - 0.5 * g() * t * t
}

fn analytic_crossing_time() -> f64 {
    let vz = V0_M_S * GAMMA0_DEG.to_radians().sin();
    (vz + (vz * vz + 2.0 * g() * (H0_M - H_STOP_M)).sqrt()) / g()
}

fn check(sc: Scenario) {
    let t = sc.run();
    assert_eq!(t.stop_reason.id(), "altitude-reached");
    let ev = t.event(EventKind::AltitudeReached).unwrap();
    // Issue bar: the crossing located to ≤ 1 mm in altitude — both in the integrated state at
    // the event and in the closed form's altitude at the event time.
    assert!(
        (ev.alt_m - H_STOP_M).abs() <= 1e-3,
        "state altitude {}",
        ev.alt_m
    );
    assert!(
        (analytic_altitude(ev.t_s) - H_STOP_M).abs() <= 1e-3,
        "closed-form altitude at t_event"
    );
    assert!((ev.t_s - analytic_crossing_time()).abs() < 1e-5);
    assert_eq!(t.summary.final_sample.t_s, ev.t_s);
    // The top of the arc (γ = 0) at v0 sin γ0 / g.
    let top = t.event(EventKind::Apoapsis).unwrap();
    let t_top = V0_M_S * GAMMA0_DEG.to_radians().sin() / g();
    assert!(
        (top.t_s - t_top).abs() < 1e-6,
        "apex at {} vs {t_top}",
        top.t_s
    );
}

#[test]
fn altitude_crossing_is_located_to_a_millimetre_with_dopri5() {
    // rtol 1e-10: the closed-form comparison also contains the integration error, which at the
    // default rtol (1e-7 of r ≈ 6.4e6 m) is itself ~0.6 m; location and integration are
    // separate errors and this test bounds their sum.
    check(projectile("[integrator]\nrtol = 1e-10"));
}

#[test]
fn altitude_crossing_is_located_to_a_millimetre_with_rk4() {
    check(projectile("[integrator]\nmethod = \"rk4\"\nstep_s = 0.5"));
}

#[test]
fn ground_impact_always_stops() {
    let text = include_str!("../../../scenarios/fire-ii.toml")
        .replace("altitude_km = 10.0", "speed_km_s = 0.001");
    let t = Scenario::from_toml(&text, None).unwrap().run();
    assert_eq!(t.stop_reason.id(), "ground-impact");
    assert!(t.summary.final_sample.alt_m.abs() < 1e-3);
}

#[test]
fn speed_threshold_stops() {
    let text = include_str!("../../../scenarios/fire-ii.toml")
        .replace("altitude_km = 10.0", "speed_km_s = 2.0");
    let t = Scenario::from_toml(&text, None).unwrap().run();
    assert_eq!(t.stop_reason.id(), "speed-reached");
    assert!((t.summary.final_sample.speed_m_s - 2000.0).abs() < 1e-3);
}

#[test]
fn skip_out_stops_with_its_reason() {
    let t = edla_core::preset("apollo-skip").unwrap().scenario().run();
    assert_eq!(t.stop_reason.id(), "skip-out");
    let f = t.summary.final_sample;
    assert!(f.flight_path_rad > 0.0);
    assert!((f.alt_m - 121_900.0).abs() < 1e-3);
}

#[test]
fn time_and_step_limits_stop_with_their_reasons() {
    let base = include_str!("../../../scenarios/fire-ii.toml");
    let t = Scenario::from_toml(&(base.to_string() + "time_s = 20.0\n"), None)
        .unwrap()
        .run();
    assert_eq!(t.stop_reason.id(), "time-limit");
    assert!((t.summary.final_sample.t_s - 20.0).abs() < 1e-9);
    let t = Scenario::from_toml(&(base.to_string() + "max_steps = 5\n"), None)
        .unwrap()
        .run();
    assert_eq!(t.stop_reason.id(), "step-limit");
    assert_eq!(t.segments.len(), 5);
}

#[test]
fn vertical_drop_switches_to_cartesian_and_lands() {
    // γ = −90°: the spherical equations are singular (1/cos γ); the run must still finish.
    let text = include_str!("../../../scenarios/fire-ii.toml")
        .replace("flight_path_deg = -14.7", "flight_path_deg = -90.0")
        .replace("speed_km_s = 11.35", "speed_km_s = 1.0");
    let t = Scenario::from_toml(&text, None).unwrap().run();
    assert_eq!(t.stop_reason.id(), "altitude-reached");
    assert!(t.event(EventKind::SwitchedToCartesian).is_some());
    assert!(
        t.samples
            .iter()
            .all(|s| s.speed_m_s.is_finite() && s.alt_m.is_finite())
    );
}

/// A lifting capsule over a flat planet, 120 km up at 7.5 km/s, at `flight_path_deg` with a
/// fixed `bank_deg`, over the model `model` (at most 20 000 steps).
fn near_vertical_lifting(model: &str, flight_path_deg: f64, bank_deg: f64) -> Scenario {
    Scenario::from_toml(
        &format!(
            r#"
planet = "earth"
model = "{model}"
[start]
altitude_km = 120.0
speed_km_s = 7.5
flight_path_deg = {flight_path_deg}
heading_deg = 90.0
[vehicle]
mass_kg = 3000.0
diameter_m = 4.0
drag_coefficient = 1.3
lift_to_drag = 0.3
bank_deg = {bank_deg}
nose_radius_m = 1.0
[stop]
max_steps = 20000
"#
        ),
        None,
    )
    .unwrap()
}

#[test]
fn flat_model_flies_near_the_vertical_in_its_cartesian_form() {
    // Lift sideways 0.01° from the vertical: the flat form's heading equation ψ' = L sin σ /
    // (V cos γ) is singular there. Before the flat model had a Cartesian form, this run took
    // 2.0 million evaluations (41 777 steps); a lift-down bank of 120° at −88° failed with a
    // step-size underflow.
    let flat = near_vertical_lifting("flat", -89.99, 90.0).run();
    assert_eq!(flat.stop_reason.id(), "ground-impact");
    assert!(flat.event(EventKind::SwitchedToCartesian).is_some());
    assert!(
        flat.evaluations < 200_000,
        "{} evaluations",
        flat.evaluations
    );
    // A second formulation: in vertical flight the flat and the spherical equations differ only
    // by the curvature of the few metres flown across, V_h²/(g r) ≈ 3e-8 relative: impact time
    // and speed agree to 1e-6 with the non-rotating sphere's own Cartesian form.
    let sphere = near_vertical_lifting("non-rotating", -89.99, 90.0).run();
    let (f, s) = (flat.summary.final_sample, sphere.summary.final_sample);
    assert!(
        (f.t_s / s.t_s - 1.0).abs() < 1e-6,
        "{} s vs {} s",
        f.t_s,
        s.t_s
    );
    assert!(
        (f.speed_m_s / s.speed_m_s - 1.0).abs() < 1e-6,
        "{} vs {} m/s",
        f.speed_m_s,
        s.speed_m_s
    );
    // Crossing into the vertical during the flight (not at the start): lift down at 120° bank.
    // The flat form failed here with a step-size underflow; in either Cartesian form the bank's
    // reference plane turns over at the vertical, and without the lift's fade inside 1e-3 rad
    // of it (`LIFT_FADE_SIN`) the flight chattered across it to the step limit.
    for model in ["flat", "non-rotating"] {
        for bank_deg in [120.0, 180.0] {
            let t = near_vertical_lifting(model, -88.0, bank_deg).run();
            assert_eq!(t.stop_reason.id(), "ground-impact", "{model} {bank_deg}°");
            let switch = t.event(EventKind::SwitchedToCartesian).expect("switched");
            assert!(switch.t_s > 0.0);
            assert!(
                t.evaluations < 100_000,
                "{model} {bank_deg}°: {}",
                t.evaluations
            );
        }
    }
}

/// `StopReason::IDS` names every stop reason once, in the enum's order (the match below stops
/// compiling when a reason is added, so the list cannot silently fall behind).
#[test]
fn the_stop_reason_ids_list_every_reason() {
    use edla_core::StopReason as S;
    let all = [
        S::AltitudeReached,
        S::GroundImpact,
        S::Touchdown,
        S::PropellantDepleted,
        S::SpeedReached,
        S::SkipOut,
        S::TimeLimit,
        S::StepLimit,
        S::IntegrationFailure(String::new()),
        S::OrbitInsertion,
        S::OrbitNotReached,
        S::Apogee,
        S::EnergyReached,
        S::Captured,
        S::Escaped,
        S::FellIn,
    ];
    for r in &all {
        match r {
            S::AltitudeReached
            | S::GroundImpact
            | S::Touchdown
            | S::PropellantDepleted
            | S::SpeedReached
            | S::SkipOut
            | S::TimeLimit
            | S::StepLimit
            | S::IntegrationFailure(_)
            | S::OrbitInsertion
            | S::OrbitNotReached
            | S::Apogee
            | S::EnergyReached
            | S::Captured
            | S::Escaped
            | S::FellIn => {}
        }
    }
    assert_eq!(all.map(|r| r.id()), S::IDS);
}
