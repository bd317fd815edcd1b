//! The approach hyperbola in space: from the direction of its incoming asymptote, the angle of
//! its aim point in the B-plane and its periapsis radius, the inertial state where the incoming
//! branch crosses a given radius (the entry interface), as latitude, longitude, speed,
//! flight-path angle and heading (planet-fixed axes at t = 0, which are the inertial ones then).
//!
//! Conventions (Kizner's B-plane, as in Vallado, *Fundamentals of Astrodynamics*, §12):
//! Ŝ is the unit vector along the incoming asymptote, the arrival's velocity far from the planet
//! (its declination δ∞ and right ascension α∞ are measured in the planet's equator, from the
//! prime meridian at t = 0); T̂ = Ŝ × Ẑ / |Ŝ × Ẑ| lies in the equator's plane and R̂ = Ŝ × T̂;
//! the aim point B = b (cos θ T̂ + sin θ R̂), θ the B-plane angle, b the impact parameter. The
//! orbit's angular momentum points along B̂ × Ŝ: θ = 0 (aiming along T̂, south of the asymptote
//! seen from the planet for δ∞ = 0) gives a prograde equatorial pass, θ = 180° a retrograde one.

use nalgebra::Vector3;

/// The interface state of an approach (inertial, at t = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InterfacePoint {
    /// Latitude (rad).
    pub lat_rad: f64,
    /// Longitude (rad), of the planet-fixed axes at t = 0.
    pub lon_rad: f64,
    /// Inertial speed (m/s).
    pub speed_m_s: f64,
    /// Inertial flight-path angle (rad, negative: arriving).
    pub flight_path_rad: f64,
    /// Inertial heading (rad from North, towards East).
    pub heading_rad: f64,
    /// Position (m) and velocity (m/s), planet-centred inertial.
    pub position_m: Vector3<f64>,
    /// Velocity (m/s), planet-centred inertial.
    pub velocity_m_s: Vector3<f64>,
}

/// The unit vector of declination `dec_rad` and right ascension `ra_rad`.
pub fn direction(dec_rad: f64, ra_rad: f64) -> Vector3<f64> {
    Vector3::new(
        dec_rad.cos() * ra_rad.cos(),
        dec_rad.cos() * ra_rad.sin(),
        dec_rad.sin(),
    )
}

/// The B-plane axes (T̂, R̂) of an incoming asymptote `s` (unit). An asymptote along the pole
/// has no T̂ of its own: the prime meridian's X̂ stands in.
pub fn b_plane_axes(s: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let z = Vector3::z();
    let t = s.cross(&z);
    let t = if t.norm() > 1e-12 {
        t.normalize()
    } else {
        Vector3::x()
    };
    (t, s.cross(&t))
}

/// Where the incoming branch of the hyperbola with incoming asymptote `s` (unit), B-plane angle
/// `theta_rad`, excess speed `v_inf_m_s` and periapsis radius `r_p_m` about a body of
/// gravitational parameter `mu_m3_s2` crosses the radius `r_m` (> r_p): `None` if it does not.
pub fn interface_point(
    s: &Vector3<f64>,
    theta_rad: f64,
    v_inf_m_s: f64,
    r_p_m: f64,
    r_m: f64,
    mu_m3_s2: f64,
) -> Option<InterfacePoint> {
    if !(r_m > r_p_m && r_p_m > 0.0 && v_inf_m_s > 0.0) {
        return None;
    }
    let (t, r_axis) = b_plane_axes(s);
    let b_hat = theta_rad.cos() * t + theta_rad.sin() * r_axis;
    let h_hat = b_hat.cross(s);
    // e = 1 + r_p v∞²/μ; the incoming asymptote makes the angle β = acos(1/e) with the
    // periapsis direction P̂, on the far side of Q̂ = ĥ × P̂: Ŝ = cos β P̂ + sin β Q̂.
    let e = 1.0 + r_p_m * v_inf_m_s * v_inf_m_s / mu_m3_s2;
    let (cos_b, sin_b) = (1.0 / e, (e * e - 1.0).sqrt() / e);
    let p_hat = cos_b * s - sin_b * h_hat.cross(s);
    let q_hat = h_hat.cross(&p_hat);
    let p = r_p_m * (1.0 + e);
    // The incoming branch: true anomaly from −ν∞ up to 0 at the periapsis.
    let nu = -(((p / r_m) - 1.0) / e).clamp(-1.0, 1.0).acos();
    let position = r_m * (nu.cos() * p_hat + nu.sin() * q_hat);
    let v_scale = (mu_m3_s2 / p).sqrt();
    let velocity = v_scale * (-nu.sin() * p_hat + (e + nu.cos()) * q_hat);
    let lat = (position.z / r_m).asin();
    let lon = position.y.atan2(position.x);
    let up = position / r_m;
    let east = Vector3::new(-lon.sin(), lon.cos(), 0.0);
    let north = up.cross(&east);
    let speed = velocity.norm();
    Some(InterfacePoint {
        lat_rad: lat,
        lon_rad: lon,
        speed_m_s: speed,
        flight_path_rad: (velocity.dot(&up) / speed).asin(),
        heading_rad: velocity.dot(&east).atan2(velocity.dot(&north)),
        position_m: position,
        velocity_m_s: velocity,
    })
}

