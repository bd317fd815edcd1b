//! Earth's coastlines as the globe's line segments: the 1:110m outlines for views from afar,
//! the 1:50m ones for close views, kept in 10° cells so that a view draws only the cells it
//! can see (60 000 segments in all: on a software rasterizer, drawing every one in every frame
//! halves the frame rate of a close view).

use std::ops::Range;

use glam::Vec3;

use super::camera::{OrbitCamera, lat_lon_to_world};
use super::globe_gpu::SegmentInstance;
use super::land::{Ring, earth_coastline_rings, earth_rings};

/// Radius of the coastlines (planet radii; 2.5 km on Earth): above the sphere mesh's faces,
/// below the ground track.
const COASTLINE_RHO: f32 = 1.0004;
/// The coastlines' colour (linear RGBA): a pale, half-transparent line that reads over the
/// map's dark oceans and bright deserts and over the plain globe.
const COASTLINE_RGBA: [f32; 4] = [0.85, 0.85, 0.8, 0.55];
/// Below this eye distance from the planet's centre (planet radii) a view draws the 1:50m
/// coastlines (segments of 10–20 km, sharp at the closest camera); above it the 1:110m ones,
/// whose 50–100 km segments are a few pixels long on a whole-planet view.
pub(crate) const FINE_COASTLINE_BELOW_EYE_RADIUS: f32 = 2.0;
/// The side of a cell of the fine coastlines (degrees of latitude and longitude).
const CELL_DEG: f64 = 10.0;
/// The longest segment kept (chord, planet radii): longer edges close a ring along a pole or
/// the antimeridian and are not coasts.
const MAX_SEGMENT_CHORD: f32 = 0.05;

/// A cell of the fine coastlines: where it is and which segments it holds.
#[derive(Debug, Clone)]
struct Cell {
    /// Its centre on the unit sphere.
    centre: Vec3,
    /// The chord from the centre to its farthest corner, plus the longest segment (planet radii).
    radius: f32,
    /// Its segments (indices into [`Coastlines::segments`]).
    range: Range<u32>,
}

/// Where each detail's and each cell's segments are in Earth's coastline buffer.
#[derive(Debug, Clone)]
pub(crate) struct Coastlines {
    coarse: Range<u32>,
    cells: Vec<Cell>,
}

