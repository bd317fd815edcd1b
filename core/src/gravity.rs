//! Gravity models: none, constant, inverse-square, inverse-square with J2.

use crate::math::DetMath;
use nalgebra::Vector3;

use super::planet::Planet;

/// Which gravity field acts on the vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum GravityModel {
    /// No gravity (for checking closed forms that neglect it).
    None,
    /// Constant g = μ/R², radial, independent of altitude.
    Constant,
    /// Point mass: g = μ/r².
    InverseSquare,
    /// Point mass plus the J2 zonal harmonic (oblateness).
    J2,
}

impl GravityModel {
    /// Scenario-file name of the model.
    pub fn id(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Constant => "constant",
            Self::InverseSquare => "inverse-square",
            Self::J2 => "j2",
        }
    }
}

/// Gravity in the local vertical frame: `down_m_s2` towards the planet centre and
/// `north_m_s2` along the local meridian (positive towards North; only J2 has one).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalGravity {
    /// Component towards the centre (m/s²), positive down.
    pub down_m_s2: f64,
    /// Component towards local North (m/s²).
    pub north_m_s2: f64,
}

/// Gravity at radius `r_m` and geocentric latitude `lat_rad`, in the local vertical frame.
///
/// With U = −μ/r [1 − J2 (R/r)² P₂(sin φ)], g = ∇(−U): the radial component is
/// μ/r² [1 − 1.5 J2 (R/r)² (3 sin²φ − 1)] and the northward one −3 μ/r² J2 (R/r)² sin φ cos φ.
pub fn local(model: GravityModel, planet: &Planet, r_m: f64, lat_rad: f64) -> LocalGravity {
    let mu = planet.mu_m3_s2;
    match model {
        GravityModel::None => LocalGravity {
            down_m_s2: 0.0,
            north_m_s2: 0.0,
        },
        GravityModel::Constant => LocalGravity {
            down_m_s2: planet.surface_gravity_m_s2(),
            north_m_s2: 0.0,
        },
        GravityModel::InverseSquare => LocalGravity {
            down_m_s2: mu / (r_m * r_m),
            north_m_s2: 0.0,
        },
        GravityModel::J2 => {
            let g_point = mu / (r_m * r_m);
            let k = planet.j2 * (planet.radius_m / r_m).powi(2);
            let (s, c) = lat_rad.dsin_cos();
            LocalGravity {
                down_m_s2: g_point * (1.0 - 1.5 * k * (3.0 * s * s - 1.0)),
                north_m_s2: -3.0 * g_point * k * s * c,
            }
        }
    }
}

/// Gravity acceleration vector (m/s²) at the planet-centred position `r` (m), with z along the
/// spin axis: the Cartesian form of [`local`] (used by the inertial cross-check formulation).
pub fn cartesian(model: GravityModel, planet: &Planet, r: &Vector3<f64>) -> Vector3<f64> {
    let rn = r.norm();
    let mu = planet.mu_m3_s2;
    match model {
        GravityModel::None => Vector3::zeros(),
        GravityModel::Constant => -r / rn * planet.surface_gravity_m_s2(),
        GravityModel::InverseSquare => -r * (mu / (rn * rn * rn)),
        GravityModel::J2 => {
            // Vallado, Fundamentals of Astrodynamics, eq. 8-30 (J2 acceleration).
            let k = 1.5 * planet.j2 * (planet.radius_m / rn).powi(2);
            let z2 = (r.z / rn).powi(2);
            let f = mu / (rn * rn * rn);
            Vector3::new(
                -f * r.x * (1.0 - k * (5.0 * z2 - 1.0)),
                -f * r.y * (1.0 - k * (5.0 * z2 - 1.0)),
                -f * r.z * (1.0 - k * (5.0 * z2 - 3.0)),
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planet::EARTH;

    /// The local-frame and Cartesian J2 forms are two derivations of one field: they must agree
    /// to rounding (1e-12 relative) at any latitude.
    #[test]
    fn j2_local_matches_cartesian() {
        for lat_deg in [-80.0f64, -33.0, 0.0, 12.0, 45.0, 89.0] {
            let lat = lat_deg.to_radians();
            let lon = 0.7f64;
            let r = EARTH.radius_m + 300e3;
            let pos = Vector3::new(
                r * lat.dcos() * lon.dcos(),
                r * lat.dcos() * lon.dsin(),
                r * lat.dsin(),
            );
            let g = cartesian(GravityModel::J2, &EARTH, &pos);
            let up = pos / r;
            let north = Vector3::new(
                -lat.dsin() * lon.dcos(),
                -lat.dsin() * lon.dsin(),
                lat.dcos(),
            );
            let l = local(GravityModel::J2, &EARTH, r, lat);
            let scale = g.norm();
            assert!(
                ((-g.dot(&up)) - l.down_m_s2).abs() < 1e-12 * scale,
                "down at {lat_deg}"
            );
            assert!(
                (g.dot(&north) - l.north_m_s2).abs() < 1e-12 * scale,
                "north at {lat_deg}"
            );
        }
    }

    #[test]
    fn j2_radial_gravity_at_equator_is_point_mass_times_one_plus_1_5_j2() {
        let r = EARTH.radius_m;
        let eq = local(GravityModel::J2, &EARTH, r, 0.0).down_m_s2;
        let pm = local(GravityModel::InverseSquare, &EARTH, r, 0.0).down_m_s2;
        // Factor 1 + 1.5 J2 at the equator: 1.0016239.
        assert!((eq / pm - (1.0 + 1.5 * EARTH.j2)).abs() < 1e-12);
    }
}
