//! Integrators: fixed-step classical Runge–Kutta (RK4) and the adaptive Dormand–Prince 5(4)
//! pair with error control and its continuous (dense) output.
//!
//! Dormand–Prince coefficients: J. R. Dormand & P. J. Prince, "A family of embedded Runge–Kutta
//! formulae", J. Comp. Appl. Math. 6 (1980); the dense-output coefficients and the step-size
//! controller follow Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I*,
//! 2nd ed., §II.4–II.6 (their code DOPRI5).

use super::state::{STATE_DIM, StateVector};
use crate::math::DetMath;

/// Which integrator, with its settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// Classical fourth-order Runge–Kutta with a fixed step (s); dense output by cubic Hermite
    /// interpolation.
    Rk4 {
        /// Step (s).
        step_s: f64,
    },
    /// Adaptive Dormand–Prince 5(4) with relative tolerance `rtol` (absolute tolerances are
    /// `rtol` times a typical magnitude of each variable) and a largest step `max_step_s` (s).
    DormandPrince {
        /// Relative tolerance.
        rtol: f64,
        /// Largest step (s).
        max_step_s: f64,
    },
}

impl Method {
    /// The same method with relative tolerance `rtol` (RK4, which has none, unchanged).
    pub fn with_rtol(self, rtol: f64) -> Self {
        match self {
            Self::DormandPrince { max_step_s, .. } => Self::DormandPrince { rtol, max_step_s },
            Self::Rk4 { .. } => self,
        }
    }
}

/// The equations an integrator steps, dy/dt = f(t, y). Every closure `Fn(t, &y) -> dy/dt` is
/// one; a caller that wants what the right-hand side computes at a step's end (the last stage
/// of RK4 and of Dormand–Prince is f at the new state, first-same-as-last) implements
/// [`RightHandSide::at_step_end`] to keep it.
pub trait RightHandSide {
    /// f(t_s, y) (units of y per second).
    fn at(&self, t_s: f64, y: &StateVector) -> StateVector;
    /// f at a step's end (t_s, y) = (t + h, y₁): the same value as [`RightHandSide::at`].
    fn at_step_end(&self, t_s: f64, y: &StateVector) -> StateVector {
        self.at(t_s, y)
    }
}

impl<F: Fn(f64, &StateVector) -> StateVector> RightHandSide for F {
    fn at(&self, t_s: f64, y: &StateVector) -> StateVector {
        self(t_s, y)
    }
}

/// Why an integration step could not be taken.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IntegrationError {
    /// The error controller shrank the step below what the time resolution allows.
    #[error(
        "step size underflow at t = {t_s} s (h = {h_s:e} s): the equations are too stiff or singular here"
    )]
    StepSizeUnderflow {
        /// Time (s).
        t_s: f64,
        /// Last tried step (s).
        h_s: f64,
    },
    /// The right-hand side produced NaN or infinity.
    #[error("the equations of motion produced a non-finite value at t = {t_s} s")]
    NonFinite {
        /// Time (s).
        t_s: f64,
    },
}

/// Continuous output over one step.
#[derive(Debug, Clone, PartialEq)]
pub enum Dense {
    /// Dormand–Prince: y(t0 + θh) = c0 + θ(c1 + (1−θ)(c2 + θ(c3 + (1−θ)c4))).
    DormandPrince([StateVector; 5]),
    /// Cubic Hermite through (y0, f0) and (y1, f1), scaled by h.
    Hermite {
        /// y0.
        y0: StateVector,
        /// y1.
        y1: StateVector,
        /// h f(t0, y0).
        hf0: StateVector,
        /// h f(t1, y1).
        hf1: StateVector,
    },
}

/// One accepted step from `t0_s` to `t0_s + h_s`.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// Start time (s).
    pub t0_s: f64,
    /// Step length (s).
    pub h_s: f64,
    /// State at the start.
    pub y0: StateVector,
    /// State at the end.
    pub y1: StateVector,
    /// Continuous output.
    pub dense: Dense,
}

