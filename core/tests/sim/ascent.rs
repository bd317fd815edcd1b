//! Launch and ascent (chapter 3): lift-off from rest in every model, the staging sequence, the
//! gravity turn against a second formulation, the multi-stage vertical flight against its closed
//! form, the Δv budget's closure, orbit insertion of the presets, and the scenario errors.

use edla_core::propagate::StopAt;
use edla_core::theory::rocket::{exhaust_speed_m_s, vertical_burnout};
use edla_core::trajectory::EventKind;
use edla_core::world::PlanetModel;
use edla_core::{Scenario, StopReason, preset};

/// Curtis's gravity turn (Orbital Mechanics for Engineering Students, Example 11.3 inputs:
/// 68 000 kg, n = 15, T/W 1.4 with g0 = 9.81, Isp 390 s, 5 m, C_D 0.5, ρ0 1.225 kg/m³, H 7.5
/// km, vertical to 130 m then 89.85°) over our Earth's R and μ.
const CURTIS: &str = r#"
model = "non-rotating"
gravity = "inverse-square"
[atmosphere]
kind = "exponential"
surface_density_kg_m3 = 1.225
scale_height_km = 7.5
[start]
altitude_km = 0.0
speed_km_s = 0.0
flight_path_deg = 90.0
heading_deg = 90.0
[vehicle]
diameter_m = 5.0
drag_coefficient = 0.5
[[stages]]
propellant_kg = 63466.666666666664
dry_kg = 4533.333333333333
isp_s = 390.0
thrust_kn = 933.912
[guidance]
kind = "gravity-turn"
pitch_over_altitude_km = 0.13
pitch_over_flight_path_deg = 89.85
[integrator]
rtol = 1e-11
step_s = 2.0
"#;

