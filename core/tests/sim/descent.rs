//! Descent and landing against closed forms: terminal speed under a canopy, deploy triggers at
//! their thresholds, the suicide burn on a flat airless planet, Tsiolkovsky for the propellant,
//! and the errors and stop reasons of bad descent inputs.

use edla_core::Scenario;
use edla_core::trajectory::{EventKind, Trajectory};
use edla_core::units::G0_M_S2;

fn run(text: &str) -> Trajectory {
    Scenario::from_toml(text, None)
        .unwrap_or_else(|e| panic!("{e}"))
        .run()
}

fn error(text: &str) -> String {
    Scenario::from_toml(text, None)
        .expect_err("the scenario must be rejected")
        .to_string()
}

const RHO0: f64 = 1.225;
const H_KM: f64 = 7.2;

/// A capsule dropped slowly into an exponential atmosphere over a flat planet with constant
/// gravity, with one parachute opening at the start.
fn canopy(extra: &str) -> String {
    format!(
        r#"
planet = "earth"
model = "flat"
gravity = "constant"
[atmosphere]
kind = "exponential"
surface_density_kg_m3 = {RHO0}
scale_height_km = {H_KM}
[start]
altitude_km = 12.0
speed_km_s = 0.1
flight_path_deg = -60.0
[vehicle]
mass_kg = 500.0
diameter_m = 1.5
drag_coefficient = 1.0
[[parachutes]]
name = "main"
diameter_m = 12.0
drag_coefficient = 0.6
deploy_altitude_km = 11.9
inflation_time_s = 3.0
{extra}
"#
    )
}

#[test]
fn under_a_full_canopy_the_speed_approaches_the_terminal_speed() {
    // The full equations to the ground (not the quasi-steady descent, which assumes the result).
    let t = run(&canopy("[integrator]\nterminal_descent = false"));
    assert!(t.event(EventKind::TerminalDescent).is_none());
    assert_eq!(t.stop_reason.id(), "touchdown");
    let g = edla_core::planet::EARTH.surface_gravity_m_s2();
    let cds = std::f64::consts::PI / 4.0 * (1.0 * 1.5 * 1.5 + 0.6 * 12.0 * 12.0);
    let inflated = t.event(EventKind::ParachuteInflated).expect("inflates").t_s;
    let end = t.summary.final_sample.t_s;
    let mut checked = 0;
    for k in 1..20 {
        let tt = inflated + 30.0 + (end - inflated - 31.0) * f64::from(k) / 20.0;
        let s = t.sample_at(tt).unwrap();
        let rho = RHO0 * (-s.alt_m / (H_KM * 1e3)).exp();
        let v_terminal = (2.0 * s.mass_kg * g / (rho * cds)).sqrt();
        // The issue's bar, 1 %: the quasi-steady lag in a density that grows as the vehicle
        // sinks is (v_t / 2gH)·v_t ~ 1e-4 relative here.
        assert!(
            (s.speed_m_s - v_terminal).abs() / v_terminal < 0.01,
            "at {:.0} m: {} m/s against terminal {} m/s",
            s.alt_m,
            s.speed_m_s,
            v_terminal
        );
        checked += 1;
    }
    assert_eq!(checked, 19);
    let td = t.touchdown().expect("touchdown");
    let v_ground = (2.0 * 500.0 * g / (RHO0 * cds)).sqrt();
    assert!((td.vertical_speed_m_s - v_ground).abs() / v_ground < 0.01);
    // Terminal descent is cheap: the whole 12 km drop takes a few hundred steps, not thousands.
    assert!(t.segments.len() < 400, "{} steps", t.segments.len());
}

/// The quasi-steady terminal descent against the full equations (a second formulation): the
/// same touchdown time to 0.1 % and speed to 0.5 % (the lag it neglects is V_t²/(4gH) ≈ 1e-4
/// here, the drift of a rotating planet's centrifugal term below 2 % of V_t), in far fewer
/// steps. Soyuz under its main, over the rotating Earth, to the soft-landing motors' ignition.
#[test]
fn the_quasi_steady_descent_matches_the_full_equations_in_fewer_steps() {
    let soyuz = edla_core::preset("soyuz").unwrap().toml;
    let off = format!("{soyuz}\n[integrator]\nterminal_descent = false\n");
    let (fast, full) = (run(soyuz), run(&off));
    assert!(fast.event(EventKind::TerminalDescent).is_some());
    assert!(full.event(EventKind::TerminalDescent).is_none());
    let ignition = |t: &Trajectory| *t.event(EventKind::EngineIgnition).unwrap();
    let (a, b) = (ignition(&fast), ignition(&full));
    assert!(
        (a.t_s - b.t_s).abs() < 1e-3 * b.t_s,
        "{} vs {} s",
        a.t_s,
        b.t_s
    );
    assert!(
        (a.speed_m_s - b.speed_m_s).abs() < 5e-3 * b.speed_m_s,
        "{} vs {} m/s",
        a.speed_m_s,
        b.speed_m_s
    );
    assert!(
        3 * fast.segments.len() < full.segments.len(),
        "{} steps against {}",
        fast.segments.len(),
        full.segments.len()
    );
}

