//! The open-loop bank programmes as guidance laws: a constant σ, or σ interpolated against time
//! or against the planet-relative speed (the presets' schedules, fitted to their flights).

use super::{Command, Guidance, Observed};
use crate::vehicle::Bank;
use crate::world::World;

impl Bank {
    /// The programme's bank angle σ (rad) at time `t_s` and planet-relative speed `speed_m_s`.
    #[inline]
    pub fn at(&self, t_s: f64, speed_m_s: f64) -> f64 {
        match self {
            Bank::Constant(s) => *s,
            Bank::ByTime(s) => s.at(t_s),
            Bank::BySpeed(s) => s.at(speed_m_s),
        }
    }
}

impl Guidance for Bank {
    #[inline]
    fn command(&self, _world: &World, o: &Observed) -> Command {
        Command {
            bank_rad: Some(self.at(o.kinematics.t_s, o.kinematics.speed_m_s)),
            thrust: None,
        }
    }
}
