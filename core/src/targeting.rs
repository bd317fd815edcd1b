//! Targeting by shooting: the inputs `x` (each within its bounds) whose outputs `y(x)` meet
//! their targets `y*`, by Newton's method on the residual scaled by each target's tolerance,
//! r = (y − y*) / tol, with
//!
//! - a forward-difference Jacobian (one flight per input, the step 1e-6 of the input's size,
//!   taken inwards at a bound),
//! - the least-squares, minimum-norm step of J δx = −r (SVD: as many targets as inputs, fewer,
//!   or more),
//! - the step kept inside the bounds (each input clamped to its bound) and halved until the
//!   largest scaled residual falls (at most [`HALVINGS`] times): when no halving helps, the
//!   target is out of reach from here, and the closest run found is the answer.
//!
//! The flights are the caller's (`eval`): the command line edits the scenario text by key and
//! flies it, reading the outputs from the summary; a flight that fails (an input refused, an
//! output missing from that run) stops the search with its message.

use nalgebra::{DMatrix, DVector};

/// The most times a step is halved before the search gives up.
pub const HALVINGS: usize = 6;

/// Relative size of the forward-difference step.
pub const FD_STEP: f64 = 1e-6;

/// A flight of the search: the inputs in, the outputs (in the targets' order) out, or why not.
pub type Flight<'a> = dyn FnMut(&[f64]) -> Result<Vec<f64>, String> + 'a;

/// The search's inputs: bounds and targets.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// The lower bound of each input (included).
    pub lo: Vec<f64>,
    /// The upper bound of each input (included).
    pub hi: Vec<f64>,
    /// The target of each output.
    pub targets: Vec<f64>,
    /// How close each output must come to its target (> 0, the output's unit).
    pub tolerances: Vec<f64>,
    /// The most Newton iterations.
    pub max_iterations: usize,
}

/// One point of the search: the inputs, the outputs, and the largest |y − y*| / tol.
#[derive(Debug, Clone, PartialEq)]
pub struct Iteration {
    /// The inputs.
    pub x: Vec<f64>,
    /// The outputs.
    pub y: Vec<f64>,
    /// The largest scaled residual (≤ 1: every target met).
    pub residual: f64,
}

/// Why the search stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// Every output within its tolerance.
    Converged,
    /// No step (halved down to 1/2⁶) brought the outputs closer: out of reach from here (an
    /// input at its bound, or the targets not reachable together).
    Stalled,
    /// The iteration limit.
    IterationLimit,
}

impl Stop {
    /// Its identifier in the JSON (`converged`, `stalled`, `iteration-limit`).
    pub fn id(self) -> &'static str {
        match self {
            Self::Converged => "converged",
            Self::Stalled => "stalled",
            Self::IterationLimit => "iteration-limit",
        }
    }
}

/// The search: every accepted iterate (the first is the start), the flights flown, why it
/// stopped; the last iterate is the closest found.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// The accepted iterates, the start first.
    pub iterations: Vec<Iteration>,
    /// Flights flown, the Jacobians' and the rejected steps' included.
    pub flights: usize,
    /// Why it stopped.
    pub stop: Stop,
}

impl Solution {
    /// The closest point found (the last accepted iterate).
    pub fn best(&self) -> &Iteration {
        // The search records the start before anything else: never empty.
        &self.iterations[self.iterations.len() - 1]
    }
}

fn residual(y: &[f64], p: &Problem) -> (DVector<f64>, f64) {
    let r = DVector::from_iterator(
        y.len(),
        y.iter()
            .zip(&p.targets)
            .zip(&p.tolerances)
            .map(|((y, t), tol)| (y - t) / tol),
    );
    let worst = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    (r, worst)
}