impl Step {
    /// End time (s).
    pub fn t1_s(&self) -> f64 {
        self.t0_s + self.h_s
    }

    /// The continuous output's slopes dy/dt at the start and at the end of the step (per
    /// second): the derivatives the method evaluated there (Dormand–Prince's dense output and
    /// the Hermite cubic both match them).
    pub fn end_slopes(&self) -> (StateVector, StateVector) {
        let (hf0, hf1) = match &self.dense {
            // y(θ) = c0 + θ c1 + θ(1−θ)(c2 + θ(c3 + (1−θ) c4)): y'(0) = c1 + c2, y'(1) = c1 − c2 − c3.
            Dense::DormandPrince(c) => (c[1] + c[2], c[1] - c[2] - c[3]),
            Dense::Hermite { hf0, hf1, .. } => (*hf0, *hf1),
        };
        (hf0 / self.h_s, hf1 / self.h_s)
    }

    /// This step and the `next` one (which starts where this one ends) as one step whose
    /// continuous output is the cubic Hermite through the outer ends' states and slopes: what
    /// a long run keeps when it thins its record (exact at the ends, O(h⁴) between them).
    pub fn joined(&self, next: &Step) -> Step {
        let h_s = next.t1_s() - self.t0_s;
        let (f0, _) = self.end_slopes();
        let (_, f1) = next.end_slopes();
        Step {
            t0_s: self.t0_s,
            h_s,
            y0: self.y0,
            y1: next.y1,
            dense: Dense::Hermite {
                y0: self.y0,
                y1: next.y1,
                hf0: f0 * h_s,
                hf1: f1 * h_s,
            },
        }
    }

    /// State at time `t_s` within the step (continuous output).
    pub fn at(&self, t_s: f64) -> StateVector {
        let th = (t_s - self.t0_s) / self.h_s;
        let th1 = 1.0 - th;
        match &self.dense {
            Dense::DormandPrince(c) => c[0] + (c[1] + (c[2] + (c[3] + c[4] * th1) * th) * th1) * th,
            Dense::Hermite { y0, y1, hf0, hf1 } => {
                let h00 = (1.0 + 2.0 * th) * th1 * th1;
                let h10 = th * th1 * th1;
                let h01 = th * th * (3.0 - 2.0 * th);
                let h11 = -th * th * th1;
                y0 * h00 + hf0 * h10 + y1 * h01 + hf1 * h11
            }
        }
    }
}

// Dormand–Prince 5(4) tableau.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error estimate: 5th-order weights minus the embedded 4th-order ones.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Hairer's DOPRI5, CONTD5).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// A stepping integrator; it keeps the step size and the first stage between steps.
#[derive(Debug, Clone)]
pub struct Integrator {
    method: Method,
    /// Typical magnitude of each state variable; absolute tolerance = rtol × scale.
    scale: StateVector,
    h_s: Option<f64>,
    /// f(t, y) at the start of the next step (first-same-as-last), if known.
    f_next: Option<(f64, StateVector)>,
    /// Number of right-hand-side evaluations so far.
    pub evaluations: usize,
    /// Multiplies the method's largest step (1 by default).
    step_cap_scale: f64,
}

impl Integrator {
    /// A new integrator with per-variable magnitudes `scale` for the absolute tolerances.
    pub fn new(method: Method, scale: StateVector) -> Self {
        Self {
            method,
            scale,
            h_s: None,
            f_next: None,
            evaluations: 0,
            step_cap_scale: 1.0,
        }
    }

    /// Multiplies the adaptive method's largest step by `k` (> 0) from the next step on: a
    /// smooth, slow phase (the quasi-steady descent) need not be cut into the entry's steps.
    pub fn set_step_cap_scale(&mut self, k: f64) {
        self.step_cap_scale = k;
    }

