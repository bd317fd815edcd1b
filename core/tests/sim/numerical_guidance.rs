//! The numerical guidance laws: the predictor against the full propagation, the
//! predictor-corrector entry to Gale crater (with and without the density estimate), guided
//! aerocapture at Mars and Titan with its outcome, its stated failures, and the inputs refused.

use edla_core::guidance::entry::{EntryLaw, Until, central_angle_rad};
use edla_core::math::DetMath;
use edla_core::scenario::{Scenario, preset};
use edla_core::units::deg_to_rad;
use edla_core::vehicle::Bank;

fn toml_of(id: &str) -> String {
    preset(id).unwrap().toml.to_string()
}

/// msl-guided flown by the predictor-corrector instead of MSL's law.
fn pc_toml() -> String {
    toml_of("msl-guided").replace("kind = \"msl\"", "kind = \"predictor-corrector\"")
}

fn error_of(text: &str) -> (String, String) {
    let e = Scenario::from_toml(text, None).unwrap_err();
    (e.key.clone(), e.message())
}

#[test]
fn the_predictor_matches_the_full_propagation() {
    // MSL's entry at a constant 60° bank, to the 405 m/s target speed: the predictor (RK4,
    // fixed 2 s steps) against the full adaptive propagation of the same world. Measured: the
    // end points 0.5 m apart, of 584 km flown, in 412 evaluations. Within the corrector's
    // 50 m tolerance (RANGE_TOLERANCE_M): the range it corrects on is the propagation's to
    // within what it is asked to reach.
    let sc = Scenario::from_toml(&pc_toml(), None).unwrap();
    let g = sc.world.entry_guidance.clone().unwrap();
    let EntryLaw::PredictorCorrector(law) = &g.law else {
        panic!("a predictor-corrector");
    };
    let bank = deg_to_rad(60.0);
    let mut full = sc.clone();
    full.world.entry_guidance = None;
    full.world.vehicle.bank = Bank::Constant(bank);
    let t = full.run();
    let end = t.summary.final_sample;
    assert_eq!(t.stop_reason.id(), "speed-reached");
    let p = law.predictor.fly(
        &law.model,
        0.0,
        &sc.start,
        1.0,
        &|_| bank,
        Until::Speed(405.0),
    );
    let r = sc.world.planet.radius_m;
    let apart = r * central_angle_rad(end.lat_rad, end.lon_rad, p.state.lat_rad, p.state.lon_rad);
    let flown = r * central_angle_rad(sc.start.lat_rad, sc.start.lon_rad, end.lat_rad, end.lon_rad);
    assert!(
        apart < edla_core::guidance::entry::RANGE_TOLERANCE_M,
        "{apart:.1} m apart of {flown:.0} m"
    );
    assert!((p.t_s - end.t_s).abs() < 2.0, "{} vs {}", p.t_s, end.t_s);
    // And far fewer evaluations than the propagation's adaptive steps take.
    assert!(p.evaluations < 1000, "{}", p.evaluations);
}

