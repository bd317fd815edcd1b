//! The aerocapture corridor: its limits against AMAT 2.3.0 flown on the same inputs and world
//! (a second implementation of the same bisection: AMAT's planet set to EDLA's R and μ with no
//! J2 and no rotation, EDLA's atmosphere as its table; `scripts/amat/corridor.sh` reproduces
//! the figures), the exit apoapsis crossing the target at each limit, the early energy stop
//! changing no limit, and a bracket without a limit refused.

use edla_core::aerocapture::{CorridorError, CorridorMode, Exit, corridor, fly_pass};
use edla_core::scenario::Scenario;

const MARS: &str = include_str!("../../../scenarios/aerocapture/mars.toml");
const TITAN: &str = include_str!("../../../scenarios/aerocapture/titan.toml");

fn deg(x: f64) -> f64 {
    x.to_radians()
}

/// AMAT 2.3.0 on the same inputs (its bisections to 1e-6°, its solver at 1e-10). EDLA's limits
/// agree within 3e-6°; 1e-4° leaves room for the two integrators and is 1000 times inside the
/// issue's 0.1°.
const AMAT_TOLERANCE_DEG: f64 = 1e-4;

#[test]
fn the_mars_corridor_is_amats() {
    let sc = Scenario::from_toml(MARS, None).unwrap();
    let c = corridor(&sc, 2.0e6, (deg(-30.0), deg(-2.0)), CorridorMode::Lift).unwrap();
    for (got, amat) in [
        (c.overshoot.flight_path_rad, -9.321171402931213),
        (c.undershoot.flight_path_rad, -10.792890667915344),
    ] {
        assert!(
            (got.to_degrees() - amat).abs() < AMAT_TOLERANCE_DEG,
            "{} vs AMAT {amat}",
            got.to_degrees()
        );
    }
    let dm = corridor(
        &sc,
        2.0e6,
        (deg(-30.0), deg(-2.0)),
        CorridorMode::DragModulation { beta_ratio: 3.0 },
    )
    .unwrap();
    for (got, amat) in [
        (dm.overshoot.flight_path_rad, -9.846158385276794),
        (dm.undershoot.flight_path_rad, -10.402446985244751),
    ] {
        assert!(
            (got.to_degrees() - amat).abs() < AMAT_TOLERANCE_DEG,
            "{} vs AMAT {amat}",
            got.to_degrees()
        );
    }
    // Lift widens the corridor beyond a ×3 drag modulation's.
    assert!(c.width_rad() > dm.width_rad() && dm.width_rad() > 0.0);
}

#[test]
fn the_titan_corridor_is_amats_and_each_limit_is_where_the_apoapsis_crosses() {
    // AMAT 2.3.0 on the same inputs: −35.226998925209045°, −38.57078284025192°.
    // 1e-5° either side of a limit (ten times the bisection's tolerance) the pass exits above
    // the target on the shallow side and at or below it on the steep side.
    let sc = Scenario::from_toml(TITAN, None).unwrap();
    let target = 1.7e6;
    let c = corridor(&sc, target, (deg(-50.0), deg(-20.0)), CorridorMode::Lift).unwrap();
    for (got, amat) in [
        (c.overshoot.flight_path_rad, -35.226998925209045),
        (c.undershoot.flight_path_rad, -38.57078284025192),
    ] {
        assert!(
            (got.to_degrees() - amat).abs() < AMAT_TOLERANCE_DEG,
            "{got} vs {amat}"
        );
    }
    for (limit, bank) in [(&c.overshoot, std::f64::consts::PI), (&c.undershoot, 0.0)] {
        let mut pass = sc.clone();
        pass.world.vehicle.bank = edla_core::vehicle::Bank::Constant(bank);
        let g = limit.flight_path_rad;
        let shallow = fly_pass(&pass, g + deg(1e-5)).0.exit.apoapsis_m();
        let steep = fly_pass(&pass, g - deg(1e-5)).0.exit.apoapsis_m();
        assert!(shallow > target && steep <= target, "{shallow} {steep}");
        // The reported pass is captured, its apoapsis within 1 km of the target.
        match limit.pass.exit {
            Exit::Orbit(e) => assert!((e.apogee_alt_m - target).abs() < 1.0e3, "{e:?}"),
            other => panic!("{other:?}"),
        }
    }
    // The undershoot pass, steeper, pulls more g than the overshoot's.
    assert!(c.undershoot.pass.peak_deceleration_g > c.overshoot.pass.peak_deceleration_g);
}

#[test]
fn a_bracket_without_a_limit_is_refused() {
    let sc = Scenario::from_toml(MARS, None).unwrap();
    // Both ends shallower than the overshoot limit: every pass escapes or stays high.
    let e = corridor(&sc, 2.0e6, (deg(-8.0), deg(-2.0)), CorridorMode::Lift).unwrap_err();
    let CorridorError::NoLimitInBracket { limit, apoapsis_m } = e;
    assert_eq!(limit, "overshoot");
    assert!(
        apoapsis_m.0 > 2.0e6 && apoapsis_m.1 > 2.0e6,
        "{apoapsis_m:?}"
    );
}

/// The search flown a pass at a time (as the app flies it between frames) counts its passes
/// ahead: the two ends, the halvings of the 28° bracket down to 1e-6° (25 of them) and the limit
/// pass, per limit, which are the iterations each limit reports.
#[test]
fn the_stepped_search_flies_the_passes_it_announces() {
    use edla_core::aerocapture::CorridorSearch;
    let sc = Scenario::from_toml(MARS, None).unwrap();
    let mut s = CorridorSearch::new(&sc, 2.0e6, (deg(-30.0), deg(-2.0)), CorridorMode::Lift);
    let expected = s.passes_expected();
    assert_eq!(expected, 2 * (2 + 25 + 1));
    let c = loop {
        if let Some(r) = s.step() {
            break r.unwrap();
        }
        assert!(s.passes_flown() < expected, "more passes than announced");
    };
    assert_eq!(s.passes_flown(), expected);
    assert_eq!(c.overshoot.iterations + c.undershoot.iterations, expected);
}