    /// The step the controller proposes next (s), once a step has been taken (adaptive only).
    pub fn proposed_step_s(&self) -> Option<f64> {
        match self.method {
            Method::DormandPrince { .. } => self.h_s,
            Method::Rk4 { .. } => None,
        }
    }

    /// f(t, y) at the start of the next step if the last step left it (first-same-as-last) and
    /// it is at `t_s`.
    pub fn derivative_at(&self, t_s: f64) -> Option<StateVector> {
        self.f_next.filter(|(t, _)| *t == t_s).map(|(_, f)| f)
    }

    /// The method.
    pub fn method(&self) -> Method {
        self.method
    }

    /// Forgets the cached derivative (after the state or the equations change discontinuously).
    pub fn reset(&mut self, scale: StateVector) {
        self.scale = scale;
        self.f_next = None;
    }

    fn eval<F: RightHandSide + ?Sized>(&mut self, f: &F, t: f64, y: &StateVector) -> StateVector {
        self.evaluations += 1;
        f.at(t, y)
    }

    /// [`Self::eval`] at a step's end: the last stage, f(t + h, y₁).
    fn eval_end<F: RightHandSide + ?Sized>(
        &mut self,
        f: &F,
        t: f64,
        y: &StateVector,
    ) -> StateVector {
        self.evaluations += 1;
        f.at_step_end(t, y)
    }

    fn first_derivative<F: RightHandSide + ?Sized>(
        &mut self,
        f: &F,
        t: f64,
        y: &StateVector,
    ) -> StateVector {
        match self.f_next {
            Some((tc, fc)) if tc == t => fc,
            _ => self.eval(f, t, y),
        }
    }

    /// Takes one accepted step from (`t`, `y`), no longer than `h_max_s`.
    pub fn step<F: RightHandSide + ?Sized>(
        &mut self,
        f: &F,
        t: f64,
        y: &StateVector,
        h_max_s: f64,
    ) -> Result<Step, IntegrationError> {
        let k1 = self.first_derivative(f, t, y);
        if !all_finite(&k1) {
            return Err(IntegrationError::NonFinite { t_s: t });
        }
        match self.method {
            Method::Rk4 { step_s } => {
                let h = step_s.min(h_max_s);
                let y1 = self.rk4(f, t, y, &k1, h);
                let f1 = self.eval_end(f, t + h, &y1);
                if !all_finite(&y1) || !all_finite(&f1) {
                    return Err(IntegrationError::NonFinite { t_s: t });
                }
                self.f_next = Some((t + h, f1));
                Ok(Step {
                    t0_s: t,
                    h_s: h,
                    y0: *y,
                    y1,
                    dense: Dense::Hermite {
                        y0: *y,
                        y1,
                        hf0: k1 * h,
                        hf1: f1 * h,
                    },
                })
            }
            Method::DormandPrince { rtol, max_step_s } => {
                let h_cap = (max_step_s * self.step_cap_scale).min(h_max_s);
                let mut h = match self.h_s {
                    Some(h) => h,
                    None => self.initial_step(f, t, y, &k1, rtol, h_cap),
                }
                .min(h_cap);
                loop {
                    let (y1, k7, err, rcont5) = self.dopri_stages(f, t, y, &k1, h, rtol);
                    if err <= 1.0 {
                        // Accept; Hairer's controller with safety 0.9, growth ≤ 10.
                        let fac = (0.9 * (-0.2 * err.max(1e-10).dln()).dexp()).clamp(0.2, 10.0);
                        self.h_s = Some(h * fac);
                        self.f_next = Some((t + h, k7));
                        let c1 = y1 - y;
                        let c2 = k1 * h - c1;
                        let c3 = c1 - k7 * h - c2;
                        return Ok(Step {
                            t0_s: t,
                            h_s: h,
                            y0: *y,
                            y1,
                            dense: Dense::DormandPrince([*y, c1, c2, c3, rcont5]),
                        });
                    }
                    let fac = if err.is_finite() {
                        (0.9 * (-0.2 * err.dln()).dexp()).clamp(0.2, 1.0)
                    } else {
                        0.25
                    };
                    h *= fac;
                    if h < 1e-13 * t.abs().max(1.0) {
                        return Err(IntegrationError::StepSizeUnderflow { t_s: t, h_s: h });
                    }
                }
            }
        }
    }

