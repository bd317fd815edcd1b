//! # EDLA — Entry, Descent, Landing and Ascent
//!
//! A teaching simulator of atmospheric entry and rocket ascent.
//!
//! - [`sim`]: the simulation core (f64, SI units, no graphics): planets, atmospheres, vehicles,
//!   the equations of motion and their particular cases, integrators with events, heating, the
//!   closed-form theory, scenario files and trajectories.
//! - [`cli`]: the `edla` command line (simulate, presets).
//!
//! Data flows one way: a scenario (TOML, preset) is parsed and validated into
//! [`sim::Scenario`], flown by [`sim::propagate`] into a [`sim::Trajectory`], and printed or
//! exported.

pub mod cli;
#[cfg(feature = "render")]
pub mod render;
pub mod sim;
