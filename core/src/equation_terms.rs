//! The value of each term of the equations of motion for V, γ and ψ at one instant, for the
//! equations panel (lecture notes 1.4.3: which terms matter, and when). The terms are written as
//! accelerations (m/s²): dV/dt itself, V dγ/dt (normal to the velocity, in the vertical plane)
//! and V cos γ dψ/dt (sideways), so the three equations share one unit. Their sums are the derivatives
//! that [`World::derivative`] integrates (tested).

use super::dynamics::Observation;
use super::gravity;
use super::math::DetMath;
use super::world::{PlanetModel, World};

/// One term: its name (as the equations panel writes it) and its value (m/s²). The gravity terms
/// include the J2 field's northward part g_N where the model has it.
pub type Term = (&'static str, f64);

/// The terms of the three dynamic equations at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct EquationTerms {
    /// V̇ = T_V − D − g sin γ + rotation (m/s²).
    pub speed: Vec<Term>,
    /// V γ̇ = L cos σ + T_n − g cos γ + (V²/r) cos γ + Coriolis + transport (m/s²).
    pub flight_path: Vec<Term>,
    /// V cos γ ψ̇ = L sin σ + T_s + curvature + Coriolis + transport (m/s²).
    pub heading: Vec<Term>,
}

impl World {
    /// The terms of the equations of the world's model at observation `o` (spherical or flat
    /// form; the rotation terms are zero for the non-rotating and flat models).
    pub fn equation_terms(&self, o: &Observation) -> EquationTerms {
        let s = &o.state;
        let c = &o.conditions;
        let flat = self.model == PlanetModel::Flat;
        let lat = if flat { 0.0 } else { s.lat_rad };
        let g = gravity::local(self.gravity, &self.planet, s.r_m, lat);
        let (gd, gn) = (g.down_m_s2, if flat { 0.0 } else { g.north_m_s2 });
        let w = self.omega_rad_s();
        let (r, v) = (s.r_m, s.speed_m_s);
        let (sg, cg) = s.flight_path_rad.dsin_cos();
        let (sp, cp) = lat.dsin_cos();
        let (ss, cs) = s.heading_rad.dsin_cos();
        let (n_vertical, n_side) = c.normal_components();
        let w2r = w * w * r;
        let curv = if flat { 0.0 } else { v * v / r };
        EquationTerms {
            speed: vec![
                ("T_V", c.thrust_along_m_s2),
                ("−D", -c.drag_m_s2),
                ("−g sin γ", -gd * sg + gn * cg * cs),
                ("ω² r cos φ (…)", w2r * cp * (sg * cp - cg * sp * cs)),
            ],
            flight_path: vec![
                ("L cos σ + T_n", n_vertical),
                ("−g cos γ", -gd * cg - gn * sg * cs),
                ("(V²/r) cos γ", curv * cg),
                ("2ωV cos φ sin ψ", 2.0 * w * v * cp * ss),
                ("ω² r cos φ (…)", w2r * cp * (cg * cp + sg * sp * cs)),
            ],
            heading: vec![
                ("L sin σ + T_s", n_side),
                ("(V²/r) cos²γ sin ψ tan φ", curv * cg * cg * ss * (sp / cp)),
                ("−g_N sin ψ (J2)", -gn * ss),
                (
                    "−2ωV (sin γ cos φ cos ψ − cos γ sin φ)",
                    -2.0 * w * v * (sg * cp * cs - cg * sp),
                ),
                ("ω² r sin φ cos φ sin ψ", w2r * sp * cp * ss),
            ],
        }
    }
}

impl super::trajectory::Trajectory {
    /// The terms of the equations at time `t_s` of the run (the world's model), from the
    /// continuous output; `None` outside the run.
    pub fn equation_terms_at(&self, t_s: f64) -> Option<EquationTerms> {
        self.observation_at(t_s)
            .map(|o| self.world.equation_terms(&o))
    }
}

/// The sum of a list of terms (m/s²).
pub fn sum(terms: &[Term]) -> f64 {
    terms.iter().map(|t| t.1).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::Formulation;

    /// The terms add up to the integrated derivatives (a second formulation of the same
    /// equations): V̇, V γ̇ and V cos γ ψ̇ of a banked lifting entry on the rotating J2 Earth at
    /// 35° N, and of the flat model, to 1e-12 relative.
    #[test]
    fn terms_sum_to_the_derivatives() {
        for model in ["rotating", "flat"] {
            let text = format!(
                r#"
model = "{model}"
gravity = "j2"
[start]
altitude_km = 70.0
speed_km_s = 7.0
flight_path_deg = -2.0
heading_deg = 40.0
latitude_deg = 35.0
[vehicle]
mass_kg = 5000.0
reference_area_m2 = 12.0
drag_coefficient = 1.3
lift_to_drag = 0.3
bank_deg = 50.0
"#
            );
            let sc = crate::Scenario::from_toml(&text, None).unwrap();
            let f = Formulation::for_model(sc.world.model);
            let y = sc.start.to_vector();
            let d = sc.world.derivative(f, 0.0, &y);
            let o = sc.world.observe(f, 0.0, &y);
            let t = sc.world.equation_terms(&o);
            let (v, g) = (sc.start.speed_m_s, sc.start.flight_path_rad);
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1e-6);
            assert!(
                close(sum(&t.speed), d[3]),
                "{model}: {} {}",
                sum(&t.speed),
                d[3]
            );
            assert!(close(sum(&t.flight_path), v * d[4]), "{model}");
            assert!(close(sum(&t.heading), v * g.cos() * d[5]), "{model}");
        }
    }
}
