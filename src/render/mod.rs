//! The wgpu renderer: a globe with the trajectory and the trajectory/heating plots, laid out by
//! egui and painted by egui-wgpu (the globe as a paint callback), so a native window, a browser
//! canvas and an offscreen texture show the same picture. glam and f32 here; the conversion from
//! the core's f64 happens in [`scene`] and nowhere else.

pub mod ascent_view;
pub mod camera;
pub mod camera_control;
mod coastlines;
pub mod corridor_view;
pub mod descent_view;
pub mod error;
pub mod figure;
mod figure_plots;
pub mod globe;
mod globe_gpu;
mod globe_pipelines;
mod globe_ui;
pub mod gpu;
pub mod guidance_view;
pub mod imagery;
pub mod land;
mod montecarlo_figure;
pub mod montecarlo_view;
pub mod offscreen;
pub mod path_colour;
pub mod plot_draw;
pub mod plot_layout;
pub mod plot_marks;
pub mod plot_spec;
pub mod plots;
pub mod scene;
pub mod style;
pub mod theme;
pub mod theory_view;
pub mod waterfall;

pub use error::RenderError;
pub use figure::{Figure, FigureOptions, View};
pub use gpu::Gpu;
pub use offscreen::{Image, OffscreenRenderer};
pub use theme::{Theme, ThemeKind};
