//! `edla figures`: the lecturer's figure kit writes every lesson figure (and, without
//! `--lessons`, every preset's) at the size and theme asked for, lists them in figures.json
//! with the URL state each shows, and draws what the app draws for that state (two lesson
//! figures are snapshots).

use crate::common::cli::{edla, tmp};
use crate::common::snapshot::assert_snapshot;
use edla::app::lessons::Manifest;
use edla::render::Image;

fn load(path: &std::path::Path) -> Image {
    let img = image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8();
    Image {
        width: img.width(),
        height: img.height(),
        rgba: img.into_raw(),
    }
}

#[test]
fn the_lessons_figures_are_written_listed_and_drawn_as_the_app_draws_them() {
    let out = tmp("figures", "lessons");
    let _ = std::fs::remove_dir_all(&out);
    let o = edla(&[
        "figures",
        "--lessons",
        "--out",
        out.to_str().unwrap(),
        "--size",
        "800x450",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let manifest = Manifest::load().unwrap();
    let listed: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("figures.json")).unwrap()).unwrap();
    let figures = listed["figures"].as_array().unwrap();
    assert_eq!(
        figures.len(),
        manifest.figures().len(),
        "--lessons: the lessons' only"
    );
    for (name, query) in manifest.figures() {
        let file = format!("lessons/{name}.png");
        assert!(
            figures
                .iter()
                .any(|f| f["file"] == file && f["query"] == query),
            "{file} not listed"
        );
        let img = load(&out.join(&file));
        assert_eq!((img.width, img.height), (800, 450), "{file}");
    }
    assert_snapshot(
        "lesson-ballistic-entry-fire",
        &load(&out.join("lessons/ballistic-entry-fire.png")),
    );
    assert_snapshot(
        "lesson-rocket-equation-vsb30",
        &load(&out.join("lessons/rocket-equation-vsb30.png")),
    );
}

#[test]
fn every_preset_is_drawn_too_and_the_dark_theme_is_dark() {
    let out = tmp("figures", "all-dark");
    let _ = std::fs::remove_dir_all(&out);
    let o = edla(&[
        "figures",
        "--out",
        out.to_str().unwrap(),
        "--size",
        "320x180",
        "--theme",
        "dark",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for p in edla::sim::PRESETS {
        let img = load(&out.join(format!("presets/{}.png", p.id)));
        // Dark theme: the mean luminance of the image is low (the light one's is > 200).
        let mean: f64 = img
            .rgba
            .chunks(4)
            .map(|c| c[0] as f64 + c[1] as f64 + c[2] as f64)
            .sum::<f64>()
            / (3.0 * (img.rgba.len() / 4) as f64);
        assert!(mean < 90.0, "{}: mean level {mean:.0}", p.id);
    }
}

#[test]
fn italian_figures_differ_from_english_ones_in_their_words() {
    // The same figure with its titles and axes in Italian: same size, other pixels (the words).
    let (en, it) = (tmp("figures", "en"), tmp("figures", "it"));
    for (dir, lang) in [(&en, "en"), (&it, "it")] {
        let o = edla(&[
            "figures",
            "--lessons",
            "--out",
            dir.to_str().unwrap(),
            "--size",
            "640x360",
            "--lang",
            lang,
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let (a, b) = (
        load(&en.join("lessons/heating-fire_heat.png")),
        load(&it.join("lessons/heating-fire_heat.png")),
    );
    assert_eq!((a.width, a.height), (b.width, b.height));
    let differing = a
        .rgba
        .chunks(4)
        .zip(b.rgba.chunks(4))
        .filter(|(x, y)| x != y)
        .count();
    let fraction = differing as f64 / (a.rgba.len() / 4) as f64;
    assert!(
        fraction > 0.002 && fraction < 0.2,
        "{:.4} of the pixels differ",
        fraction
    );
    let o = edla(&["figures", "--out", "/tmp/x", "--lang", "fr"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--lang"));
}

#[test]
fn bad_flags_are_refused_naming_them() {
    let o = edla(&["figures", "--out", "/tmp/x", "--size", "0x100"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--size"));
    let o = edla(&["figures", "--size", "100x100"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--out"));
}
