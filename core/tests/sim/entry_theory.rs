//! Chapter 2 of the notes: each closed form against the numerical solution under the closed
//! form's own assumptions, the phases at their thresholds, the radiative heat load, the
//! inertial start state and the polar-orbit singularity.

use edla_core::Scenario;
use edla_core::state::LocalVelocity;
use edla_core::theory::fit::ExponentialFit;
use edla_core::theory::glide::EquilibriumGlide;
use edla_core::theory::report::TheoryReport;
use edla_core::trajectory::EventKind;

fn flat_ballistic() -> Scenario {
    let text = include_str!("../../../scenarios/ballistic-flat.toml").to_string()
        + "\n[integrator]\nmethod = \"dopri5\"\nrtol = 1e-10\n";
    Scenario::from_toml(&text, None).unwrap()
}

/// The flat, gravity-free, ballistic run in an exponential atmosphere is Allen & Eggers' world:
/// every row of the theory report (peak g and q with their altitudes and speeds, the heat load
/// to the stop) agrees with the numbers to the issue's 0.1 % (what is left is integration and
/// peak-location error).
#[test]
fn allen_eggers_report_matches_its_own_world() {
    let sc = flat_ballistic();
    let t = sc.run();
    let rep = TheoryReport::of(&t);
    assert_eq!(rep.regime, "ballistic");
    assert!(rep.rows.len() >= 7);
    for r in &rep.rows {
        assert!(
            r.difference_percent.abs() < 0.1,
            "{}: closed form {} against {} ({:.4} %)",
            r.quantity,
            r.closed_form,
            r.numerical,
            r.difference_percent
        );
    }
    assert!(rep.row("heat_load_j_cm2").is_some());
}

/// On a real atmosphere (US76 with gravity and rotation) the same report shows what the
/// simplifications cost: FIRE II's peak g differs by more than 5 % (it would be a wrong test if
/// the closed form matched a world it does not assume).
#[test]
fn allen_eggers_differs_on_a_real_trajectory() {
    let sc = edla_core::preset("fire-ii").unwrap().scenario();
    let t = sc.run();
    let rep = TheoryReport::of(&t);
    let g = rep.row("peak_deceleration_g").unwrap();
    assert!(g.difference_percent.abs() > 5.0, "{g:?}");
    assert!(rep.fit.unwrap().method.contains("least squares"));
    // FIRE II's radiative peak lies at a density above Tauber–Sutton's fitted 6.31e-4 kg/m³.
    // (The core says it by message key: `core.theory.density_outside` in the string tables.)
    assert!(
        rep.notes
            .iter()
            .any(|n| n.outside.iter().any(|o| o.key == "density_outside")),
        "{:?}",
        rep.notes
    );
}

fn glide_world(v0: f64, gamma_deg: f64) -> Scenario {
    let text = format!(
        r#"
name = "glide"
planet = "earth"
model = "non-rotating"
gravity = "inverse-square"
[atmosphere]
kind = "exponential"
surface_density_kg_m3 = 1.225
scale_height_km = 7.2
[start]
altitude_km = 75.0
speed_km_s = {}
flight_path_deg = {gamma_deg}
heading_deg = 90.0
[vehicle]
mass_kg = 90000.0
reference_area_m2 = 250.0
drag_coefficient = 0.84
lift_to_drag = 1.0
nose_radius_m = 1.0
[stop]
speed_km_s = 3.5
[integrator]
rtol = 1e-10
"#,
        v0 / 1000.0
    );
    Scenario::from_toml(&text, None).unwrap()
}

fn glide_theory(sc: &Scenario) -> EquilibriumGlide {
    EquilibriumGlide {
        vertical_lift_to_drag: 1.0,
        lift_to_drag: 1.0,
        ballistic_coefficient_kg_m2: 90000.0 / (0.84 * 250.0),
        fit: ExponentialFit {
            surface_density_kg_m3: 1.225,
            scale_height_m: 7200.0,
            method: String::new(),
        },
        planet_radius_m: sc.world.planet.radius_m,
        mu_m3_s2: sc.world.planet.mu_m3_s2,
        reference_altitude_m: 60e3,
    }
}

