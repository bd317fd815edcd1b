//! A missing or corrupt surface map: the globe falls back to its procedural surface (Earth's
//! land mask, another planet's tint), never blank. Its own test binary: the map store is the
//! process's, and this test replaces Earth's map in it.

use crate::common::globe::{colour_below, gpu};
use edla::render::imagery::{self, Imagery, PlanetImage};

#[test]
fn a_corrupt_or_missing_map_falls_back_to_the_procedural_globe() {
    // A JPEG cut short after its header: the decoder's error names the file.
    let cut = &include_bytes!("../../data/imagery/earth.jpg")[..600];
    let err = PlanetImage::decode("earth.jpg", cut).expect_err("a truncated JPEG");
    assert!(
        err.to_string()
            .starts_with("earth.jpg: not a readable image"),
        "{err}"
    );
    imagery::insert("earth", Imagery::Failed(err.to_string()));
    assert!(matches!(imagery::get("earth"), Imagery::Failed(_)));

    let g = gpu();
    let (w, h) = (320, 240);
    let sahara = colour_below(&g, "earth", [0.2, 0.4, 0.8], (23.0, 12.0), (w, h), 5);
    let pacific = colour_below(&g, "earth", [0.2, 0.4, 0.8], (-10.0, -165.0), (w, h), 5);
    // The land mask's two colours (the light theme's land and ocean), not the map's dark navy
    // (about (15, 22, 44) lit, tests/render_globe.rs) and not the white background.
    let lum = |c: [f32; 3]| 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    assert!(
        lum(pacific) > 100.0 && pacific[2] > pacific[0],
        "the procedural ocean: {pacific:?}"
    );
    assert!(
        pacific.iter().any(|&c| c < 235.0),
        "not the background: {pacific:?}"
    );
    let differs = sahara
        .iter()
        .zip(&pacific)
        .any(|(a, b)| (a - b).abs() > 30.0);
    assert!(
        differs,
        "land ({sahara:?}) and ocean ({pacific:?}) look alike"
    );

    // A planet without any map draws its tint.
    let plain = colour_below(&g, "nowhere", [0.8, 0.3, 0.1], (0.0, 15.0), (w, h), 5);
    assert!(
        plain[0] > plain[1] + 40.0 && plain[1] > plain[2],
        "the tint: {plain:?}"
    );
}
