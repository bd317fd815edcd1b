//! The entry guidance's reference table and its flight, for a scenario with `[guidance]`:
//!   cargo run -p edla-core --example entry_guidance_table -- scenarios/msl-guided.toml
//! Prints the reference (bank, vertical L/D, range) and every 20th row of its table (speed,
//! range to go, drag, altitude rate, the adjoint gains F1, F2, F3), then the guided flight at
//! 30 instants: bank flown and commanded, range to go and crossrange, and the range control's
//! predicted range error R − R_p.
#![allow(clippy::disallowed_methods)]

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: entry_guidance_table SCENARIO.toml");
        std::process::exit(2);
    };
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        eprintln!("{path}: {e}");
        std::process::exit(1)
    });
    let sc = edla_core::scenario::Scenario::from_toml(&text, None).unwrap_or_else(|e| {
        eprintln!("{path}: {}: {}", e.key, e.message());
        std::process::exit(1)
    });
    let Some(g) = sc.world.entry_guidance.clone() else {
        eprintln!("{path}: no entry guidance ([guidance] kind = \"msl\")");
        std::process::exit(1)
    };
    let km = |m: f64| m / 1e3;
    let r = g.law.reference().expect("msl-guided flies the Apollo law");
    println!(
        "reference: bank {:.2}°, vertical L/D {:.4}, range {:.1} km, {} rows",
        r.bank_rad.to_degrees(),
        r.lift_to_drag_vertical,
        km(r.range_m),
        r.rows.len()
    );
    println!(
        "{:>8} {:>9} {:>8} {:>8} {:>10} {:>8} {:>11}",
        "V (m/s)", "R (km)", "D (m/s²)", "ṙ (m/s)", "F1 (s²)", "F2 (s)", "F3 (km)"
    );
    for row in r.rows.iter().step_by(20) {
        println!(
            "{:8.1} {:9.1} {:8.2} {:8.1} {:10.1} {:8.1} {:11.1}",
            row.speed_m_s,
            km(row.range_m),
            row.drag_m_s2,
            row.altitude_rate_m_s,
            row.range_per_drag_s2,
            row.range_per_altitude_rate_s,
            km(row.range_per_lift_to_drag_m)
        );
    }
    let t = sc.run();
    let radius = sc.world.planet.radius_m;
    println!(
        "\n{:>7} {:>8} {:>7} {:>8} {:>8} {:>9} {:>9} {:>9}",
        "t (s)", "V (m/s)", "h (km)", "σ (°)", "σ_c (°)", "R (km)", "xr (km)", "R−Rp (km)"
    );
    for s in t.resample(30) {
        let b = g
            .law
            .steering()
            .unwrap()
            .target
            .bearing(s.lat_rad, s.lon_rad, s.heading_rad);
        let row = r.at(s.speed_m_s);
        let d = s.dynamic_pressure_pa * s.drag_area_m2 / s.mass_kg;
        let predicted = row.range_m
            + row.range_per_drag_s2 * (d - row.drag_m_s2)
            + row.range_per_altitude_rate_s * (s.vertical_speed_m_s() - row.altitude_rate_m_s);
        println!(
            "{:7.1} {:8.1} {:7.2} {:8.2} {:8.2} {:9.2} {:9.2} {:9.2}",
            s.t_s,
            s.speed_m_s,
            km(s.alt_m),
            s.bank_rad.to_degrees(),
            s.bank_command_rad.to_degrees(),
            km(b.range_rad * radius),
            km(b.crossrange_rad * radius),
            km(b.range_rad * radius - predicted)
        );
    }
}
