//! The globe view of a figure: the globe (a paint callback), its markers with labels placed
//! where they overlap nothing, the captions and the map's credit, and, when the view is zoomed
//! in, a small whole-planet inset that shows where it looks.

use egui::{Color32, FontId, Pos2, Rect, Stroke, Vec2};
use glam::Vec2 as GVec2;

use super::camera::OrbitCamera;
use super::camera_control::CameraPreset;
use super::figure::Figure;
use super::globe::GlobeCallback;
use super::scene::MarkerKind;
use super::theme::Theme;
use crate::i18n::{tr, trf};

/// The inset is drawn when the eye is closer to the ground than this (planet radii): the
/// whole planet no longer fits the view.
const INSET_BELOW_ALTITUDE: f32 = 1.2;

impl Figure {
    /// The globe in `rect`, with markers and captions painted over it.
    pub fn globe_ui(&self, ui: &mut egui::Ui, rect: Rect) {
        let ppp = ui.ctx().pixels_per_point();
        // The framing fits the vertical field of view; a tall, narrow view needs more distance.
        let mut camera = self.camera;
        let aspect = rect.width() / rect.height().max(1.0);
        if self.auto_framed && aspect < 1.0 {
            camera.distance /= aspect;
        }
        ui.painter().rect_filled(rect, 0.0, self.theme.space);
        ui.painter().add(egui_wgpu::Callback::new_paint_callback(
            rect,
            GlobeCallback {
                view_id: 0,
                camera,
                scene: self.scene.clone(),
                theme: self.theme,
                viewport_px: [rect.width() * ppp, rect.height() * ppp],
            },
        ));
        let painter = ui.painter_at(rect);
        let theme = &self.theme;
        let font = FontId::proportional(13.0);
        // The colour bar first: the labels are then placed off it.
        let mut placed: Vec<Rect> = self.colour_bar_ui(ui, rect).into_iter().collect();
        // The dots first, so that no label is placed over a later marker's dot.
        let visible: Vec<(Pos2, &super::scene::Marker)> = self
            .scene
            .markers
            .iter()
            .filter(|m| !camera.occluded(m.position))
            .filter_map(|m| {
                let p = camera.project(
                    m.position,
                    GVec2::new(rect.min.x, rect.min.y),
                    GVec2::new(rect.width(), rect.height()),
                )?;
                let p = Pos2::new(p.x, p.y);
                rect.contains(p).then_some((p, m))
            })
            .collect();
        for (p, m) in &visible {
            let color = marker_color(theme, m.kind);
            painter.circle(*p, 5.5, color, Stroke::new(1.5, theme.label_bg.to_opaque()));
            placed.push(Rect::from_center_size(*p, Vec2::splat(11.0)));
        }
        for &(p, m) in &visible {
            let color = marker_color(theme, m.kind);
            // The first of eight positions around the marker where the label overlaps no other
            // label or marker and stays inside the view.
            let galley = painter.layout_no_wrap(m.label.clone(), font.clone(), color);
            let size = galley.size();
            let candidates = [
                (1.0, -1.0),
                (1.0, 1.0),
                (-1.0, -1.0),
                (-1.0, 1.0),
                (1.0, 0.0),
                (-1.0, 0.0),
                (0.0, -1.6),
                (0.0, 1.6),
            ];
            let spots: Vec<Rect> = candidates
                .iter()
                .map(|&(dx, dy)| {
                    let c = p + Vec2::new(dx * (9.0 + size.x * 0.5), dy * (9.0 + size.y * 0.5));
                    Rect::from_center_size(c, size)
                })
                .collect();
            let overlap = |r: &Rect| -> f32 {
                placed
                    .iter()
                    .map(|o| o.expand(2.0).intersect(*r))
                    .filter(|i| i.is_positive())
                    .map(|i| i.area())
                    .sum()
            };
            let free = spots
                .iter()
                .find(|r| rect.contains_rect(**r) && overlap(r) == 0.0)
                .copied();
            // A descent event without room keeps its dot and loses its label (they cluster
            // near the ground); the other markers always say what they are: where there is no
            // free spot, the one overlapping least, moved inside the view.
            let label_rect = match free {
                Some(r) => r,
                None if m.kind == MarkerKind::Descent => continue,
                None => {
                    let inside = |r: &Rect| {
                        let dx =
                            (rect.left() - r.left()).max(0.0) - (r.right() - rect.right()).max(0.0);
                        let dy =
                            (rect.top() - r.top()).max(0.0) - (r.bottom() - rect.bottom()).max(0.0);
                        r.translate(Vec2::new(dx, dy))
                    };
                    spots
                        .iter()
                        .map(inside)
                        .min_by(|a, b| overlap(a).total_cmp(&overlap(b)))
                        .unwrap_or_else(|| Rect::from_min_size(p + Vec2::new(9.0, 9.0), size))
                }
            };
            placed.push(label_rect);
            painter.rect_filled(label_rect.expand(2.0), 3.0, theme.label_bg);
            painter.galley(label_rect.min, galley, color);
        }
        self.inset_ui(ui, rect, &camera);
        // Captions: planet, exaggeration, legend of the lines.
        let lang = self.lang;
        let caption = self.caption();
        // Wrapped to the view: a narrow one gets two lines rather than a clipped one.
        let galley = painter.layout(caption, font, theme.text, (rect.width() - 22.0).max(80.0));
        let r = Rect::from_min_size(
            rect.left_bottom() + Vec2::new(8.0, -8.0 - galley.size().y),
            galley.size(),
        );
        painter.rect_filled(r.expand(3.0), 3.0, theme.label_bg);
        painter.galley(r.min, galley, theme.text);
        // The map's state, read once a frame (a lock on the map store).
        let map = super::imagery::get(&self.scene.planet_id);
        // In the browser the map arrives after the first frames: say so meanwhile.
        if matches!(map, super::imagery::Imagery::Absent)
            && super::imagery::file_name(&self.scene.planet_id).is_some()
        {
            painter.text(
                rect.center_bottom() - Vec2::new(0.0, 40.0),
                egui::Align2::CENTER_BOTTOM,
                tr(lang, "figure.globe.loading_map"),
                FontId::proportional(12.0),
                theme.text,
            );
        }
        // The map's credit, bottom right, when the map is what the globe shows.
        if let (super::imagery::Imagery::Ready(_), Some(credit)) =
            (map, super::imagery::credit(&self.scene.planet_id))
        {
            let credit = trf(lang, "figure.globe.map_credit", &[("source", &credit)]);
            let galley = painter.layout_no_wrap(credit, FontId::proportional(11.0), theme.text);
            let mut c = Rect::from_min_size(
                rect.right_bottom() - Vec2::new(8.0 + galley.size().x, 8.0 + galley.size().y),
                galley.size(),
            );
            // Above the caption when the view is too narrow for both on one line.
            if c.left() < r.right() + 12.0 {
                c = c.translate(Vec2::new(0.0, -(r.height() + 8.0)));
            }
            painter.rect_filled(c.expand(3.0), 3.0, theme.label_bg);
            painter.galley(c.min, galley, theme.text);
        }
    }

