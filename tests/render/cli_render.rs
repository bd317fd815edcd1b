//! `edla render` and `edla simulate --png` end to end, on the machine's adapter.

use crate::common::cli::edla;

fn tmp(name: &str) -> std::path::PathBuf {
    crate::common::cli::tmp("cli-render", name)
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

/// `edla target --png`: the solution's plots with the earlier iterates overlaid, each in its own
/// colour (the legend names them; the plot of the start, 77 g, is not the solution's, 8 g).
#[test]
fn target_png_draws_the_iterates_beside_the_solution() {
    let out = tmp("target.png");
    let r = edla(&[
        "target",
        "--preset",
        "fire-ii",
        "--vary",
        "start.flight_path_deg",
        "--to",
        "peak_deceleration.value_g=8",
        "--png",
        out.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(String::from_utf8_lossy(&r.stdout).contains("wrote"));
    assert_eq!(png_size(&out), (1600, 900));
    // The overlays are drawn: the start's curve (the palette's second colour, an orange-yellow,
    // the first overlay) is on the picture, not only the solution's blue.
    let img = image::open(&out).unwrap().to_rgb8();
    let yellowish = img
        .pixels()
        .filter(|p| p[0] > 200 && p[1] > 140 && p[1] < 190 && p[2] < 60)
        .count();
    assert!(
        yellowish > 500,
        "{yellowish} pixels of the first overlay's colour"
    );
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

/// `--camera` gives three different pictures of the same run; a preset that does not exist is
/// refused naming the allowed ones.
#[test]
fn the_camera_presets_draw_different_globes() {
    let mut images = Vec::new();
    for camera in ["planet", "side", "follow"] {
        let out = tmp(&format!("camera-{camera}.png"));
        let r = edla(&[
            "render",
            "--preset",
            "fire-ii",
            "--view",
            "globe",
            "--size",
            "320x240",
            "--msaa",
            "1",
            "--camera",
            camera,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        images.push(image::open(&out).unwrap().to_rgba8().into_raw());
    }
    for (i, j) in [(0, 1), (1, 2), (0, 2)] {
        let differ = images[i]
            .chunks(4)
            .zip(images[j].chunks(4))
            .filter(|(a, b)| a.iter().zip(*b).any(|(x, y)| x.abs_diff(*y) > 24))
            .count();
        assert!(
            differ > images[i].len() / 4 / 5,
            "cameras {i} and {j} drew nearly the same picture ({differ} pixels differ)"
        );
    }
    let r = edla(&[
        "render", "--preset", "fire-ii", "--camera", "top", "--out", "x.png",
    ]);
    assert_eq!(r.status.code(), Some(2));
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(err.contains("planet") && err.contains("follow"), "{err}");
}

/// `--colour-by` and `--exaggeration` out of their ranges are refused naming the flag.
#[test]
fn bad_colour_and_exaggeration_flags_name_the_allowed_values() {
    for (flag, value, want) in [
        ("--colour-by", "mach", "heat-flux"),
        ("--exaggeration", "0", "1 to 1000"),
        ("--exaggeration", "NaN", "1 to 1000"),
    ] {
        let r = edla(&[
            "render", "--preset", "fire-ii", flag, value, "--out", "x.png",
        ]);
        assert_eq!(r.status.code(), Some(2), "{flag} {value}");
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(
            err.contains(flag) && err.contains(want),
            "{flag} {value}: {err}"
        );
    }
}
