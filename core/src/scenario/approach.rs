//! `[start] from = "approach"`: the entry interface state from the approach hyperbola. The
//! arrival's hyperbolic excess speed v∞ and its vacuum periapsis r_p (or the flight-path angle
//! at the interface) give, by the conservation of energy and angular momentum on the conic,
//! the inertial speed V_EI = √(v∞² + 2μ/r_EI) and flight-path angle
//! cos γ_EI = r_p V_p / (r_EI V_EI), V_p = √(v∞² + 2μ/r_p), γ_EI < 0 (arriving). The interface
//! point and heading are the file's (`latitude_deg`, `longitude_deg`, `heading_deg`, inertial),
//! or, given the arrival asymptote (its declination and right ascension, and the aim point's
//! B-plane angle), where the incoming branch crosses the interface ([`crate::hyperbola`]).

use super::checks::required;
use super::{ScenarioError, StartFile};
use crate::params as P;
use crate::planet::Planet;
use crate::units::{deg_to_rad, km_to_m, rad_to_deg};

/// The interface state of an approach (inertial).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct ApproachState {
    /// Inertial speed (km/s).
    pub speed_km_s: f64,
    /// Inertial flight-path angle (deg).
    pub flight_path_deg: f64,
    /// Latitude, longitude and inertial heading (deg), when the asymptote places them.
    pub point_deg: Option<(f64, f64, f64)>,
}

/// The interface state at the start altitude `alt_km` of the approach `st` to `planet`.
pub(super) fn interface_state(
    st: &StartFile,
    planet: &Planet,
    alt_km: f64,
) -> Result<ApproachState, ScenarioError> {
    if st.speed_km_s.is_some() {
        return Err(ScenarioError::new(
            "start.speed_km_s",
            "start.approach_speed_given",
            &[],
        ));
    }
    let v_inf_km_s = P::START_V_INFINITY.check(required(
        P::START_V_INFINITY.key,
        st.v_infinity_km_s,
        "start.missing_v_infinity",
    )?)?;
    let mu = planet.mu_m3_s2;
    let r_ei = planet.radius_m + km_to_m(alt_km);
    let v_inf = km_to_m(v_inf_km_s);
    let v_ei = (v_inf * v_inf + 2.0 * mu / r_ei).sqrt();
    let gamma_deg = match (st.periapsis_altitude_km, st.flight_path_deg) {
        (Some(_), Some(_)) => {
            return Err(ScenarioError::new(
                "start.periapsis_altitude_km",
                "start.periapsis_and_flight_path",
                &[],
            ));
        }
        (None, Some(g)) => P::START_FLIGHT_PATH.check(g)?,
        (Some(hp), None) => {
            let hp = P::START_PERIAPSIS_ALTITUDE.check(hp)?;
            let r_p = planet.radius_m + km_to_m(hp);
            if !(r_p > 0.0 && r_p < r_ei) {
                return Err(ScenarioError::new(
                    P::START_PERIAPSIS_ALTITUDE.key,
                    "start.periapsis_outside",
                    &[
                        ("value", &hp),
                        ("centre", &format!("{:.0}", -planet.radius_m / 1e3)),
                        ("interface", &alt_km),
                    ],
                ));
            }
            let v_p = (v_inf * v_inf + 2.0 * mu / r_p).sqrt();
            let cos_gamma = (r_p * v_p / (r_ei * v_ei)).min(1.0);
            -rad_to_deg(cos_gamma.acos())
        }
        (None, None) => {
            return Err(ScenarioError::new(
                P::START_PERIAPSIS_ALTITUDE.key,
                "start.missing_periapsis",
                &[],
            ));
        }
    };
    let point_deg = asymptote_point(st, planet, r_ei, v_ei, v_inf, gamma_deg)?;
    Ok(ApproachState {
        speed_km_s: v_ei / 1e3,
        flight_path_deg: gamma_deg,
        point_deg,
    })
}

