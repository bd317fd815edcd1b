//! # EDLA — Entry, Descent, Landing and Ascent
//!
//! A teaching simulator of atmospheric entry and rocket ascent.
//!
//! - [`sim`]: the simulation core, the crate `edla-core` (`core/`) (f64, SI units, no graphics): planets, atmospheres, vehicles,
//!   the equations of motion and their particular cases, integrators with events, heating, the
//!   closed-form theory, scenario files and trajectories.
//! - `render` (feature `render`): the wgpu renderer of the globe and plots, offscreen to PNG.
//! - `app` (feature `app`): the interactive egui app, native and in the browser.
//! - [`cli`]: the `edla` command line (simulate, presets, render, figures, app).
//! - [`i18n`]: the user-facing strings, one table per language (`i18n/<lang>.toml`).
//! - [`words`]: the core's message keys (stop reasons, theory notes, range errors, compared
//!   runs) put into those words.
//!
//! Data flows one way: a scenario (TOML, preset) is parsed and validated into
//! [`sim::Scenario`], flown by [`sim::propagate`] into a [`sim::Trajectory`], and printed or
//! exported.

#[cfg(feature = "app")]
pub mod app;
pub mod cli;
pub mod i18n;
#[cfg(feature = "render")]
pub mod render;
// Test support (the properties the fuzzers and property tests check), public only so that the
// integration tests and `fuzz/` can reach it: not an API.
#[doc(hidden)]
pub mod robustness;
/// The simulation core, its own crate (`core/`, `edla-core`): re-exported so that the renderer,
/// the app and the command line name it `sim`.
pub use edla_core as sim;
pub mod words;
