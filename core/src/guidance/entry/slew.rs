//! The bank angle the vehicle flies between two guidance cycles: a time-optimal slew from the
//! achieved angle and rate to the commanded angle under a rate limit and an acceleration limit
//! (bang–coast–bang), then held. A reversal goes through zero (lift up), as MSL's and Apollo's
//! did, and takes time: at 20°/s and 5°/s², ±60° → ∓60° takes about 10 s.

/// One phase of a slew: from `t0_s`, σ = σ0 + ω0 τ + α τ²/2.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Phase {
    t0_s: f64,
    sigma0_rad: f64,
    rate0_rad_s: f64,
    accel_rad_s2: f64,
}

impl Phase {
    fn at(&self, t_s: f64) -> (f64, f64) {
        let tau = t_s - self.t0_s;
        (
            self.sigma0_rad + self.rate0_rad_s * tau + 0.5 * self.accel_rad_s2 * tau * tau,
            self.rate0_rad_s + self.accel_rad_s2 * tau,
        )
    }
}

/// A planned bank slew (SI): accelerate, coast at the rate limit, decelerate, hold. A small
/// value carried by the configuration of every integration step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BankSlew {
    /// The accelerate, coast and decelerate phases, then the hold (a phase of zero rate).
    phases: [Phase; 4],
}

impl BankSlew {
    /// Holds `sigma_rad` from time `t_s` on.
    pub fn hold(t_s: f64, sigma_rad: f64) -> Self {
        let p = Phase {
            t0_s: t_s,
            sigma0_rad: sigma_rad,
            ..Phase::default()
        };
        Self { phases: [p; 4] }
    }

    /// The time-optimal slew from angle `sigma0_rad` turning at `rate0_rad_s` at time `t_s` to
    /// `target_rad`, at most `max_rate_rad_s` and `max_accel_rad_s2` (both > 0; the start
    /// rate within the rate limit).
    pub fn plan(
        t_s: f64,
        sigma0_rad: f64,
        rate0_rad_s: f64,
        target_rad: f64,
        max_rate_rad_s: f64,
        max_accel_rad_s2: f64,
    ) -> Self {
        let (a, w, w0) = (max_accel_rad_s2, max_rate_rad_s, rate0_rad_s);
        let delta = target_rad - sigma0_rad;
        // Where it would come to rest decelerating at once.
        let stop = w0 * w0.abs() / (2.0 * a);
        let mut d = (delta - stop).signum();
        if delta - stop == 0.0 {
            if w0 == 0.0 {
                return Self::hold(t_s, sigma0_rad);
            }
            d = w0.signum();
        }
        // Peak rate: the limit if a coast fits, else the triangle's.
        let coast_at_limit = delta - d * (2.0 * w * w - w0 * w0) / (2.0 * a);
        let (peak, coast_s) = if d * coast_at_limit >= 0.0 {
            (d * w, coast_at_limit.abs() / w)
        } else {
            (
                d * ((2.0 * a * d * delta + w0 * w0) / 2.0).max(0.0).sqrt(),
                0.0,
            )
        };
        let t1 = ((peak - w0) / (d * a)).max(0.0);
        let t3 = peak.abs() / a;
        let p0 = Phase {
            t0_s: t_s,
            sigma0_rad,
            rate0_rad_s: w0,
            accel_rad_s2: d * a,
        };
        let (s1, _) = p0.at(t_s + t1);
        let p1 = Phase {
            t0_s: t_s + t1,
            sigma0_rad: s1,
            rate0_rad_s: peak,
            accel_rad_s2: 0.0,
        };
        let (s2, _) = p1.at(t_s + t1 + coast_s);
        let p2 = Phase {
            t0_s: t_s + t1 + coast_s,
            sigma0_rad: s2,
            rate0_rad_s: peak,
            accel_rad_s2: -d * a,
        };
        let p3 = Phase {
            t0_s: t_s + t1 + coast_s + t3,
            sigma0_rad: target_rad,
            ..Phase::default()
        };
        Self {
            phases: [p0, p1, p2, p3],
        }
    }

