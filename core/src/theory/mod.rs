//! Closed-form results of the lecture notes, beside the numerical solution.

pub mod allen_eggers;
pub mod fit;
pub mod glide;
pub mod report;
pub mod rocket;
pub mod staging;
pub mod tsiolkovsky;
