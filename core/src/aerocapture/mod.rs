//! Aerocapture: one pass through the atmosphere that turns a hyperbolic arrival into an orbit.
//! [`corridor`] finds the band of entry flight-path angles inside which a vehicle can capture
//! to a target apoapsis (the theoretical corridor of Lu, Cerimele, Tigges & Matz and of AMAT,
//! Girija et al. 2020): the overshoot limit (the shallowest angle from which full lift down
//! still pulls the apoapsis down to the target) and the undershoot limit (the steepest from
//! which full lift up still leaves the apoapsis at the target); with drag modulation, the pass
//! at the ballistic coefficient β and at β × R. [`ApoapsisControl`] flies a pass guided to the
//! target apoapsis, and [`crate::trajectory::Trajectory::aerocapture_report`] reads its outcome.

mod corridor;
mod corridor_search;
mod guidance;

pub use corridor::{
    Corridor, CorridorError, CorridorLimit, CorridorMode, Exit, MAX_TARGET_APOAPSIS_M, Pass,
    corridor, fly_pass, is_bracket, pass_scenario, sweep, sweep_scenario,
};
pub use corridor_search::{CorridorSearch, CorridorSweep};
pub use guidance::{
    APOAPSIS_TOLERANCE, AerocaptureReport, ApoapsisControl, inverse_apoapsis_radius, outcome,
    periapsis_raise_dv_m_s, plane_normal,
};
