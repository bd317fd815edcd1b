//! The thrust and mass-flow terms against Tsiolkovsky's rocket equation: in free space (no
//! gravity, no air) with thrust along V, V(t_burn) − V0 = Isp g0 ln(m0 / mf) exactly.

use edla_core::propagate::{StopConditions, propagate};
use edla_core::propulsion::Engine;
use edla_core::theory::tsiolkovsky::delta_v_m_s;
use edla_core::units::G0_M_S2;
use edla_core::{Scenario, integrate::Method};

#[test]
fn burn_in_free_space_gives_the_rocket_equation_delta_v() {
    let sc = Scenario::from_toml(
        r#"
model = "flat"
gravity = "none"
[atmosphere]
kind = "none"
[start]
altitude_km = 500.0
speed_km_s = 1.0
flight_path_deg = 10.0
[vehicle]
mass_kg = 1000.0
reference_area_m2 = 1.0
drag_coefficient = 1.0
"#,
        None,
    )
    .unwrap();
    let engine = Engine {
        thrust_n: 20_000.0,
        isp_s: 310.0,
        thrust_angle_rad: 0.0,
        burnout_mass_kg: 300.0,
    };
    let mut world = sc.world.clone();
    world.engine = Some(engine);
    let flow = engine.thrust_n / (engine.isp_s * G0_M_S2);
    let t_burn = (1000.0 - 300.0) / flow;
    let stop = StopConditions {
        altitude_m: None,
        speed_m_s: None,
        time_s: t_burn,
        max_steps: 100_000,
        skip_out: false,
        lands: false,
        quasi_steady_descent: false,
        at: None,
    };
    let method = Method::DormandPrince {
        rtol: 1e-11,
        max_step_s: 10.0,
    };
    let t = propagate("burn", &world, &sc.start, &stop, method);
    let f = t.summary.final_sample;
    assert!((f.mass_kg - 300.0).abs() < 1e-6, "mass {}", f.mass_kg);
    let dv = f.speed_m_s - sc.start.speed_m_s;
    let want = delta_v_m_s(engine.isp_s, 1000.0, 300.0);
    // Integration at rtol 1e-11 over a smooth burn: 1e-9 relative.
    assert!((dv - want).abs() / want < 1e-9, "Δv {dv} vs {want}");
    // Sensed acceleration at the end is T/mf (in g).
    let a_end = engine.thrust_n / f.mass_kg / G0_M_S2;
    assert!((t.samples[t.samples.len() - 1].deceleration_g - a_end).abs() / a_end < 1e-6);
}

/// Straight up in vacuum under constant gravity (the flat model, thrust along V), against the
/// closed form: burnout speed v0 + c ln n − g t_b and height v0 t_b + c t_b (1 − ln n/(n − 1))
/// − g t_b²/2, to 1e-6 (the issue's bar; the integration at rtol 1e-11 gives ~1e-10).
#[test]
fn vertical_burn_under_constant_gravity_matches_the_closed_form() {
    use edla_core::theory::rocket::{exhaust_speed_m_s, vertical_burnout};
    let sc = Scenario::from_toml(
        r#"
model = "flat"
gravity = "constant"
[atmosphere]
kind = "none"
[start]
altitude_km = 0.0
speed_km_s = 0.001
flight_path_deg = 90.0
[vehicle]
mass_kg = 1000.0
reference_area_m2 = 1.0
drag_coefficient = 1.0
"#,
        None,
    )
    .unwrap();
    let engine = Engine {
        thrust_n: 30_000.0,
        isp_s: 300.0,
        thrust_angle_rad: 0.0,
        burnout_mass_kg: 250.0,
    };
    let mut world = sc.world.clone();
    world.engine = Some(engine);
    let c = exhaust_speed_m_s(engine.isp_s);
    let t_burn = (1000.0 - 250.0) / (engine.thrust_n / c);
    let stop = StopConditions {
        altitude_m: None,
        speed_m_s: None,
        time_s: t_burn,
        max_steps: 100_000,
        skip_out: false,
        lands: false,
        quasi_steady_descent: false,
        at: None,
    };
    let method = Method::DormandPrince {
        rtol: 1e-11,
        max_step_s: 5.0,
    };
    let t = propagate("up", &world, &sc.start, &stop, method);
    let f = t.summary.final_sample;
    let g = world.planet.surface_gravity_m_s2();
    let (v_bo, h_bo, _) = vertical_burnout(c, 4.0, t_burn, g, 1.0);
    assert!(
        (f.speed_m_s - v_bo).abs() < 1e-6 * v_bo,
        "{} vs {v_bo}",
        f.speed_m_s
    );
    assert!(
        (f.alt_m - h_bo).abs() < 1e-6 * h_bo,
        "{} vs {h_bo}",
        f.alt_m
    );
}
