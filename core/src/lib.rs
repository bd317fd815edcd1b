//! The simulation core: point-mass equations of motion over a spherical rotating planet (and
//! the lecture notes' particular cases), planets, atmospheres, vehicles, integrators with
//! events, heating, the closed-form theory, scenarios and trajectories.
//!
//! f64 and SI units throughout; no graphics, no I/O, no threads, no clock (it also runs in the
//! browser as WebAssembly).

pub mod aerocapture;
pub mod ascent;
pub mod atmosphere;
mod breakpoints;
pub mod compare;
pub mod configuration;
mod csv;
pub mod dense_output;
pub mod descent;
pub mod dispersion;
pub mod dynamics;
pub mod equation_terms;
pub mod event;
pub mod forces;
pub mod gravity;
pub mod guidance;
pub mod heating;
pub mod hyperbola;
pub mod integrate;
pub mod math;
pub mod nondimensional;
pub mod orbit;
pub mod params;
pub mod phases;
pub mod planet;
pub mod propagate;
pub(crate) mod propagation_rhs;
pub mod record;
pub mod roots;
pub(crate) mod sampling;
pub mod scenario;
pub mod sequence;
pub mod state;
pub mod targeting;
pub mod theory;
pub mod trajectory;
pub mod units;
pub mod vehicle;
pub mod world;

pub use scenario::{PRESETS, Preset, Scenario, ScenarioError, preset};
pub use trajectory::{StopReason, Trajectory};
