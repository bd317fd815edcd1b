//! The corridor's bisection one pass at a time ([`CorridorSearch`]), so that an interactive
//! caller can fly it in slices between frames; [`super::corridor`] runs it to the end. And the
//! figure's sweep of passes across the bracket ([`CorridorSweep`]), stepped the same way.

use super::corridor::{
    Corridor, CorridorError, CorridorLimit, CorridorMode, Pass, TOLERANCE_RAD, fly_pass,
    pass_scenario, with_energy_stop,
};
use crate::scenario::Scenario;
use crate::trajectory::Trajectory;
use crate::units::deg_to_rad;

/// Where one limit's bisection is.
#[derive(Debug, Clone, PartialEq)]
enum Stage {
    /// The bracket's steep end is next.
    Steep,
    /// The shallow end is next; the steep end's exit apoapsis (m).
    Shallow { apoapsis_steep_m: f64 },
    /// Halving `[lo, hi]` (rad), `passes` flown so far for this limit.
    Halving { lo: f64, hi: f64, passes: usize },
}

/// The corridor's bisection, one pass per [`CorridorSearch::step`]: the overshoot limit (full
/// lift down, or the full drag) within the bracket to [`TOLERANCE_RAD`], then the undershoot
/// limit. The passes and the arithmetic are those of [`super::corridor`], which runs this.
#[derive(Debug, Clone)]
pub struct CorridorSearch {
    /// The overshoot configuration's pass scenario, then the undershoot one's.
    passes_of: [Scenario; 2],
    target_apoapsis_m: f64,
    bracket_rad: (f64, f64),
    mode: CorridorMode,
    /// The limit being bisected: 0 overshoot, 1 undershoot.
    limit: usize,
    stage: Stage,
    overshoot: Option<CorridorLimit>,
    flown: usize,
}

/// The limits' names, in search order.
const LIMITS: [&str; 2] = ["overshoot", "undershoot"];

impl CorridorSearch {
    /// The search of `base`'s corridor (its start state but for the flight-path angle) to a
    /// target apoapsis altitude `target_apoapsis_m`, within `bracket_rad` (steep, shallow).
    pub fn new(
        base: &Scenario,
        target_apoapsis_m: f64,
        bracket_rad: (f64, f64),
        mode: CorridorMode,
    ) -> Self {
        let of =
            |overshoot| with_energy_stop(pass_scenario(base, mode, overshoot), target_apoapsis_m);
        Self {
            passes_of: [of(true), of(false)],
            target_apoapsis_m,
            bracket_rad,
            mode,
            limit: 0,
            stage: Stage::Steep,
            overshoot: None,
            flown: 0,
        }
    }

    /// Passes flown so far.
    pub fn passes_flown(&self) -> usize {
        self.flown
    }

    /// Passes the whole search flies when both limits are in the bracket: per limit its two
    /// ends, the halvings down to [`TOLERANCE_RAD`] and the pass at the limit found.
    pub fn passes_expected(&self) -> usize {
        let (mut width, mut halvings) = (self.bracket_rad.1 - self.bracket_rad.0, 0);
        while width > TOLERANCE_RAD {
            width *= 0.5;
            halvings += 1;
        }
        2 * (2 + halvings + 1)
    }

    /// Flies the next pass. Returns the corridor once both limits are found, or why it cannot
    /// be, and `None` while passes remain.
    pub fn step(&mut self) -> Option<Result<Corridor, CorridorError>> {
        let sc = &self.passes_of[self.limit];
        let target = self.target_apoapsis_m;
        let (steep, shallow) = self.bracket_rad;
        self.flown += 1;
        match self.stage {
            Stage::Steep => {
                let apoapsis_steep_m = fly_pass(sc, steep).0.exit.apoapsis_m();
                self.stage = Stage::Shallow { apoapsis_steep_m };
            }
            Stage::Shallow { apoapsis_steep_m } => {
                let a_shallow = fly_pass(sc, shallow).0.exit.apoapsis_m();
                if !(apoapsis_steep_m <= target && a_shallow > target) {
                    return Some(Err(CorridorError::NoLimitInBracket {
                        limit: LIMITS[self.limit],
                        apoapsis_m: (apoapsis_steep_m, a_shallow),
                    }));
                }
                self.stage = Stage::Halving {
                    lo: steep,
                    hi: shallow,
                    passes: 2,
                };
            }
            Stage::Halving { lo, hi, passes } if hi - lo > TOLERANCE_RAD => {
                let mid = 0.5 * (lo + hi);
                let above = fly_pass(sc, mid).0.exit.apoapsis_m() > target;
                let (lo, hi) = if above { (lo, mid) } else { (mid, hi) };
                self.stage = Stage::Halving {
                    lo,
                    hi,
                    passes: passes + 1,
                };
            }
            Stage::Halving { lo, hi, passes } => {
                let g = 0.5 * (lo + hi);
                let found = CorridorLimit {
                    flight_path_rad: g,
                    pass: fly_pass(sc, g).0,
                    iterations: passes + 1,
                };
                if self.limit == 1 {
                    let overshoot = self.overshoot.take()?;
                    return Some(Ok(Corridor {
                        target_apoapsis_m: target,
                        mode: self.mode,
                        overshoot,
                        undershoot: found,
                    }));
                }
                self.overshoot = Some(found);
                self.limit = 1;
                self.stage = Stage::Steep;
            }
        }
        None
    }
}