/// The same flight by Curtis's own planar equations (his Eqs. 11.6–11.8), integrated here by
/// fixed-step RK4, landing the pitch-over on 130 m by bisection of the step: a second
/// formulation. Returns (burnout speed, γ, altitude, downrange).
fn curtis_reference(r_planet: f64, mu: f64) -> (f64, f64, f64, f64) {
    let (t_n, c) = (933_912.0, 390.0 * 9.80665);
    let (m0, mp) = (68_000.0, 63_466.666666666664);
    let flow = t_n / c;
    let t_burn = mp / flow;
    let area = std::f64::consts::PI * 2.5 * 2.5;
    let f = |t: f64, y: [f64; 4], turning: bool| {
        let [v, g, _x, h] = y;
        let m = m0 - flow * t;
        let r = r_planet + h;
        let grav = mu / (r * r);
        let drag = 0.5 * 1.225 * (-h / 7500.0_f64).exp() * v * v * area * 0.5;
        let g_dot = if turning {
            -(grav - v * v / r) * g.cos() / v
        } else {
            0.0
        };
        [
            t_n / m - drag / m - grav * g.sin(),
            g_dot,
            r_planet / r * v * g.cos(),
            v * g.sin(),
        ]
    };
    let rk4 = |t: f64, y: [f64; 4], dt: f64, turning: bool| {
        let add = |a: [f64; 4], b: [f64; 4], s: f64| [0, 1, 2, 3].map(|i| a[i] + s * b[i]);
        let k1 = f(t, y, turning);
        let k2 = f(t + dt / 2.0, add(y, k1, dt / 2.0), turning);
        let k3 = f(t + dt / 2.0, add(y, k2, dt / 2.0), turning);
        let k4 = f(t + dt, add(y, k3, dt), turning);
        [0, 1, 2, 3].map(|i| y[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    };
    let dt = 0.002;
    let (mut t, mut y) = (0.0, [0.0, std::f64::consts::FRAC_PI_2, 0.0, 0.0]);
    // Vertical rise to 130 m, the last step bisected onto it.
    loop {
        let next = rk4(t, y, dt, false);
        if next[3] < 130.0 {
            (t, y) = (t + dt, next);
            continue;
        }
        let (mut lo, mut hi) = (0.0, dt);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if rk4(t, y, mid, false)[3] < 130.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        y = rk4(t, y, hi, false);
        t += hi;
        break;
    }
    y[1] = 89.85_f64.to_radians();
    while t < t_burn {
        let h = dt.min(t_burn - t);
        y = rk4(t, y, h, true);
        t += h;
    }
    (y[0], y[1], y[3], y[2])
}

#[test]
fn gravity_turn_matches_curtis_equations_integrated_independently() {
    let sc = Scenario::from_toml(CURTIS, None).unwrap();
    let t = sc.run();
    let b = &t.burnouts()[0];
    let (v, g, h, x) = curtis_reference(sc.world.planet.radius_m, sc.world.planet.mu_m3_s2);
    // Both integrate to ~1e-10; the turn amplifies differences in the kick, which both land on
    // 130 m: 1e-6 relative is the bar.
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    assert!(
        rel(b.sample.speed_m_s, v) < 1e-6,
        "speed {} vs {v}",
        b.sample.speed_m_s
    );
    assert!(
        rel(b.sample.alt_m, h) < 1e-6,
        "altitude {} vs {h}",
        b.sample.alt_m
    );
    assert!(
        rel(b.sample.flight_path_rad, g) < 1e-5,
        "γ {} vs {g}",
        b.sample.flight_path_rad
    );
    assert!(
        rel(b.sample.downrange_m, x) < 1e-6,
        "downrange {} vs {x}",
        b.sample.downrange_m
    );
    // The held rise ends at the pitch-over at 130 m.
    let po = t
        .events
        .iter()
        .find(|e| e.kind == EventKind::PitchOver)
        .unwrap();
    assert!((po.alt_m - 130.0).abs() < 1e-6, "{}", po.alt_m);
}

/// Two stages straight up in vacuum under constant gravity (flat model), with a coast between
/// them, to the apogee: stage by stage the closed form v0 + c ln n − g t_b and its height.
#[test]
fn two_stages_straight_up_match_the_closed_form_stage_by_stage() {
    let text = r#"
model = "flat"
gravity = "constant"
[atmosphere]
kind = "none"
[start]
altitude_km = 0.0
speed_km_s = 0.0
flight_path_deg = 90.0
[vehicle]
diameter_m = 1.0
drag_coefficient = 0.5
payload_kg = 100.0
[[stages]]
propellant_kg = 2000.0
dry_kg = 300.0
isp_s = 250.0
thrust_kn = 80.0
[[stages]]
propellant_kg = 500.0
dry_kg = 80.0
isp_s = 300.0
thrust_kn = 20.0
coast_before_s = 5.0
[stop]
at = "apogee"
[integrator]
rtol = 1e-12
step_s = 2.0
"#;
    let sc = Scenario::from_toml(text, None).unwrap();
    assert_eq!(sc.stop.at, Some(StopAt::Apogee));
    let t = sc.run();
    assert_eq!(t.stop_reason, StopReason::Apogee);
    let g = sc.world.planet.surface_gravity_m_s2();
    let m0 = 100.0 + 2300.0 + 580.0;
    // Stage 1.
    let c1 = exhaust_speed_m_s(250.0);
    let tb1 = 2000.0 / (80_000.0 / c1);
    let (v1, h1, _) = vertical_burnout(c1, m0 / (m0 - 2000.0), tb1, g, 0.0);
    // Coast 5 s.
    let (v1c, h1c) = (v1 - g * 5.0, h1 + v1 * 5.0 - 0.5 * g * 25.0);
    // Stage 2.
    let m2 = 680.0;
    let c2 = exhaust_speed_m_s(300.0);
    let tb2 = 500.0 / (20_000.0 / c2);
    let (v2, dh2, apogee_gain) = vertical_burnout(c2, m2 / (m2 - 500.0), tb2, g, v1c);
    let h2 = h1c + dh2;
    let b = t.burnouts();
    assert_eq!(b.len(), 2);
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    // rtol 1e-12 over smooth burns: 1e-6 is the issue's bar with margin.
    assert!(
        rel(b[0].sample.speed_m_s, v1) < 1e-6,
        "{} vs {v1}",
        b[0].sample.speed_m_s
    );
    assert!(
        rel(b[0].sample.alt_m, h1) < 1e-6,
        "{} vs {h1}",
        b[0].sample.alt_m
    );
    assert!(
        rel(b[1].sample.speed_m_s, v2) < 1e-6,
        "{} vs {v2}",
        b[1].sample.speed_m_s
    );
    assert!(
        rel(b[1].sample.alt_m, h2) < 1e-6,
        "{} vs {h2}",
        b[1].sample.alt_m
    );
    assert!((b[0].sample.t_s - tb1).abs() < 1e-6);
    assert!((b[1].sample.t_s - (tb1 + 5.0 + tb2)).abs() < 1e-6);
    // The dry mass of stage 1 is dropped at its burnout: the burnout mass of stage 2 is
    // payload + its dry mass.
    assert!(
        (b[1].sample.mass_kg - 180.0).abs() < 1e-6,
        "{}",
        b[1].sample.mass_kg
    );
    let apogee = h1c + apogee_gain;
    assert!(
        rel(t.max_altitude_m(), apogee) < 1e-6,
        "{} vs {apogee}",
        t.max_altitude_m()
    );
    // Staging is an event.
    assert!(t.events.iter().any(|e| e.kind == EventKind::Staging));
}

/// A vertical sounding flight from rest in each planet model: held on the vertical to the top,
/// then falling back (Cartesian over the sphere, held over the flat planet) to the ground,
/// nothing non-finite on the way; the rotating and non-rotating apogees agree to the spin's
/// small effect.
#[test]
fn lift_off_from_rest_works_in_every_model() {
    let base = preset("sounding").unwrap().scenario();
    let mut text = preset("sounding").unwrap().toml.to_string();
    text = text.replace("flight_path_deg = 84.0", "flight_path_deg = 90.0");
    text = text.replace(
        "[guidance]\n# The rail (about 10 m) holds the path; then the thrust stays along the velocity.\nkind = \"gravity-turn\"\npitch_over_altitude_km = 0.01\n",
        "",
    );
    text = text.replace("at = \"apogee\"", "time_s = 2000.0");
    let vertical = Scenario::from_toml(&text, None).unwrap();
    let mut tops = Vec::new();
    for model in PlanetModel::ALL {
        let t = vertical.with_model(model).run();
        assert_eq!(t.stop_reason, StopReason::GroundImpact, "{model:?}");
        assert!(
            t.samples.iter().all(|s| s.alt_m.is_finite()
                && s.speed_m_s.is_finite()
                && s.flight_path_rad.is_finite()),
            "{model:?}"
        );
        let top = t
            .events
            .iter()
            .find(|e| e.kind == EventKind::Apoapsis)
            .unwrap();
        tops.push(top.alt_m);
    }
    // Rotating vs non-rotating: the centrifugal lift ω²r cos²φ ≈ 0.034 m/s² against ~9.5 m/s²:
    // well under 1 %.
    assert!((tops[0] - tops[1]).abs() / tops[1] < 0.01, "{tops:?}");
    // Straight up, the flat and the non-rotating sphere are the same equations (the V²/r term
    // multiplies cos γ = 0; gravity falls with r in both): equal to rounding.
    assert!((tops[2] - tops[1]).abs() < 1e-9 * tops[1], "{tops:?}");
    // The inclined preset leaves its rail and reaches its apogee.
    let t = base.run();
    assert_eq!(t.stop_reason, StopReason::Apogee);
}

/// The Δv budget closes: ideal − losses (+ kick + held path) = achieved, to the quadrature's
/// accuracy (the issue's bar is 0.1 %; ~1e-5 is what the 3-point Gauss sums give).
#[test]
fn delta_v_budget_closes_for_every_ascent_preset() {
    for id in ["saturn-v", "falcon9", "vega", "sounding"] {
        let t = preset(id).unwrap().scenario().run();
        let b = t.delta_v_budget().unwrap();
        let err = b.closure_error_m_s();
        assert!(
            err.abs() < 1e-3 * b.achieved_m_s.abs(),
            "{id}: closure {err} m/s of {} m/s ({b:?})",
            b.achieved_m_s
        );
        assert!(
            b.gravity_loss_m_s > 0.0 && b.drag_loss_m_s > 0.0,
            "{id}: {b:?}"
        );
    }
}

/// The ideal Δv is Σ c ln(m0/mf) of each burn, by hand for the sounding rocket (no mass is
/// dropped during a burn).
#[test]
fn ideal_delta_v_is_the_sum_of_the_rocket_equations() {
    let sc = preset("sounding").unwrap().scenario();
    let t = sc.run();
    let c = exhaust_speed_m_s(266.5);
    let m0: f64 = 392.0 + 900.0 + 1200.0;
    let want = c * (m0 / (m0 - 616.0)).ln() + c * (1592.0_f64 / (1592.0 - 859.0)).ln();
    let got = t.delta_v_budget().unwrap().ideal_m_s;
    assert!((got - want).abs() < 1e-9 * want, "{got} vs {want}");
}

/// The orbital presets reach a stable orbit (perigee above 150 km, the issue's bar) at the end
/// of their insertion burn.
#[test]
fn orbital_presets_reach_a_stable_orbit() {
    for id in ["saturn-v", "falcon9", "vega"] {
        let t = preset(id).unwrap().scenario().run();
        assert_eq!(t.stop_reason, StopReason::OrbitInsertion, "{id}");
        let o = t.final_orbit().unwrap();
        assert!(
            o.perigee_alt_m > 150e3,
            "{id}: perigee {} km",
            o.perigee_alt_m / 1e3
        );
        assert!(o.eccentricity < 0.01, "{id}: e {}", o.eccentricity);
        // Every stage burnt out in order before the insertion.
        let n = t.world.ascent.as_ref().unwrap().stages.len();
        assert_eq!(t.burnouts().len(), n, "{id}");
    }
}

/// The osculating orbit of a circular state: e = 0, the period 2π√(r³/μ), the inclination of
/// an eastward start at latitude φ equal to φ.
#[test]
fn osculating_orbit_of_a_circular_state() {
    let sc = preset("saturn-v").unwrap().scenario();
    let w = &sc.world;
    let mut s = sc.start;
    s.r_m = w.planet.radius_m + 300e3;
    s.lat_rad = 20.0_f64.to_radians();
    s.heading_rad = std::f64::consts::FRAC_PI_2;
    s.flight_path_rad = 0.0;
    let v_circ = (w.planet.mu_m3_s2 / s.r_m).sqrt();
    // Planet-relative speed that is circular inertially (eastward: subtract the surface speed).
    s.speed_m_s = v_circ - w.omega_rad_s() * s.r_m * s.lat_rad.cos();
    let o = w.osculating_orbit(&s).unwrap();
    assert!(o.eccentricity < 1e-12, "{}", o.eccentricity);
    assert!((o.perigee_alt_m - 300e3).abs() < 1e-3);
    let period = std::f64::consts::TAU * (s.r_m.powi(3) / w.planet.mu_m3_s2).sqrt();
    assert!((o.period_s - period).abs() < 1e-6 * period);
    assert!((o.inclination_rad - s.lat_rad).abs() < 1e-12);
    assert!(o.is_orbit(w));
}

/// Bad launch-vehicle inputs are one-line errors naming the key.
#[test]
fn bad_ascent_inputs_name_their_key() {
    let base = preset("falcon9").unwrap().toml;
    let cases: [(&str, &str, &str); 10] = [
        ("dry_kg = 25600.0", "dry_kg = 0.0", "stages[0].dry_kg"),
        ("isp_s = 348.0", "isp_s = 0.0", "stages[1].isp_s"),
        (
            "kind = \"gravity-turn\"",
            "kind = \"pitch-table\"\npitch_table = [[0.0, 90.0], [20.0, 80.0], [10.0, 70.0]]",
            "guidance.pitch_table[2]",
        ),
        (
            "thrust_vacuum_kn = 934.0",
            "thrust_vacuum_kn = 934.0\nmass_flow_kg_s = 200.0",
            "stages[1].mass_flow_kg_s",
        ),
        (
            "payload_kg = 3600.0",
            "payload_kg = 3600.0\nmass_kg = 500000.0",
            "vehicle.mass_kg",
        ),
        (
            "kind = \"gravity-turn\"",
            "kind = \"loop\"",
            "guidance.kind",
        ),
        (
            "burn_time_s = 130.0",
            "burn_time_s = 400.0",
            "stages[0].burn_time_s",
        ),
        (
            "thrust_kn = 7607.0",
            "thrust_kn = 2000.0",
            "stages[0].thrust_kn",
        ),
        ("at = \"orbit\"", "at = \"moon\"", "stop.at"),
        (
            "target_altitude_km = 200.0",
            "target_altitude_km = 200.0\nupper_pitch_deg = 10.0",
            "guidance.upper_pitch_deg",
        ),
    ];
    for (from, to, key) in cases {
        assert!(base.contains(from), "{from}");
        let text = base.replacen(from, to, 1);
        let e = Scenario::from_toml(&text, None).expect_err(key);
        assert_eq!(e.key, key, "{to}: {e}");
        assert!(!e.to_string().contains('\n'), "{e}");
    }
    // A stage key without stages, and both thrust forms.
    let e = Scenario::from_toml(
        &preset("fire-ii")
            .unwrap()
            .toml
            .replace("[vehicle]", "[vehicle]\npayload_kg = 5.0"),
        None,
    )
    .unwrap_err();
    assert_eq!(e.key, "vehicle.payload_kg");
    let both = base.replacen(
        "thrust_vacuum_kn = 934.0",
        "thrust_vacuum_kn = 934.0\nthrust_kn = 900.0",
        1,
    );
    assert_eq!(
        Scenario::from_toml(&both, None).unwrap_err().key,
        "stages[1].mass_flow_kg_s"
    );
}

/// The orbit drawn on the globe: every point of the frozen ellipse lies between the perigee
/// and apogee altitudes, and the ring closes.
#[test]
fn orbit_points_lie_between_perigee_and_apogee() {
    let t = preset("saturn-v").unwrap().scenario().run();
    let f = t.samples.last().unwrap();
    let s = t.state_of(f);
    let o = t.final_orbit().unwrap();
    let pts = t.world.orbit_points(&s, 91);
    assert_eq!(pts.len(), 91);
    for &(lat, _, alt) in &pts {
        assert!(
            alt >= o.perigee_alt_m - 1e-3 && alt <= o.apogee_alt_m + 1e-3,
            "{alt}"
        );
        // The inclination bounds the latitude.
        assert!(lat.abs() <= o.inclination_rad + 1e-9);
    }
    let (a, b) = (pts[0], pts[90]);
    assert!((a.0 - b.0).abs() < 1e-9 && (a.2 - b.2).abs() < 1e-3);
}