#[test]
fn the_aerocapture_predictor_matches_the_full_pass() {
    // Mars's guided pass at a constant 60° bank: the exit orbit's apoapsis from the predictor
    // (4 s steps, growing on the climb out) against the full propagation to the interface.
    // Measured: 7461.38 km against 7461.21 km, in 296 evaluations. Within the corrector's
    // tolerance (APOAPSIS_TOLERANCE of the apoapsis radius, 1.1 km here).
    let sc = preset("mars-aerocapture").unwrap().scenario();
    let g = sc.world.entry_guidance.clone().unwrap();
    let EntryLaw::Aerocapture(law) = &g.law else {
        panic!("an aerocapture");
    };
    let bank = deg_to_rad(60.0);
    let mut full = sc.clone();
    full.world.entry_guidance = None;
    full.world.vehicle.bank = Bank::Constant(bank);
    full.stop.energy_j_kg = None;
    let t = full.run();
    assert_eq!(t.stop_reason.id(), "skip-out");
    let exit = t
        .world
        .osculating_orbit(&t.state_of(&t.summary.final_sample))
        .unwrap();
    let until = Until::Exit {
        radius_m: law.interface_radius_m,
        min_energy_j_kg: -sc.world.planet.mu_m3_s2 / law.interface_radius_m,
    };
    let p = law
        .predictor
        .fly(&law.model, 0.0, &sc.start, 1.0, &|_| bank, until);
    let predicted = law.model.osculating_orbit(&p.state).unwrap();
    let ra = sc.world.planet.radius_m + exit.apogee_alt_m;
    assert!(
        (predicted.apogee_alt_m - exit.apogee_alt_m).abs()
            < edla_core::aerocapture::APOAPSIS_TOLERANCE * ra,
        "{:.1} km vs {:.1} km",
        predicted.apogee_alt_m / 1e3,
        exit.apogee_alt_m / 1e3
    );
}

#[test]
fn the_predictor_corrector_reaches_gale() {
    // The nominal: within 1 km at the parachute deploy, as the issue asks of a guided MSL
    // (measured 0.68 km).
    let t = Scenario::from_toml(&pc_toml(), None).unwrap().run();
    let g = t.guidance_report().unwrap();
    assert_eq!(g.kind, "predictor-corrector");
    assert!(g.miss_distance_m < 1000.0, "{:.0} m", g.miss_distance_m);
    assert!(!g.reversals.is_empty());
}

#[test]
fn the_density_estimate_flies_out_a_denser_atmosphere() {
    // The day's air 20 % denser than the model at every altitude (the file's atmosphere
    // scaled; the guidance's model keeps the nominal one): flown with the density filter the
    // miss is smaller than without it, and within 2 km (the nominal requirement is
    // 1 km; this day is a 4σ one of msl-guided's dispersions). Measured: 1.22 km with the
    // filter, 9.14 km without.
    let base = Scenario::from_toml(&pc_toml(), None).unwrap();
    let off = Scenario::from_toml(
        &pc_toml().replace(
            "kind = \"predictor-corrector\"",
            "kind = \"predictor-corrector\"\ndensity_filter_gain = 0",
        ),
        None,
    )
    .unwrap();
    let fly = |sc: &Scenario| {
        let mut s = sc.clone();
        s.world.density_scale.factor = 1.2;
        s.run().guidance_report().unwrap().miss_distance_m
    };
    let (with, without) = (fly(&base), fly(&off));
    assert!(
        with < without,
        "with the filter {with:.0} m, without {without:.0} m"
    );
    assert!(with < 2000.0, "{with:.0} m");
}

#[test]
fn guided_aerocapture_captures_to_its_target_apoapsis() {
    for (id, tolerance_km) in [("mars-aerocapture", 2.0), ("titan-aerocapture", 2.0)] {
        let t = preset(id).unwrap().scenario().run();
        assert_eq!(t.stop_reason.id(), "captured", "{id}");
        let a = t.aerocapture_report().unwrap();
        let err = a.apoapsis_error_m.unwrap() / 1e3;
        assert!(err.abs() < tolerance_km, "{id}: {err:.2} km");
        let dv = a.periapsis_raise_dv_m_s.unwrap();
        // The burn against its closed form from the exit orbit's two radii.
        let e = a.exit_orbit.unwrap();
        let (mu, r) = (t.world.planet.mu_m3_s2, t.world.planet.radius_m);
        let (ra, rp, rt) = (
            r + e.apogee_alt_m,
            r + e.perigee_alt_m,
            r + a.target_periapsis_m,
        );
        let v = |rp: f64| (2.0 * mu * rp / (ra * (ra + rp))).sqrt();
        assert!((dv - (v(rt) - v(rp))).abs() < 1e-9 * dv, "{id}");
        let j = t.aerocapture_json().unwrap();
        for k in [
            "captured",
            "exit_apoapsis_km",
            "exit_periapsis_km",
            "periapsis_raise_dv_m_s",
            "apoapsis_error_km",
        ] {
            assert!(!j[k].is_null(), "{id}: {k}");
        }
    }
}