/// Entry angles sampled across the bracket for the peak-g curves.
const SWEEP_POINTS: usize = 41;
/// Entry angles sampled about the corridor for the apoapsis curves.
const WINDOW_POINTS: usize = 81;
/// Entry angles sampled within 0.15° of each limit.
const LIMIT_POINTS: usize = 41;
/// Half-width of the dense sampling about each limit (deg).
const LIMIT_HALF_WIDTH_DEG: f64 = 0.15;
/// Least margin of the window about the corridor (deg).
const WINDOW_MARGIN_DEG: f64 = 0.5;

/// The corridor figure's passes: both configurations flown at entry angles across the bracket
/// (for the peak deceleration), densely across a window about the corridor and more densely
/// still about each limit (the exit apoapsis turns from no exit to an escape within a fraction
/// of a degree there), and the two limit passes' trajectories. One pass per
/// [`CorridorSweep::step`].
#[derive(Debug, Clone)]
pub struct CorridorSweep {
    /// The corridor swept about.
    pub corridor: Corridor,
    /// The bracket it was searched in (rad, steep then shallow).
    pub bracket_rad: (f64, f64),
    /// The window of the apoapsis curves (rad): the corridor and a margin either side.
    pub window_rad: (f64, f64),
    /// The entry angles swept (rad, increasing).
    pub angles_rad: Vec<f64>,
    /// The overshoot configuration's passes at those angles, then the undershoot one's.
    pub passes: [Vec<Pass>; 2],
    /// The overshoot limit's trajectory, then the undershoot limit's, once flown.
    pub limit_runs: [Option<Trajectory>; 2],
    scenarios: [Scenario; 2],
}

impl CorridorSweep {
    /// The sweep of `base` about its corridor `c`, found in `bracket_rad`.
    pub fn new(base: &Scenario, c: &Corridor, bracket_rad: (f64, f64)) -> Self {
        let (steep, shallow) = bracket_rad;
        let (over_rad, under_rad) = (c.overshoot.flight_path_rad, c.undershoot.flight_path_rad);
        let margin = c.width_rad().abs().max(deg_to_rad(WINDOW_MARGIN_DEG));
        let window = (
            (under_rad.min(over_rad) - margin).max(steep),
            (under_rad.max(over_rad) + margin).min(shallow),
        );
        let spread = |(a, b): (f64, f64), n: usize| -> Vec<f64> {
            (0..n)
                .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
                .collect()
        };
        let mut angles = spread(bracket_rad, SWEEP_POINTS);
        angles.extend(spread(window, WINDOW_POINTS));
        for l in [over_rad, under_rad] {
            let d = deg_to_rad(LIMIT_HALF_WIDTH_DEG);
            angles.extend(spread(
                ((l - d).max(steep), (l + d).min(shallow)),
                LIMIT_POINTS,
            ));
        }
        angles.extend([over_rad, under_rad]);
        angles.sort_by(f64::total_cmp);
        angles.dedup();
        let of = |overshoot| super::corridor::sweep_scenario(base, c.mode, overshoot);
        Self {
            corridor: c.clone(),
            bracket_rad,
            window_rad: window,
            angles_rad: angles,
            passes: [Vec::new(), Vec::new()],
            limit_runs: [None, None],
            scenarios: [of(true), of(false)],
        }
    }

    /// Passes flown so far, and in all.
    pub fn progress(&self) -> (usize, usize) {
        let runs = self.limit_runs.iter().filter(|r| r.is_some()).count();
        (
            self.passes[0].len() + self.passes[1].len() + runs,
            2 * self.angles_rad.len() + 2,
        )
    }

    /// Whether every pass is flown.
    pub fn done(&self) -> bool {
        let (n, total) = self.progress();
        n == total
    }

    /// Flies the next pass (nothing once done).
    pub fn step(&mut self) {
        for k in 0..2 {
            if self.passes[k].len() < self.angles_rad.len() {
                let g = self.angles_rad[self.passes[k].len()];
                self.passes[k].push(fly_pass(&self.scenarios[k], g).0);
                return;
            }
            if self.limit_runs[k].is_none() {
                let g = [&self.corridor.overshoot, &self.corridor.undershoot][k].flight_path_rad;
                self.limit_runs[k] = Some(fly_pass(&self.scenarios[k], g).1);
                return;
            }
        }
    }
}
