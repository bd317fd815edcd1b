//! The about box: what EDLA is, the graphics it runs on, the sources of its maps and the
//! licences.

use super::i18n::{planet_in, tr, trf};
use super::state::AppState;
use super::ui::UiState;

/// The about box: the version, the graphics in use (WebGPU where the browser offers it,
/// WebGL2 otherwise; natively Vulkan, Metal, DirectX or GL), the map's credit and the licences.
pub(crate) fn about_box(ui: &egui::Ui, st: &AppState, us: &mut UiState) {
    let mut open = us.about_open;
    let l = st.lang;
    egui::Window::new(tr(l, "about.title"))
        .open(&mut open)
        .collapsible(false)
        .resizable(false)
        .default_width(380.0)
        .show(ui.ctx(), |ui| {
            ui.label(trf(
                l,
                "about.what",
                &[("version", &env!("CARGO_PKG_VERSION"))],
            ));
            ui.label(trf(l, "about.graphics", &[("graphics", &us.graphics)]));
            let planet = st.current.world.planet.id;
            ui.label(match crate::render::imagery::credit(planet) {
                Some(c) => format!("{}: {c}", planet_in(l, &st.current.world.planet)),
                None => trf(
                    l,
                    "about.no_map",
                    &[("planet", &planet_in(l, &st.current.world.planet))],
                ),
            });
            ui.label(tr(l, "about.maps"));
            ui.label(tr(l, "about.licences"));
        });
    us.about_open = open;
}

/// The graphics API and adapter of a wgpu adapter, as the about box says it.
pub fn describe_graphics(info: &wgpu::AdapterInfo) -> String {
    let api = match info.backend {
        wgpu::Backend::BrowserWebGpu => "WebGPU".to_string(),
        wgpu::Backend::Gl if cfg!(target_arch = "wasm32") => "WebGL2".to_string(),
        b => b.to_string(),
    };
    // A browser's WebGPU adapter has no name to give.
    if info.name.is_empty() {
        api
    } else {
        format!("{api} · {}", info.name)
    }
}