/// The glide's speed at 75 km and its descent angle there: with Z = ρ r E / (2β), u² = 1/(1+Z)
/// and dV/dt = −g(1 − u²)/E, the glide's sin γ = (dh/dV)(dV/dt)/V = −2H / (E r u²).
fn on_the_glide() -> (EquilibriumGlide, f64, f64) {
    let probe = glide_world(7000.0, -0.1);
    let g = glide_theory(&probe);
    let v0 = g.speed_m_s(75e3);
    let r = probe.world.planet.radius_m + 75e3;
    let gr = probe.world.planet.mu_m3_s2 / r;
    let u2 = v0 * v0 / gr;
    let gamma = (-2.0 * 7200.0 / (1.0 * r * u2)).asin().to_degrees();
    (g, v0, gamma)
}

/// A lifting entry started on the equilibrium glide (its speed at 75 km, a shallow −0.1°)
/// follows V(h) within the issue's 1 % once the start transient has died out: checked at every
/// sample after the first 300 s down to 3.5 km/s (u² = V²/(g r) ≈ 0.2). Below that the glide
/// steepens and the neglected V γ̇ and sin γ terms grow: the run drifts from V(h) by 1.2 % at 2.9
/// km/s and 2 % at 2.2 km/s (measured), as the closed form's assumptions predict.
#[test]
fn equilibrium_glide_speed_within_one_percent() {
    let (g, v0, gamma0) = on_the_glide();
    let sc = glide_world(v0, gamma0);
    let t = sc.run();
    let mut checked = 0;
    let mut worst: f64 = 0.0;
    for s in t.samples.iter().filter(|s| s.t_s > 300.0) {
        let e = (g.speed_m_s(s.alt_m) / s.speed_m_s - 1.0).abs();
        worst = worst.max(e);
        checked += 1;
    }
    assert!(checked > 20, "{checked} samples");
    assert!(worst < 0.01, "worst relative difference {worst}");
}

/// The glide's range and time from the start speed to 3.5 km/s against the run: within 3 %.
/// The closed forms hold r and g at a reference altitude (60 km) while the run descends from 75
/// to ~35 km, and start from equilibrium, which the run only reaches after its transient.
#[test]
fn equilibrium_glide_range_and_time() {
    let (g, v0, gamma0) = on_the_glide();
    let sc = glide_world(v0, gamma0);
    let t = sc.run();
    let f = t.summary.final_sample;
    let r = g.range_m(v0, f.speed_m_s).unwrap();
    let time = g.time_s(v0, f.speed_m_s).unwrap();
    assert!(
        (r / f.downrange_m - 1.0).abs() < 0.03,
        "{r} {}",
        f.downrange_m
    );
    assert!((time / f.t_s - 1.0).abs() < 0.03, "{time} {}", f.t_s);
}

/// Phase events fire at their thresholds (to the root finder's precision): 0.05 g at the onset,
/// Mach 5 at the end of the hypersonic phase; the convective and the total heat flux peaks are
/// marked apart.
#[test]
fn phase_events_at_their_thresholds() {
    let sc = edla_core::preset("stardust").unwrap().scenario();
    let t = sc.run();
    let on = t.event(EventKind::DecelerationOnset).unwrap();
    let x = t.sample_at(on.t_s).unwrap();
    assert!(
        (x.deceleration_g - 0.05).abs() < 1e-6,
        "{}",
        x.deceleration_g
    );
    let m5 = t.event(EventKind::HypersonicEnd).unwrap();
    assert!((t.sample_at(m5.t_s).unwrap().mach - 5.0).abs() < 1e-6);
    let names: Vec<_> = t.phases().iter().map(|p| p.name).collect();
    assert_eq!(
        names,
        [
            "entry-interface",
            "deceleration-onset",
            // At 12.6 km/s radiation adds to the convection: the total peaks 0.8 s earlier.
            "peak-total-heat-flux",
            "peak-heat-flux",
            "peak-deceleration",
            "hypersonic-end",
            "subsonic",
            "end"
        ]
    );
}

