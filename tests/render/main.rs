//! The renderer (one binary, feature `render`): figures and globes drawn offscreen on the
//! machine's adapter (lavapipe in CI) against their snapshots, the colours, the plot curves and
//! `edla render`.

#[path = "../common/mod.rs"]
mod common;

mod cli_render;
mod colour_blind;
mod figures;
mod globe;
mod imagery_fallback;
mod plot_curves;
