//! The ascent part of `edla simulate`'s summary: each stage's burnout, the highest point and
//! max-Q, the orbit at the end, and the Δv budget as a table.

use std::fmt::Write as _;

use crate::sim::trajectory::Trajectory;
use crate::sim::units::{m_to_km, rad_to_deg};

/// Appends the ascent tables to `o` (nothing for a run without a launch vehicle).
pub fn ascent_text(o: &mut String, t: &Trajectory) {
    let Some(b) = t.delta_v_budget() else { return };
    let _ = writeln!(
        o,
        "\n{:<16} {:>9} {:>13} {:>12} {:>15} {:>7} {:>7} {:>11} {:>14}",
        "burnout",
        "time (s)",
        "altitude (km)",
        "speed (km/s)",
        "inertial (km/s)",
        "γ (°)",
        "γᵢ (°)",
        "mass (kg)",
        "downrange (km)"
    );
    for x in t.burnouts() {
        let s = &x.sample;
        let _ = writeln!(
            o,
            "{:<16} {:>9.2} {:>13.2} {:>12.4} {:>15.4} {:>7.2} {:>7.2} {:>11.0} {:>14.1}",
            format!("{} {}", x.stage, x.name),
            s.t_s,
            m_to_km(s.alt_m),
            m_to_km(s.speed_m_s),
            m_to_km(x.inertial_speed_m_s),
            rad_to_deg(s.flight_path_rad),
            rad_to_deg(x.inertial_flight_path_rad),
            s.mass_kg,
            m_to_km(s.downrange_m),
        );
    }
    let q = &t.summary.peak_dynamic_pressure;
    let _ = writeln!(
        o,
        "highest point {:.2} km; max-Q {:.2} kPa at {:.1} s, {:.2} km",
        m_to_km(t.max_altitude_m()),
        q.value / 1e3,
        q.t_s,
        m_to_km(q.alt_m)
    );
    match t.final_orbit() {
        Some(e) if e.is_orbit(&t.world) => {
            let _ = writeln!(
                o,
                "orbit: {:.1} × {:.1} km, inclination {:.2}°, eccentricity {:.5}, period {:.2} min",
                m_to_km(e.perigee_alt_m),
                m_to_km(e.apogee_alt_m),
                rad_to_deg(e.inclination_rad),
                e.eccentricity,
                e.period_s / 60.0
            );
        }
        Some(e) if !e.apogee_alt_m.is_finite() => {
            let _ = writeln!(
                o,
                "no orbit: escape (eccentricity {:.5}, no apogee), perigee {:.1} km",
                e.eccentricity,
                m_to_km(e.perigee_alt_m)
            );
        }
        Some(e) => {
            let _ = writeln!(
                o,
                "no orbit: perigee {:.1} km, below the orbit floor {:.0} km",
                m_to_km(e.perigee_alt_m),
                m_to_km(crate::sim::orbit::orbit_floor_m(&t.world))
            );
        }
        None => {}
    }
    let _ = writeln!(o, "\nΔv budget (inertial speed)           m/s");
    let rows = [
        ("ideal Σ c ln(m0/mf)", b.ideal_m_s),
        ("− thrust lost to ambient pressure", -b.pressure_loss_m_s),
        ("− gravity loss ∫ g sin γᵢ dt", -b.gravity_loss_m_s),
        ("− drag loss ∫ D/m dt", -b.drag_loss_m_s),
        ("− steering loss ∫ T/m (1 − cos α) dt", -b.steering_loss_m_s),
        ("  of which off the airspeed", -b.steering_off_airspeed_m_s),
        ("+ pitch-over kick", b.kick_m_s),
        ("+ held start path", b.held_path_m_s),
        ("= achieved (end − start)", b.achieved_m_s),
    ];
    for (label, v) in rows {
        let _ = writeln!(o, "{label:<36} {v:>9.1}");
    }
    let _ = writeln!(
        o,
        "(start {:.1} m/s, end {:.1} m/s; closure error {:.3} m/s)",
        b.start_speed_m_s,
        b.start_speed_m_s + b.achieved_m_s,
        b.closure_error_m_s()
    );
}
