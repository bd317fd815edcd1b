//! The app (one binary, feature `app`): its state, UI (egui_kittest), URL state, page API,
//! imports, languages, the figure kit and the random-input harness.

#[path = "../common/mod.rs"]
mod common;

mod figure_language;
mod figures_kit;
mod fuzz;
mod hostile_imports;
mod i18n;
mod page_api;
mod solve;
mod state;
mod ui;
mod url;
