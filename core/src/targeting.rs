//! Targeting by shooting: the inputs `x` (each within its bounds) whose outputs `y(x)` meet
//! their targets `y*`, by Newton's method on the residual scaled by each target's tolerance,
//! r = (y − y*) / tol, with
//!
//! - a forward-difference Jacobian (one flight per input, the step 1e-6 of the input's size,
//!   taken inwards at a bound),
//! - the step of the damped normal equations (JᵀJ + μI) δx = −Jᵀr, μ tiny: Newton's for as
//!   many targets as inputs, least squares for more, least norm for fewer (Cholesky),
//! - the step kept inside the bounds (each input clamped to its bound) and halved until the
//!   largest scaled residual falls (at most [`HALVINGS`] times): when no halving helps, the
//!   target is out of reach from here, and the closest run found is the answer.
//!
//! The flights are the caller's (`eval`): the command line edits the scenario text by key and
//! flies it, reading the outputs from the summary; a flight that fails (an input refused, an
//! output missing from that run) stops the search with its message.

/// The most times a step is halved before the search gives up.
pub const HALVINGS: usize = 6;

/// Relative size of the forward-difference step.
pub const FD_STEP: f64 = 1e-6;

/// How close an output must come to its target when nothing else is asked: 1e-6 of the target
/// (absolute under a target of 1). The command line's, the app's and the Python package's.
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// The most Newton iterations when nothing else is asked.
pub const DEFAULT_MAX_ITERATIONS: usize = 20;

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

impl Problem {
    /// Inputs bounded by `lo` and `hi`, outputs to meet `targets` each within `relative` of the
    /// target (absolute under a target of 1).
    pub fn new(
        lo: Vec<f64>,
        hi: Vec<f64>,
        targets: Vec<f64>,
        relative: f64,
        max_iterations: usize,
    ) -> Self {
        let tolerances = targets
            .iter()
            .map(|t| relative * t.abs().max(1.0))
            .collect();
        Self {
            lo,
            hi,
            targets,
            tolerances,
            max_iterations,
        }
    }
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

fn residual(y: &[f64], p: &Problem) -> (Vec<f64>, f64) {
    let r: Vec<f64> = y
        .iter()
        .zip(&p.targets)
        .zip(&p.tolerances)
        .map(|((y, t), tol)| (y - t) / tol)
        .collect();
    let worst = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    (r, worst)
}

/// Where the search is: the point it flies next and what it does with the outputs.
#[derive(Debug, Clone, PartialEq)]
enum Phase {
    /// Flying the start.
    Start,
    /// Flying column `j` of the Jacobian (the step `h` from the iterate).
    Jacobian { j: usize, h: f64 },
    /// Flying the step scaled by `scale`, after `halvings` halvings.
    LineSearch { scale: f64, halvings: usize },
    /// Done.
    Done,
}

/// The search one flight at a time (the app flies one per frame): [`Search::next`] says where
/// to fly, [`Search::tell`] takes the outputs there; [`solve`] runs it to the end.
#[derive(Debug, Clone, PartialEq)]
pub struct Search {
    problem: Problem,
    phase: Phase,
    /// The iterate.
    x: Vec<f64>,
    /// The scaled residual at the iterate, and its largest magnitude.
    r: Vec<f64>,
    worst: f64,
    /// The Jacobian being filled (targets × inputs, row by row), and the step once it is.
    jac: Vec<f64>,
    step: Vec<f64>,
    iterations: Vec<Iteration>,
    flights: usize,
    stop: Option<Stop>,
}

impl Search {
    /// A search from `x0` (clamped into the bounds).
    pub fn new(x0: &[f64], problem: Problem) -> Self {
        let x = clamp(x0, &problem);
        let (m, n) = (problem.targets.len(), x.len());
        Self {
            problem,
            phase: Phase::Start,
            x,
            r: vec![0.0; m],
            worst: f64::INFINITY,
            jac: vec![0.0; m * n],
            step: vec![0.0; n],
            iterations: Vec::new(),
            flights: 0,
            stop: None,
        }
    }

    /// The point to fly next; `None` once the search is done.
    pub fn next(&self) -> Option<Vec<f64>> {
        match &self.phase {
            Phase::Start => Some(self.x.clone()),
            Phase::Jacobian { j, h } => {
                let mut xh = self.x.clone();
                xh[*j] += h;
                Some(xh)
            }
            Phase::LineSearch { scale, .. } => Some(self.trial(*scale)),
            Phase::Done => None,
        }
    }

    /// The outputs `y` (in the targets' order) at the point [`Search::next`] gave.
    pub fn tell(&mut self, y: Vec<f64>) {
        self.flights += 1;
        let (r, worst) = residual(&y, &self.problem);
        match self.phase.clone() {
            Phase::Start => {
                self.iterations.push(Iteration {
                    x: self.x.clone(),
                    y,
                    residual: worst,
                });
                (self.r, self.worst) = (r, worst);
                self.after_accept();
            }
            Phase::Jacobian { j, h } => {
                let n = self.x.len();
                for (i, (ri, r0)) in r.iter().zip(&self.r).enumerate() {
                    self.jac[i * n + j] = (ri - r0) / h;
                }
                if j + 1 < self.x.len() {
                    self.phase = Phase::Jacobian {
                        j: j + 1,
                        h: self.fd_step(j + 1),
                    };
                } else {
                    match gauss_newton_step(&self.jac, &self.r, self.x.len()) {
                        Some(step) => {
                            self.step = step;
                            self.phase = Phase::LineSearch {
                                scale: 1.0,
                                halvings: 0,
                            };
                        }
                        None => self.finish(Stop::Stalled),
                    }
                }
            }
            Phase::LineSearch { scale, halvings } => {
                if worst < self.worst {
                    self.x = self.trial(scale);
                    self.iterations.push(Iteration {
                        x: self.x.clone(),
                        y,
                        residual: worst,
                    });
                    (self.r, self.worst) = (r, worst);
                    self.after_accept();
                } else if halvings >= HALVINGS {
                    self.finish(Stop::Stalled);
                } else {
                    self.phase = Phase::LineSearch {
                        scale: scale * 0.5,
                        halvings: halvings + 1,
                    };
                }
            }
            Phase::Done => {}
        }
    }

