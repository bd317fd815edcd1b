//! Closed-loop entry guidance (MSL's entry terminal point controller over EDLA's own reference
//! and adjoint gains): the nominal flight reaches its target, the reference is flown back, the
//! bank slews within its limits, a target alone changes nothing, and bad guidance inputs are
//! refused with the key and the reason.

use edla_core::guidance::entry::EntryPhase;
use edla_core::scenario::{Scenario, preset};

fn msl_guided() -> Scenario {
    preset("msl-guided").unwrap().scenario()
}

fn toml_of(id: &str) -> String {
    preset(id).unwrap().toml.to_string()
}

#[test]
fn the_guided_msl_reaches_gale_within_a_kilometre() {
    // The requirement for the nominal run: miss ≤ 1 km at the parachute deploy (MSL's
    // requirement was 12.5 km; it flew 2.4 km on the real, dispersed, day).
    let t = msl_guided().run();
    let g = t.guidance_report().expect("msl-guided has a target");
    assert_eq!(g.kind, "msl");
    assert!(
        g.miss_distance_m < 1000.0,
        "miss {:.0} m",
        g.miss_distance_m
    );
    // Measured where the speed falls to the target's 405 m/s.
    assert!((g.at.speed_m_s - 405.0).abs() < 1e-3, "{}", g.at.speed_m_s);
    // The parts are the legs of the miss (a right spherical triangle, flat at this size).
    let legs = g.downrange_error_m.hypot(g.crossrange_error_m);
    assert!((legs - g.miss_distance_m).abs() < 1e-3 * g.miss_distance_m.max(1.0));
    // At least one reversal: the pre-bank's lateral lift carries the vehicle across the
    // corridor (MSL flew three).
    assert!(!g.reversals.is_empty());
    for r in &g.reversals {
        assert!(r.from_rad.signum() != r.to_rad.signum(), "{r:?}");
    }
}

#[test]
fn the_reference_is_flown_back_with_zero_dispersions() {
    // Over the range control, the nominal flight's range to go stays on the reference's at the
    // same speed: within 1 km (0.16 % of the 633 km range), what the reference leaves out: its
    // flight is in the vertical plane, the guided one banks its lift sideways and slews
    // through lift up at each reversal.
    let sc = msl_guided();
    let g = sc.world.entry_guidance.clone().unwrap();
    let t = sc.run();
    let r = sc.world.planet.radius_m;
    let mut checked = 0;
    for seg in &t.segments {
        if seg.config.guidance.phase != EntryPhase::RangeControl {
            continue;
        }
        let s = t.sample_at(seg.step.t0_s).unwrap();
        let steer = g.law.steering().unwrap();
        let b = steer.target.bearing(s.lat_rad, s.lon_rad, s.heading_rad);
        let dev = b.range_rad * r - g.law.reference().unwrap().at(s.speed_m_s).range_m;
        assert!(
            dev.abs() < 1000.0,
            "at {:.1} s, {:.0} m/s: {dev:.0} m",
            s.t_s,
            s.speed_m_s
        );
        checked += 1;
    }
    assert!(checked > 50, "{checked} range-control steps");
}

#[test]
fn the_bank_never_turns_faster_than_its_limits() {
    // Sampled on the continuous output every 10 ms: the bank's rate stays within 20°/s (to the
    // sampling's rounding) across every reversal and command.
    let sc = msl_guided();
    let g = sc.world.entry_guidance.clone().unwrap();
    let t = sc.run();
    let end = t.samples.last().unwrap().t_s;
    let n = (end / 0.01) as usize;
    let bank: Vec<f64> = (0..=n)
        .map(|i| t.sample_at(end * i as f64 / n as f64).unwrap().bank_rad)
        .collect();
    let dt = end / n as f64;
    let fastest = bank
        .windows(2)
        .map(|w| ((w[1] - w[0]) / dt).abs())
        .fold(0.0, f64::max);
    assert!(
        fastest <= g.max_bank_rate_rad_s * (1.0 + 1e-9),
        "fastest {:.3}°/s",
        fastest.to_degrees()
    );
    // And it does turn that fast in a reversal (the limit is met, not avoided).
    assert!(
        fastest > 0.9 * g.max_bank_rate_rad_s,
        "{}",
        fastest.to_degrees()
    );
}