#[test]
fn the_opening_load_shows_in_the_deceleration_and_the_jettison_drops_the_mass() {
    let t = run(&canopy("jettison_mass_kg = 80.0\njettison_delay_s = 10.0"));
    let r = t.descent_report();
    let c = &r.parachutes[0];
    let deploy = c.deploy.expect("deployed");
    // Opening at 100 m/s-ish in thin air: the load peaks above 1 g during inflation, and the
    // area's growth ∝ t² makes it a smooth rise, not a step at the deploy.
    let load = c.opening_load_g.unwrap();
    assert!(load > 1.5, "opening load {load} g");
    let just_after = t.sample_at(deploy.t_s + 0.05).unwrap().deceleration_g;
    let at_deploy = t.sample_at(deploy.t_s).unwrap().deceleration_g;
    assert!((just_after - at_deploy).abs() < 0.05 * load);
    let j = t.event(EventKind::Jettison).expect("jettison").t_s;
    assert!((j - (deploy.t_s + 10.0)).abs() < 1e-9);
    assert!((t.summary.final_sample.mass_kg - 420.0).abs() < 1e-9);
}

/// An entry with one parachute triggered by `trigger`.
fn entry_with(trigger: &str) -> String {
    format!(
        r#"
planet = "earth"
[start]
altitude_km = 100.0
speed_km_s = 5.0
flight_path_deg = -10.0
[vehicle]
mass_kg = 300.0
diameter_m = 1.2
drag_coefficient = 1.2
[[parachutes]]
name = "drogue"
diameter_m = 2.0
drag_coefficient = 0.5
{trigger}
[stop]
altitude_km = 1.0
"#
    )
}

#[test]
fn deploy_triggers_fire_at_their_thresholds() {
    type Quantity = fn(&edla_core::trajectory::Sample) -> f64;
    let cases: [(&str, Quantity, f64); 4] = [
        ("deploy_mach = 1.6", |s| s.mach, 1.6),
        (
            "deploy_dynamic_pressure_pa = 3000.0",
            |s| s.dynamic_pressure_pa,
            3000.0,
        ),
        ("deploy_altitude_km = 7.5", |s| s.alt_m, 7500.0),
        ("deploy_time_s = 150.0", |s| s.t_s, 150.0),
    ];
    for (trigger, quantity, want) in cases {
        let t = run(&entry_with(trigger));
        let e = t
            .event(EventKind::ParachuteDeploy)
            .unwrap_or_else(|| panic!("{trigger}: no deploy"));
        let at = t.sample_at(e.t_s).unwrap();
        // Event precision: the root is located to 1e-13 s on the continuous output and Newton
        // lands the integrated state on it, so the quantity matches to ~1e-9 relative.
        let got = quantity(&at);
        assert!(
            (got - want).abs() <= 1e-8 * want,
            "{trigger}: {got} at the event"
        );
        // Crossed downwards: just before, the quantity was above (time: below).
        let before = quantity(&t.sample_at(e.t_s - 0.5).unwrap());
        if want == 150.0 {
            assert!(before < want);
        } else {
            assert!(before > want, "{trigger}: {before} before the event");
        }
    }
}

#[test]
fn a_trigger_that_never_fires_is_reported_in_the_events() {
    // Deploy at 500 m, but the run stops at 1 km.
    let t = run(&entry_with("deploy_altitude_km = 0.5"));
    assert_eq!(t.stop_reason.id(), "altitude-reached");
    let e = t
        .event(EventKind::ParachuteNotDeployed)
        .expect("reported as never deployed");
    assert_eq!(t.event_item(e), Some("drogue"));
    let json = t.summary_json();
    assert_eq!(json["descent"]["parachutes"][0]["deployed"], false);
    assert!(
        json["events"]
            .as_array()
            .unwrap()
            .iter()
            .any(|e| e["kind"] == "parachute-not-deployed" && e["name"] == "drogue")
    );
}

// ---------------------------------------------------------------------------------------------
// Powered descent on a flat airless planet with constant gravity (the Moon's g).