    /// The state after exactly `h` seconds from (`t`, `y`) by the method's formula, without
    /// error control (for landing on an event time inside an accepted step).
    pub fn exact_step<F: RightHandSide + ?Sized>(
        &mut self,
        f: &F,
        t: f64,
        y: &StateVector,
        h: f64,
    ) -> StateVector {
        let k1 = self.first_derivative(f, t, y);
        match self.method {
            Method::Rk4 { .. } => self.rk4(f, t, y, &k1, h),
            Method::DormandPrince { rtol, .. } => self.dopri_stages(f, t, y, &k1, h, rtol).0,
        }
    }

    fn rk4<F: RightHandSide + ?Sized>(
        &mut self,
        f: &F,
        t: f64,
        y: &StateVector,
        k1: &StateVector,
        h: f64,
    ) -> StateVector {
        let k2 = self.eval(f, t + 0.5 * h, &(y + k1 * (0.5 * h)));
        let k3 = self.eval(f, t + 0.5 * h, &(y + k2 * (0.5 * h)));
        let k4 = self.eval(f, t + h, &(y + k3 * h));
        y + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0)
    }

    /// The six further stages of one Dormand–Prince step: returns (y1, f(t+h, y1), scaled error
    /// norm, the fifth dense-output coefficient).
    fn dopri_stages<F: RightHandSide + ?Sized>(
        &mut self,
        f: &F,
        t: f64,
        y: &StateVector,
        k1: &StateVector,
        h: f64,
        rtol: f64,
    ) -> (StateVector, StateVector, f64, StateVector) {
        let k2 = self.eval(f, t + C2 * h, &(y + k1 * (h * A21)));
        let k3 = self.eval(f, t + C3 * h, &(y + (k1 * A31 + k2 * A32) * h));
        let k4 = self.eval(f, t + C4 * h, &(y + (k1 * A41 + k2 * A42 + k3 * A43) * h));
        let k5 = self.eval(
            f,
            t + C5 * h,
            &(y + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * h),
        );
        let k6 = self.eval(
            f,
            t + h,
            &(y + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * h),
        );
        let y1 = y + (k1 * A71 + k3 * A73 + k4 * A74 + k5 * A75 + k6 * A76) * h;
        let k7 = self.eval_end(f, t + h, &y1);
        let e = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;
        let mut sum = 0.0;
        for i in 0..STATE_DIM {
            let tol = rtol * (self.scale[i] + y[i].abs().max(y1[i].abs()));
            sum += (e[i] / tol).powi(2);
        }
        let err = (sum / STATE_DIM as f64).sqrt();
        let err = if all_finite(&y1) && all_finite(&k7) {
            err
        } else {
            f64::INFINITY
        };
        let rcont5 = (k1 * D1 + k3 * D3 + k4 * D4 + k5 * D5 + k6 * D6 + k7 * D7) * h;
        (y1, k7, err, rcont5)
    }

    /// Starting step (Hairer et al., §II.4, "starting step size").
    fn initial_step<F: RightHandSide + ?Sized>(
        &mut self,
        f: &F,
        t: f64,
        y: &StateVector,
        f0: &StateVector,
        rtol: f64,
        h_cap: f64,
    ) -> f64 {
        let scale = self.scale;
        let w = |v: &StateVector| -> f64 {
            let mut s = 0.0;
            for i in 0..STATE_DIM {
                let sc = rtol * (scale[i] + y[i].abs());
                s += (v[i] / sc).powi(2);
            }
            (s / STATE_DIM as f64).sqrt()
        };
        let (d0, d1) = (w(y), w(f0));
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        }
        .min(h_cap);
        let y1 = y + f0 * h0;
        let f1 = self.eval(f, t + h0, &y1);
        let d2 = w(&(f1 - f0)) / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).dpowf(0.2)
        };
        (100.0 * h0).min(h1).min(h_cap)
    }
}

