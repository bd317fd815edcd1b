//! The spherical rotating-planet equations (DESIGN.md, the lecture notes' chapter 1) against an
//! independent formulation: Newton's law in the inertial Cartesian frame, with the same forces.
//! Both are integrated with DOPRI5 at rtol 1e-12 and compared at checkpoints; the issue's bar
//! is 1e-6 relative in position and speed.

use edla_core::Scenario;
use edla_core::configuration::Configuration;
use edla_core::dynamics::Formulation;
use edla_core::integrate::{Integrator, Method};
use edla_core::state::{SphericalState, StateVector};
use edla_core::world::World;

fn integrate(
    world: &World,
    cfg: &Configuration,
    f: Formulation,
    y0: StateVector,
    checkpoints: &[f64],
) -> Vec<StateVector> {
    let scale = match f {
        Formulation::Cartesian => StateVector::from([6.4e6, 6.4e6, 6.4e6, 1e3, 1e3, 1e3, 1e3, 1e6]),
        _ => StateVector::from([6.4e6, 1.0, 1.0, 1e3, 1.0, 1.0, 1e3, 1e6]),
    };
    let mut ig = Integrator::new(
        Method::DormandPrince {
            rtol: 1e-12,
            max_step_s: 5.0,
        },
        scale,
    );
    let rhs = |t: f64, y: &StateVector| world.derivative_in(f, cfg, t, y);
    let (mut t, mut y) = (0.0, y0);
    let mut out = Vec::new();
    for &tc in checkpoints {
        while t < tc {
            let s = ig.step(&rhs, t, &y, tc - t).unwrap();
            t = s.t1_s();
            y = s.y1;
        }
        out.push(y);
    }
    out
}

fn compare(world: &World, start: &SphericalState, checkpoints: &[f64]) -> (f64, f64) {
    compare_in(world, &Configuration::default(), start, checkpoints)
}

fn compare_in(
    world: &World,
    cfg: &Configuration,
    start: &SphericalState,
    checkpoints: &[f64],
) -> (f64, f64) {
    let w = world.omega_rad_s();
    let sph = integrate(
        world,
        cfg,
        Formulation::Spherical,
        start.to_vector(),
        checkpoints,
    );
    let car = integrate(
        world,
        cfg,
        Formulation::Cartesian,
        start.to_cartesian(0.0, w),
        checkpoints,
    );
    let mut worst = (0.0f64, 0.0f64);
    for ((ys, yc), &t) in sph.iter().zip(&car).zip(checkpoints) {
        let s = SphericalState::from_vector(ys);
        let c = SphericalState::from_cartesian(yc, t, w);
        let ps = s.to_cartesian(t, w);
        let pc = c.to_cartesian(t, w);
        let dpos =
            (ps.fixed_rows::<3>(0) - pc.fixed_rows::<3>(0)).norm() / ps.fixed_rows::<3>(0).norm();
        let dv = (s.speed_m_s - c.speed_m_s).abs() / s.speed_m_s;
        worst = (worst.0.max(dpos), worst.1.max(dv));
    }
    worst
}

fn lifting_entry() -> Scenario {
    Scenario::from_toml(
        r#"
planet = "earth"
model = "rotating"
gravity = "j2"
[start]
altitude_km = 120.0
speed_km_s = 7.8
flight_path_deg = -2.0
heading_deg = 35.0
latitude_deg = 28.0
longitude_deg = -80.0
[vehicle]
mass_kg = 5000.0
reference_area_m2 = 12.0
drag_coefficient = 1.3
lift_to_drag = 0.35
bank_schedule_time = [[0.0, 30.0], [150.0, -60.0], [300.0, 45.0]]
nose_radius_m = 2.0
"#,
        None,
    )
    .unwrap()
}

#[test]
fn banked_lifting_entry_on_rotating_j2_earth_agrees_with_cartesian() {
    let sc = lifting_entry();
    let checkpoints: Vec<f64> = (1..=30).map(|k| k as f64 * 10.0).collect();
    let (dpos, dv) = compare(&sc.world, &sc.start, &checkpoints);
    assert!(dpos < 1e-6, "position rel diff {dpos:e}");
    assert!(dv < 1e-6, "speed rel diff {dv:e}");
    // Both are integrated to 1e-12: in practice they agree far better than the bar.
    assert!(dpos < 1e-9 && dv < 1e-9, "dpos {dpos:e} dv {dv:e}");
}

#[test]
fn thrusting_flight_with_pitch_and_yaw_agrees_with_cartesian() {
    // The thrust terms in all three directions through the guidance seam: a stage burning at a
    // fixed pitch of 20° above the horizon (T along V and normal to it) with the yaw steering
    // that keeps the ground track a great circle (T sideways), ṁ = −T/(Isp g0), on the
    // rotating J2 Earth, climbing through 30 km.
    let sc = Scenario::from_toml(
        r#"
planet = "earth"
model = "rotating"
gravity = "j2"
[start]
altitude_km = 30.0
speed_km_s = 1.5
flight_path_deg = 28.6
heading_deg = 35.0
latitude_deg = 28.0
longitude_deg = -80.0
[vehicle]
diameter_m = 2.0
drag_coefficient = 0.4
payload_kg = 1000.0
[[stages]]
name = "test stage"
propellant_kg = 4000.0
dry_kg = 1000.0
isp_s = 300.0
thrust_kn = 60.0
[guidance]
kind = "gravity-turn"
pitch_over_altitude_km = 31.0
upper_stage_law = "fixed-attitude"
upper_from_stage = 1
upper_pitch_deg = 20.0
"#,
        None,
    )
    .unwrap();
    let mut cfg = Configuration::default();
    cfg.ascent.burning = true;
    cfg.ascent.pitched_over = true;
    let checkpoints: Vec<f64> = (1..=12).map(|k| k as f64 * 5.0).collect();
    let (dpos, dv) = compare_in(&sc.world, &cfg, &sc.start, &checkpoints);
    assert!(dpos < 1e-9 && dv < 1e-9, "dpos {dpos:e} dv {dv:e}");
    // The yaw steering acts: without it the flight leaves the great circle (a check that could
    // fail if the sideways thrust were lost in one of the two forms).
    let o = sc
        .world
        .observe_in(Formulation::Spherical, &cfg, 0.0, &sc.start.to_vector());
    assert!(
        o.conditions.thrust_side_m_s2.abs() > 1e-3,
        "{:?}",
        o.conditions
    );
    assert!(
        o.conditions.thrust_normal_m_s2.abs() > 1.0,
        "{:?}",
        o.conditions
    );
}

#[test]
fn non_rotating_model_agrees_with_cartesian() {
    let sc = lifting_entry().with_model(edla_core::world::PlanetModel::NonRotating);
    let checkpoints: Vec<f64> = (1..=20).map(|k| k as f64 * 10.0).collect();
    let (dpos, dv) = compare(&sc.world, &sc.start, &checkpoints);
    assert!(dpos < 1e-9 && dv < 1e-9, "dpos {dpos:e} dv {dv:e}");
}
