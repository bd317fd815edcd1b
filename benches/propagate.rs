//! Benchmarks of the simulation core: one full entry propagation of each preset (the live
//! re-simulation budget is one frame, 16 ms; the target for the default preset is 200 µs).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn presets(c: &mut Criterion) {
    for p in edla::sim::PRESETS {
        let sc = p.scenario();
        c.bench_function(&format!("propagate/{}", p.id), |b| {
            b.iter(|| black_box(sc.run()))
        });
    }
    let text = edla::sim::preset("fire-ii").unwrap().toml;
    c.bench_function("parse+validate/fire-ii", |b| {
        b.iter(|| black_box(edla::sim::Scenario::from_toml(black_box(text), None).unwrap()))
    });
}

criterion_group!(benches, presets);
criterion_main!(benches);
