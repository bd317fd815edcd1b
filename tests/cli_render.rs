//! `edla render` and `edla simulate --png` end to end, on the machine's adapter.

#![cfg(feature = "render")]

mod common;

use common::cli::edla;

fn tmp(name: &str) -> std::path::PathBuf {
    common::cli::tmp("cli-render", name)
}

fn png_size(path: &std::path::Path) -> (u32, u32) {
    let img = image::open(path).unwrap();
    (img.width(), img.height())
}

#[test]
fn render_writes_a_png_of_the_requested_size_and_views() {
    for (view, size) in [
        ("all", "960x540"),
        ("globe", "640x480"),
        ("plots", "800x450"),
    ] {
        let out = tmp(&format!("{view}.png"));
        let r = edla(&[
            "render",
            "--preset",
            "fire-ii",
            "--out",
            out.to_str().unwrap(),
            "--size",
            size,
            "--view",
            view,
            "--time",
            "30",
            "--verbose",
        ]);
        assert!(
            r.status.success(),
            "{view}: {}",
            String::from_utf8_lossy(&r.stderr)
        );
        let text = String::from_utf8(r.stdout).unwrap();
        assert!(
            text.contains("adapter:") && text.contains("wrote"),
            "{text}"
        );
        let (w, h) = size.split_once('x').unwrap();
        assert_eq!(png_size(&out), (w.parse().unwrap(), h.parse().unwrap()));
    }
}

#[test]
fn simulate_png_writes_the_default_figure() {
    let out = tmp("sim.png");
    let r = edla(&[
        "simulate",
        "--preset",
        "stardust",
        "--png",
        out.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert_eq!(png_size(&out), (1600, 900));
}

#[test]
fn bad_render_flags_are_one_line_errors() {
    let out = tmp("bad.png");
    let o = out.to_str().unwrap();
    for (args, word) in [
        (vec!["render", "--out", o, "--size", "10x10"], "--size"),
        (vec!["render", "--out", o, "--size", "wide"], "--size"),
        (vec!["render", "--out", o, "--time", "1e9"], "--time"),
        (vec!["render", "--out", o, "--time", "-1"], "--time"),
        (vec!["render", "--out", o, "--view", "side"], "--view"),
        (vec!["render", "--out", o, "--msaa", "3"], "--msaa"),
        (vec!["render", "--out", "/proc/forbidden/x.png"], "--out"),
    ] {
        let r = edla(&args);
        assert_eq!(r.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(r.stderr).unwrap();
        assert!(err.contains(word), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}
