//! Entry vehicles: mass, reference area, drag (constant or a Mach table), lift-to-drag ratio,
//! bank angle (constant or a schedule), nose radius.

/// A piecewise-linear function y(x) through points sorted by x, held constant outside them.
#[derive(Debug, Clone, PartialEq)]
pub struct Schedule {
    /// Abscissae, strictly increasing.
    pub x: Vec<f64>,
    /// Ordinates, one per abscissa.
    pub y: Vec<f64>,
}

impl Schedule {
    /// Builds a schedule from `(x, y)` points, which must be strictly increasing in x.
    pub fn new(points: &[(f64, f64)]) -> Result<Self, String> {
        if points.is_empty() {
            return Err("needs at least one point".into());
        }
        if let Some(w) = points.windows(2).find(|w| w[1].0 <= w[0].0) {
            return Err(format!(
                "points must be strictly increasing in their first value ({} then {})",
                w[0].0, w[1].0
            ));
        }
        Ok(Self {
            x: points.iter().map(|p| p.0).collect(),
            y: points.iter().map(|p| p.1).collect(),
        })
    }

    /// Value at `x` (linear interpolation, clamped at the ends).
    pub fn at(&self, x: f64) -> f64 {
        let n = self.x.len();
        if n == 1 || x <= self.x[0] {
            return self.y[0];
        }
        if x >= self.x[n - 1] {
            return self.y[n - 1];
        }
        let i = self.x.partition_point(|&a| a <= x) - 1;
        let f = (x - self.x[i]) / (self.x[i + 1] - self.x[i]);
        self.y[i] + f * (self.y[i + 1] - self.y[i])
    }
}

/// The drag coefficient model.
#[derive(Debug, Clone, PartialEq)]
pub enum Drag {
    /// A constant C_D.
    Constant(f64),
    /// C_D as a function of Mach number.
    MachTable(Schedule),
}

/// The bank angle σ programme (rad).
#[derive(Debug, Clone, PartialEq)]
pub enum Bank {
    /// Constant σ (rad).
    Constant(f64),
    /// σ (rad) as a function of time since start (s).
    ByTime(Schedule),
    /// σ (rad) as a function of planet-relative speed (m/s).
    BySpeed(Schedule),
    /// σ flown by the closed-loop entry guidance (the world's `entry_guidance`), slewing
    /// between its commands; `start_rad` is the pre-bank it starts with (rad).
    Guided {
        /// The bank at the start (rad).
        start_rad: f64,
    },
}

/// A point-mass entry vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// Mass m (kg).
    pub mass_kg: f64,
    /// Aerodynamic reference area S (m²).
    pub reference_area_m2: f64,
    /// Drag coefficient model.
    pub drag: Drag,
    /// Lift-to-drag ratio L/D (C_L = (L/D) C_D).
    pub lift_to_drag: f64,
    /// Bank angle programme.
    pub bank: Bank,
    /// Nose radius R_n (m) for stagnation-point heating.
    pub nose_radius_m: f64,
    /// Emissivity ε of the heat-shield surface (0, 1], for the radiative-equilibrium wall
    /// temperature.
    pub emissivity: f64,
    /// The body's drag area C_D S (m²) once a parachute is out; `None`: the entry drag.
    pub drag_area_under_canopy_m2: Option<f64>,
}

impl Vehicle {
    /// Drag coefficient at Mach number `mach`.
    pub fn drag_coefficient(&self, mach: f64) -> f64 {
        match &self.drag {
            Drag::Constant(cd) => *cd,
            Drag::MachTable(s) => s.at(mach),
        }
    }

    /// The bank programme's σ (rad) at time `t_s` and planet-relative speed `speed_m_s`.
    pub fn bank_rad(&self, t_s: f64, speed_m_s: f64) -> f64 {
        self.bank.at(t_s, speed_m_s)
    }

    /// Ballistic coefficient β = m / (C_D S) (kg/m²) at Mach `mach`.
    pub fn ballistic_coefficient_kg_m2(&self, mach: f64) -> f64 {
        self.mass_kg / (self.drag_coefficient(mach) * self.reference_area_m2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedule_interpolates_and_clamps() {
        let s = Schedule::new(&[(0.0, 1.0), (10.0, 3.0)]).unwrap();
        assert_eq!(s.at(-5.0), 1.0);
        assert_eq!(s.at(5.0), 2.0);
        assert_eq!(s.at(50.0), 3.0);
        assert!(Schedule::new(&[(1.0, 0.0), (1.0, 2.0)]).is_err());
    }
}
