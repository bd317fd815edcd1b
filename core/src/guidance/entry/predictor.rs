//! The predictor of the numerical guidance laws: a fast, coarse propagation of the same
//! equations of motion ([`World::derivative_in`], the spherical form of the model world: its
//! planet, rotation, gravity, atmosphere and aerodynamics) from the navigated state to the
//! law's end condition, by classical fourth-order Runge–Kutta at a fixed step, the bank held
//! over each step at the profile's value at its start. The end is located by linear
//! interpolation within the last step. Climbing where the drag is small (out of an aerocapture
//! pass, or a skip) the flight is nearly Keplerian and the step grows, as √(D₀ / D) with
//! D₀ = [`FULL_STEP_DRAG_M_S2`], to at most [`MAX_STEP_GROWTH`] steps.
//!
//! The atmosphere's density estimate K (ρ_sensed / ρ_model, [`super::density_filter`]) enters
//! through the mass: the lift and drag accelerations are ρ V² S C / (2 m), so flying the
//! model's density with the mass m / K gives exactly the accelerations of the density K ρ
//! (gravity does not depend on the mass, and an entry burns no propellant).

use crate::configuration::Configuration;
use crate::dynamics::Formulation;
use crate::guidance::entry::slew::BankSlew;
use crate::state::SphericalState;
use crate::world::World;

/// Above this drag (m/s²) the predictor takes its set step.
pub const FULL_STEP_DRAG_M_S2: f64 = 1.0;

/// The largest growth of the step where the drag is small.
pub const MAX_STEP_GROWTH: f64 = 30.0;

/// Where a prediction stops.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Until {
    /// The planet-relative speed falls to this (m/s): a target condition.
    Speed(f64),
    /// The vehicle climbs out through this radius (m), or its inertial specific energy falls
    /// to `min_energy_j_kg` (it can no longer leave: it falls in).
    Exit {
        /// The atmosphere's edge, the entry interface (m from the centre).
        radius_m: f64,
        /// The energy below which no exit is possible (J/kg): −μ / r_EI.
        min_energy_j_kg: f64,
    },
}

/// How a prediction ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PredictionEnd {
    /// The end condition was met.
    Reached,
    /// The speed never fell that far: the vehicle left the atmosphere, or ran out of time.
    TimeLimit,
    /// It reached the ground first.
    Ground,
    /// (Exit) Its energy fell below the exit energy: it falls in.
    FellIn,
}

/// A predicted end state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prediction {
    /// The state there (its mass the predictor's m / K).
    pub state: SphericalState,
    /// The time there (s).
    pub t_s: f64,
    /// Why it ended.
    pub end: PredictionEnd,
    /// Right-hand sides evaluated.
    pub evaluations: u32,
}

/// The predictor's settings (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Predictor {
    /// The fixed step (s).
    pub step_s: f64,
    /// The longest flight predicted (s).
    pub max_time_s: f64,
}

/// The inertial specific orbital energy V_I²/2 − μ/r (J/kg) of a planet-relative state in
/// `world` (the planet's rotation added to the velocity where the model rotates).
pub fn inertial_energy_j_kg(world: &World, s: &SphericalState) -> f64 {
    let v = s.inertial_velocity(world.omega_rad_s()).speed_m_s;
    0.5 * v * v - world.planet.mu_m3_s2 / s.r_m
}

