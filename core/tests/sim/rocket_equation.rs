//! The thrust and mass-flow terms against Tsiolkovsky's rocket equation: in free space (no
//! gravity, no air) a burn changes the speed by Isp g0 ln(m0 / mf) exactly, and straight down
//! under constant gravity a braking burn follows the closed form of a vertical burn. The thrust
//! comes through the guidance seam: a descent engine at constant thrust, pointed against V.

use edla_core::event::EventKind;
use edla_core::propagate::{StopConditions, propagate};
use edla_core::theory::tsiolkovsky::delta_v_m_s;
use edla_core::units::G0_M_S2;
use edla_core::{Scenario, integrate::Method};

/// The stop at `time_s` and nothing else.
fn at_time(time_s: f64) -> StopConditions {
    StopConditions {
        altitude_m: None,
        speed_m_s: None,
        time_s,
        max_steps: 100_000,
        skip_out: false,
        lands: false,
        quasi_steady_descent: false,
        at: None,
        energy_j_kg: None,
    }
}

/// A vacuum flight over a flat planet with gravity `gravity` from `altitude_km` at `speed_km_s`
/// and `flight_path_deg`, its mass `m0` (kg) carrying `propellant` (kg) for a descent engine of
/// `thrust_n` (N) and `isp_s` (s) burning at constant thrust against V from the start.
fn engine_burn(
    gravity: &str,
    (altitude_km, speed_km_s, flight_path_deg): (f64, f64, f64),
    (thrust_n, isp_s, m0, propellant): (f64, f64, f64, f64),
) -> Scenario {
    Scenario::from_toml(
        &format!(
            r#"
model = "flat"
gravity = "{gravity}"
[atmosphere]
kind = "none"
[start]
altitude_km = {altitude_km}
speed_km_s = {speed_km_s}
flight_path_deg = {flight_path_deg}
[vehicle]
mass_kg = {m0}
reference_area_m2 = 1.0
drag_coefficient = 1.0
[descent_engine]
thrust_kn = {}
isp_s = {isp_s}
propellant_kg = {propellant}
guidance = "constant-thrust"
"#,
            thrust_n / 1e3
        ),
        None,
    )
    .unwrap()
}

#[test]
fn burn_in_free_space_gives_the_rocket_equation_delta_v() {
    let (thrust_n, isp_s, m0, propellant) = (20_000.0, 310.0, 1000.0, 700.0);
    let sc = engine_burn(
        "none",
        (500.0, 5.0, 10.0),
        (thrust_n, isp_s, m0, propellant),
    );
    let flow = thrust_n / (isp_s * G0_M_S2);
    let t_burn = propellant / flow;
    let method = Method::DormandPrince {
        rtol: 1e-11,
        max_step_s: 10.0,
    };
    // Burn, then coast 10 s (no force acts: the speed holds).
    let t = propagate(
        "burn",
        &sc.world,
        &sc.start,
        &at_time(t_burn + 10.0),
        method,
    );
    let f = t.summary.final_sample;
    let mf = m0 - propellant;
    assert!((f.mass_kg - mf).abs() < 1e-6, "mass {}", f.mass_kg);
    let dv = sc.start.speed_m_s - f.speed_m_s;
    let want = delta_v_m_s(isp_s, m0, mf);
    // Integration at rtol 1e-11 over a smooth burn: 1e-9 relative.
    assert!((dv - want).abs() / want < 1e-9, "Δv {dv} vs {want}");
    // The burn ends at the propellant's burn time, and the sensed acceleration just before is
    // T/m (in g).
    let out = t.event(EventKind::EngineBurnout).expect("burnout");
    assert!(
        (out.t_s - t_burn).abs() < 1e-6 * t_burn,
        "{} vs {t_burn}",
        out.t_s
    );
    let last = t
        .samples
        .iter()
        .rev()
        .find(|x| x.t_s < out.t_s && x.mass_kg > mf + 1.0)
        .unwrap();
    let a = thrust_n / last.mass_kg / G0_M_S2;
    assert!(
        (last.deceleration_g - a).abs() / a < 1e-9,
        "{} vs {a}",
        last.deceleration_g
    );
}

/// Straight down in vacuum under constant gravity (the flat model), braking against V, against
/// the closed form of a vertical burn with upward velocity u: u_bo = u0 + c ln n − g t_b and
/// height gained u0 t_b + c t_b (1 − ln n/(n − 1)) − g t_b²/2, to 1e-6 (the issue's bar; the
/// integration at rtol 1e-11 gives ~1e-10).
#[test]
fn vertical_burn_under_constant_gravity_matches_the_closed_form() {
    use edla_core::theory::rocket::{exhaust_speed_m_s, vertical_burnout};
    let (thrust_n, isp_s, m0, propellant) = (30_000.0, 300.0, 1000.0, 500.0);
    let sc = engine_burn(
        "constant",
        (300.0, 3.0, -90.0),
        (thrust_n, isp_s, m0, propellant),
    );
    let c = exhaust_speed_m_s(isp_s);
    let t_burn = propellant / (thrust_n / c);
    let method = Method::DormandPrince {
        rtol: 1e-11,
        max_step_s: 5.0,
    };
    let t = propagate("down", &sc.world, &sc.start, &at_time(t_burn), method);
    let f = t.summary.final_sample;
    let g = sc.world.planet.surface_gravity_m_s2();
    let u0 = -sc.start.speed_m_s;
    let (u_bo, h_gained, _) = vertical_burnout(c, m0 / (m0 - propellant), t_burn, g, u0);
    // Still falling at burnout (the closed form holds while thrust stays against V).
    assert!(u_bo < 0.0, "{u_bo}");
    assert!(
        (f.speed_m_s + u_bo).abs() < 1e-6 * u_bo.abs(),
        "{} vs {}",
        f.speed_m_s,
        -u_bo
    );
    let h_bo = sc.start.r_m - sc.world.planet.radius_m + h_gained;
    assert!(
        (f.alt_m - h_bo).abs() < 1e-6 * h_bo,
        "{} vs {h_bo}",
        f.alt_m
    );
}
