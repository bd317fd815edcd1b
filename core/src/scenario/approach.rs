//! `[start] from = "approach"`: the entry interface state from the approach hyperbola. The
//! arrival's hyperbolic excess speed v∞ and its vacuum periapsis r_p (or the flight-path angle
//! at the interface) give, by the conservation of energy and angular momentum on the conic,
//! the inertial speed V_EI = √(v∞² + 2μ/r_EI) and flight-path angle
//! cos γ_EI = r_p V_p / (r_EI V_EI), V_p = √(v∞² + 2μ/r_p), γ_EI < 0 (arriving). The arrival
//! asymptote's direction is the file's interface point and heading (`latitude_deg`,
//! `longitude_deg`, `heading_deg`, inertial).

use super::checks::required;
use super::{ScenarioError, StartFile};
use crate::params as P;
use crate::planet::Planet;
use crate::units::{km_to_m, rad_to_deg};

/// The inertial speed (km/s) and flight-path angle (deg) at the start altitude `alt_km` of the
/// approach `st` to `planet`.
pub(super) fn interface_state(
    st: &StartFile,
    planet: &Planet,
    alt_km: f64,
) -> Result<(f64, f64), ScenarioError> {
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
    Ok((v_ei / 1e3, gamma_deg))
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
        let (v, g) = interface_state(&st, mars, 120.0).unwrap();
        let (mu, r) = (mars.mu_m3_s2, mars.radius_m + 120e3);
        let vv = (2.5e3f64.powi(2) + 2.0 * mu / r).sqrt() / 1e3;
        assert!((v - vv).abs() < 1e-12, "{v} vs {vv}");
        assert!(g < 0.0 && g > -20.0, "{g}");
        let rp = mars.radius_m + 30e3;
        let vp = (2.5e3f64.powi(2) + 2.0 * mu / rp).sqrt();
        let h = r * v * 1e3 * g.to_radians().cos();
        assert!((h - rp * vp).abs() < 1e-12 * h, "{h} vs {}", rp * vp);
        st.periapsis_altitude_km = Some(119.999_999);
        let (_, g) = interface_state(&st, mars, 120.0).unwrap();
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
