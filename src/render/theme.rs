//! Colours of the figure: light (the lecture-notes figure theme) and dark.

use egui::Color32;
use glam::Vec3;

/// Light or dark.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ThemeKind {
    /// White background: figures for lecture notes.
    #[default]
    Light,
    /// Dark background: the app at night.
    Dark,
}

/// The colours of one theme (globe colours in linear RGB, plot colours as egui sRGB colours).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Theme {
    /// Which one.
    pub kind: ThemeKind,
    /// Ocean (linear RGB).
    pub ocean_rgb: Vec3,
    /// Land (linear RGB).
    pub land_rgb: Vec3,
    /// Grid lines (linear RGB).
    pub grid_rgb: Vec3,
    /// Grid opacity.
    pub grid_alpha: f32,
    /// Ambient light fraction.
    pub ambient: f32,
    /// The trajectory line (linear RGBA).
    pub trajectory_rgba: [f32; 4],
    /// The atmosphere's limb (linear RGBA).
    pub atmosphere_rgba: [f32; 4],
    /// The ground track (linear RGBA) over a plain globe.
    pub ground_track_rgba: [f32; 4],
    /// The ground track (linear RGBA) over a surface map: light, to read over dark oceans,
    /// maria and rock alike.
    pub ground_track_on_map_rgba: [f32; 4],
    /// Colours of successive curves in plots (the first is the current run).
    pub curves: [Color32; 5],
    /// Fills of the phase bands on time plots (translucent).
    pub bands: [Color32; 3],
    /// Closed-form (theory) curves.
    pub theory: Color32,
    /// Peak heating marker.
    pub heating: Color32,
    /// Peak deceleration marker.
    pub deceleration: Color32,
    /// Start marker.
    pub start: Color32,
    /// Stop marker.
    pub stop: Color32,
    /// Current-time marker and cursor.
    pub current: Color32,
    /// Text.
    pub text: Color32,
    /// Label background.
    pub label_bg: Color32,
    /// Background of the globe view (space).
    pub space: Color32,
}

/// sRGB byte → linear.
fn lin(c: u8) -> f32 {
    let c = c as f32 / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

fn rgb(r: u8, g: u8, b: u8) -> Vec3 {
    Vec3::new(lin(r), lin(g), lin(b))
}

/// A colour as linear RGBA with opacity `a`.
pub(crate) fn rgba(c: Color32, a: f32) -> [f32; 4] {
    [lin(c.r()), lin(c.g()), lin(c.b()), a]
}

impl Theme {
    /// The theme of a kind.
    pub fn new(kind: ThemeKind) -> Self {
        match kind {
            ThemeKind::Light => Self {
                kind,
                ocean_rgb: rgb(160, 196, 228),
                land_rgb: rgb(214, 200, 160),
                grid_rgb: rgb(255, 255, 255),
                grid_alpha: 0.55,
                ambient: 0.45,
                trajectory_rgba: rgba(Color32::from_rgb(214, 39, 40), 1.0),
                atmosphere_rgba: rgba(Color32::from_rgb(120, 185, 255), 0.8),
                ground_track_rgba: rgba(Color32::from_rgb(60, 60, 60), 0.9),
                ground_track_on_map_rgba: rgba(Color32::from_rgb(255, 236, 160), 0.95),
                curves: [
                    // Okabe & Ito's colour-blind-safe palette: blue, orange, bluish green,
                    // reddish purple, vermillion (tests/colour_blind.rs).
                    Color32::from_rgb(0, 114, 178),
                    Color32::from_rgb(230, 159, 0),
                    Color32::from_rgb(0, 158, 115),
                    Color32::from_rgb(204, 121, 167),
                    Color32::from_rgb(213, 94, 0),
                ],
                bands: [
                    Color32::from_rgba_unmultiplied(86, 180, 233, 28),
                    Color32::from_rgba_unmultiplied(230, 159, 0, 28),
                    Color32::from_rgba_unmultiplied(0, 158, 115, 28),
                ],
                theory: Color32::from_rgb(20, 20, 20),
                heating: Color32::from_rgb(213, 94, 0),
                deceleration: Color32::from_rgb(204, 121, 167),
                start: Color32::from_rgb(44, 160, 44),
                stop: Color32::from_rgb(20, 20, 20),
                current: Color32::from_rgb(230, 159, 0),
                text: Color32::from_rgb(20, 20, 20),
                label_bg: Color32::from_rgba_unmultiplied(255, 255, 255, 215),
                space: Color32::from_rgb(232, 236, 242),
            },
            ThemeKind::Dark => Self {
                kind,
                ocean_rgb: rgb(22, 48, 86),
                land_rgb: rgb(70, 92, 62),
                grid_rgb: rgb(150, 170, 200),
                grid_alpha: 0.35,
                ambient: 0.35,
                trajectory_rgba: rgba(Color32::from_rgb(255, 120, 60), 1.0),
                atmosphere_rgba: rgba(Color32::from_rgb(120, 185, 255), 0.8),
                ground_track_rgba: rgba(Color32::from_rgb(230, 230, 230), 0.8),
                ground_track_on_map_rgba: rgba(Color32::from_rgb(255, 236, 160), 0.95),
                curves: [
                    // Light variants of Okabe & Ito's: sky blue, orange, yellow, vermillion,
                    // light grey (tests/colour_blind.rs).
                    Color32::from_rgb(86, 180, 233),
                    Color32::from_rgb(230, 159, 0),
                    Color32::from_rgb(240, 228, 66),
                    Color32::from_rgb(255, 120, 80),
                    Color32::from_rgb(170, 170, 170),
                ],
                bands: [
                    Color32::from_rgba_unmultiplied(86, 180, 233, 34),
                    Color32::from_rgba_unmultiplied(230, 159, 0, 34),
                    Color32::from_rgba_unmultiplied(0, 158, 115, 34),
                ],
                theory: Color32::from_rgb(240, 240, 240),
                heating: Color32::from_rgb(255, 120, 80),
                deceleration: Color32::from_rgb(160, 120, 230),
                start: Color32::from_rgb(110, 210, 110),
                stop: Color32::from_rgb(240, 240, 240),
                current: Color32::from_rgb(255, 200, 60),
                text: Color32::from_rgb(235, 235, 235),
                label_bg: Color32::from_rgba_unmultiplied(20, 20, 20, 200),
                space: Color32::from_rgb(8, 10, 18),
            },
        }
    }

    /// egui visuals for this theme.
    pub fn visuals(&self) -> egui::Visuals {
        match self.kind {
            ThemeKind::Light => egui::Visuals::light(),
            ThemeKind::Dark => egui::Visuals::dark(),
        }
    }
}