#[test]
fn an_aerocapture_outside_its_corridor_says_how_it_failed() {
    // Shallower than the overshoot limit (−9.32°) even full lift down leaves on a hyperbola;
    // steeper than the undershoot limit (−10.79°) even full lift up falls in.
    let base = toml_of("mars-aerocapture");
    let shallow = Scenario::from_toml(
        &base.replace("flight_path_deg = -10.05", "flight_path_deg = -8.8"),
        None,
    )
    .unwrap()
    .run();
    assert_eq!(shallow.stop_reason.id(), "escaped");
    let a = shallow.aerocapture_report().unwrap();
    assert!(!a.captured && a.exit_orbit.unwrap().eccentricity > 1.0);
    let steep = Scenario::from_toml(
        &base.replace("flight_path_deg = -10.05", "flight_path_deg = -11.5"),
        None,
    )
    .unwrap()
    .run();
    assert_eq!(steep.stop_reason.id(), "fell-in");
    assert!(steep.aerocapture_json().unwrap()["periapsis_raise_dv_m_s"].is_null());
}

#[test]
fn an_aerocapture_reversal_turns_within_the_rate_limit_through_lift_down() {
    // Sampled every 10 ms, the bank unwrapped across ±180°: no faster than 20°/s; and a
    // reversal from beyond 90° passes through 180° (lift down), never through 0.
    let t = preset("mars-aerocapture").unwrap().scenario().run();
    let end = t.samples.last().unwrap().t_s;
    let n = (end / 0.01) as usize;
    let bank: Vec<f64> = (0..=n)
        .map(|i| {
            t.sample_at((end * i as f64 / n as f64).min(end))
                .unwrap()
                .bank_rad
        })
        .collect();
    let dt = end / n as f64;
    let mut fastest: f64 = 0.0;
    for w in bank.windows(2) {
        let d = edla_core::guidance::entry::wrap_pi(w[1] - w[0]);
        fastest = fastest.max((d / dt).abs());
    }
    assert!(
        fastest <= deg_to_rad(20.0) * (1.0 + 1e-6),
        "{}",
        fastest.to_degrees()
    );
    let reversals = t.bank_reversals();
    let deep = reversals
        .iter()
        .find(|r| r.from_rad.abs() > deg_to_rad(90.0))
        .expect("a reversal beyond 90°");
    let during: Vec<f64> = t
        .samples
        .iter()
        .filter(|s| s.t_s > deep.t_s && s.t_s < deep.t_s + 10.0)
        .map(|s| s.bank_rad.dcos())
        .collect();
    assert!(during.iter().all(|c| *c < 0.0), "{during:?}");
}

