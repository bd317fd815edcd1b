//! The command line and the scenario format end to end (one binary): the `edla` binary's
//! outputs and errors, the missions, the Monte Carlo runner, the property tests and the
//! scenario errors in words. Needs no graphics feature (`cargo test --no-default-features`).

#[path = "../common/mod.rs"]
mod common;

mod commands;
mod guidance;
mod missions;
mod montecarlo;
mod properties;
mod scenario_errors;
mod summary_keys;
mod target;
