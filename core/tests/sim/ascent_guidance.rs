//! Ascent guidance and the launch vehicle's parts, each against what it must hold exactly: the
//! pitch table and a fixed attitude, the fairing's drop, the thrust at ambient pressure, and the
//! yaw steering's great-circle ground track.

use edla_core::trajectory::EventKind;
use edla_core::{Scenario, preset};

/// A pitch table flies its pitches: after the vertical rise, every sample's thrust pitch is the
/// table's linear interpolation (to rounding); a fixed-attitude upper stage holds its pitch; the
/// fairing goes at its altitude as an event and a mass drop; a pressure-dependent engine gives
/// T_vac − p0 A_e at the pad and T_vac in vacuum.
#[test]
fn pitch_table_fixed_attitude_fairing_and_pressure_thrust() {
    let text = r#"
model = "non-rotating"
[atmosphere]
kind = "us76"
[start]
altitude_km = 0.0
speed_km_s = 0.0
flight_path_deg = 90.0
heading_deg = 90.0
[vehicle]
diameter_m = 2.0
drag_coefficient = 0.4
payload_kg = 500.0
fairing_kg = 300.0
fairing_jettison_altitude_km = 60.0
[[stages]]
propellant_kg = 30000.0
dry_kg = 3000.0
isp_vacuum_s = 300.0
nozzle_exit_area_m2 = 1.5
thrust_vacuum_kn = 700.0
[[stages]]
propellant_kg = 6000.0
dry_kg = 700.0
isp_s = 340.0
thrust_kn = 90.0
[guidance]
kind = "pitch-table"
pitch_table = [[0.0, 90.0], [10.0, 90.0], [60.0, 60.0], [120.0, 35.0]]
upper_stage_law = "fixed-attitude"
upper_pitch_deg = 20.0
[stop]
time_s = 400.0
"#;
    let sc = Scenario::from_toml(text, None).unwrap();
    let t = sc.run();
    let po = t
        .events
        .iter()
        .find(|e| e.kind == EventKind::PitchOver)
        .unwrap();
    assert!(
        (po.t_s - 10.0).abs() < 1e-9,
        "the table leaves 90° at 10 s: {}",
        po.t_s
    );
    let a = t.world.ascent.as_ref().unwrap();
    let first_burnout = t.burnouts()[0].sample.t_s;
    let points = [(0.0, 90.0), (10.0, 90.0), (60.0, 60.0), (120.0, 35.0)];
    let table = |x: f64| -> f64 {
        let rad: Vec<(f64, f64)> = points
            .iter()
            .map(|&(t, p)| (t, f64::to_radians(p)))
            .collect();
        edla_core::ascent::LowerGuidance::table_pitch_rad(&rad, x)
    };
    let mut checked = 0;
    for s in t
        .samples
        .iter()
        .filter(|s| s.t_s > 10.0 + 1e-6 && s.t_s < first_burnout - 1e-6)
    {
        assert!(
            (s.pitch_rad - table(s.t_s)).abs() < 1e-9,
            "t {} pitch {}",
            s.t_s,
            s.pitch_rad
        );
        checked += 1;
    }
    assert!(checked > 5, "{checked} samples checked");
    // The second stage holds 20°.
    let second: Vec<_> = t
        .samples
        .iter()
        .filter(|s| s.t_s > first_burnout + 1e-6 && s.thrust_n > 0.0)
        .collect();
    assert!(!second.is_empty());
    for s in second {
        assert!(
            (s.pitch_rad - 20f64.to_radians()).abs() < 1e-9,
            "{}",
            s.pitch_rad
        );
    }
    // The fairing: an event at 60 km, 300 kg dropped there.
    let f = t
        .events
        .iter()
        .find(|e| e.kind == EventKind::FairingJettison)
        .unwrap();
    assert!((f.alt_m - 60e3).abs() < 1e-3, "{}", f.alt_m);
    let before = t
        .samples
        .iter()
        .rev()
        .find(|s| s.t_s <= f.t_s)
        .unwrap()
        .mass_kg;
    let after = t.samples.iter().find(|s| s.t_s > f.t_s).unwrap();
    let flow = a.stages[0].mass_flow_kg_s();
    let expected = before - 300.0 - flow * (after.t_s - f.t_s);
    let burning_stage = if f.t_s < first_burnout { 0 } else { 1 };
    assert_eq!(
        burning_stage, 0,
        "the fairing goes during the first burn here"
    );
    assert!(
        (after.mass_kg - expected).abs() < 1e-6,
        "{} vs {expected}",
        after.mass_kg
    );
    // Thrust: at the pad T_vac − p0 A_e, in vacuum T_vac.
    let p0 = sc.world.atmosphere.at(0.0).pressure_pa;
    assert!((t.samples[0].thrust_n - (700e3 - p0 * 1.5)).abs() < 1e-6);
    // At the first burnout, high up: T_vac − p(h) A_e with p(h) almost nothing.
    let bo = &t.burnouts()[0].sample;
    let p_bo = sc.world.atmosphere.at(bo.alt_m).pressure_pa;
    assert!(p_bo < 0.01 * p0, "burnout at {} km", bo.alt_m / 1e3);
    assert!(
        (bo.thrust_n - (700e3 - p_bo * 1.5)).abs() < 1e-6,
        "{}",
        bo.thrust_n
    );
}

