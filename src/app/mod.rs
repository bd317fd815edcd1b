//! The interactive app (egui + eframe with the wgpu renderer), the same code native and in the
//! browser: [`state`] holds the scenario and its runs, [`ui`] draws them (with [`views`] for the
//! globe and plots and [`analysis`] for the side panel), [`url`] turns the state
//! into a share link and back.

pub mod about;
pub mod analysis;
pub mod ascent_panel;
pub mod corridor;
pub mod descent_panel;
pub mod equations;
pub mod page_api;
pub mod solve;
pub use crate::i18n;
pub mod headless_platform;
pub mod import;
pub mod inputs;
pub mod lessons;
pub mod montecarlo;
pub mod state;
mod timeline;
mod top_bar;
pub mod ui;
pub mod url;
pub mod views;

#[cfg(not(target_arch = "wasm32"))]
pub mod native;

pub use headless_platform::NoFiles;
pub use state::AppState;
pub use ui::{Platform, UiState, app_ui};

use crate::render::globe::GlobeResources;

/// The eframe application: state, UI state and the platform.
pub struct EdlaApp<P: Platform> {
    /// The scenario and its runs.
    pub state: AppState,
    /// Panels and messages.
    pub ui_state: UiState,
    /// Files and address bar.
    pub platform: P,
    /// CPU time of the last frame's UI pass, re-simulation included (ms).
    pub frame_cpu_ms: f64,
    /// Frames drawn so far.
    pub frames: u64,
    last_time: Option<f64>,
}

impl<P: Platform> EdlaApp<P> {
    /// Creates the app and registers the globe's GPU resources with eframe's wgpu renderer.
    pub fn new(cc: &eframe::CreationContext<'_>, state: AppState, platform: P) -> Self {
        crate::render::style::apply(&cc.egui_ctx);
        let mut ui_state = UiState::default();
        if let Some(rs) = &cc.wgpu_render_state {
            let res = GlobeResources::new(&rs.device, &rs.queue, rs.target_format, 1);
            rs.renderer.write().callback_resources.insert(res);
            ui_state.graphics = about::describe_graphics(&rs.adapter.get_info());
        }
        Self {
            state,
            ui_state,
            platform,
            frame_cpu_ms: 0.0,
            frames: 0,
            last_time: None,
        }
    }
}

impl<P: Platform + 'static> eframe::App for EdlaApp<P> {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let t0 = web_time::Instant::now();
        let now = ui.ctx().input(|i| i.time);
        let dt = self.last_time.map_or(0.0, |t| (now - t).clamp(0.0, 0.25));
        self.last_time = Some(now);
        app_ui(
            ui,
            &mut self.state,
            &mut self.ui_state,
            &mut self.platform,
            dt,
        );
        self.frame_cpu_ms = t0.elapsed().as_secs_f64() * 1e3;
        self.frames += 1;
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(self)
    }
}