    /// Whether the search is done.
    pub fn done(&self) -> bool {
        self.phase == Phase::Done
    }

    /// The search so far: its iterates, flights, and (once done) why it stopped.
    pub fn solution(&self) -> Option<Solution> {
        Some(Solution {
            iterations: self.iterations.clone(),
            flights: self.flights,
            stop: self.stop?,
        })
    }

    /// The accepted iterates so far (the start first).
    pub fn iterations(&self) -> &[Iteration] {
        &self.iterations
    }

    /// Flights flown so far.
    pub fn flights(&self) -> usize {
        self.flights
    }

    fn finish(&mut self, stop: Stop) {
        self.stop = Some(stop);
        self.phase = Phase::Done;
    }

    /// After an accepted point: done when every target is met or the iterations are spent,
    /// else the next Jacobian.
    fn after_accept(&mut self) {
        if self.worst <= 1.0 {
            self.finish(Stop::Converged);
        } else if self.iterations.len() > self.problem.max_iterations {
            self.finish(Stop::IterationLimit);
        } else {
            self.phase = Phase::Jacobian {
                j: 0,
                h: self.fd_step(0),
            };
        }
    }

    /// The forward-difference step of input `j` at the iterate, taken inwards at the upper
    /// bound.
    fn fd_step(&self, j: usize) -> f64 {
        let (x, lo, hi) = (self.x[j], self.problem.lo[j], self.problem.hi[j]);
        let size = x.abs().max((hi - lo).abs().min(1.0)).max(1e-12);
        let h = FD_STEP * size;
        if x + h > hi { -h } else { h }
    }

    fn trial(&self, scale: f64) -> Vec<f64> {
        let t: Vec<f64> = self
            .x
            .iter()
            .zip(self.step.iter())
            .map(|(a, d)| a + scale * d)
            .collect();
        clamp(&t, &self.problem)
    }
}

/// The step δ of the damped normal equations (JᵀJ + μI) δ = −Jᵀr, μ = 1e-12 of JᵀJ's largest
/// diagonal entry: Newton's step for as many targets as inputs (J invertible), the
/// least-squares step for more targets, the least-norm one for fewer (the damping picks it).
/// `jac` is targets × inputs (`n` inputs), row by row. A Cholesky factorisation written out
/// here rather than nalgebra's dynamic matrices: the browser's module carries this search, and
/// nalgebra's SVD or Cholesky on `DMatrix` added 9–16 kB to it compressed (the page's budget
/// is 3 MB). `None` when JᵀJ is zero, not finite or not positive definite.
fn gauss_newton_step(jac: &[f64], r: &[f64], n: usize) -> Option<Vec<f64>> {
    let m = r.len();
    let mut a = vec![0.0; n * n];
    let mut b = vec![0.0; n];
    for i in 0..m {
        let row = &jac[i * n..(i + 1) * n];
        for (p, jp) in row.iter().enumerate() {
            b[p] -= jp * r[i];
            for (q, jq) in row.iter().enumerate() {
                a[p * n + q] += jp * jq;
            }
        }
    }
    let scale = (0..n).fold(0.0f64, |s, k| s.max(a[k * n + k].abs()));
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    for k in 0..n {
        a[k * n + k] += 1e-12 * scale;
    }
    // A = L Lᵀ, L in the lower triangle of `a`.
    for j in 0..n {
        let d = a[j * n + j] - (0..j).map(|k| a[j * n + k] * a[j * n + k]).sum::<f64>();
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let d = d.sqrt();
        a[j * n + j] = d;
        for i in j + 1..n {
            let s = a[i * n + j] - (0..j).map(|k| a[i * n + k] * a[j * n + k]).sum::<f64>();
            a[i * n + j] = s / d;
        }
    }
    // L y = b, then Lᵀ δ = y.
    for i in 0..n {
        b[i] = (b[i] - (0..i).map(|k| a[i * n + k] * b[k]).sum::<f64>()) / a[i * n + i];
    }
    for i in (0..n).rev() {
        b[i] = (b[i] - (i + 1..n).map(|k| a[k * n + i] * b[k]).sum::<f64>()) / a[i * n + i];
    }
    b.iter().all(|v| v.is_finite()).then_some(b)
}

fn clamp(x: &[f64], p: &Problem) -> Vec<f64> {
    x.iter()
        .zip(p.lo.iter().zip(&p.hi))
        .map(|(v, (lo, hi))| v.clamp(*lo, *hi))
        .collect()
}

/// Searches from `x0` (clamped into the bounds) to the end; `eval` flies the inputs and
/// returns the outputs, in the order of the targets, or why it cannot.
pub fn solve(x0: &[f64], p: &Problem, eval: &mut Flight<'_>) -> Result<Solution, String> {
    let mut search = Search::new(x0, p.clone());
    while let Some(x) = search.next() {
        let y = eval(&x)?;
        search.tell(y);
    }
    search
        .solution()
        .ok_or_else(|| "the search ended without a result".to_string())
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