impl Coastlines {
    /// The vendored outlines as segments (the 1:110m ones, then the 1:50m ones cell by cell,
    /// to upload once) and where each detail's and cell's are.
    pub(crate) fn build() -> (Vec<SegmentInstance>, Self) {
        let mut segments: Vec<SegmentInstance> =
            ring_segments(&earth_rings()).map(|(_, s)| s).collect();
        let coarse = 0..segments.len() as u32;
        let rows = (180.0 / CELL_DEG) as usize;
        let cols = (360.0 / CELL_DEG) as usize;
        let cell_of = |(lon, lat): (f64, f64)| {
            let row = (((lat + 90.0) / CELL_DEG) as usize).min(rows - 1);
            let col = (((lon + 180.0) / CELL_DEG) as usize).min(cols - 1);
            row * cols + col
        };
        let mut buckets: Vec<Vec<SegmentInstance>> = vec![Vec::new(); rows * cols];
        for (first, segment) in ring_segments(&earth_coastline_rings()) {
            buckets[cell_of(first)].push(segment);
        }
        let mut cells = Vec::new();
        for (i, bucket) in buckets.into_iter().enumerate() {
            if bucket.is_empty() {
                continue;
            }
            let (row, col) = (i / cols, i % cols);
            let lat0 = row as f64 * CELL_DEG - 90.0;
            let lon0 = col as f64 * CELL_DEG - 180.0;
            let at = |lat: f64, lon: f64| {
                lat_lon_to_world((lat as f32).to_radians(), (lon as f32).to_radians(), 1.0)
            };
            let centre = at(lat0 + 0.5 * CELL_DEG, lon0 + 0.5 * CELL_DEG);
            let corners = [(0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (1.0, 1.0)];
            let reach = corners
                .iter()
                .map(|&(a, b)| centre.distance(at(lat0 + a * CELL_DEG, lon0 + b * CELL_DEG)))
                .fold(0.0, f32::max);
            let start = segments.len() as u32;
            segments.extend(bucket);
            cells.push(Cell {
                centre,
                radius: reach + MAX_SEGMENT_CHORD,
                range: start..segments.len() as u32,
            });
        }
        (segments, Self { coarse, cells })
    }

    /// The segment ranges a view from `camera` (viewport `aspect`, width over height) draws:
    /// the coarse outlines from afar; close by, the fine cells on the visible side of the
    /// planet and inside the view's cone, neighbouring cells merged into one range.
    pub(crate) fn visible(&self, camera: &OrbitCamera, aspect: f32) -> Vec<Range<u32>> {
        let eye = camera.eye();
        let r = eye.length();
        if r >= FINE_COASTLINE_BELOW_EYE_RADIUS {
            return vec![self.coarse.clone()];
        }
        let eye_dir = eye / r.max(1e-6);
        // A point of the unit sphere is on the visible side when its angle from the eye's
        // direction is below acos(1/r).
        let horizon_rad = (1.0 / r.max(1.0)).acos();
        let forward = (camera.target - eye).normalize_or(-eye_dir);
        let tan_y = (0.5 * camera.fov_y_rad).tan();
        let half_diagonal_rad = (tan_y * (1.0 + aspect * aspect).sqrt()).atan();
        let mut out: Vec<Range<u32>> = Vec::new();
        for cell in &self.cells {
            // The cell's angular radius about the planet's centre (chord to angle).
            let cell_rad = 2.0 * (0.5 * cell.radius).min(1.0).asin();
            let from_eye_dir = cell.centre.dot(eye_dir).clamp(-1.0, 1.0).acos();
            if from_eye_dir > horizon_rad + cell_rad {
                continue;
            }
            let to_cell = cell.centre * COASTLINE_RHO - eye;
            let dist = to_cell.length();
            if dist > cell.radius {
                let seen_rad = (cell.radius / dist).min(1.0).asin();
                let off_axis = (to_cell / dist).dot(forward).clamp(-1.0, 1.0).acos();
                if off_axis > half_diagonal_rad + seen_rad {
                    continue;
                }
            }
            match out.last_mut() {
                Some(last) if last.end == cell.range.start => last.end = cell.range.end,
                _ => out.push(cell.range.clone()),
            }
        }
        out
    }
}

/// The rings' edges as segments, each with its first point (lon_deg, lat_deg), all but the
/// long closing edges along a pole or the antimeridian.
fn ring_segments(rings: &[Ring]) -> impl Iterator<Item = ((f64, f64), SegmentInstance)> + '_ {
    rings.iter().flat_map(|ring| {
        let pts: Vec<Vec3> = ring
            .points
            .iter()
            .map(|&(lon, lat)| {
                lat_lon_to_world(
                    (lat as f32).to_radians(),
                    (lon as f32).to_radians(),
                    COASTLINE_RHO,
                )
            })
            .collect();
        let n = pts.len();
        (0..n).filter_map(move |i| {
            let (p, q) = (pts[i], pts[(i + 1) % n]);
            (p.distance(q) < MAX_SEGMENT_CHORD).then(|| {
                let segment = SegmentInstance {
                    p0: p.into(),
                    width_px: 1.0,
                    p1: q.into(),
                    color: COASTLINE_RGBA,
                };
                (ring.points[i], segment)
            })
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn count(ranges: &[Range<u32>]) -> usize {
        ranges.iter().map(|r| r.len()).sum()
    }

    #[test]
    fn every_fine_segment_is_in_one_cell_and_far_views_draw_the_coarse_ones() {
        let (segments, c) = Coastlines::build();
        let fine: usize = c.cells.iter().map(|cell| cell.range.len()).sum();
        assert_eq!(c.coarse.len() + fine, segments.len());
        // Each segment lies within its cell's radius of the cell's centre.
        for cell in &c.cells {
            for s in &segments[cell.range.start as usize..cell.range.end as usize] {
                let p = Vec3::from(s.p0) / COASTLINE_RHO;
                assert!(
                    p.distance(cell.centre) <= cell.radius,
                    "{p:?} outside {cell:?}"
                );
            }
        }
        let far = OrbitCamera::default();
        assert!(far.eye().length() >= FINE_COASTLINE_BELOW_EYE_RADIUS);
        assert_eq!(c.visible(&far, 1.6), vec![c.coarse.clone()]);
    }

    #[test]
    fn a_close_view_draws_the_cells_it_sees_and_no_others() {
        let (segments, c) = Coastlines::build();
        let bahamas = lat_lon_to_world(24f32.to_radians(), (-76f32).to_radians(), 1.0);
        let cameras = [
            // Straight down on the Bahamas from 300 km.
            OrbitCamera {
                yaw_rad: (-76f32).to_radians(),
                pitch_rad: 24f32.to_radians(),
                distance: 1.0 + 300.0 / 6378.0,
                ..OrbitCamera::default()
            },
            // Looking at them obliquely from 0.15 radii, towards the horizon.
            OrbitCamera {
                target: bahamas,
                yaw_rad: (-40f32).to_radians(),
                pitch_rad: 20f32.to_radians(),
                distance: 0.15,
                ..OrbitCamera::default()
            },
        ];
        let fine = segments.len() - c.coarse.len();
        for cam in cameras {
            let ranges = c.visible(&cam, 1.6);
            let drawn = count(&ranges);
            assert!(
                drawn > 0 && drawn * 4 < fine,
                "{drawn} of {fine} fine segments drawn"
            );
            // Every fine segment that projects into the view, on the side facing the eye, is
            // among those drawn.
            let vp = cam.view_projection(1.6);
            for (i, s) in segments.iter().enumerate().skip(c.coarse.len()) {
                let p = Vec3::from(s.p0);
                let clip = vp * p.extend(1.0);
                let ndc = clip.truncate() / clip.w;
                let on_screen = clip.w > 0.0 && ndc.x.abs() <= 1.0 && ndc.y.abs() <= 1.0;
                let facing = p.normalize().dot(cam.eye() - p) > 0.0;
                if on_screen && facing {
                    let i = i as u32;
                    assert!(
                        ranges.iter().any(|r| r.contains(&i)),
                        "segment {i} seen, not drawn"
                    );
                }
            }
        }
    }
}
