//! A scenario's atmosphere as a table, for another tool to fly the same air (AMAT's
//! `Planet.loadAtmosphereModel` reads it with heights in m):
//!   cargo run -p edla-core --example atmosphere_table -- SCENARIO.toml [TOP_KM] [STEP_M]
//! Columns: altitude (m), temperature (K), pressure (Pa), density (kg/m³); from 0 to TOP_KM
//! (default 200) every STEP_M (default 100 m).
#![allow(clippy::disallowed_methods)]

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let Some(path) = args.get(1) else {
        eprintln!("usage: atmosphere_table SCENARIO.toml [TOP_KM] [STEP_M]");
        std::process::exit(2);
    };
    let number = |i: usize, default: f64| -> f64 {
        args.get(i).map_or(default, |a| {
            a.parse().unwrap_or_else(|_| {
                eprintln!("{a}: not a number");
                std::process::exit(2)
            })
        })
    };
    let (top_km, step_m) = (number(2, 200.0), number(3, 100.0));
    if !(top_km > 0.0 && step_m > 0.0 && top_km * 1e3 / step_m <= 1e6) {
        eprintln!("TOP_KM and STEP_M must be positive, at most 10^6 rows");
        std::process::exit(2);
    }
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| {
        eprintln!("{path}: {e}");
        std::process::exit(1)
    });
    let sc = edla_core::scenario::Scenario::from_toml(&text, None).unwrap_or_else(|e| {
        eprintln!("{path}: {}: {}", e.key, e.message());
        std::process::exit(1)
    });
    let n = (top_km * 1e3 / step_m).round() as usize;
    for i in 0..=n {
        let h = i as f64 * step_m;
        let a = sc.world.atmosphere.at(h);
        println!(
            "{h} {} {:e} {:e}",
            a.temperature_k, a.pressure_pa, a.density_kg_m3
        );
    }
}
