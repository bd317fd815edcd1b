//! The nondimensional variables of entry (lecture notes 2.3), for any trajectory.
//!
//! - `speed_circular_ratio` = V / √(g r): 1 at circular speed;
//! - `u_energy` = V² / (g r): the kinetic-to-potential ratio of the glide equations;
//! - `density_ballistic` = ρ H / (β sin|γ₀|): Allen–Eggers' density variable, V/V_E =
//!   exp(−density_ballistic / 2) on every ballistic entry;
//! - `density_glide` = ρ r (L/D) / (2β): the equilibrium glide has u_energy = 1 / (1 +
//!   density_glide);
//! - `time_nd` = t √(g_s / R) and `range_nd` = s / R.
//!
//! H is the planet's exponential scale height (or the scenario's exponential atmosphere's), β
//! the hypersonic m/(C_D S), γ₀ the start flight-path angle (at least 0.1° for the variable to
//! stay finite), g the local gravity magnitude.

use super::atmosphere::Atmosphere;
use super::math::DetMath;
use super::trajectory::{Sample, Trajectory};

/// The nondimensional variables of one sample.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Nondimensional {
    /// V / √(g r).
    pub speed_circular_ratio: f64,
    /// V² / (g r).
    pub u_energy: f64,
    /// ρ H / (β sin|γ₀|).
    pub density_ballistic: f64,
    /// ρ r (L/D) / (2β).
    pub density_glide: f64,
    /// t √(g_s / R).
    pub time_nd: f64,
    /// s / R.
    pub range_nd: f64,
}

impl Nondimensional {
    /// CSV column names, in the order of [`Nondimensional::values`].
    pub const COLUMNS: [&'static str; 6] = [
        "speed_circular_ratio",
        "u_energy",
        "density_ballistic",
        "density_glide",
        "time_nd",
        "range_nd",
    ];

    /// The values in column order.
    pub fn values(&self) -> [f64; 6] {
        [
            self.speed_circular_ratio,
            self.u_energy,
            self.density_ballistic,
            self.density_glide,
            self.time_nd,
            self.range_nd,
        ]
    }
}

impl Trajectory {
    /// The scale height H used by the nondimensional density (m).
    pub fn reference_scale_height_m(&self) -> f64 {
        match &self.world.atmosphere {
            Atmosphere::Exponential(e) => e.scale_height_m,
            _ => self.world.planet.exp_scale_height_m,
        }
    }

    /// The nondimensional variables of sample `s` of this trajectory.
    pub fn nondimensional(&self, s: &Sample) -> Nondimensional {
        let p = &self.world.planet;
        let v = &self.world.vehicle;
        let r = p.radius_m + s.alt_m;
        let g = s.terms.gravity_m_s2.max(1e-12);
        let beta = v.ballistic_coefficient_kg_m2(s.mach);
        let gamma0 = self
            .samples
            .first()
            .map_or(0.0, |x| x.flight_path_rad)
            .abs()
            .max(0.1f64.to_radians());
        let u = s.speed_m_s * s.speed_m_s / (g * r);
        Nondimensional {
            speed_circular_ratio: u.sqrt(),
            u_energy: u,
            density_ballistic: s.density_kg_m3 * self.reference_scale_height_m()
                / (beta * gamma0.dsin()),
            density_glide: s.density_kg_m3 * r * v.lift_to_drag / (2.0 * beta),
            time_nd: s.t_s * (p.surface_gravity_m_s2() / p.radius_m).sqrt(),
            range_nd: s.downrange_m / p.radius_m,
        }
    }
}
