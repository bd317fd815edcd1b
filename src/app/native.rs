//! The native window: `edla app`.

use super::i18n::{Lang, trf};
use super::{AppState, EdlaApp, Platform};
use crate::render::{Figure, Gpu, OffscreenRenderer, Theme};

/// Files go to the working folder; PNGs are rendered offscreen on their own device.
#[derive(Default)]
pub struct NativePlatform {
    gpu: Option<Gpu>,
}

impl Platform for NativePlatform {
    fn save(&mut self, name: &str, bytes: &[u8], _mime: &str, lang: Lang) -> String {
        match std::fs::write(name, bytes) {
            Ok(()) => trf(lang, "status.wrote", &[("name", &name)]),
            Err(e) => trf(
                lang,
                "status.cannot_write",
                &[("name", &name), ("error", &e)],
            ),
        }
    }

    /// Opens the built lessons (`web/dist/lessons/<lang>/index.html`, under the working folder
    /// or the source tree) in the system's browser.
    fn open_lessons(&mut self, lang: Lang) -> String {
        let rel = format!("web/dist/lessons/{}/index.html", lang.id());
        let found = [
            std::path::PathBuf::from(&rel),
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(&rel),
        ]
        .into_iter()
        .find(|p| p.is_file());
        let Some(page) = found else {
            return trf(lang, "status.lessons_not_here", &[("lang", &lang.id())]);
        };
        let opener = if cfg!(target_os = "macos") {
            "open"
        } else if cfg!(windows) {
            "explorer"
        } else {
            "xdg-open"
        };
        let url = page.display().to_string();
        match std::process::Command::new(opener).arg(&page).spawn() {
            Ok(_) => trf(lang, "status.lessons_opened", &[("url", &url)]),
            Err(e) => trf(
                lang,
                "status.lessons_failed",
                &[("url", &url), ("error", &e)],
            ),
        }
    }

    fn render_png(&mut self, st: &AppState) -> Result<Vec<u8>, String> {
        if self.gpu.is_none() {
            self.gpu = Some(Gpu::headless().map_err(|e| e.to_string())?);
        }
        let gpu = self.gpu.as_ref().ok_or("no device")?;
        let mut fig: Figure = st.figure.clone();
        fig.theme = Theme::new(st.theme);
        let mut r = OffscreenRenderer::new(gpu, 1600, 900, 4).map_err(|e| e.to_string())?;
        let img = r.render(gpu, &fig).map_err(|e| e.to_string())?;
        img.to_png().map_err(|e| e.to_string())
    }
}

/// Opens the app in a window on `state`.
pub fn run(state: AppState) -> Result<(), String> {
    let options = eframe::NativeOptions {
        depth_buffer: 32,
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1280.0, 800.0])
            .with_title("EDLA"),
        ..Default::default()
    };
    eframe::run_native(
        "EDLA",
        options,
        Box::new(move |cc| Ok(Box::new(EdlaApp::new(cc, state, NativePlatform::default())))),
    )
    .map_err(|e| e.to_string())
}
