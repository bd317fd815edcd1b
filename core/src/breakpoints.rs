//! Steps that end at the kinks of the equations: where the density's slope jumps (the US 1976
//! standard's layer bases) and at the corners of schedules in time (a bank programme, a pitch
//! table). A Runge–Kutta step that straddles a kink loses its order and the error estimate
//! misjudges it: FIRE II's peaks came out 10–100 times less accurate than the tolerance
//! promised. The next step is shortened to end at a corner in time, or just past an altitude
//! kink predicted from the altitude's rate and acceleration at the step start; neither costs an
//! evaluation.

use super::ascent::LowerGuidance;
use super::configuration::Configuration;
use super::dynamics::{Formulation, Observation};
use super::integrate::Integrator;
use super::vehicle::Bank;
use crate::math::DetMath;
use crate::world::World;

/// A predicted crossing closer than this fraction of the proposed step is left alone: the last
/// step ended that close before the kink, and so short a straddle costs nothing.
const NEGLIGIBLE_FRACTION: f64 = 0.01;
/// The shortened step overshoots the predicted crossing by this fraction, so that a slightly
/// early prediction still carries the step past the kink instead of leaving a sliver.
const OVERSHOOT_FRACTION: f64 = 1e-3;

/// The longest step (s) from the observation `o` that does not straddle a kink of the
/// atmosphere by more than a sliver; infinite when the integrator's proposed step reaches none.
pub(crate) fn kink_step_cap_s(
    world: &World,
    form: Formulation,
    o: &Observation,
    ig: &Integrator,
) -> f64 {
    let kinks = world.atmosphere.kink_altitudes_m();
    let Some(h) = ig.proposed_step_s() else {
        return f64::INFINITY;
    };
    if kinks.is_empty() {
        return f64::INFINITY;
    }
    let s = &o.state;
    let (sg, cg) = s.flight_path_rad.dsin_cos();
    let rate = s.speed_m_s * sg;
    // The altitude's acceleration from the state's derivative where it is (V̇, γ̇) at hand.
    let accel = match (form, ig.derivative_at(o.t_s)) {
        (Formulation::Spherical | Formulation::Flat | Formulation::HeldPath { .. }, Some(f)) => {
            f[3] * sg + s.speed_m_s * cg * f[4]
        }
        _ => 0.0,
    };
    let target = if rate < 0.0 {
        kinks.iter().rev().find(|&&k| k < o.alt_m)
    } else if rate > 0.0 {
        kinks.iter().find(|&&k| k > o.alt_m)
    } else {
        None
    };
    let Some(&k) = target else {
        return f64::INFINITY;
    };
    match time_to_altitude_s(k - o.alt_m, rate, accel) {
        Some(t) if t < h && t > NEGLIGIBLE_FRACTION * h => t * (1.0 + OVERSHOOT_FRACTION),
        _ => f64::INFINITY,
    }
}

/// The longest step (s) from `t_s` that does not cross a corner of a schedule in time (a bank
/// or pitch table, the closed loop's bank slew in configuration `cfg`);
/// infinite when the integrator's proposed step reaches none.
pub(crate) fn schedule_step_cap_s(
    world: &World,
    cfg: &Configuration,
    t_s: f64,
    ig: &Integrator,
) -> f64 {
    let Some(h) = ig.proposed_step_s() else {
        return f64::INFINITY;
    };
    // A corner the last step ended on, to rounding, is behind.
    let passed = t_s + 1e-9 * t_s.abs().max(1.0);
    let next_after = |times: &mut dyn Iterator<Item = f64>| {
        times.filter(|&x| x > passed).fold(f64::INFINITY, f64::min)
    };
    let mut next = f64::INFINITY;
    if let Bank::ByTime(s) = &world.vehicle.bank {
        next = next.min(next_after(&mut s.x.iter().copied()));
    }
    if let Bank::Guided { .. } = &world.vehicle.bank {
        next = next.min(next_after(&mut cfg.guidance.slew.corners_s().into_iter()));
    }
    if let Some(LowerGuidance::PitchTable { points, .. }) =
        world.ascent.as_ref().map(|a| &a.guidance.lower)
    {
        next = next.min(next_after(&mut points.iter().map(|p| p.0)));
    }
    if next - t_s < h {
        next - t_s
    } else {
        f64::INFINITY
    }
}

/// The first time t > 0 at which d = v t + a t²/2 (the motion's direction), if any.
fn time_to_altitude_s(d: f64, v: f64, a: f64) -> Option<f64> {
    let disc = v * v + 2.0 * a * d;
    if disc < 0.0 || v == 0.0 {
        return None;
    }
    // The root reached moving along v, in the form that does not cancel.
    let t = 2.0 * d / (v + v.signum() * disc.sqrt());
    (t.is_finite() && t > 0.0).then_some(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_crossing_time_solves_the_quadratic() {
        // Falling at 100 m/s, decelerating at 20 m/s²: the fall stops after 250 m, so 300 m
        // down is never reached (10 t² − 100 t + 300 has no real root).
        assert_eq!(time_to_altitude_s(-300.0, -100.0, 20.0), None);
        // 100 m down at 100 m/s with 20 m/s² upwards: 10 t² − 100 t + 100 = 0, t = 5 − √15.
        let t = time_to_altitude_s(-100.0, -100.0, 20.0).unwrap();
        assert!((t - (5.0 - 15f64.sqrt())).abs() < 1e-12, "{t}");
        // Without acceleration: d / v.
        assert_eq!(time_to_altitude_s(50.0, 10.0, 0.0), Some(5.0));
        // Moving away from the altitude: never.
        assert_eq!(time_to_altitude_s(50.0, -10.0, 0.0), None);
    }
}
