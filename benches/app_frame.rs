//! One frame of the interactive app after a slider move, without a GPU: the re-simulation, the
//! figure rebuild and egui's layout and tessellation of the whole window (what the browser test
//! times as "app frame CPU", plus the tessellation it leaves to eframe). Stardust with the closed
//! form and the term magnitudes on is the heaviest view the browser test holds to 16 ms.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

use edla::app::inputs::Input;
use edla::app::{NoFiles, UiState, app_ui};

/// The views the browser test times, at its 1280×720 viewport.
const QUERIES: [(&str, &str); 4] = [
    ("fire-ii-plots", "preset=fire-ii&view=plots"),
    (
        "stardust-theory-terms",
        "preset=stardust&view=all&theory=1&plots=altitude-speed,deceleration,total-heat-flux,terms",
    ),
    ("huygens-all", "preset=huygens&view=all"),
    ("saturn-v-all", "preset=saturn-v&view=all"),
];

fn frame(c: &mut Criterion) {
    let mut group = c.benchmark_group("app-frame");
    for (name, query) in QUERIES {
        let ctx = egui::Context::default();
        let mut st = edla::app::url::state_from_query(query);
        let mut us = UiState::default();
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(
                egui::Pos2::ZERO,
                egui::vec2(1280.0, 720.0),
            )),
            ..Default::default()
        };
        // Two warm-up frames: fonts and layout caches as in a running page.
        for _ in 0..2 {
            let out = ctx.run_ui(input.clone(), |ui| {
                app_ui(ui, &mut st, &mut us, &mut NoFiles, 0.0)
            });
            black_box(ctx.tessellate(out.shapes, out.pixels_per_point));
        }
        let base = st.input(Input::FlightPath);
        let mut k = 0u32;
        group.bench_function(name, |b| {
            b.iter(|| {
                k += 1;
                st.set_input(Input::FlightPath, base - 0.01 * f64::from(k % 50));
                st.resimulate(false);
                let out = ctx.run_ui(input.clone(), |ui| {
                    app_ui(ui, &mut st, &mut us, &mut NoFiles, 0.0)
                });
                black_box(ctx.tessellate(out.shapes, out.pixels_per_point))
            })
        });
        group.bench_function(format!("{name}/resimulate-only"), |b| {
            b.iter(|| {
                k += 1;
                st.set_input(Input::FlightPath, base - 0.01 * f64::from(k % 50));
                st.resimulate(false);
            })
        });
        group.bench_function(format!("{name}/ui-only"), |b| {
            b.iter(|| {
                let out = ctx.run_ui(input.clone(), |ui| {
                    app_ui(ui, &mut st, &mut us, &mut NoFiles, 0.0)
                });
                black_box(out)
            })
        });
    }
    group.finish();
}

/// Re-simulating a guided aerocapture, full and while a slider is dragged (the coarser
/// guidance the app flies when a full run would not fit a frame), with the overlays of the
/// other models on as the app has them by default.
fn guided_drag(c: &mut Criterion) {
    let mut group = c.benchmark_group("app-resimulate");
    for id in ["mars-aerocapture", "titan-aerocapture", "msl-guided"] {
        let mut st = edla::app::AppState::new(id);
        let base = st.input(Input::FlightPath);
        let mut k = 0u32;
        group.bench_function(format!("{id}/full"), |b| {
            b.iter(|| {
                k += 1;
                st.set_input(Input::FlightPath, base - 0.001 * f64::from(k % 50));
                st.resimulate(false);
            })
        });
        group.bench_function(format!("{id}/dragging"), |b| {
            b.iter(|| {
                k += 1;
                // Over a frame's budget, as the full run above left it.
                st.last_update_ms = 1000.0;
                st.set_input(Input::FlightPath, base - 0.001 * f64::from(k % 50));
                st.resimulate(true);
            })
        });
    }
    group.finish();
}

criterion_group!(benches, frame, guided_drag);
criterion_main!(benches);