#[test]
fn a_target_alone_changes_no_trajectory() {
    // The open-loop msl with Gale as its target: the same flight bit for bit, measured.
    let plain = preset("msl").unwrap().scenario().run();
    let text = toml_of("msl")
        + "\n[target]\nlatitude_deg = -4.5965\nlongitude_deg = 137.4019\nspeed_km_s = 0.405\n";
    let aimed = Scenario::from_toml(&text, None).unwrap().run();
    assert_eq!(plain.digest(), aimed.digest());
    let g = aimed.guidance_report().unwrap();
    assert_eq!(g.kind, "open-loop");
    assert!(g.reversals.is_empty());
    // Its fitted schedule ends a few km from the target (it was fitted to the parachute
    // conditions, not to the site).
    assert!(g.miss_distance_m > 1000.0, "{}", g.miss_distance_m);
}

fn error_of(text: &str) -> (String, String) {
    let e = Scenario::from_toml(text, None).unwrap_err();
    (e.key.clone(), e.message())
}

#[test]
fn bad_guidance_inputs_are_refused_with_the_key_and_the_reason() {
    let base = toml_of("msl-guided");
    // A target beyond the footprint: both reachable ranges stated.
    let far = base.replace("longitude_deg = 137.4019", "longitude_deg = 150.0");
    let (key, msg) = error_of(&far);
    assert_eq!(key, "target");
    assert!(
        msg.contains("beyond the reachable footprint") && msg.contains("full lift up"),
        "{msg}"
    );
    let near = base.replace("longitude_deg = 137.4019", "longitude_deg = 129.0");
    let (_, msg) = error_of(&near);
    assert!(
        msg.contains("banked") || msg.contains("full lift down"),
        "{msg}"
    );
    // A bank rate of zero.
    let (key, msg) =
        error_of(&base.replace("kind = \"msl\"", "kind = \"msl\"\nbank_rate_deg_s = 0"));
    assert_eq!(key, "guidance.bank_rate_deg_s");
    assert!(msg.contains("(0, 360]"), "{msg}");
    // A vehicle without lift.
    let (key, msg) = error_of(&base.replace("lift_to_drag = 0.24", "lift_to_drag = 0.0"));
    assert_eq!(key, "guidance.kind");
    assert!(msg.contains("has none"), "{msg}");
    // A bank schedule beside the guidance.
    let (key, _) = error_of(&base.replace(
        "nose_radius_m = 1.125",
        "nose_radius_m = 1.125\nbank_deg = 30",
    ));
    assert_eq!(key, "vehicle.bank_deg");
    // No target, or no target speed.
    let untargeted = base.replace("[target]", "[unused]");
    assert!(Scenario::from_toml(&untargeted, None).is_err());
    let (key, _) = error_of(&base.replace("speed_km_s = 0.405\n\n[guidance]", "\n[guidance]"));
    assert_eq!(key, "target.speed_km_s");
    // An ascent key on an entry guidance.
    let (key, _) =
        error_of(&base.replace("kind = \"msl\"", "kind = \"msl\"\npitch_over_time_s = 10"));
    assert_eq!(key, "guidance.pitch_over_time_s");
}

#[test]
fn the_apollo_law_flies_its_reference_back_and_reaches_the_splashdown_point() {
    // Apollo 10 flown by the Apollo final phase (no pre-bank beyond the 0.05 g discrete, no
    // heading alignment): over the range control the range to go stays on the reference's at
    // the same speed within 5 % of the 2400 km range. Measured: 3.3 % at worst (79 km), on the
    // climb of the skip to 66 km, where the law steers to its predicted range R_p, not to the
    // reference's, and the planar gains are least exact (Apollo flew its upcontrol and Kepler
    // phases there, which EDLA does not); within 1 km from the second cycle to the skip (the
    // first, still accelerating, meets the table above its fastest row). And the miss at
    // 1000 ft/s is within the 6.4 km that the flown splashdown lay from the prime recovery
    // ship (NASA S69-36594). Measured: 3.35 km.
    let sc = preset("apollo-guided").unwrap().scenario();
    let g = sc.world.entry_guidance.clone().unwrap();
    assert_eq!(g.law.id(), "apollo");
    let t = sc.run();
    let r = sc.world.planet.radius_m;
    let steer = g.law.steering().unwrap();
    let reference = g.law.reference().unwrap();
    let mut worst: f64 = 0.0;
    for seg in &t.segments {
        if seg.config.guidance.phase != EntryPhase::RangeControl {
            continue;
        }
        let s = t.sample_at(seg.step.t0_s).unwrap();
        let b = steer.target.bearing(s.lat_rad, s.lon_rad, s.heading_rad);
        worst = worst.max((b.range_rad * r - reference.at(s.speed_m_s).range_m).abs());
    }
    assert!(worst < 0.05 * reference.range_m, "{worst:.0} m");
    let miss = t.guidance_report().unwrap().miss_distance_m;
    assert!(miss < 6.4e3, "{miss:.0} m");
}