/// The radiative heat load (3-point Gauss on each step's continuous output) against a
/// trapezoid rule on 20 000 evenly resampled points: within 0.1 % (the trapezoid's own error on
/// the ~40 s pulse at 6 ms spacing is below 1e-4).
#[test]
fn radiative_heat_load_is_the_integral_of_its_flux() {
    let sc = edla_core::preset("stardust").unwrap().scenario();
    let t = sc.run();
    let s = t.resample(20_000);
    let trap: f64 = s
        .windows(2)
        .map(|w| {
            0.5 * (w[0].radiative_heat_flux_w_m2 + w[1].radiative_heat_flux_w_m2)
                * (w[1].t_s - w[0].t_s)
        })
        .sum();
    let q = t.summary.final_sample.radiative_heat_load_j_m2;
    assert!(q > 0.0);
    assert!((q / trap - 1.0).abs() < 1e-3, "{q} {trap}");
    assert!((t.summary.total_heat_load_j_m2 - (t.summary.heat_load_j_m2 + q)).abs() < 1e-9 * q);
    // The sample at a time inside the run carries the partial load.
    let mid = t.sample_at(t.summary.peak_radiative_heat_flux.t_s).unwrap();
    assert!(mid.radiative_heat_load_j_m2 > 0.0 && mid.radiative_heat_load_j_m2 < q);
}

/// `frame = "inertial"`: at the equator heading East the planet's surface speed ω r cos φ is
/// taken off the East component (hand computation in the test), and the JSON echoes both.
#[test]
fn inertial_start_is_converted() {
    let text = r#"
name = "inertial"
[start]
frame = "inertial"
altitude_km = 121.9
speed_km_s = 11.0
flight_path_deg = -6.0
heading_deg = 90.0
[vehicle]
mass_kg = 5000.0
reference_area_m2 = 12.0
drag_coefficient = 1.3
[stop]
altitude_km = 60.0
"#;
    let sc = Scenario::from_toml(text, None).unwrap();
    let r = sc.start.r_m;
    let w = sc.world.planet.rotation_rad_s;
    let (u, e) = (
        11_000.0 * (-6.0f64).to_radians().sin(),
        11_000.0 * 6.0f64.to_radians().cos() - w * r,
    );
    assert!((sc.start.speed_m_s - u.hypot(e)).abs() < 1e-6);
    assert!((sc.start.flight_path_rad - (u / u.hypot(e)).asin()).abs() < 1e-12);
    let t = sc.run();
    let j = t.summary_json();
    assert!((j["start_inertial"]["speed_m_s"].as_f64().unwrap() - 11_000.0).abs() < 1e-6);
    assert!((j["start_inertial"]["flight_path_deg"].as_f64().unwrap() + 6.0).abs() < 1e-9);
    let back = LocalVelocity {
        speed_m_s: sc.start.speed_m_s,
        flight_path_rad: sc.start.flight_path_rad,
        heading_rad: sc.start.heading_rad,
    }
    .relative_to_inertial(r, 0.0, w);
    assert!((back.speed_m_s - 11_000.0).abs() < 1e-6);
}

/// An RK4 polar orbit with 10 s steps crosses both poles: the run must switch to the Cartesian
/// form at the edge of the singular region (inside a step, not only at step starts), keep the
/// latitude within ±90° and close the orbit. After one period a circular orbit is back over its
/// start: the final latitude within 0.05° and the downrange within 10 km of zero (RK4 at 10 s
/// on a 5550 s orbit has a phase error of metres; the bound is loose against the failure, which
/// ends thousands of km off with a latitude of 359.9°).
#[test]
fn polar_orbit_rk4_crosses_the_poles() {
    let mu: f64 = 3.986_004_418e14;
    let r = 6_378_137.0 + 300e3;
    let v = (mu / r).sqrt();
    let period = std::f64::consts::TAU * (r.powi(3) / mu).sqrt();
    let text = format!(
        r#"
name = "polar"
model = "non-rotating"
[atmosphere]
kind = "none"
[start]
altitude_km = 300.0
speed_km_s = {}
flight_path_deg = 0.0
heading_deg = 0.0
[vehicle]
mass_kg = 1000.0
reference_area_m2 = 1.0
drag_coefficient = 1.0
[stop]
time_s = {period}
[integrator]
method = "rk4"
step_s = 10.0
"#,
        v / 1000.0
    );
    let sc = Scenario::from_toml(&text, None).unwrap();
    let t = sc.run();
    assert!(t.event(EventKind::SwitchedToCartesian).is_some());
    for s in &t.samples {
        assert!(s.lat_rad.abs() <= std::f64::consts::FRAC_PI_2 + 1e-12);
    }
    let f = t.summary.final_sample;
    assert!(
        f.lat_rad.to_degrees().abs() < 0.05,
        "lat {}",
        f.lat_rad.to_degrees()
    );
    assert!(f.downrange_m < 10e3, "downrange {}", f.downrange_m);
    assert!((f.alt_m - 300e3).abs() < 100.0, "altitude {}", f.alt_m);
}