/// Searches from `x0` (clamped into the bounds); `eval` flies the inputs and returns the
/// outputs, in the order of the targets, or why it cannot.
pub fn solve(
    x0: &[f64],
    p: &Problem,
    eval: &mut Flight<'_>,
) -> Result<Solution, String> {
    let n = x0.len();
    let clamp = |x: &[f64]| -> Vec<f64> {
        x.iter()
            .zip(p.lo.iter().zip(&p.hi))
            .map(|(v, (lo, hi))| v.clamp(*lo, *hi))
            .collect()
    };
    let mut flights = 0;
    let mut fly = |x: &[f64]| -> Result<Vec<f64>, String> {
        flights += 1;
        eval(x)
    };
    let mut x = clamp(x0);
    let mut y = fly(&x)?;
    let (mut r, mut worst) = residual(&y, p);
    let mut iterations = vec![Iteration {
        x: x.clone(),
        y: y.clone(),
        residual: worst,
    }];
    let mut stop = Stop::IterationLimit;
    for _ in 0..p.max_iterations {
        if worst <= 1.0 {
            stop = Stop::Converged;
            break;
        }
        // The Jacobian of the scaled residual, column by column.
        let mut jac = DMatrix::zeros(r.len(), n);
        for j in 0..n {
            let size = x[j]
                .abs()
                .max((p.hi[j] - p.lo[j]).abs().min(1.0))
                .max(1e-12);
            let mut h = FD_STEP * size;
            if x[j] + h > p.hi[j] {
                h = -h;
            }
            let mut xh = x.clone();
            xh[j] += h;
            let yh = fly(&xh)?;
            let (rh, _) = residual(&yh, p);
            jac.set_column(j, &((rh - &r) / h));
        }
        let step = jac
            .svd(true, true)
            .solve(&(-&r), 1e-12)
            .map_err(|e| format!("the Jacobian cannot be solved: {e}"))?;
        let mut accepted = false;
        let mut scale = 1.0;
        for _ in 0..=HALVINGS {
            let trial: Vec<f64> = x
                .iter()
                .zip(step.iter())
                .map(|(a, d)| a + scale * d)
                .collect();
            let trial = clamp(&trial);
            let yt = fly(&trial)?;
            let (rt, wt) = residual(&yt, p);
            if wt < worst {
                (x, y, r, worst) = (trial, yt, rt, wt);
                accepted = true;
                break;
            }
            scale *= 0.5;
        }
        if !accepted {
            stop = Stop::Stalled;
            break;
        }
        iterations.push(Iteration {
            x: x.clone(),
            y: y.clone(),
            residual: worst,
        });
    }
    if worst <= 1.0 {
        stop = Stop::Converged;
    }
    Ok(Solution {
        iterations,
        flights,
        stop,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn problem(targets: Vec<f64>, lo: Vec<f64>, hi: Vec<f64>) -> Problem {
        let tolerances = vec![1e-9; targets.len()];
        Problem {
            lo,
            hi,
            targets,
            tolerances,
            max_iterations: 30,
        }
    }

    #[test]
    fn a_square_nonlinear_system_converges_to_its_root() {
        // x² + y² = 4, x − y = 0: the root in the first quadrant is (√2, √2).
        let p = problem(vec![4.0, 0.0], vec![0.0, 0.0], vec![10.0, 10.0]);
        let s = solve(&[1.0, 0.5], &p, &mut |x| {
            Ok(vec![x[0] * x[0] + x[1] * x[1], x[0] - x[1]])
        })
        .unwrap();
        assert_eq!(s.stop, Stop::Converged);
        let b = s.best();
        assert!((b.x[0] - 2f64.sqrt()).abs() < 1e-8 && (b.x[1] - 2f64.sqrt()).abs() < 1e-8);
    }

    #[test]
    fn a_target_beyond_a_bound_stops_at_the_bound_as_the_closest() {
        // y = x³ on [−1, 2]: y = 27 needs x = 3, outside; the closest is x = 2, y = 8.
        let p = problem(vec![27.0], vec![-1.0], vec![2.0]);
        let s = solve(&[0.5], &p, &mut |x| Ok(vec![x[0].powi(3)])).unwrap();
        assert_eq!(s.stop, Stop::Stalled);
        assert_eq!(s.best().x, vec![2.0]);
        assert_eq!(s.best().y, vec![8.0]);
    }

    #[test]
    fn a_failed_flight_stops_the_search_with_its_message() {
        let p = problem(vec![1.0], vec![0.0], vec![1.0]);
        let e = solve(&[0.5], &p, &mut |_| Err("no orbit".into())).unwrap_err();
        assert_eq!(e, "no orbit");
    }
}
