//! Earth's land masses: the vendored Natural Earth 1:110m outlines (`data/coastline/`,
//! public domain) rasterised on the CPU into an equirectangular land mask for the globe shader.

/// One outline ring in degrees (longitude, latitude).
#[derive(Debug, Clone, PartialEq)]
pub struct Ring {
    /// Points (lon_deg, lat_deg); the ring closes from the last point to the first.
    pub points: Vec<(f64, f64)>,
    /// An interior ring (a lake such as the Caspian Sea) of the preceding exterior.
    pub hole: bool,
}

/// Parses the `ring N` / `hole N` + `lon lat` text format of `data/coastline/land-110m.txt`.
pub fn parse_rings(text: &str) -> Result<Vec<Ring>, String> {
    let mut rings = Vec::new();
    let mut lines = text.lines().enumerate().filter(|(_, l)| {
        let t = l.trim();
        !t.is_empty() && !t.starts_with('#')
    });
    while let Some((i, l)) = lines.next() {
        let mut head = l.split_whitespace();
        let hole = match head.next() {
            Some("ring") => false,
            Some("hole") => true,
            _ => return Err(format!("line {}: expected 'ring N' or 'hole N'", i + 1)),
        };
        let n: usize = head
            .next()
            .and_then(|s| s.parse().ok())
            .ok_or_else(|| format!("line {}: missing point count", i + 1))?;
        let mut points = Vec::with_capacity(n);
        for _ in 0..n {
            let (j, p) = lines.next().ok_or("unexpected end of file")?;
            let mut it = p.split_whitespace().map(str::parse::<f64>);
            match (it.next(), it.next()) {
                (Some(Ok(lon)), Some(Ok(lat))) => points.push((lon, lat)),
                _ => return Err(format!("line {}: expected 'lon lat'", j + 1)),
            }
        }
        rings.push(Ring { points, hole });
    }
    Ok(rings)
}

/// The vendored land outlines.
pub fn earth_rings() -> Vec<Ring> {
    parse_rings(include_str!("../../data/coastline/land-110m.txt"))
        .expect("the vendored coastline parses (tested)")
}

/// Unwraps a ring's longitudes to be continuous; a ring that winds once around the pole (its
/// unwrapped longitudes span 360°, like Antarctica) is closed along the pole it encloses.
fn unwrapped_polygon(ring: &Ring) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(ring.points.len() + 2);
    for &(lon, lat) in &ring.points {
        let lon = match out.last() {
            Some(&(prev, _)) => lon + 360.0 * ((prev - lon) / 360.0).round(),
            None => lon,
        };
        out.push((lon, lat));
    }
    if let (Some(&first), Some(&last)) = (out.first(), out.last()) {
        let closing = first.0 + 360.0 * ((last.0 - first.0) / 360.0).round();
        let winding = closing - first.0;
        if winding.abs() > 180.0 {
            let pole = if ring.points.iter().map(|p| p.1).sum::<f64>() < 0.0 {
                -90.0
            } else {
                90.0
            };
            out.push((closing, last.1));
            out.push((closing, pole));
            out.push((first.0, pole));
        }
    }
    out
}

/// Rasterises the rings into a `width × height` equirectangular mask (row 0 at +90° latitude,
/// column 0 at −180° longitude; 255 = land, 0 = water), by even–odd scanline filling, so holes
/// come out as water.
pub fn land_mask(rings: &[Ring], width: usize, height: usize) -> Vec<u8> {
    let mut mask = vec![0u8; width * height];
    let dx = 360.0 / width as f64;
    let mut xs: Vec<f64> = Vec::new();
    for ring in rings {
        let poly = unwrapped_polygon(ring);
        let n = poly.len();
        for j in 0..height {
            let lat = 90.0 - (j as f64 + 0.5) * 180.0 / height as f64;
            xs.clear();
            for k in 0..n {
                let (x0, y0) = poly[k];
                let (x1, y1) = poly[(k + 1) % n];
                if (y0 <= lat) != (y1 <= lat) {
                    xs.push(x0 + (lat - y0) / (y1 - y0) * (x1 - x0));
                }
            }
            xs.sort_by(f64::total_cmp);
            for span in xs.chunks_exact(2) {
                let first = ((span[0] + 180.0) / dx - 0.5).ceil() as i64;
                let last = ((span[1] + 180.0) / dx - 0.5).floor() as i64;
                for i in first..=last {
                    let col = i.rem_euclid(width as i64) as usize;
                    mask[j * width + col] ^= 255;
                }
            }
        }
    }
    mask
}

#[cfg(test)]
mod tests {
    use super::*;

    fn is_land(mask: &[u8], w: usize, h: usize, lon: f64, lat: f64) -> bool {
        let i = (((lon + 180.0) / 360.0 * w as f64) as usize).min(w - 1);
        let j = (((90.0 - lat) / 180.0 * h as f64) as usize).min(h - 1);
        mask[j * w + i] == 255
    }

    #[test]
    fn known_places_are_land_or_water() {
        let (w, h) = (720, 360);
        let m = land_mask(&earth_rings(), w, h);
        let land = [
            ("Sahara", 15.0, 23.0),
            ("Amazon", -60.0, -5.0),
            ("Siberia", 100.0, 60.0),
            ("Greenland", -40.0, 75.0),
            ("Australia", 134.0, -25.0),
            ("South Pole", 0.0, -89.9),
            ("Antarctica across 180°", 179.9, -85.0),
            ("Chukotka (ring crosses 180°)", 176.0, 67.0),
        ];
        for (name, lon, lat) in land {
            assert!(is_land(&m, w, h, lon, lat), "{name} should be land");
        }
        let water = [
            ("Pacific", -150.0, 0.0),
            ("Atlantic", -30.0, 30.0),
            ("Indian Ocean", 80.0, -20.0),
            ("Arctic Ocean", 0.0, 89.0),
            ("Caspian Sea (a hole)", 51.0, 42.0),
        ];
        for (name, lon, lat) in water {
            assert!(!is_land(&m, w, h, lon, lat), "{name} should be water");
        }
        // Land is 29 % of Earth's surface; on an equirectangular grid, weighted by cos φ.
        let mut area = 0.0;
        let mut total = 0.0;
        for j in 0..h {
            let wgt = ((90.0 - (j as f64 + 0.5) * 0.5f64).to_radians()).cos();
            for i in 0..w {
                total += wgt;
                if m[j * w + i] == 255 {
                    area += wgt;
                }
            }
        }
        let frac = area / total;
        assert!((0.27..0.31).contains(&frac), "land fraction {frac}");
    }
}
