//! Flies a preset many times, for profiling the core (e.g. under `valgrind --tool=callgrind`):
//! `cargo run --release -p edla-core --example propagate_loop -- fire-ii 200`. `RTOL=1e-6` flies it at
//! that relative tolerance instead of the preset's (what a looser tolerance would save).

// A command-line tool over the core, not the core: it may read its arguments and the
// environment (core/clippy.toml bans that inside the core).
#![allow(clippy::disallowed_methods)]

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let id = args.get(1).map_or("fire-ii", String::as_str);
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(200);
    let mut sc = edla_core::preset(id)
        .unwrap_or_else(|| panic!("unknown preset {id}"))
        .scenario();
    if let Ok(text) = std::env::var("RTOL") {
        if matches!(sc.method, edla_core::integrate::Method::Rk4 { .. }) {
            panic!("RTOL: preset {id} integrates with a fixed step, which has no tolerance");
        }
        let [lo, hi] = edla_core::scenario::RTOL_RANGE;
        match text.parse::<f64>() {
            Ok(rtol) if (lo..=hi).contains(&rtol) => sc.method = sc.method.with_rtol(rtol),
            _ => panic!("RTOL = {text:?}: must be a number in [{lo:e}, {hi:e}]"),
        }
    }
    let mut steps = 0;
    for _ in 0..n {
        steps += std::hint::black_box(sc.run()).segments.len();
    }
    println!("{id}: {n} runs, {steps} steps");
}