    fn phase(&self, t_s: f64) -> &Phase {
        let p = &self.phases;
        if t_s >= p[3].t0_s {
            &p[3]
        } else if t_s >= p[2].t0_s {
            &p[2]
        } else if t_s >= p[1].t0_s {
            &p[1]
        } else {
            &p[0]
        }
    }

    /// The bank angle σ (rad) at time `t_s`.
    #[inline]
    pub fn angle_rad(&self, t_s: f64) -> f64 {
        self.phase(t_s).at(t_s).0
    }

    /// The bank angle σ (rad) and its rate (rad/s) at time `t_s`.
    pub fn angle_and_rate(&self, t_s: f64) -> (f64, f64) {
        self.phase(t_s).at(t_s)
    }

    /// The angle the slew ends holding (rad).
    pub fn target_rad(&self) -> f64 {
        self.phases[3].sigma0_rad
    }

    /// The times (s) where the angle's second derivative jumps: the phase boundaries, for the
    /// integrator to end its steps on.
    pub fn corners_s(&self) -> [f64; 3] {
        [
            self.phases[1].t0_s,
            self.phases[2].t0_s,
            self.phases[3].t0_s,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Samples a slew finely and returns the largest |rate| and |acceleration| seen, and the
    /// angle at the end.
    fn envelope(s: &BankSlew, t0: f64, t1: f64) -> (f64, f64, f64) {
        let n = 20_000;
        let dt = (t1 - t0) / n as f64;
        let (mut wmax, mut amax) = (0.0f64, 0.0f64);
        let mut prev = s.angle_and_rate(t0).1;
        for i in 1..=n {
            let (_, w) = s.angle_and_rate(t0 + i as f64 * dt);
            wmax = wmax.max(w.abs());
            amax = amax.max(((w - prev) / dt).abs());
            prev = w;
        }
        (wmax, amax, s.angle_rad(t1))
    }

    #[test]
    fn a_reversal_reaches_the_rate_limit_and_ends_at_rest_on_the_command() {
        let (w, a) = (20f64.to_radians(), 5f64.to_radians());
        let s = BankSlew::plan(0.0, 60f64.to_radians(), 0.0, -60f64.to_radians(), w, a);
        let (wmax, amax, end) = envelope(&s, 0.0, 30.0);
        assert!(wmax <= w * (1.0 + 1e-12), "{wmax}");
        assert!(amax <= a * (1.0 + 1e-6), "{amax}");
        assert!((end + 60f64.to_radians()).abs() < 1e-12);
        // 120° at 20°/s with 4 s ramps at each end: 4 + 2 + 4 = 10 s (the coast covers 40°).
        assert!(
            (s.corners_s()[2] - 10.0).abs() < 1e-12,
            "{:?}",
            s.corners_s()
        );
        // The angle is continuous across the phases.
        for c in s.corners_s() {
            let (l, r) = (s.angle_rad(c - 1e-9), s.angle_rad(c + 1e-9));
            assert!((l - r).abs() < 1e-8);
        }
    }

    #[test]
    fn a_short_slew_is_a_triangle_and_a_moving_start_is_braked() {
        let (w, a) = (20f64.to_radians(), 5f64.to_radians());
        // 5°: no room to reach 20°/s (that takes 40° of ramps): peak √(a Δ) = 5°/s.
        let s = BankSlew::plan(0.0, 0.0, 0.0, 5f64.to_radians(), w, a);
        let (wmax, _, end) = envelope(&s, 0.0, 10.0);
        assert!((wmax - 5f64.to_radians()).abs() < 1e-3 * w, "{wmax}");
        assert!((end - 5f64.to_radians()).abs() < 1e-12);
        // Turning at 20°/s towards a command 10° ahead: it cannot stop in time (40° needed),
        // overshoots and comes back, within the limits, ending on the command.
        let s = BankSlew::plan(0.0, 0.0, w, 10f64.to_radians(), w, a);
        let (wmax, amax, end) = envelope(&s, 0.0, 40.0);
        assert!(wmax <= w * (1.0 + 1e-9) && amax <= a * (1.0 + 1e-6));
        assert!((end - 10f64.to_radians()).abs() < 1e-9, "{end}");
        // A hold stays put.
        let h = BankSlew::hold(3.0, 0.5);
        assert_eq!(h.angle_and_rate(100.0), (0.5, 0.0));
    }
}