    /// The globe's caption: the planet, the altitude exaggeration, the limb and the lines (or
    /// the view's own, [`Figure::globe_caption`]), in the figure's language.
    pub fn caption(&self) -> String {
        let (lang, k) = (self.lang, self.scene.altitude_exaggeration);
        self.globe_caption.clone().unwrap_or_else(|| {
            let limb = self.scene.atmosphere.map_or(String::new(), |(_, h_km)| {
                trf(
                    lang,
                    "figure.globe.limb",
                    &[("h", &format!("{h_km:.1}")), ("k", &k)],
                )
            });
            trf(
                lang,
                "figure.globe.caption",
                &[("planet", &self.planet_name), ("k", &k), ("limb", &limb)],
            )
        })
    }

    /// The colour bar of the quantity that colours the trajectory, down the left side of
    /// `rect`: the scale, its ends and the quantity with its unit. Returns the rectangle it
    /// covers.
    fn colour_bar_ui(&self, ui: &egui::Ui, rect: Rect) -> Option<Rect> {
        let (label, lo, hi) = self.scene.colour_bar.as_ref()?;
        let painter = ui.painter_at(rect);
        let h = (rect.height() * 0.4).clamp(80.0, 220.0);
        let bar = Rect::from_min_size(
            Pos2::new(rect.left() + 12.0, rect.center().y - 0.5 * h),
            Vec2::new(12.0, h),
        );
        let font = FontId::proportional(11.0);
        let fmt = |v: f32| {
            let d = if (hi - lo).abs() >= 20.0 {
                0
            } else if (hi - lo).abs() >= 2.0 {
                1
            } else {
                2
            };
            format!("{v:.d$}")
        };
        let title = painter.layout_no_wrap(label.clone(), font.clone(), self.theme.text);
        let top = painter.layout_no_wrap(fmt(*hi), font.clone(), self.theme.text);
        let bottom = painter.layout_no_wrap(fmt(*lo), font, self.theme.text);
        let width = title
            .size()
            .x
            .max(bar.width() + 6.0 + top.size().x.max(bottom.size().x));
        let back = Rect::from_min_max(
            bar.min - Vec2::new(6.0, 8.0 + title.size().y),
            Pos2::new(bar.min.x + width + 6.0, bar.max.y + 6.0),
        );
        painter.rect_filled(back, 4.0, self.theme.label_bg.to_opaque());
        painter.galley(back.min + Vec2::new(6.0, 4.0), title, self.theme.text);
        let steps = 32;
        for k in 0..steps {
            let y0 = bar.bottom() - bar.height() * k as f32 / steps as f32;
            let y1 = bar.bottom() - bar.height() * (k + 1) as f32 / steps as f32;
            painter.rect_filled(
                Rect::from_min_max(Pos2::new(bar.left(), y1), Pos2::new(bar.right(), y0)),
                0.0,
                super::path_colour::scale_colour((k as f32 + 0.5) / steps as f32),
            );
        }
        painter.galley(
            Pos2::new(bar.right() + 6.0, bar.top() - 2.0),
            top,
            self.theme.text,
        );
        let by = bar.bottom() - bottom.size().y + 2.0;
        painter.galley(Pos2::new(bar.right() + 6.0, by), bottom, self.theme.text);
        Some(back)
    }