/// The term magnitudes against an independent vector computation in the planet-fixed frame:
/// |2 ω × v| and |ω × (ω × r)| from position and velocity vectors built from the sample's
/// latitude, longitude, speed, flight-path angle and heading (1e-9 relative).
#[test]
fn term_magnitudes_match_vector_products() {
    use nalgebra::Vector3;
    let t = edla_core::preset("apollo").unwrap().scenario().run();
    let w = edla_core::planet::EARTH.rotation_rad_s;
    let omega = Vector3::new(0.0, 0.0, w);
    for time in [30.0, 80.0, 200.0, 400.0] {
        let s = t.sample_at(time).unwrap();
        let r = edla_core::planet::EARTH.radius_m + s.alt_m;
        let (lat, lon) = (s.lat_rad, s.lon_rad);
        let up = Vector3::new(lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin());
        let east = Vector3::new(-lon.sin(), lon.cos(), 0.0);
        let north = up.cross(&east);
        let (g, psi) = (s.flight_path_rad, s.heading_rad);
        let v = (up * g.sin() + (east * psi.sin() + north * psi.cos()) * g.cos()) * s.speed_m_s;
        let pos = up * r;
        let coriolis = (omega.cross(&v) * 2.0).norm();
        let transport = omega.cross(&omega.cross(&pos)).norm();
        assert!(
            (s.terms.coriolis_m_s2 / coriolis - 1.0).abs() < 1e-9,
            "{time}"
        );
        assert!(
            (s.terms.transport_m_s2 / transport - 1.0).abs() < 1e-9,
            "{time}"
        );
        assert!((s.terms.centrifugal_m_s2 - s.speed_m_s.powi(2) / r).abs() < 1e-12);
        // Drag and lift are the sensed load's components: L = (L/D) D, |L + D| = sensed.
        assert!((s.terms.lift_m_s2 - 0.325 * s.terms.drag_m_s2).abs() < 1e-9 * s.terms.drag_m_s2);
        let sensed = s.terms.drag_m_s2.hypot(s.terms.lift_m_s2) / 9.80665;
        assert!((sensed / s.deceleration_g - 1.0).abs() < 1e-12);
    }
}

/// The nondimensional density of the notes is Allen–Eggers' variable: on the closed form's own
/// world every sample has V/V_E = exp(−density_ballistic / 2) (1e-6, the integration's accuracy
/// at rtol 1e-10), and the time and range variables are t √(g/R), s/R.
#[test]
fn nondimensional_density_is_allen_eggers_variable() {
    let sc = flat_ballistic();
    let t = sc.run();
    let rep = TheoryReport::of(&t);
    let Some(edla_core::theory::report::ClosedForm::Ballistic(e)) = rep.closed_form else {
        panic!("ballistic closed form expected");
    };
    let mut checked = 0;
    for s in t.resample(200) {
        let nd = t.nondimensional(&s);
        let expect = (-nd.density_ballistic / 2.0).exp();
        assert!((s.speed_m_s / e.entry_speed_m_s / expect - 1.0).abs() < 1e-6);
        let p = &sc.world.planet;
        assert!(
            (nd.time_nd - s.t_s * (p.surface_gravity_m_s2() / p.radius_m).sqrt()).abs() < 1e-12
        );
        assert!((nd.range_nd - s.downrange_m / p.radius_m).abs() < 1e-15);
        checked += 1;
    }
    assert_eq!(checked, 200);
}

