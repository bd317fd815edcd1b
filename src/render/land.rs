//! Earth's land masses from the vendored Natural Earth outlines (`data/coastline/`, public
//! domain): the 1:110m rings rasterised on the CPU into an equirectangular land mask for the
//! globe shader's fallback, and the 1:50m rings (packed) that the globe draws as coastlines.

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

/// The vendored 1:110m land outlines (the land mask's source).
pub fn earth_rings() -> Vec<Ring> {
    parse_rings(include_str!("../../data/coastline/land-110m.txt"))
        .expect("the vendored coastline parses (tested)")
}

/// The vendored 1:50m land outlines (the coastlines drawn on the globe: segments of 10–20 km,
/// sharp down to the closest camera, 0.1 planet radii from the vehicle).
pub fn earth_coastline_rings() -> Vec<Ring> {
    parse_packed_rings(include_bytes!("../../data/coastline/land-50m.bin"))
        .expect("the vendored 1:50m coastline parses (tested)")
}

/// The first bytes of a packed coastline file.
const PACKED_MAGIC: &[u8; 8] = b"EDLACST1";

/// Parses the packed binary outlines of `data/coastline/land-50m.bin` (the format is written
/// out in `data/scripts/pack_coastline.py`: varint counts, zigzag-varint deltas in hundredths
/// of a degree). Malformed input is an error saying where, never a panic.
pub fn parse_packed_rings(bytes: &[u8]) -> Result<Vec<Ring>, String> {
    let body = bytes
        .strip_prefix(PACKED_MAGIC.as_slice())
        .ok_or("not a packed coastline (no EDLACST1 header)")?;
    let mut at = 0usize;
    let varint = |at: &mut usize, what: &str| -> Result<u64, String> {
        let mut value = 0u64;
        for shift in (0..64).step_by(7) {
            let byte = *body
                .get(*at)
                .ok_or_else(|| format!("byte {}: the file ends inside {what}", *at + 8))?;
            *at += 1;
            value |= u64::from(byte & 0x7F) << shift;
            if byte < 0x80 {
                return Ok(value);
            }
        }
        Err(format!("byte {}: {what} is longer than 64 bits", *at + 8))
    };
    let count = varint(&mut at, "the ring count")?;
    let mut rings = Vec::new();
    for r in 0..count {
        let head = varint(&mut at, "a ring's point count")?;
        let n = head >> 1;
        // Each point takes at least 2 bytes: a count beyond what is left is corrupt.
        if n > (body.len() - at) as u64 / 2 {
            return Err(format!("ring {r}: {n} points cannot fit in the file"));
        }
        let (mut lon, mut lat) = (0i64, 0i64);
        let mut points = Vec::with_capacity(n as usize);
        for _ in 0..n {
            let unzig = |v: u64| (v >> 1) as i64 ^ -((v & 1) as i64);
            lon += unzig(varint(&mut at, "a longitude")?);
            lat += unzig(varint(&mut at, "a latitude")?);
            if lon.abs() > 18_000 || lat.abs() > 9_000 {
                return Err(format!(
                    "ring {r}: a point off the globe ({lon}, {lat})/100 deg"
                ));
            }
            points.push((lon as f64 / 100.0, lat as f64 / 100.0));
        }
        rings.push(Ring {
            points,
            hole: head & 1 == 1,
        });
    }
    if at != body.len() {
        return Err(format!("{} bytes after the last ring", body.len() - at));
    }
    Ok(rings)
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
    fn the_packed_50m_outlines_decode_to_their_published_counts() {
        // The counts gen_coastline.js printed for Natural Earth 1:50m land (world-atlas 2.0.2).
        let rings = earth_coastline_rings();
        let holes = rings.iter().filter(|r| r.hole).count();
        let points: usize = rings.iter().map(|r| r.points.len()).sum();
        assert_eq!((rings.len() - holes, holes, points), (1418, 2, 60601));
        // The same coasts as the 1:110m outlines: 99 % of the 110m points lie within 55 km
        // (0.5 mm, a printed coastline's width, at 1:110 million) of a 50m point.
        let fine: Vec<(f64, f64)> = rings.iter().flat_map(|r| r.points.clone()).collect();
        let coarse = earth_rings();
        let mut far = 0;
        let mut total = 0;
        for p in coarse.iter().flat_map(|r| r.points.iter()).step_by(7) {
            total += 1;
            let near = fine.iter().any(|q| {
                let dlon = (p.0 - q.0).abs().min(360.0 - (p.0 - q.0).abs());
                let dx = dlon * p.1.to_radians().cos();
                (dx * dx + (p.1 - q.1).powi(2)).sqrt() * 111.2 < 55.0
            });
            far += usize::from(!near);
        }
        assert!(
            far * 100 < total,
            "{far} of {total} 110m points far from every 50m one"
        );
    }

    #[test]
    fn malformed_packed_outlines_are_errors_not_panics() {
        let good = include_bytes!("../../data/coastline/land-50m.bin");
        assert!(parse_packed_rings(b"not a coastline").is_err());
        for cut in [8, 9, 100, good.len() / 2, good.len() - 1] {
            let e = parse_packed_rings(&good[..cut]).unwrap_err();
            assert!(
                e.contains("ends inside") || e.contains("cannot fit"),
                "{cut}: {e}"
            );
        }
        let mut longer = good.to_vec();
        longer.push(0);
        assert!(
            parse_packed_rings(&longer)
                .unwrap_err()
                .contains("after the last ring")
        );
        // One ring claiming 2^40 points, and a point off the globe.
        let mut huge = PACKED_MAGIC.to_vec();
        huge.extend([1, 0x80, 0x80, 0x80, 0x80, 0x80, 0x40]);
        assert!(
            parse_packed_rings(&huge)
                .unwrap_err()
                .contains("cannot fit")
        );
        let mut off = PACKED_MAGIC.to_vec();
        off.extend([1, 2, 0x80, 0xBB, 0x02, 0]); // zigzag 40 320 = +20 160: lon 201.6°
        assert!(
            parse_packed_rings(&off)
                .unwrap_err()
                .contains("off the globe")
        );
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