impl Predictor {
    /// Flies `model` from `start` at time `t0_s` with the density estimate `density_ratio`
    /// (K > 0) and the bank `bank_rad(state)` until `until`.
    pub fn fly(
        &self,
        model: &World,
        t0_s: f64,
        start: &SphericalState,
        density_ratio: f64,
        bank_rad: &dyn Fn(&SphericalState) -> f64,
        until: Until,
    ) -> Prediction {
        let f = Formulation::Spherical;
        let mut s0 = *start;
        s0.mass_kg /= density_ratio;
        let mut y = s0.to_vector();
        let mut t = t0_s;
        let mut cfg = Configuration::default();
        let mut evaluations = 0u32;
        // The signed distance to the end condition: crossing zero ends the flight.
        let gap = |s: &SphericalState| match until {
            Until::Speed(v) => s.speed_m_s - v,
            Until::Exit { radius_m, .. } => {
                if s.flight_path_rad > 0.0 {
                    radius_m - s.r_m
                } else {
                    f64::INFINITY
                }
            }
        };
        let ground_r = model.planet.radius_m + model.terrain_altitude_m;
        let mut prev = SphericalState::from_vector(&y);
        let mut g_prev = gap(&prev);
        if g_prev <= 0.0 {
            return Prediction {
                state: prev,
                t_s: t,
                end: PredictionEnd::Reached,
                evaluations,
            };
        }
        while t - t0_s < self.max_time_s {
            cfg.guidance.slew = BankSlew::hold(t, bank_rad(&prev));
            // The first stage's flight conditions give the drag that sets the step.
            let (k1, conditions) = model.derivative_and_conditions(f, &cfg, t, &y);
            let drag = conditions.map_or(f64::INFINITY, |c| c.drag_m_s2);
            let h = self.step_s
                * if drag >= FULL_STEP_DRAG_M_S2 || prev.flight_path_rad <= 0.0 {
                    1.0
                } else {
                    (FULL_STEP_DRAG_M_S2 / drag).sqrt().min(MAX_STEP_GROWTH)
                };
            let k2 = model.derivative_in(f, &cfg, t + 0.5 * h, &(y + k1 * (0.5 * h)));
            let k3 = model.derivative_in(f, &cfg, t + 0.5 * h, &(y + k2 * (0.5 * h)));
            let k4 = model.derivative_in(f, &cfg, t + h, &(y + k3 * h));
            evaluations += 4;
            let y1 = y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
            let s1 = SphericalState::from_vector(&y1);
            let g1 = gap(&s1);
            let lerp = |frac: f64| {
                let yf = y + (y1 - y) * frac;
                (SphericalState::from_vector(&yf), t + frac * h)
            };
            if g1 <= 0.0 {
                let frac = if g_prev.is_finite() {
                    (g_prev / (g_prev - g1)).clamp(0.0, 1.0)
                } else {
                    1.0
                };
                let (state, t_s) = lerp(frac);
                return Prediction {
                    state,
                    t_s,
                    end: PredictionEnd::Reached,
                    evaluations,
                };
            }
            if s1.r_m <= ground_r {
                let frac = ((prev.r_m - ground_r) / (prev.r_m - s1.r_m)).clamp(0.0, 1.0);
                let (state, t_s) = lerp(frac);
                return Prediction {
                    state,
                    t_s,
                    end: PredictionEnd::Ground,
                    evaluations,
                };
            }
            if let Until::Exit {
                min_energy_j_kg, ..
            } = until
                && inertial_energy_j_kg(model, &s1) <= min_energy_j_kg
            {
                return Prediction {
                    state: s1,
                    t_s: t + h,
                    end: PredictionEnd::FellIn,
                    evaluations,
                };
            }
            y = y1;
            t += h;
            prev = s1;
            g_prev = g1;
        }
        Prediction {
            state: prev,
            t_s: t,
            end: PredictionEnd::TimeLimit,
            evaluations,
        }
    }
}

/// A root of the increasing `f` on `[lo, hi]` by a safeguarded secant method from `x0` with
/// the slope `slope0` (df/dx > 0) of the previous solve: each secant step uses the last
/// positive slope measured (a non-positive one, across a jump of `f`, is not trusted), and once
/// two points bracket the root a step that leaves the bracket is replaced by its midpoint. At
/// most `max_iterations` evaluations of `f`, stopping once |f| ≤ `tolerance`. Returns the best
/// point (the smallest |f|), its value, and the slope for the next solve. At a bound where `f`
/// keeps its sign the bound is returned (the law saturates).
pub fn secant(
    f: &mut dyn FnMut(f64) -> f64,
    (x0, slope0): (f64, f64),
    (lo, hi): (f64, f64),
    tolerance: f64,
    max_iterations: u32,
) -> (f64, f64, f64) {
    let mut x = x0.clamp(lo, hi);
    let mut fx = f(x);
    let mut best = (x, fx);
    let mut slope = if slope0 > 0.0 && slope0.is_finite() {
        slope0
    } else {
        1.0
    };
    // The bracket: the largest x known below the root (f < 0), the smallest above (f > 0).
    let (mut below, mut above) = (lo, hi);
    let mut bracket = (false, false);
    let note = |x: f64, fx: f64, below: &mut f64, above: &mut f64, b: &mut (bool, bool)| {
        if fx < 0.0 && x >= *below {
            *below = x;
            b.0 = true;
        } else if fx > 0.0 && x <= *above {
            *above = x;
            b.1 = true;
        }
    };
    note(x, fx, &mut below, &mut above, &mut bracket);
    for _ in 1..max_iterations {
        if fx.abs() <= tolerance || !fx.is_finite() {
            break;
        }
        if (x == hi && fx < 0.0) || (x == lo && fx > 0.0) {
            // The root lies beyond the bound: saturated.
            break;
        }
        let mut x1 = (x - fx / slope).clamp(lo, hi);
        if bracket.0 && bracket.1 && !(x1 > below && x1 < above) {
            x1 = 0.5 * (below + above);
        }
        if x1 == x {
            break;
        }
        let f1 = f(x1);
        if f1.is_finite() {
            let s = (f1 - fx) / (x1 - x);
            if s > 0.0 && s.is_finite() {
                slope = s;
            }
            note(x1, f1, &mut below, &mut above, &mut bracket);
        }
        x = x1;
        fx = f1;
        if fx.abs() < best.1.abs() {
            best = (x, fx);
        }
    }
    (best.0, best.1, slope)
}