/// The periapsis radius (m) of the hyperbola of excess speed `v_inf_m_s` whose state at radius
/// `r_m` has inertial speed `v_m_s` and flight-path angle `gamma_rad`: the root of
/// v∞² r_p² + 2 μ r_p − h² = 0, h = r V cos γ (the conservation of angular momentum and
/// energy between there and the periapsis).
pub fn periapsis_radius_m(r_m: f64, v_m_s: f64, gamma_rad: f64, v_inf_m_s: f64, mu: f64) -> f64 {
    let h = r_m * v_m_s * gamma_rad.cos();
    let v2 = v_inf_m_s * v_inf_m_s;
    h * h / ((mu * mu + v2 * h * h).sqrt() + mu)
}

#[cfg(test)]
mod tests {
    use super::*;

    const MU_MARS: f64 = 4.282_837e13;
    const R_EI: f64 = 3_396_200.0 + 125_000.0;

    /// The state read back through the eccentricity vector (a second formulation): its
    /// incoming asymptote is Ŝ, its aim point's angle θ, its periapsis r_p, its energy v∞²/2.
    #[test]
    fn the_interface_state_has_the_asymptote_aim_and_periapsis_asked() {
        for (dec, ra, theta) in [
            (10.0f64, 40.0f64, 30.0f64),
            (-60.0, 200.0, -120.0),
            (0.0, 0.0, 0.0),
        ] {
            let s = direction(dec.to_radians(), ra.to_radians());
            let (v_inf, r_p) = (2_500.0, 3_396_200.0 + 40_000.0);
            let x = interface_point(&s, theta.to_radians(), v_inf, r_p, R_EI, MU_MARS).unwrap();
            let (r, v) = (x.position_m, x.velocity_m_s);
            let energy = 0.5 * v.norm_squared() - MU_MARS / r.norm();
            assert!(
                (energy - 0.5 * v_inf * v_inf).abs() < 1e-9 * energy,
                "{energy}"
            );
            let h = r.cross(&v);
            let e_vec = ((v.norm_squared() - MU_MARS / r.norm()) * r - r.dot(&v) * v) / MU_MARS;
            let e = e_vec.norm();
            let rp = h.norm_squared() / MU_MARS / (1.0 + e);
            assert!((rp - r_p).abs() < 1e-6, "r_p {rp} vs {r_p}");
            let (p_hat, h_hat) = (e_vec / e, h.normalize());
            let s_back = p_hat / e + ((e * e - 1.0).sqrt() / e) * h_hat.cross(&p_hat);
            assert!((s_back - s).norm() < 1e-12, "Ŝ {s_back} vs {s}");
            let b_hat = s.cross(&h_hat);
            let (t, ra_axis) = b_plane_axes(&s);
            let theta_back = b_hat.dot(&ra_axis).atan2(b_hat.dot(&t)).to_degrees();
            assert!(
                (theta_back - theta).abs() < 1e-9,
                "θ {theta_back} vs {theta}"
            );
            assert!(x.flight_path_rad < 0.0 && r.dot(&v) < 0.0, "arriving");
            // The flight-path angle's own route to the periapsis gives it back.
            let rp2 = periapsis_radius_m(R_EI, x.speed_m_s, x.flight_path_rad, v_inf, MU_MARS);
            assert!((rp2 - r_p).abs() < 1e-6, "{rp2} vs {r_p}");
        }
    }

    /// θ = 0 for an asymptote in the equator is a prograde equatorial pass: latitude 0,
    /// heading due East; θ = 180° the retrograde one, heading due West.
    #[test]
    fn the_b_plane_angle_sets_the_plane() {
        let s = direction(0.0, 0.0);
        let pro = interface_point(&s, 0.0, 3e3, 3.4e6, R_EI, MU_MARS).unwrap();
        assert!(pro.lat_rad.abs() < 1e-12 && (pro.heading_rad - 90f64.to_radians()).abs() < 1e-12);
        let retro = interface_point(&s, std::f64::consts::PI, 3e3, 3.4e6, R_EI, MU_MARS).unwrap();
        assert!(retro.lat_rad.abs() < 1e-9);
        assert!(
            (retro.heading_rad + 90f64.to_radians()).abs() < 1e-9,
            "{}",
            retro.heading_rad
        );
        assert!(interface_point(&s, 0.0, 3e3, R_EI + 1.0, R_EI, MU_MARS).is_none());
    }
}