/// The interface point and heading (deg) that the file's arrival asymptote places, if it gives
/// one: all three of its keys, and none of the point's own.
fn asymptote_point(
    st: &StartFile,
    planet: &Planet,
    r_ei: f64,
    v_ei: f64,
    v_inf: f64,
    gamma_deg: f64,
) -> Result<Option<(f64, f64, f64)>, ScenarioError> {
    let keys = [
        (P::START_ASYMPTOTE_DECLINATION, st.asymptote_declination_deg),
        (
            P::START_ASYMPTOTE_RIGHT_ASCENSION,
            st.asymptote_right_ascension_deg,
        ),
        (P::START_B_PLANE_ANGLE, st.b_plane_angle_deg),
    ];
    let given = keys.iter().filter(|(_, v)| v.is_some()).count();
    if given == 0 {
        return Ok(None);
    }
    if let Some((p, _)) = keys.iter().find(|(_, v)| v.is_none()) {
        return Err(ScenarioError::new(p.key, "start.asymptote_incomplete", &[]));
    }
    for (key, v) in [
        (P::START_LATITUDE.key, st.latitude_deg),
        (P::START_LONGITUDE.key, st.longitude_deg),
        (P::START_HEADING.key, st.heading_deg),
    ] {
        if v.is_some() {
            return Err(ScenarioError::new(key, "start.asymptote_and_point", &[]));
        }
    }
    let mut deg = [0.0; 3];
    for (d, (p, v)) in deg.iter_mut().zip(keys) {
        *d = p.check(v.unwrap_or_default())?;
    }
    let grazing = || ScenarioError::new(P::START_FLIGHT_PATH.key, "start.asymptote_grazing", &[]);
    if gamma_deg >= 0.0 {
        return Err(grazing());
    }
    let s = crate::hyperbola::direction(deg_to_rad(deg[0]), deg_to_rad(deg[1]));
    let gamma = deg_to_rad(gamma_deg);
    let r_p = crate::hyperbola::periapsis_radius_m(r_ei, v_ei, gamma, v_inf, planet.mu_m3_s2);
    let x = crate::hyperbola::interface_point(
        &s,
        deg_to_rad(deg[2]),
        v_inf,
        r_p,
        r_ei,
        planet.mu_m3_s2,
    )
    .ok_or_else(grazing)?;
    Ok(Some((
        rad_to_deg(x.lat_rad),
        rad_to_deg(x.lon_rad),
        rad_to_deg(x.heading_rad),
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mars at v∞ = 2.5 km/s: the interface speed against the vis-viva equation, and a
    /// periapsis at the interface altitude itself grazes it (γ = 0), one below it arrives
    /// descending; the angular momentum r V cos γ is the periapsis's r_p V_p to 1e-12.
    #[test]
    fn the_approach_hyperbola_gives_the_interface_state() {
        let mars = crate::planet::by_id("mars").unwrap();
        let mut st = StartFile {
            v_infinity_km_s: Some(2.5),
            periapsis_altitude_km: Some(30.0),
            ..StartFile::default()
        };
        let a = interface_state(&st, mars, 120.0).unwrap();
        let (v, g) = (a.speed_km_s, a.flight_path_deg);
        let (mu, r) = (mars.mu_m3_s2, mars.radius_m + 120e3);
        let vv = (2.5e3f64.powi(2) + 2.0 * mu / r).sqrt() / 1e3;
        assert!((v - vv).abs() < 1e-12, "{v} vs {vv}");
        assert!(g < 0.0 && g > -20.0, "{g}");
        let rp = mars.radius_m + 30e3;
        let vp = (2.5e3f64.powi(2) + 2.0 * mu / rp).sqrt();
        let h = r * v * 1e3 * g.to_radians().cos();
        assert!((h - rp * vp).abs() < 1e-12 * h, "{h} vs {}", rp * vp);
        st.periapsis_altitude_km = Some(119.999_999);
        let g = interface_state(&st, mars, 120.0).unwrap().flight_path_deg;
        assert!(g.abs() < 0.1, "{g}");
        st.periapsis_altitude_km = Some(150.0);
        let e = interface_state(&st, mars, 120.0).unwrap_err();
        assert_eq!(e.key, "start.periapsis_altitude_km");
        st.periapsis_altitude_km = None;
        assert_eq!(
            interface_state(&st, mars, 120.0).unwrap_err().key,
            "start.periapsis_altitude_km"
        );
    }
}