#[test]
fn bad_numerical_guidance_inputs_are_refused_with_the_key_and_the_reason() {
    let aero = toml_of("mars-aerocapture");
    let (key, msg) = error_of(&aero.replace("target_apoapsis_km = 2000.0\n", ""));
    assert_eq!(key, "guidance.target_apoapsis_km");
    assert!(msg.contains("missing"), "{msg}");
    let (key, msg) = error_of(&aero.replace(
        "target_periapsis_km = 200.0",
        "target_periapsis_km = 2500.0",
    ));
    assert_eq!(key, "guidance.target_periapsis_km");
    assert!(msg.contains("above the target apoapsis"), "{msg}");
    let (key, msg) = error_of(&aero.replace("model = \"non-rotating\"", "model = \"flat\""));
    assert_eq!(key, "guidance.kind");
    assert!(msg.contains("flat"), "{msg}");
    let (key, _) = error_of(&aero.replace(
        "kind = \"aerocapture\"",
        "kind = \"aerocapture\"\novercontrol_gain = 4",
    ));
    assert_eq!(key, "guidance.overcontrol_gain");
    let (key, msg) = error_of(&aero.replace("predictor_step_s = 4.0", "predictor_step_s = 0"));
    assert_eq!(key, "guidance.predictor_step_s");
    assert!(msg.contains("[0.05, 60]"), "{msg}");
    let (key, _) = error_of(&aero.replace("lift_to_drag = 0.24", "lift_to_drag = 0"));
    assert_eq!(key, "guidance.kind");
    let (key, _) = error_of(
        &toml_of("msl-guided")
            .replace("kind = \"msl\"", "kind = \"msl\"\ntarget_apoapsis_km = 300"),
    );
    assert_eq!(key, "guidance.target_apoapsis_km");
    let (key, _) = error_of(&pc_toml().replace(
        "[target]\nlatitude_deg = -4.5965\nlongitude_deg = 137.4019\nspeed_km_s = 0.405\n",
        "",
    ));
    assert_eq!(key, "target");
}

#[test]
fn an_approach_gives_the_interface_state_of_the_hyperbola() {
    // mars-aerocapture's 6.0 km/s at 120 km is the approach hyperbola of v∞ = √(V² − 2μ/r):
    // flown from the approach (from = "approach", v∞, the same flight-path angle), the start
    // speed is 6.0 km/s to 1e-12 and the guided pass is captured the same way; from its
    // vacuum periapsis instead, the angular momentum r V cos γ is the periapsis's r_p V_p.
    let base = preset("mars-aerocapture").unwrap().scenario();
    let (mu, r) = (base.world.planet.mu_m3_s2, base.start.r_m);
    let v_inf = (6.0e3f64.powi(2) - 2.0 * mu / r).sqrt();
    let text = toml_of("mars-aerocapture").replace(
        "speed_km_s = 6.0\n",
        &format!("from = \"approach\"\nv_infinity_km_s = {}\n", v_inf / 1e3),
    );
    let sc = Scenario::from_toml(&text, None).unwrap();
    assert!(
        (sc.start.speed_m_s - 6.0e3).abs() < 1e-12 * 6.0e3,
        "{}",
        sc.start.speed_m_s
    );
    assert!((sc.start.flight_path_rad - base.start.flight_path_rad).abs() < 1e-15);
    assert_eq!(sc.run().stop_reason.id(), "captured");
    let by_periapsis = Scenario::from_toml(
        &text.replace("flight_path_deg = -10.05", "periapsis_altitude_km = 20.0"),
        None,
    )
    .unwrap();
    let s = &by_periapsis.start;
    let rp = base.world.planet.radius_m + 20e3;
    let vp = (v_inf * v_inf + 2.0 * mu / rp).sqrt();
    let h = s.r_m * s.speed_m_s * s.flight_path_rad.dcos();
    assert!((h - rp * vp).abs() < 1e-12 * h, "{h} vs {}", rp * vp);
    assert!(s.flight_path_rad < 0.0);
    // Both a speed and an approach, or no periapsis and no angle: refused naming the key.
    let (key, _) =
        error_of(&text.replace("from = \"approach\"", "from = \"approach\"\nspeed_km_s = 6"));
    assert_eq!(key, "start.speed_km_s");
    let (key, _) = error_of(&text.replace("flight_path_deg = -10.05\n", ""));
    assert_eq!(key, "start.periapsis_altitude_km");
    let (key, _) = error_of(&text.replace("from = \"approach\"\n", ""));
    assert_eq!(key, "start.v_infinity_km_s");
}

