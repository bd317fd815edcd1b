//! Parachutes: drag area, deploy trigger, inflation, jettison and release.
//!
//! Inflation follows the drag-area growth law of Knacke's *Parachute Recovery Systems Design
//! Manual* (NWC TP 6575, 1992, §5): C_D S(t) = C_D S_full (t / t_f)^n over the filling time t_f,
//! with n = 2 here (a canopy whose projected area grows with the square of time; Knacke gives n
//! from 1 for slotted canopies to 6 for solid ones at low speed). The opening load, the peak of
//! the deceleration as the area grows while the speed is still high, follows from it.

/// What deploys a parachute: the quantity crosses its value downwards (altitude and time fire at
/// once if they are already past when the parachute's turn comes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DeployTrigger {
    /// Mach number falling through the value.
    Mach(f64),
    /// Dynamic pressure (Pa) falling through the value (after its peak).
    DynamicPressure(f64),
    /// Altitude (m) falling through the value.
    Altitude(f64),
    /// Time since start (s).
    Time(f64),
    /// Time (s) after the previous parachute's deploy.
    AfterPrevious(f64),
}

impl DeployTrigger {
    /// Scenario-file key of the trigger.
    pub fn key(&self) -> &'static str {
        match self {
            Self::Mach(_) => "deploy_mach",
            Self::DynamicPressure(_) => "deploy_dynamic_pressure_pa",
            Self::Altitude(_) => "deploy_altitude_km",
            Self::Time(_) => "deploy_time_s",
            Self::AfterPrevious(_) => "deploy_after_previous_s",
        }
    }
}

/// Exponent n of the drag-area growth C_D S ∝ (t / t_f)^n during inflation.
pub const INFLATION_EXPONENT: i32 = 2;

/// One parachute of a descent sequence.
#[derive(Debug, Clone, PartialEq)]
pub struct Parachute {
    /// Name (e.g. "drogue", "main").
    pub name: String,
    /// Fully inflated drag area C_D S (m²).
    pub drag_area_m2: f64,
    /// Drag coefficient C_D on the nominal area.
    pub drag_coefficient: f64,
    /// When it deploys.
    pub trigger: DeployTrigger,
    /// Filling time from deploy to full inflation (s); 0 opens it at once.
    pub inflation_time_s: f64,
    /// Mass dropped after deploy (kg), e.g. the heat shield; 0 for none.
    pub jettison_mass_kg: f64,
    /// Delay of that drop after the deploy (s).
    pub jettison_delay_s: f64,
    /// Altitude (m) at which it is cut away, if any. Deploying the next parachute also cuts it.
    pub release_altitude_m: Option<f64>,
}

impl Parachute {
    /// Fraction of the full drag area `since_deploy_s` seconds after the deploy, in [0, 1].
    pub fn inflation_fraction(&self, since_deploy_s: f64) -> f64 {
        if since_deploy_s >= self.inflation_time_s {
            1.0
        } else if since_deploy_s <= 0.0 {
            0.0
        } else {
            (since_deploy_s / self.inflation_time_s).powi(INFLATION_EXPONENT)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inflation_grows_with_the_square_of_time_to_one() {
        let p = Parachute {
            name: "main".into(),
            drag_area_m2: 100.0,
            drag_coefficient: 0.8,
            trigger: DeployTrigger::Altitude(3000.0),
            inflation_time_s: 4.0,
            jettison_mass_kg: 0.0,
            jettison_delay_s: 0.0,
            release_altitude_m: None,
        };
        assert_eq!(p.inflation_fraction(-1.0), 0.0);
        assert_eq!(p.inflation_fraction(2.0), 0.25);
        assert_eq!(p.inflation_fraction(4.0), 1.0);
        assert_eq!(p.inflation_fraction(9.0), 1.0);
    }
}
