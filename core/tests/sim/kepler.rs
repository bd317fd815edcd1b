//! A vacuum Kepler orbit conserves energy and angular momentum, and its period is
//! 2π√(a³/μ): a propagator that does not, to its tolerance, has a bug.

use edla_core::Scenario;
use edla_core::planet::EARTH;
use edla_core::trajectory::EventKind;

const RP_ALT_KM: f64 = 400.0;
const RA_ALT_KM: f64 = 4000.0;

fn orbit(heading_deg: f64, model: &str) -> (f64, Scenario) {
    let mu = EARTH.mu_m3_s2;
    let rp = EARTH.radius_m + RP_ALT_KM * 1e3;
    let ra = EARTH.radius_m + RA_ALT_KM * 1e3;
    let a = 0.5 * (rp + ra);
    let vp = (mu * (2.0 / rp - 1.0 / a)).sqrt();
    let period = std::f64::consts::TAU * (a.powi(3) / mu).sqrt();
    let text = format!(
        r#"
name = "Kepler"
planet = "earth"
model = "{model}"
gravity = "inverse-square"
[atmosphere]
kind = "none"
[start]
altitude_km = {RP_ALT_KM}
speed_km_s = {}
flight_path_deg = 0.0
heading_deg = {heading_deg}
latitude_deg = 0.0
longitude_deg = 0.0
[vehicle]
mass_kg = 1000.0
reference_area_m2 = 1.0
drag_coefficient = 1.0
[stop]
time_s = {}
[integrator]
rtol = 1e-12
step_s = 600.0
"#,
        vp / 1000.0,
        10.3 * period
    );
    (period, Scenario::from_toml(&text, None).unwrap())
}

fn check_conservation(heading_deg: f64) -> edla_core::Trajectory {
    let (_, sc) = orbit(heading_deg, "non-rotating");
    let t = sc.run();
    let mu = EARTH.mu_m3_s2;
    let r_of = |s: &edla_core::trajectory::Sample| EARTH.radius_m + s.alt_m;
    let energy = |s: &edla_core::trajectory::Sample| 0.5 * s.speed_m_s.powi(2) - mu / r_of(s);
    let momentum =
        |s: &edla_core::trajectory::Sample| r_of(s) * s.speed_m_s * s.flight_path_rad.cos();
    let (e0, h0) = (energy(&t.samples[0]), momentum(&t.samples[0]));
    let mut worst = (0.0f64, 0.0f64);
    for s in &t.samples {
        worst.0 = worst.0.max(((energy(s) - e0) / e0).abs());
        worst.1 = worst.1.max(((momentum(s) - h0) / h0).abs());
    }
    // Issue bar: 1e-9 relative over 10 orbits.
    assert!(worst.0 <= 1e-9, "energy drift {:e}", worst.0);
    assert!(worst.1 <= 1e-9, "angular momentum drift {:e}", worst.1);
    assert_eq!(t.stop_reason.id(), "time-limit");
    t
}

#[test]
fn inclined_orbit_conserves_energy_and_angular_momentum_over_ten_orbits() {
    check_conservation(45.0);
}

#[test]
fn polar_orbit_through_the_poles_conserves_them_too() {
    // Heading 0 from the equator: the orbit passes over both poles, where tan φ is singular;
    // the propagator must switch to the Cartesian form and still conserve both integrals.
    let t = check_conservation(0.0);
    assert!(t.event(EventKind::SwitchedToCartesian).is_some());
}

#[test]
fn period_matches_kepler_third_law() {
    let (period, sc) = orbit(45.0, "non-rotating");
    let t = sc.run();
    let apo: Vec<f64> = t
        .events
        .iter()
        .filter(|e| e.kind == EventKind::Apoapsis)
        .map(|e| e.t_s)
        .collect();
    assert_eq!(apo.len(), 10, "ten apoapses in 10.3 periods");
    for w in apo.windows(2) {
        let e = ((w[1] - w[0]) - period).abs() / period;
        // Issue bar: 1e-8 relative.
        assert!(e < 1e-8, "period error {e:e}");
    }
    // The first apoapsis is half a period after the start at periapsis.
    assert!((apo[0] - 0.5 * period).abs() / period < 1e-8);
    // ... at the apoapsis altitude.
    let ev = t.event(EventKind::Apoapsis).unwrap();
    assert!(
        (ev.alt_m - RA_ALT_KM * 1e3).abs() < 1e-3 * 1e3,
        "apoapsis altitude {}",
        ev.alt_m
    );
}