/// The yaw steering keeps an ascent's ground track on the great circle it starts along after
/// the pitch-over: the side thrust cancels the Coriolis, centrifugal and J2 terms of ψ̇, leaving
/// the great circle's own ψ̇ = V cos γ sin ψ tan φ / r. Every later sample lies within 1e-3 rad
/// (6 km) of that circle's plane. The coasts between stages have no thrust to steer with: there
/// the Coriolis term turns the heading by 2ω sin φ Δt (Saturn V 6 s at 28.5°: 4e-4 rad; Falcon 9
/// 11 s at 28.5°: 8e-4; Vega 30 s at 6–13°: 6.5e-4), and a heading error δψ moves the track off
/// the circle by at most δψ (found 9e-5, 1.6e-4, 5.6e-4). Unsteered, Saturn V's track is 7e-2
/// rad off.
#[test]
fn yaw_steering_keeps_the_ground_track_on_a_great_circle() {
    let unit = |lat: f64, lon: f64| [lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin()];
    for id in ["saturn-v", "falcon9", "vega"] {
        let t = preset(id).unwrap().scenario().run();
        let kick = t
            .events
            .iter()
            .find(|e| e.kind == EventKind::PitchOver)
            .unwrap_or_else(|| panic!("{id}: no pitch-over"))
            .t_s;
        // The circle through the first sample after the pitch-over, along its heading.
        let s0 = t.samples.iter().find(|s| s.t_s > kick + 1.0).unwrap();
        let (lat, lon, psi) = (s0.lat_rad, s0.lon_rad, s0.heading_rad);
        let p0 = unit(lat, lon);
        let east = [-lon.sin(), lon.cos(), 0.0];
        let north = [-lat.sin() * lon.cos(), -lat.sin() * lon.sin(), lat.cos()];
        let d: Vec<f64> = (0..3)
            .map(|k| north[k] * psi.cos() + east[k] * psi.sin())
            .collect();
        let n = [
            p0[1] * d[2] - p0[2] * d[1],
            p0[2] * d[0] - p0[0] * d[2],
            p0[0] * d[1] - p0[1] * d[0],
        ];
        let worst = t
            .samples
            .iter()
            .filter(|s| s.t_s >= s0.t_s)
            .map(|s| {
                let p = unit(s.lat_rad, s.lon_rad);
                (p[0] * n[0] + p[1] * n[1] + p[2] * n[2]).abs()
            })
            .fold(0.0f64, f64::max);
        let travelled = t.summary.final_sample.downrange_m / t.world.planet.radius_m;
        assert!(travelled > 0.1, "{id}: {travelled} rad flown");
        assert!(worst < 1e-3, "{id}: {worst:e} rad off the great circle");
    }
}
