//! The summary's error against an rtol = 1e-11 run, per preset and tolerance, with the number
//! of right-hand-side evaluations (to tune the integrator):
//! `cargo run --release -p edla-core --example precision_sweep -- [PRESET…]`, tolerances from `RTOLS`
//! (comma-separated, default 1e-6,1e-7,4e-8,1e-8). Columns: peak g, convective, radiative,
//! total and DKR heat-flux peaks, peak dynamic pressure, convective and total heat loads
//! (`-` where the preset has none).

// A command-line tool over the core, not the core: it may read its arguments and the
// environment (core/clippy.toml bans that inside the core).
#![allow(clippy::disallowed_methods)]

use edla_core::trajectory::Summary;

fn with_rtol(sc: &edla_core::Scenario, rtol: f64) -> edla_core::Scenario {
    let mut t = sc.clone();
    t.method = sc.method.with_rtol(rtol);
    t
}

fn quantities(s: &Summary) -> [f64; 8] {
    [
        s.peak_deceleration.value,
        s.peak_heat_flux.value,
        s.peak_radiative_heat_flux.value,
        s.peak_total_heat_flux.value,
        s.peak_heat_flux_dkr.value,
        s.peak_dynamic_pressure.value,
        s.heat_load_j_m2,
        s.total_heat_load_j_m2,
    ]
}

fn main() {
    let ids: Vec<String> = std::env::args().skip(1).collect();
    let rtols: Vec<f64> = std::env::var("RTOLS")
        .ok()
        .map(|v| v.split(',').filter_map(|x| x.parse().ok()).collect())
        .unwrap_or_else(|| vec![1e-6, 1e-7, 4e-8, 1e-8]);
    for p in edla_core::PRESETS {
        if !ids.is_empty() && !ids.iter().any(|i| i == p.id) {
            continue;
        }
        let sc = p.scenario();
        let reference = quantities(&with_rtol(&sc, 1e-11).run().summary);
        println!("{}", p.id);
        for &rtol in &rtols {
            let t = with_rtol(&sc, rtol).run();
            let errors: Vec<String> = quantities(&t.summary)
                .iter()
                .zip(&reference)
                .map(|(v, r)| match *r {
                    0.0 => "-".to_string(),
                    r => format!("{:.0e}", ((v - r) / r).abs()),
                })
                .collect();
            println!(
                "  {rtol:.0e}: {:5} evaluations  {}",
                t.evaluations,
                errors.join(" ")
            );
        }
    }
}
