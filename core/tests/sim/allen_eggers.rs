//! Validation against Allen & Eggers (NACA Report 1381, 1958): the flat model with no gravity,
//! no lift and an exponential atmosphere is exactly the closed form's world (γ stays constant),
//! so numerical and analytical solutions must agree to integration accuracy.
//!
//! The bar is 0.1 %; with the assumptions holding exactly, what remains is integration
//! error (rtol 1e-10) and peak location on the continuous output, so the asserts use 1e-6.

use edla_core::roots::find_root;
use edla_core::theory::allen_eggers::BallisticEntry;
use edla_core::{Scenario, Trajectory};

const TOL: f64 = 1e-6;

fn run() -> (Scenario, Trajectory) {
    let text = include_str!("../../../scenarios/ballistic-flat.toml").to_string()
        + "\n[integrator]\nmethod = \"dopri5\"\nrtol = 1e-10\n";
    let sc = Scenario::from_toml(&text, None).unwrap();
    let t = sc.run();
    (sc, t)
}

fn theory(sc: &Scenario) -> BallisticEntry {
    let v = &sc.world.vehicle;
    BallisticEntry {
        entry_speed_m_s: sc.start.speed_m_s,
        flight_path_rad: sc.start.flight_path_rad,
        ballistic_coefficient_kg_m2: v.ballistic_coefficient_kg_m2(0.0),
        surface_density_kg_m3: 1.225,
        scale_height_m: 7200.0,
    }
    // The closed form starts at h → ∞; the run starts at 120 km (ρ ≈ 7e-8 kg/m³ there).
    .with_speed_at(sc.start.r_m - sc.world.planet.radius_m, sc.start.speed_m_s)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn speed_at_several_altitudes_matches_the_closed_form() {
    let (sc, t) = run();
    let th = theory(&sc);
    // The exponential at 120 km has V ≈ V_E: the interesting range is 80 → 25 km.
    for alt_km in [90.0, 70.0, 60.0, 50.0, 40.0, 30.0] {
        let h = alt_km * 1000.0;
        let (t0, t1) = (0.0, t.summary.final_sample.t_s);
        let tc = find_root(|x| t.sample_at(x).unwrap().alt_m - h, t0, t1, 1e-9).unwrap();
        let s = t.sample_at(tc).unwrap();
        let e = rel(s.speed_m_s, th.speed_m_s(h));
        assert!(
            e < TOL,
            "speed at {alt_km} km: {} vs {} (rel {e:e})",
            s.speed_m_s,
            th.speed_m_s(h)
        );
    }
}

#[test]
fn flight_path_angle_stays_constant() {
    let (sc, t) = run();
    for s in &t.samples {
        assert!((s.flight_path_rad - sc.start.flight_path_rad).abs() < 1e-12);
    }
}

#[test]
fn peak_deceleration_value_speed_and_altitude_match_the_closed_form() {
    let (sc, t) = run();
    let th = theory(&sc);
    let p = t.summary.peak_deceleration;
    let g0 = edla_core::units::G0_M_S2;
    let e_val = rel(p.value * g0, th.peak_deceleration_m_s2());
    let e_v = rel(p.speed_m_s, th.speed_at_peak_deceleration_m_s());
    let e_h = rel(p.alt_m, th.altitude_at_peak_deceleration_m());
    assert!(e_val < TOL, "peak deceleration rel err {e_val:e}");
    // The peak is flat: a 1e-6 error in its location moves speed and altitude by ~1e-4 of the
    // step, so speed and altitude of the peak are held to 1e-5 (still 100× the 0.1 %).
    assert!(e_v < 1e-5, "speed at peak rel err {e_v:e}");
    assert!(e_h < 1e-5, "altitude at peak rel err {e_h:e}");
}

#[test]
fn peak_heating_speed_matches_v_e_times_e_to_minus_one_sixth() {
    let (sc, t) = run();
    let th = theory(&sc);
    let p = t.summary.peak_heat_flux;
    assert!(rel(p.speed_m_s, th.speed_at_peak_heating_m_s()) < 1e-5);
    assert!(rel(p.alt_m, th.altitude_at_peak_heating_m()) < 1e-5);
}