/// The arrival asymptote places the interface point and heading: an asymptote in Mars's
/// equator aimed along T̂ (B-plane angle 0) is a prograde equatorial pass, so it arrives at
/// latitude 0 heading due East, as mars-aerocapture's file puts it, and (the world being
/// axisymmetric and not rotating) captures to the same apoapsis whatever the longitude, to the
/// integrator's tolerance. An inclined asymptote arrives where `hyperbola::interface_point`
/// says. Incomplete asymptotes, an asymptote beside a given point, and a leaving pass are
/// refused naming the key.
#[test]
fn the_arrival_asymptote_places_the_interface_point() {
    use edla_core::hyperbola::{direction, interface_point};
    let base = preset("mars-aerocapture").unwrap().scenario();
    let (mu, r) = (base.world.planet.mu_m3_s2, base.start.r_m);
    let v_inf = (6.0e3f64.powi(2) - 2.0 * mu / r).sqrt();
    let asymptote = |dec: f64, ra: f64, theta: f64| {
        toml_of("mars-aerocapture").replace(
            "speed_km_s = 6.0\nflight_path_deg = -10.05\nheading_deg = 90.0\n",
            &format!(
                "from = \"approach\"\nv_infinity_km_s = {}\nflight_path_deg = -10.05\n\
                 asymptote_declination_deg = {dec}\nasymptote_right_ascension_deg = {ra}\n\
                 b_plane_angle_deg = {theta}\n",
                v_inf / 1e3
            ),
        )
    };
    let text = asymptote(0.0, 30.0, 0.0);
    assert!(
        text.contains("b_plane_angle_deg"),
        "the preset's [start] changed"
    );
    let sc = Scenario::from_toml(&text, None).unwrap();
    assert!(sc.start.lat_rad.abs() < 1e-12, "{}", sc.start.lat_rad);
    assert!((sc.start.heading_rad - deg_to_rad(90.0)).abs() < 1e-9);
    let (a0, a1) = (
        base.run().aerocapture_report().unwrap(),
        sc.run().aerocapture_report().unwrap(),
    );
    let (e0, e1) = (a0.exit_orbit.unwrap(), a1.exit_orbit.unwrap());
    assert!(
        (e0.apogee_alt_m - e1.apogee_alt_m).abs() < 1.0,
        "{} vs {} m",
        e0.apogee_alt_m,
        e1.apogee_alt_m
    );
    let inclined = Scenario::from_toml(&asymptote(-25.0, 140.0, 60.0), None).unwrap();
    let gamma = inclined.start.flight_path_rad;
    let rp = edla_core::hyperbola::periapsis_radius_m(r, 6.0e3, gamma, v_inf, mu);
    let x = interface_point(
        &direction(deg_to_rad(-25.0), deg_to_rad(140.0)),
        deg_to_rad(60.0),
        v_inf,
        rp,
        r,
        mu,
    )
    .unwrap();
    assert!((inclined.start.lat_rad - x.lat_rad).abs() < 1e-12);
    assert!((inclined.start.lon_rad - x.lon_rad).abs() < 1e-12);
    assert!((inclined.start.heading_rad - x.heading_rad).abs() < 1e-12);
    assert!(
        (x.flight_path_rad - gamma).abs() < 1e-9,
        "{} vs {gamma}",
        x.flight_path_rad
    );
    let (key, _) = error_of(&asymptote(0.0, 30.0, 0.0).replace("b_plane_angle_deg = 0\n", ""));
    assert_eq!(key, "start.b_plane_angle_deg");
    let (key, _) = error_of(&asymptote(0.0, 30.0, 0.0).replace(
        "b_plane_angle_deg = 0\n",
        "b_plane_angle_deg = 0\nlatitude_deg = 5\n",
    ));
    assert_eq!(key, "start.latitude_deg");
    let (key, _) = error_of(&asymptote(0.0, 30.0, 0.0).replace("= -10.05", "= 3.0"));
    assert_eq!(key, "start.flight_path_deg");
    let (key, _) = error_of(&asymptote(95.0, 30.0, 0.0));
    assert_eq!(key, "start.asymptote_declination_deg");
}