fn all_finite(v: &StateVector) -> bool {
    v.iter().all(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exp_decay(_t: f64, y: &StateVector) -> StateVector {
        -y
    }

    #[test]
    fn rk4_converges_at_fourth_order() {
        // y' = −y over [0, 1]: halving the step divides the error by ≈ 2⁴ = 16 (15–17).
        let errs: Vec<f64> = [0.1, 0.05]
            .iter()
            .map(|&h| {
                let mut ig = Integrator::new(Method::Rk4 { step_s: h }, StateVector::repeat(1.0));
                let (mut t, mut y) = (0.0, StateVector::repeat(1.0));
                while t < 1.0 - 1e-12 {
                    let s = ig.step(&exp_decay, t, &y, 1.0 - t).unwrap();
                    t = s.t1_s();
                    y = s.y1;
                }
                (y[0] - (-1.0f64).dexp()).abs()
            })
            .collect();
        let ratio = errs[0] / errs[1];
        assert!((15.0..17.0).contains(&ratio), "ratio {ratio}");
    }

    #[test]
    fn dopri_meets_its_tolerance_and_dense_output_is_accurate() {
        let mut ig = Integrator::new(
            Method::DormandPrince {
                rtol: 1e-10,
                max_step_s: 10.0,
            },
            StateVector::repeat(1.0),
        );
        let (mut t, mut y) = (0.0, StateVector::repeat(1.0));
        let mut worst_dense: f64 = 0.0;
        while t < 5.0 - 1e-12 {
            let s = ig.step(&exp_decay, t, &y, 5.0 - t).unwrap();
            let tm = s.t0_s + 0.37 * s.h_s;
            worst_dense = worst_dense.max((s.at(tm)[0] - (-tm).dexp()).abs());
            t = s.t1_s();
            y = s.y1;
        }
        // Global error of a 1e-10 controller over 5 time constants: below 1e-9.
        assert!((y[0] - (-5.0f64).dexp()).abs() < 1e-9);
        // The 4th-order continuous extension: below 1e-8 inside steps.
        assert!(worst_dense < 1e-8, "{worst_dense}");
    }

    #[test]
    fn the_end_slopes_are_the_derivatives_and_a_joined_step_is_a_fourth_order_cubic() {
        // y' = −y: the slopes at a step's ends are −y there (DP's dense output is built on
        // k1 and k7 = f(y1), to rounding); two steps joined give a Hermite cubic whose
        // midpoint error is h⁴/384 · |y⁗| for the joined length h.
        for method in [
            Method::Rk4 { step_s: 0.2 },
            Method::DormandPrince {
                rtol: 1e-12,
                max_step_s: 0.2,
            },
        ] {
            let mut ig = Integrator::new(method, StateVector::repeat(1.0));
            let y0 = StateVector::repeat(1.0);
            let a = ig.step(&exp_decay, 0.0, &y0, 0.2).unwrap();
            let b = ig
                .step(&exp_decay, a.t1_s(), &a.y1, 0.4 - a.t1_s())
                .unwrap();
            let (f0, f1) = a.end_slopes();
            assert!(
                (f0 + a.y0).amax() < 1e-14 && (f1 + a.y1).amax() < 1e-12,
                "{method:?}"
            );
            let j = a.joined(&b);
            assert_eq!((j.t0_s, j.y0, j.y1), (a.t0_s, a.y0, b.y1));
            let mid = 0.5 * (j.t0_s + j.t1_s());
            let bound = j.h_s.powi(4) / 384.0 + 1e-9;
            let err = (j.at(mid)[0] - (-mid).dexp()).abs();
            assert!(
                err < bound && err > 0.1 * j.h_s.powi(4) / 384.0,
                "{method:?}: {err}"
            );
        }
    }
}
