//! The osculating orbit of a state: the Keplerian ellipse (or hyperbola) the vehicle would fly
//! with the engines off and no air, from its inertial position and velocity (lecture notes 3.4;
//! Curtis, *Orbital Mechanics for Engineering Students*, ch. 2 and 4).
//!
//! With r and the inertial velocity (v_up, v_east, v_north) in the local frame at latitude φ:
//! energy ε = v²/2 − μ/r, a = −μ/(2ε), angular momentum h = r √(v_e² + v_n²),
//! e = √(1 − h²/(μ a)) (so r_p = a(1 − e), r_a = a(1 + e)), and the inclination from the polar
//! component of h, cos i = v_e cos φ / √(v_e² + v_n²). Period 2π √(a³/μ).

use crate::math::DetMath;
use crate::state::SphericalState;
use crate::world::World;

/// Perigee altitude (m) above which a planet with an atmosphere counts an orbit as reached: the
/// Kármán line's 100 km (for an airless body, the surface).
pub const ORBIT_FLOOR_WITH_AIR_M: f64 = 100.0e3;

/// Osculating elements.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct OrbitElements {
    /// Semi-major axis (m; negative for a hyperbola).
    pub semi_major_axis_m: f64,
    /// Eccentricity.
    pub eccentricity: f64,
    /// Perigee altitude above the reference sphere (m).
    pub perigee_alt_m: f64,
    /// Apogee altitude (m; infinite for an escape orbit).
    pub apogee_alt_m: f64,
    /// Inclination (rad).
    pub inclination_rad: f64,
    /// Period (s; infinite for an escape orbit).
    pub period_s: f64,
    /// Specific orbital energy (J/kg).
    pub energy_j_kg: f64,
}

impl OrbitElements {
    /// Whether the perigee clears the orbit floor of `world`'s planet (the vehicle stays up).
    pub fn is_orbit(&self, world: &World) -> bool {
        self.eccentricity < 1.0 && self.perigee_alt_m > orbit_floor_m(world)
    }
}

/// The orbit floor of `world` (m): [`ORBIT_FLOOR_WITH_AIR_M`] with an atmosphere, the ground
/// without.
pub fn orbit_floor_m(world: &World) -> f64 {
    if world.atmosphere.at(0.0).density_kg_m3 > 0.0 {
        ORBIT_FLOOR_WITH_AIR_M
    } else {
        world.terrain_altitude_m
    }
}

impl World {
    /// The osculating orbit of the planet-relative state `s` (the flat model has no orbit:
    /// `None`).
    pub fn osculating_orbit(&self, s: &SphericalState) -> Option<OrbitElements> {
        if self.model == crate::world::PlanetModel::Flat {
            return None;
        }
        let mu = self.planet.mu_m3_s2;
        let rad = self.planet.radius_m;
        let vi = s
            .relative_velocity()
            .relative_to_inertial(s.r_m, s.lat_rad, self.omega_rad_s());
        let (sg, cg) = vi.flight_path_rad.dsin_cos();
        let (ss, cs) = vi.heading_rad.dsin_cos();
        let v = vi.speed_m_s;
        let (_, ve, vn) = (v * sg, v * cg * ss, v * cg * cs);
        let r = s.r_m;
        let energy = 0.5 * v * v - mu / r;
        let h = r * v * cg.abs();
        let p = h * h / mu;
        let e = (1.0 + 2.0 * energy * p / mu).max(0.0).sqrt();
        let a = -mu / (2.0 * energy);
        let rp = p / (1.0 + e);
        let (ra, period) = if e < 1.0 && energy < 0.0 {
            (
                p / (1.0 - e),
                std::f64::consts::TAU * (a * a * a / mu).sqrt(),
            )
        } else {
            (f64::INFINITY, f64::INFINITY)
        };
        let horizontal = ve.dhypot(vn);
        let inclination = if horizontal > 0.0 {
            (ve * s.lat_rad.dcos() / horizontal)
                .clamp(-1.0, 1.0)
                .dacos()
        } else {
            std::f64::consts::FRAC_PI_2
        };
        Some(OrbitElements {
            semi_major_axis_m: a,
            eccentricity: e,
            perigee_alt_m: rp - rad,
            apogee_alt_m: ra - rad,
            inclination_rad: inclination,
            period_s: period,
            energy_j_kg: energy,
        })
    }
}

impl World {
    /// `n` points of the osculating orbit of state `s` as (latitude rad, longitude rad,
    /// altitude m), frozen at the state's instant: the ellipse in the planet-fixed frame of that
    /// moment (what a globe draws as "the orbit"). Empty for the flat model or an escape orbit.
    pub fn orbit_points(&self, s: &SphericalState, n: usize) -> Vec<(f64, f64, f64)> {
        let Some(el) = self.osculating_orbit(s) else {
            return Vec::new();
        };
        if el.eccentricity >= 1.0 || n < 2 {
            return Vec::new();
        }
        let mu = self.planet.mu_m3_s2;
        let (sp, cp) = s.lat_rad.dsin_cos();
        let (sl, cl) = s.lon_rad.dsin_cos();
        let up = [cp * cl, cp * sl, sp];
        let east = [-sl, cl, 0.0];
        let north = [-sp * cl, -sp * sl, cp];
        let vi = s
            .relative_velocity()
            .relative_to_inertial(s.r_m, s.lat_rad, self.omega_rad_s());
        let (sg, cg) = vi.flight_path_rad.dsin_cos();
        let (ss, cs) = vi.heading_rad.dsin_cos();
        let (vu, ve, vn) = (
            vi.speed_m_s * sg,
            vi.speed_m_s * cg * ss,
            vi.speed_m_s * cg * cs,
        );
        let pos = [0, 1, 2].map(|i| s.r_m * up[i]);
        let vel = [0, 1, 2].map(|i| vu * up[i] + ve * east[i] + vn * north[i]);
        let cross = |a: [f64; 3], b: [f64; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let norm = |a: [f64; 3]| (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        let h = cross(pos, vel);
        let hn = norm(h);
        let r = norm(pos);
        let vxh = cross(vel, h);
        let e_vec = [0, 1, 2].map(|i| vxh[i] / mu - pos[i] / r);
        let e = norm(e_vec);
        // The periapsis direction; a circular orbit has none: start at the state itself.
        let p_hat = if e > 1e-9 { e_vec.map(|x| x / e) } else { up };
        let h_hat = h.map(|x| x / hn);
        let q_hat = cross(h_hat, p_hat);
        let semi_latus = hn * hn / mu;
        (0..n)
            .map(|k| {
                let nu = std::f64::consts::TAU * k as f64 / (n - 1) as f64;
                let (sn, cn) = nu.dsin_cos();
                let rr = semi_latus / (1.0 + e * cn);
                let p = [0, 1, 2].map(|i| rr * (cn * p_hat[i] + sn * q_hat[i]));
                let lat = (p[2] / rr).clamp(-1.0, 1.0).dasin();
                let lon = p[1].datan2(p[0]);
                (lat, lon, rr - self.planet.radius_m)
            })
            .collect()
    }
}
