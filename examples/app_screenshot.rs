//! Draws the interactive app's window content offscreen into a PNG (the same egui code the
//! window and the browser run): `cargo run --example app_screenshot -- "preset=apollo-skip" out.png 1280x800`.

use edla::app::{NoFiles, UiState, app_ui};
use edla::render::{Gpu, OffscreenRenderer, Theme};

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let query = args.get(1).cloned().unwrap_or_default();
    let out = args.get(2).cloned().unwrap_or_else(|| "app.png".into());
    let (w, h) = args
        .get(3)
        .and_then(|s| s.split_once('x'))
        .map(|(a, b)| (a.parse().unwrap_or(1280), b.parse().unwrap_or(800)))
        .unwrap_or((1280, 800));
    let mut st = edla::app::url::state_from_query(&query);
    let mut us = UiState::default();
    us.equations_open = query.contains("equations");
    let gpu = Gpu::headless().map_err(|e| e.to_string())?;
    let mut r = OffscreenRenderer::new_with_scale(&gpu, w, h, 1, 1.0).map_err(|e| e.to_string())?;
    let visuals = Theme::new(st.theme).visuals();
    let img = r
        .render_ui(
            &gpu,
            |ui| app_ui(ui, &mut st, &mut us, &mut NoFiles, 0.0),
            visuals,
        )
        .map_err(|e| e.to_string())?;
    img.save_png(std::path::Path::new(&out))
        .map_err(|e| e.to_string())?;
    println!("wrote {out}");
    Ok(())
}
