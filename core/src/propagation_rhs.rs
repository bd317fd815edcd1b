//! The right-hand side a propagation steps with: the equations of motion in one formulation
//! and configuration, keeping the flight conditions of the last step end they were evaluated
//! at, so that the observation there (events, the sample) needs no second evaluation of the
//! forces: a Dormand–Prince or RK4 step's last stage is f at its new state
//! (first-same-as-last).

use super::configuration::Configuration;
use super::dynamics::{Formulation, Observation};
use super::forces::FlightConditions;
use super::integrate::{RightHandSide, Step};
use super::state::{SphericalState, StateVector};
use super::world::World;

/// The equations of motion in one formulation and configuration, keeping the flight conditions
/// of the last step end they were evaluated at: the observation there then needs no second
/// evaluation of the forces (first-same-as-last).
pub(crate) struct KeepingStepEnd<'a> {
    world: &'a World,
    form: Formulation,
    cfg: &'a Configuration,
    /// The kept (t, y, conditions) of the last step end, if the formulation gives them.
    end: std::cell::Cell<Option<(f64, StateVector, FlightConditions)>>,
}

impl RightHandSide for KeepingStepEnd<'_> {
    fn at(&self, t_s: f64, y: &StateVector) -> StateVector {
        self.world.derivative_in(self.form, self.cfg, t_s, y)
    }

    fn at_step_end(&self, t_s: f64, y: &StateVector) -> StateVector {
        let (d, c) = self
            .world
            .derivative_and_conditions(self.form, self.cfg, t_s, y);
        self.end.set(c.map(|c| (t_s, *y, c)));
        d
    }
}

impl<'a> KeepingStepEnd<'a> {
    /// The equations of `world` in formulation `form` and configuration `cfg`, nothing kept yet.
    pub(crate) fn new(world: &'a World, form: Formulation, cfg: &'a Configuration) -> Self {
        Self {
            world,
            form,
            cfg,
            end: std::cell::Cell::new(None),
        }
    }

    /// The observation at the end of `step`, from the kept conditions where they are that
    /// state's.
    pub(crate) fn observation_at_end(&self, step: &Step) -> Observation {
        let (t1, y1) = (step.t1_s(), step.y1);
        match self.end.get() {
            Some((t, y, c)) if t == t1 && y == y1 => {
                let o = Observation::new(self.world, t, SphericalState::from_vector(&y), c);
                debug_assert_eq!(o, self.world.observe_in(self.form, self.cfg, t, &y));
                o
            }
            _ => self.world.observe_in(self.form, self.cfg, t1, &y1),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::Integrator;

    /// The kept observation is the one a fresh evaluation gives, bit for bit, over FIRE II's
    /// first steps (spherical form), and the derivative is `derivative_in`'s.
    #[test]
    fn the_kept_observation_is_the_fresh_one() {
        let sc = crate::preset("fire-ii").unwrap().scenario();
        let cfg = Configuration::default();
        let rhs = KeepingStepEnd::new(&sc.world, Formulation::Spherical, &cfg);
        let mut ig = Integrator::new(sc.method, StateVector::repeat(1.0));
        let (mut t, mut y) = (0.0, sc.start.to_vector());
        for _ in 0..20 {
            let step = ig.step(&rhs, t, &y, 1e3).unwrap();
            assert!(
                rhs.end
                    .get()
                    .is_some_and(|(te, ye, _)| te == step.t1_s() && ye == step.y1)
            );
            let kept = rhs.observation_at_end(&step);
            let fresh = sc
                .world
                .observe_in(Formulation::Spherical, &cfg, step.t1_s(), &step.y1);
            assert_eq!(kept, fresh);
            assert_eq!(
                rhs.at_step_end(step.t1_s(), &step.y1),
                sc.world
                    .derivative_in(Formulation::Spherical, &cfg, step.t1_s(), &step.y1)
            );
            (t, y) = (step.t1_s(), step.y1);
        }
    }
}
