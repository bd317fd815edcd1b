//! Snapshot comparison for rendered images: the one place where the thresholds are set.
//!
//! A reference PNG lives in `tests/snapshots/NAME.png`. A pixel differs when any channel differs
//! by more than [`CHANNEL_TOLERANCE`]; the test fails when more than [`MAX_DIFFERING_FRACTION`]
//! of the pixels differ. On failure `NAME.new.png` (what was rendered) and `NAME.diff.png` (the
//! differing pixels in red over a faded copy) are written beside the reference.
//! `UPDATE_SNAPSHOTS=1 cargo test` rewrites the references instead.
//!
//! Why these numbers: the same driver gives identical bytes (the determinism test checks it);
//! between software rasterizers (lavapipe vs llvmpipe GL) about 0.02 % of pixels differ, at
//! antialiased edges, by up to ~60 levels. 0.5 % with 32 levels lets Mesa updates through and
//! still catches a moved label, a missing curve or a changed colour.

use std::path::PathBuf;

use edla::render::Image;

/// Largest per-channel difference (0–255) of a pixel that still counts as equal.
pub const CHANNEL_TOLERANCE: u8 = 32;
/// Largest fraction of differing pixels.
pub const MAX_DIFFERING_FRACTION: f64 = 0.005;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("snapshots")
}

fn load(path: &std::path::Path) -> Option<Image> {
    let img = image::open(path).ok()?.to_rgba8();
    Some(Image {
        width: img.width(),
        height: img.height(),
        rgba: img.into_raw(),
    })
}

/// Compares `img` with the reference `name`, or rewrites it under `UPDATE_SNAPSHOTS=1`.
pub fn assert_snapshot(name: &str, img: &Image) {
    let reference = dir().join(format!("{name}.png"));
    let new = dir().join(format!("{name}.new.png"));
    let diff = dir().join(format!("{name}.diff.png"));
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some_and(|v| v != "0") {
        img.save_png(&reference).unwrap();
        let _ = std::fs::remove_file(&new);
        let _ = std::fs::remove_file(&diff);
        eprintln!("snapshot {name}: reference rewritten");
        return;
    }
    let Some(want) = load(&reference) else {
        img.save_png(&new).unwrap();
        panic!(
            "snapshot {name}: no reference {}; wrote {} (run UPDATE_SNAPSHOTS=1 cargo test to accept it)",
            reference.display(),
            new.display()
        );
    };
    if (want.width, want.height) != (img.width, img.height) {
        img.save_png(&new).unwrap();
        panic!(
            "snapshot {name}: size {}x{} vs reference {}x{}; wrote {}",
            img.width,
            img.height,
            want.width,
            want.height,
            new.display()
        );
    }
    let mut differing = 0usize;
    let mut worst = 0u8;
    let mut diff_img = Vec::with_capacity(img.rgba.len());
    for (a, b) in img.rgba.chunks_exact(4).zip(want.rgba.chunks_exact(4)) {
        let d = (0..3).map(|k| a[k].abs_diff(b[k])).max().unwrap_or(0);
        worst = worst.max(d);
        if d > CHANNEL_TOLERANCE {
            differing += 1;
            diff_img.extend_from_slice(&[255, 0, 0, 255]);
        } else {
            diff_img.extend_from_slice(&[b[0] / 3 + 170, b[1] / 3 + 170, b[2] / 3 + 170, 255]);
        }
    }
    let fraction = differing as f64 / (img.width * img.height) as f64;
    if fraction > MAX_DIFFERING_FRACTION {
        img.save_png(&new).unwrap();
        Image {
            width: img.width,
            height: img.height,
            rgba: diff_img,
        }
        .save_png(&diff)
        .unwrap();
        panic!(
            "snapshot {name}: {:.3} % of pixels differ by more than {CHANNEL_TOLERANCE} (allowed {:.3} %, worst {worst}); wrote {} and {}",
            fraction * 100.0,
            MAX_DIFFERING_FRACTION * 100.0,
            new.display(),
            diff.display()
        );
    }
    eprintln!("snapshot {name}: ok ({differing} pixels differ, worst channel difference {worst})");
}
