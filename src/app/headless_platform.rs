//! A platform with no files and no renderer: what the offscreen example, the benchmarks and
//! the UI tests drive the app through (saves and PNG exports say they did not happen).

use super::i18n::{Lang, tr, trf};
use super::state::AppState;
use super::ui::Platform;

/// Saves nothing and renders nothing; every other service keeps [`Platform`]'s default.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoFiles;

impl Platform for NoFiles {
    fn save(&mut self, name: &str, _bytes: &[u8], _mime: &str, lang: Lang) -> String {
        trf(lang, "status.not_saved", &[("name", &name)])
    }

    fn render_png(&mut self, st: &AppState) -> Result<Vec<u8>, String> {
        Err(tr(st.lang, "status.no_renderer").into())
    }
}
