//! Closed-form results of the lecture notes, beside the numerical solution.

pub mod allen_eggers;
pub mod tsiolkovsky;