const M0_KG: f64 = 10_000.0;
const THRUST_N: f64 = 45_000.0;
const ISP_S: f64 = 311.0;
const H0_M: f64 = 8_000.0;
const V0_M_S: f64 = 150.0;

fn lunar_g() -> f64 {
    edla_core::planet::MOON.surface_gravity_m_s2()
}

fn lander(engine: &str) -> String {
    format!(
        r#"
planet = "moon"
model = "flat"
gravity = "constant"
[atmosphere]
kind = "none"
[start]
altitude_km = {}
speed_km_s = {}
flight_path_deg = -90.0
[vehicle]
mass_kg = {M0_KG}
reference_area_m2 = 10.0
drag_coefficient = 1.0
[descent_engine]
thrust_kn = {}
isp_s = {ISP_S}
propellant_kg = 4000.0
{engine}
[integrator]
rtol = 1e-11
"#,
        H0_M / 1e3,
        V0_M_S / 1e3,
        THRUST_N / 1e3
    )
}

/// The full-thrust vertical burn from speed `v` (down) that ends at rest, in closed form:
/// v + g t = c ln(m0 / (m0 − ṁ t)); returns (burn time, distance fallen during it).
fn full_thrust_stop(v: f64) -> (f64, f64) {
    let g = lunar_g();
    let c = ISP_S * G0_M_S2;
    let mdot = THRUST_N / c;
    let speed = |t: f64| v + g * t - c * (M0_KG / (M0_KG - mdot * t)).ln();
    let (mut lo, mut hi) = (0.0, 0.9 * M0_KG / mdot);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if speed(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    let t = 0.5 * (lo + hi);
    let m = M0_KG - mdot * t;
    // ∫ ln(m0/m) dt = t + (m/ṁ) ln(m/m0).
    let fallen = v * t + 0.5 * g * t * t - c * (t + m / mdot * (m / M0_KG).ln());
    (t, fallen)
}

#[test]
fn constant_thrust_lit_at_the_closed_form_altitude_lands_at_rest() {
    // The ignition altitude h where free fall from (H0, V0) reaches the speed whose full-thrust
    // stop covers exactly h.
    let g = lunar_g();
    let gap = |h: f64| {
        let v = (V0_M_S * V0_M_S + 2.0 * g * (H0_M - h)).sqrt();
        full_thrust_stop(v).1 - h
    };
    let (mut lo, mut hi) = (1.0, H0_M);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if gap(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    let h_ignite = 0.5 * (lo + hi);
    let v_ignite = (V0_M_S * V0_M_S + 2.0 * g * (H0_M - h_ignite)).sqrt();
    let (t_burn, _) = full_thrust_stop(v_ignite);
    let t = run(&lander(&format!(
        "guidance = \"constant-thrust\"\nignite_altitude_km = {}",
        h_ignite / 1e3
    )));
    let e = t.descent_report().engine.unwrap();
    let td = t.touchdown().expect("touchdown");
    // The issue's bar: ≤ 1 m/s at the ground against the closed form. Here the integration
    // (rtol 1e-11) leaves millimetres of altitude error: v = √(2 a δh) ≈ 0.1 m/s.
    assert!(td.speed_m_s <= 1.0, "touchdown at {} m/s", td.speed_m_s);
    // Burn time against the closed form: the ~ms left to fall or to the cutoff.
    assert!(
        (e.burn_time_s - t_burn).abs() < 0.05,
        "burn {} s against {} s",
        e.burn_time_s,
        t_burn
    );
    let mdot = THRUST_N / (ISP_S * G0_M_S2);
    assert!((e.propellant_used_kg - mdot * e.burn_time_s).abs() < 1e-6 * e.propellant_used_kg);
}

#[test]
fn the_suicide_burn_lights_at_its_closed_form_altitude_and_lands_at_rest() {
    // Lit when the constant-deceleration requirement V²/(2h) + g reaches the full thrust T/m0:
    // with V² = V0² + 2g(H0 − h), h = (V0² + 2 g H0) / (2 T/m0).
    let g = lunar_g();
    let h_closed = (V0_M_S * V0_M_S + 2.0 * g * H0_M) / (2.0 * THRUST_N / M0_KG);
    let t = run(&lander(
        "guidance = \"gravity-turn\"\nignite_throttle = 1.0",
    ));
    let r = t.descent_report();
    let e = r.engine.as_ref().unwrap();
    let ign = e.ignition.expect("lit");
    assert!(
        (ign.alt_m - h_closed).abs() < 1e-6 * h_closed,
        "lit at {} m against {} m",
        ign.alt_m,
        h_closed
    );
    let td = t.touchdown().expect("touchdown");
    assert!(td.speed_m_s <= 1.0, "touchdown at {} m/s", td.speed_m_s);
    // Tsiolkovsky: the propellant burnt for the Δv spent, m0 (1 − exp(−Δv / (Isp g0))), with Δv
    // integrated as ∫ T/m dt on the continuous output (a second formulation of the mass flow).
    let m_ignite = M0_KG;
    let want = m_ignite * (1.0 - (-e.delta_v_m_s / (ISP_S * G0_M_S2)).exp());
    assert!(
        (e.propellant_used_kg - want).abs() < 1e-6 * want,
        "{} kg burnt against {} kg for Δv {} m/s",
        e.propellant_used_kg,
        want,
        e.delta_v_m_s
    );
    assert!((e.delta_v_m_s - e.tsiolkovsky_delta_v_m_s).abs() < 1e-6 * e.delta_v_m_s);
}

#[test]
fn a_guided_descent_that_runs_dry_stops_with_that_reason() {
    let text = lander("guidance = \"gravity-turn\"")
        .replace("propellant_kg = 4000.0", "propellant_kg = 50.0");
    let t = run(&text);
    assert_eq!(t.stop_reason.id(), "propellant-depleted");
    assert!(t.event(EventKind::EngineBurnout).is_some());
    assert!(t.summary.final_sample.alt_m > 0.0);
}

#[test]
fn bad_descent_inputs_give_one_line_errors() {
    let base = canopy("");
    let cases = [
        (
            base.replace("diameter_m = 12.0", "area_m2 = -3.0"),
            "parachutes[0].area_m2: -3 is out of range",
        ),
        (
            base.replace(
                "deploy_altitude_km = 11.9",
                "deploy_altitude_km = 11.9\ndeploy_mach = 0.8",
            ),
            "parachutes[0].deploy_altitude_km: a parachute has exactly one deploy trigger; found deploy_mach and deploy_altitude_km",
        ),
        (
            base.replace("deploy_altitude_km = 11.9", ""),
            "parachutes[0].deploy_mach: missing: one deploy trigger",
        ),
        (
            lander("min_throttle = 0.8\nmax_throttle = 0.6"),
            "descent_engine.min_throttle: 0.8 is above max_throttle = 0.6",
        ),
        (
            lander("").replace("propellant_kg = 4000.0", "propellant_kg = 12000.0"),
            "descent_engine.propellant_kg: 12000 is out of range: allowed (0, 10000) kg",
        ),
        (
            lander("guidance = \"gravity-turn\"\ngate_altitude_km = 0.2"),
            "descent_engine.gate_altitude_km: applies only to guidance = \"apollo\"",
        ),
        (
            base.replace(
                "inflation_time_s = 3.0",
                "inflation_time_s = 3.0\nrelease_altitude_km = 12.0",
            ),
            "parachutes[0].release_altitude_km: 12 is not below deploy_altitude_km = 11.9",
        ),
        (
            lander("ignite_altitude_km = 1.0\nignite_speed_m_s = 10.0"),
            "descent_engine.ignite_speed_m_s: the engine has at most one ignition trigger",
        ),
    ];
    for (text, want) in cases {
        let e = error(&text);
        assert!(e.starts_with(want), "{e}\n  wanted: {want}");
        assert!(!e.contains('\n'), "one line: {e}");
    }
}

/// `[stop] altitude_km = 0` flies a bare vehicle to the ground as a touchdown (with its speed
/// reported); without it and without a descent system the ground is an impact.
#[test]
fn stop_altitude_zero_is_a_touchdown() {
    let text = entry_with("deploy_altitude_km = 0.5")
        .replace("[[parachutes]]", "[unused]")
        .replace("altitude_km = 1.0", "altitude_km = 0.0");
    let text = text.split("[unused]").next().unwrap().to_string() + "[stop]\naltitude_km = 0.0\n";
    let t = run(&text);
    assert_eq!(t.stop_reason.id(), "touchdown");
    let td = t.touchdown().unwrap();
    assert!(td.speed_m_s > 0.0 && t.summary.final_sample.alt_m.abs() < 1e-6);
    let bare = text.replace("[stop]\naltitude_km = 0.0\n", "");
    assert_eq!(run(&bare).stop_reason.id(), "ground-impact");
}

/// The guidance measures heights above the terrain: a suicide burn onto a plateau 1 km high
/// lights in time and lands at rest.
#[test]
fn the_suicide_burn_measures_height_above_the_terrain() {
    let text = lander("guidance = \"gravity-turn\"\nignite_throttle = 0.8").replace(
        "[integrator]",
        "[stop]\nterrain_altitude_km = 1.0\n[integrator]",
    );
    let t = run(&text);
    let td = t.touchdown().expect("touchdown");
    assert!((t.summary.final_sample.alt_m - 1000.0).abs() < 1e-6);
    assert!(td.speed_m_s <= 1.0, "{} m/s", td.speed_m_s);
}

/// Retro-thrust under an open canopy counts on the drag: it does not hover until it runs dry.
#[test]
fn a_retro_burn_under_a_canopy_counts_on_the_drag() {
    let text = canopy(
        "[descent_engine]\nthrust_kn = 20.0\nisp_s = 250.0\npropellant_kg = 100.0\nguidance = \"gravity-turn\"\nignite_throttle = 0.9",
    );
    let t = run(&text);
    assert_eq!(t.stop_reason.id(), "touchdown", "{:?}", t.stop_reason);
    let e = t.descent_report().engine.unwrap();
    assert!(e.ignition.is_some() && e.propellant_left_kg > 0.0);
    assert!(t.touchdown().unwrap().speed_m_s <= 1.0);
}

/// Triggers already past when armed fire at once: an ignition speed above the start speed, a
/// main's Mach below the speed it is armed at; an instant opening is inflated at its deploy.
#[test]
fn triggers_already_past_fire_at_once() {
    let t = run(&lander(
        "guidance = \"gravity-turn\"\nignite_speed_m_s = 200.0",
    ));
    assert_eq!(t.event(EventKind::EngineIgnition).unwrap().t_s, 0.0);
    let two = entry_with("deploy_altitude_km = 6.0\ninflation_time_s = 0.0")
        + "[[parachutes]]\nname = \"main\"\ndiameter_m = 10.0\ndrag_coefficient = 0.8\ndeploy_mach = 0.5\n";
    let t = run(&two);
    let deploys: Vec<_> = t
        .events
        .iter()
        .filter(|e| e.kind == EventKind::ParachuteDeploy)
        .collect();
    assert_eq!(deploys.len(), 2);
    // The drogue opens at 6 km already below Mach 0.5, so the main follows at once.
    assert_eq!(deploys[0].t_s, deploys[1].t_s);
    let inflated = t.event(EventKind::ParachuteInflated).unwrap();
    assert_eq!((inflated.t_s, inflated.index), (deploys[0].t_s, Some(0)));
}

#[test]
fn descent_inputs_that_could_not_work_are_rejected() {
    let cases = [
        (
            lander("guidance = \"gravity-turn\"\nmax_throttle = 0.5\nignite_throttle = 0.9"),
            "descent_engine.ignite_throttle: 0.9 is out of range: allowed (0, 0.5]",
        ),
        (
            lander("guidance = \"apollo\"\nignite_altitude_km = 0.4\ngate_altitude_km = 1.5"),
            "descent_engine.gate_altitude_km: 1.5 is out of range: allowed (0, 0.4] km",
        ),
        (
            lander("guidance = \"apollo\"\nmin_throttle = 0.5"),
            "descent_engine.min_throttle: 0.5: the smallest thrust, 22.5 kN, is more than the dry vehicle's weight",
        ),
        (
            entry_with("deploy_altitude_km = 1.0").replace(
                "[stop]\naltitude_km = 1.0",
                "[stop]\nterrain_altitude_km = 1.3",
            ),
            "parachutes[0].deploy_altitude_km: 1 is out of range: allowed (1.3, 100] km (above the terrain",
        ),
        (
            entry_with("deploy_after_previous_s = 10.0"),
            "parachutes[0].deploy_after_previous_s: the first parachute has no previous one",
        ),
    ];
    for (text, want) in cases {
        let e = error(&text);
        assert!(e.starts_with(want), "{e}\n  wanted: {want}");
    }
}

/// A coarse run (the app's while dragging, rtol 1e-5) settles no closer to V_t than its own
/// tolerance, and still hands over to the quasi-steady descent: Huygens in a few hundred steps
/// rather than ~800, landing within 0.1 % of the fine run's time.
#[test]
fn a_coarse_run_also_goes_quasi_steady() {
    let huygens = edla_core::preset("huygens").unwrap().toml;
    let coarse = huygens.replace("[start]", "[integrator]\nrtol = 1e-5\n\n[start]");
    let (c, f) = (run(&coarse), run(huygens));
    assert!(c.event(EventKind::TerminalDescent).is_some());
    assert!(c.segments.len() < 400, "{} steps", c.segments.len());
    let (tc, tf) = (c.touchdown().unwrap().t_s, f.touchdown().unwrap().t_s);
    assert!((tc - tf).abs() < 1e-3 * tf, "{tc} vs {tf}");
}
