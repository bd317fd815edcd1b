//! The readable summary table of `edla simulate` (units in the headers).

use std::fmt::Write as _;

use crate::sim::scenario::Scenario;
use crate::sim::trajectory::Trajectory;
use crate::sim::units::{j_m2_to_j_cm2, m_to_km, rad_to_deg, w_m2_to_w_cm2};

/// The readable summary table of a run (units in the headers).
pub fn summary_text(sc: &Scenario, t: &Trajectory) -> String {
    let w = &sc.world;
    let s = &t.summary;
    let f = &s.final_sample;
    let mut o = String::new();
    let _ = writeln!(o, "{} — {}", sc.name, sc.description);
    let _ = writeln!(
        o,
        "planet {}, model {}, gravity {}, atmosphere {}",
        w.planet.id,
        w.model.id(),
        w.gravity.id(),
        w.atmosphere.kind_id()
    );
    let _ = writeln!(
        o,
        "stop: {} ({}), {} steps, {} evaluations\n",
        t.stop_reason.describe(),
        t.stop_reason.id(),
        t.segments.len(),
        t.evaluations
    );
    let _ = writeln!(
        o,
        "{:<28} {:>12} {:>10} {:>14} {:>13}",
        "peak", "value", "time (s)", "altitude (km)", "speed (km/s)"
    );
    let rows = [
        ("deceleration (g)", &s.peak_deceleration, 1.0),
        ("heat flux (W/cm²)", &s.peak_heat_flux, w_m2_to_w_cm2(1.0)),
        (
            "dynamic pressure (kPa)",
            &s.peak_dynamic_pressure,
            m_to_km(1.0),
        ),
    ];
    for (name, p, k) in rows {
        let _ = writeln!(
            o,
            "{:<28} {:>12.4} {:>10.3} {:>14.3} {:>13.4}",
            name,
            p.value * k,
            p.t_s,
            m_to_km(p.alt_m),
            m_to_km(p.speed_m_s)
        );
    }
    let _ = writeln!(
        o,
        "{:<28} {:>12.1}\n",
        "heat load (J/cm²)",
        j_m2_to_j_cm2(s.heat_load_j_m2)
    );
    let _ = writeln!(
        o,
        "{:<10} {:>14} {:>13} {:>15} {:>13} {:>14} {:>15}",
        "final",
        "altitude (km)",
        "speed (km/s)",
        "flight path (°)",
        "latitude (°)",
        "longitude (°)",
        "downrange (km)"
    );
    let _ = writeln!(
        o,
        "t={:<8.2} {:>14.3} {:>13.4} {:>15.3} {:>13.4} {:>14.4} {:>15.2}",
        f.t_s,
        m_to_km(f.alt_m),
        m_to_km(f.speed_m_s),
        rad_to_deg(f.flight_path_rad),
        rad_to_deg(f.lat_rad),
        rad_to_deg(f.lon_rad),
        m_to_km(f.downrange_m)
    );
    if !t.events.is_empty() {
        let _ = writeln!(
            o,
            "\n{:<24} {:>10} {:>14} {:>13}",
            "event", "time (s)", "altitude (km)", "speed (km/s)"
        );
        for e in &t.events {
            let kind = serde_json::to_value(e.kind)
                .ok()
                .and_then(|v| v.as_str().map(String::from))
                .unwrap_or_default();
            let _ = writeln!(
                o,
                "{:<24} {:>10.3} {:>14.3} {:>13.4}",
                kind,
                e.t_s,
                m_to_km(e.alt_m),
                m_to_km(e.speed_m_s)
            );
        }
    }
    o
}