    /// The whole-planet inset in the top right corner of `rect`, when `camera` is zoomed in:
    /// the planet turned towards where the camera looks, the trajectory, and a ring where the
    /// main view's centre is.
    fn inset_ui(&self, ui: &egui::Ui, rect: Rect, camera: &OrbitCamera) {
        if camera.eye().length() - 1.0 > INSET_BELOW_ALTITUDE || rect.width() < 240.0 {
            return;
        }
        let side = (rect.width().min(rect.height()) * 0.26).clamp(90.0, 170.0);
        let inset = Rect::from_min_size(
            Pos2::new(rect.right() - side - 8.0, rect.top() + 8.0),
            Vec2::splat(side),
        );
        let looked_at = if camera.target.length() > 1e-3 {
            camera.target
        } else {
            camera.eye()
        };
        let planet = CameraPreset::Planet.camera(&[looked_at.normalize_or_zero()], None);
        let painter = ui.painter_at(rect);
        // The frame reaches below the inset for its label (the globe covers what is drawn on it).
        let label_h = 13.0;
        let frame = Rect::from_min_max(
            inset.min - Vec2::splat(2.0),
            inset.max + Vec2::new(2.0, label_h),
        );
        painter.rect_filled(frame, 4.0, self.theme.label_bg);
        painter.rect_filled(inset, 3.0, self.theme.space);
        let ppp = ui.ctx().pixels_per_point();
        painter.add(egui_wgpu::Callback::new_paint_callback(
            inset,
            GlobeCallback {
                view_id: 1,
                camera: planet,
                scene: self.scene.clone(),
                theme: self.theme,
                viewport_px: [inset.width() * ppp, inset.height() * ppp],
            },
        ));
        let here = planet.project(
            looked_at.normalize_or_zero() * 1.001,
            GVec2::new(inset.min.x, inset.min.y),
            GVec2::new(inset.width(), inset.height()),
        );
        if let Some(p) = here {
            painter.circle_stroke(
                Pos2::new(p.x, p.y),
                5.0,
                Stroke::new(2.0, self.theme.current),
            );
        }
        painter.text(
            inset.center_bottom() + Vec2::new(0.0, 1.0),
            egui::Align2::CENTER_TOP,
            tr(self.lang, "figure.globe.you_are_here"),
            FontId::proportional(10.0),
            self.theme.text,
        );
    }
}

/// Marker colour by kind.
pub fn marker_color(theme: &Theme, kind: MarkerKind) -> Color32 {
    match kind {
        MarkerKind::Start => theme.start,
        MarkerKind::PeakHeating => theme.heating,
        MarkerKind::PeakDeceleration => theme.deceleration,
        MarkerKind::Stop => theme.stop,
        MarkerKind::Current => theme.current,
        MarkerKind::Phase => theme.text,
        MarkerKind::Descent => theme.curves[4],
        MarkerKind::Target => theme.curves[0],
    }
}