/// On the equilibrium glide u = V²/(g r) = 1 / (1 + density_glide): the run started on the
/// glide satisfies it within the 2 % that V(h)'s 1 % gives u² (after the transient, above
/// 3.5 km/s as in the speed test).
#[test]
fn nondimensional_glide_variables_satisfy_the_glide() {
    let (_, v0, gamma0) = on_the_glide();
    let t = glide_world(v0, gamma0).run();
    for s in t.samples.iter().filter(|s| s.t_s > 300.0) {
        let nd = t.nondimensional(s);
        assert!(
            (nd.u_energy * (1.0 + nd.density_glide) - 1.0).abs() < 0.02,
            "{}",
            s.t_s
        );
        assert!((nd.speed_circular_ratio.powi(2) - nd.u_energy).abs() < 1e-12);
    }
}

/// The glide's peak Sutton–Graves heat flux (at u² = 2/3) and the sensed deceleration at the
/// end against the run on the glide: within 3 %, the size of V(h)'s 1 % raised to q's V³·√ρ
/// dependence.
#[test]
fn equilibrium_glide_heating_and_load() {
    let (g, v0, gamma0) = on_the_glide();
    let t = glide_world(v0, gamma0).run();
    let k = 1.7415e-4;
    let (q, vq) = g.peak_heat_flux(k, 1.0, v0);
    let p = &t.summary.peak_heat_flux;
    assert!((q / p.value - 1.0).abs() < 0.03, "{q} {}", p.value);
    assert!(
        (vq / p.speed_m_s - 1.0).abs() < 0.03,
        "{vq} {}",
        p.speed_m_s
    );
    let f = t.summary.final_sample;
    let a = g.sensed_deceleration_m_s2(f.alt_m) / 9.80665;
    assert!(
        (a / f.deceleration_g - 1.0).abs() < 0.03,
        "{a} {}",
        f.deceleration_g
    );
}

/// A skip-out's apogee from the osculating orbit at the stop against a second formulation: the
/// same state flown on in vacuum (no atmosphere) to its apoapsis event (1e-6 relative; both are
/// two-body, the flight at rtol 1e-12). This lunar-return skip climbs to ~665 000 km, half an orbit
/// of ~10 days.
#[test]
fn skip_apogee_from_the_osculating_orbit() {
    let sc = edla_core::preset("apollo-skip").unwrap().scenario();
    let t = sc.run();
    assert_eq!(t.stop_reason, edla_core::StopReason::SkipOut);
    let skip = t.first_skip().unwrap();
    assert!(skip.left_atmosphere && skip.apogee_time_s.is_none());
    let apogee = skip.apogee_altitude_m.unwrap();
    let f = t.summary.final_sample;
    let text = format!(
        r#"
name = "coast"
model = "{}"
gravity = "inverse-square"
[atmosphere]
kind = "none"
[start]
altitude_km = {}
speed_km_s = {}
flight_path_deg = {}
heading_deg = {}
latitude_deg = {}
longitude_deg = {}
[vehicle]
mass_kg = 1000.0
reference_area_m2 = 1.0
drag_coefficient = 1.0
[stop]
time_s = 5.0e6
[integrator]
rtol = 1e-12
"#,
        sc.world.model.id(),
        f.alt_m / 1e3,
        f.speed_m_s / 1e3,
        f.flight_path_rad.to_degrees(),
        f.heading_rad.to_degrees(),
        f.lat_rad.to_degrees(),
        f.lon_rad.to_degrees()
    );
    let coast = Scenario::from_toml(&text, None).unwrap().run();
    let apo = coast.event(EventKind::Apoapsis).unwrap();
    assert!(
        (apo.alt_m / apogee - 1.0).abs() < 1e-6,
        "{} {apogee}",
        apo.alt_m
    );
}

/// The Detra–Kemp–Riddell peak is located on the continuous output like the others: it is the
/// maximum of a 20 000-point resample to 1e-6.
#[test]
fn second_correlation_peak_is_located() {
    let t = edla_core::preset("fire-ii").unwrap().scenario().run();
    let p = t.summary.peak_heat_flux_dkr.value;
    let dense = t
        .resample(20_000)
        .iter()
        .map(|s| s.heat_flux_dkr_w_m2)
        .fold(0.0, f64::max);
    assert!(
        p >= dense * (1.0 - 1e-9) && (p / dense - 1.0).abs() < 1e-6,
        "{p} {dense}"
    );
}
