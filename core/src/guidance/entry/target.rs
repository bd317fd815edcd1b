//! The target of a guided entry and the sphere's geometry that measures the flight against it:
//! range to go, the target's crossrange from the velocity's great circle, the miss of a point.

use crate::math::DetMath;

/// Where a guided entry aims (SI): a point on the surface and the condition at which the miss is
/// measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    /// Latitude (rad).
    pub lat_rad: f64,
    /// Longitude (rad).
    pub lon_rad: f64,
    /// The miss is measured where the planet-relative speed falls to this (m/s), e.g. a
    /// parachute deploy; `None`: at the run's stop.
    pub speed_m_s: Option<f64>,
}

/// The great-circle central angle (rad) between two points (haversine form, accurate for
/// short arcs).
pub fn central_angle_rad(lat1: f64, lon1: f64, lat2: f64, lon2: f64) -> f64 {
    let a = ((lat2 - lat1) / 2.0).dsin().powi(2)
        + lat1.dcos() * lat2.dcos() * ((lon2 - lon1) / 2.0).dsin().powi(2);
    2.0 * a.sqrt().min(1.0).dasin()
}

/// The initial azimuth (rad, from North towards East) of the great circle from point 1 to 2.
pub fn azimuth_rad(lat1: f64, lon1: f64, lat2: f64, lon2: f64) -> f64 {
    let dl = lon2 - lon1;
    (dl.dsin() * lat2.dcos())
        .datan2(lat1.dcos() * lat2.dsin() - lat1.dsin() * lat2.dcos() * dl.dcos())
}

/// An angle wrapped into (−π, π].
pub fn wrap_pi(a: f64) -> f64 {
    let w = (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
    if w == -std::f64::consts::PI {
        std::f64::consts::PI
    } else {
        w
    }
}

/// The target as seen from a vehicle at one instant (angles in rad on the unit sphere).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bearing {
    /// Central angle to the target: the range to go over the planet's radius.
    pub range_rad: f64,
    /// The target's azimuth minus the heading, in (−π, π]: positive when the target lies to the
    /// right of the velocity.
    pub heading_error_rad: f64,
    /// The target's angular distance from the velocity's great circle, positive to the right
    /// (asin(sin θ sin Δψ)): the crossrange the bank reversals keep within a corridor.
    pub crossrange_rad: f64,
    /// The target's distance along that great circle (rad; negative once it is behind).
    pub downrange_rad: f64,
}

impl Target {
    /// The target seen from latitude `lat_rad`, longitude `lon_rad`, flying along
    /// `heading_rad`.
    pub fn bearing(&self, lat_rad: f64, lon_rad: f64, heading_rad: f64) -> Bearing {
        let theta = central_angle_rad(lat_rad, lon_rad, self.lat_rad, self.lon_rad);
        let dpsi = wrap_pi(azimuth_rad(lat_rad, lon_rad, self.lat_rad, self.lon_rad) - heading_rad);
        let cross = (theta.dsin() * dpsi.dsin()).clamp(-1.0, 1.0).dasin();
        // Along-track: the spherical right triangle's other leg, cos θ = cos a cos x.
        let along = (theta.dsin() * dpsi.dcos()).datan2(theta.dcos());
        Bearing {
            range_rad: theta,
            heading_error_rad: dpsi,
            crossrange_rad: cross,
            downrange_rad: along,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::deg_to_rad;

    #[test]
    fn a_quarter_of_the_equator_is_ninety_degrees_east() {
        let a = central_angle_rad(0.0, 0.0, 0.0, deg_to_rad(90.0));
        assert!((a - deg_to_rad(90.0)).abs() < 1e-12);
        assert!((azimuth_rad(0.0, 0.0, 0.0, deg_to_rad(10.0)) - deg_to_rad(90.0)).abs() < 1e-12);
        // Due North from the equator.
        assert!(azimuth_rad(0.0, 0.0, deg_to_rad(5.0), 0.0).abs() < 1e-12);
    }

    #[test]
    fn the_bearing_splits_the_range_into_downrange_and_crossrange() {
        // Flying East along the equator, a target 1° North of a point 10° ahead: the crossrange
        // is −1° (to the left), the downrange 10° (to within the sphere's excess), and the two
        // legs give back the range (cos θ = cos a cos x).
        let t = Target {
            lat_rad: deg_to_rad(1.0),
            lon_rad: deg_to_rad(10.0),
            speed_m_s: None,
        };
        let b = t.bearing(0.0, 0.0, deg_to_rad(90.0));
        assert!((b.crossrange_rad + deg_to_rad(1.0)).abs() < 1e-12, "{b:?}");
        assert!((b.downrange_rad - deg_to_rad(10.0)).abs() < 1e-12, "{b:?}");
        let c = b.downrange_rad.cos() * b.crossrange_rad.cos();
        assert!((c - b.range_rad.cos()).abs() < 1e-14);
        assert!(b.heading_error_rad < 0.0);
    }

    #[test]
    fn angles_wrap_into_the_half_open_interval() {
        assert!((wrap_pi(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((wrap_pi(-0.5) + 0.5).abs() < 1e-15);
        assert!((wrap_pi(deg_to_rad(350.0)) + deg_to_rad(10.0)).abs() < 1e-12);
    }
}
