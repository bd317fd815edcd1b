//! Statistics of the runs' outcomes (mean, σ, percentiles) and the landing footprint: the
//! ellipse of the end points' covariance in the local tangent plane at their mean.

use crate::math::DetMath;
use crate::units::{deg_to_rad, rad_to_deg};

/// Statistics of one outcome over the runs.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Statistics {
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (n − 1).
    pub std: f64,
    /// 1st percentile.
    pub p01: f64,
    /// Median.
    pub p50: f64,
    /// 99th percentile.
    pub p99: f64,
    /// Smallest.
    pub min: f64,
    /// Largest.
    pub max: f64,
}

/// The percentile `p` (0–100) of sorted values, linear between order statistics (the
/// "linear" method of NumPy and R's type 7).
fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let x = p / 100.0 * (sorted.len() - 1) as f64;
    let i = x.floor() as usize;
    let j = (i + 1).min(sorted.len() - 1);
    sorted[i] + (x - i as f64) * (sorted[j] - sorted[i])
}

/// Statistics of `values` (in any order); `None` when there are none.
pub fn statistics(values: &[f64]) -> Option<Statistics> {
    if values.is_empty() {
        return None;
    }
    let n = values.len() as f64;
    // A sum in index order: the same numbers whatever thread produced them.
    let mean = values.iter().sum::<f64>() / n;
    let var = if values.len() > 1 {
        values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    Some(Statistics {
        mean,
        std: var.sqrt(),
        p01: percentile(&sorted, 1.0),
        p50: percentile(&sorted, 50.0),
        p99: percentile(&sorted, 99.0),
        min: sorted[0],
        max: sorted[sorted.len() - 1],
    })
}

/// The landing footprint: the k-σ ellipse of the end points.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Footprint {
    /// Latitude of the mean point (deg).
    pub center_latitude_deg: f64,
    /// Longitude of the mean point (deg).
    pub center_longitude_deg: f64,
    /// Semi-major axis (km): k √λ₁ of the covariance.
    pub semi_major_km: f64,
    /// Semi-minor axis (km).
    pub semi_minor_km: f64,
    /// Direction of the major axis, clockwise from North (deg, in [0, 180)).
    pub orientation_deg: f64,
    /// k, the number of standard deviations (a Mahalanobis distance in the plane).
    pub sigma: f64,
    /// The fraction of a 2-D Gaussian cloud inside the ellipse, 1 − e^(−k²/2): 98.9 % at
    /// k = 3, not the 99.7 % of a 1-D 3σ interval.
    pub probability: f64,
    /// How many end points it was built from.
    pub runs: usize,
}

/// The fraction of a 2-D Gaussian inside its k-σ (Mahalanobis k) ellipse: 1 − e^(−k²/2)
/// (the squared Mahalanobis distance of a 2-D Gaussian is χ² with two degrees of freedom).
pub fn ellipse_probability(k: f64) -> f64 {
    1.0 - (-0.5 * k * k).dexp()
}

/// The k of the ellipse holding the fraction `p` (0 < p < 1) of a 2-D Gaussian:
/// k = √(−2 ln(1 − p)); 0.9973 (a 1-D 3σ interval's) gives 3.44, 0.997 gives 3.41.
pub fn ellipse_sigma_for(p: f64) -> f64 {
    (-2.0 * (1.0 - p).dln()).sqrt()
}

/// The points' (east, north) offsets (km) from (lat0, lon0) in the local tangent plane of a
/// sphere of radius `radius_km` (an azimuthal equidistant projection).
pub fn tangent_plane_km(
    points_deg: &[(f64, f64)],
    (lat0, lon0): (f64, f64),
    radius_km: f64,
) -> Vec<(f64, f64)> {
    let (p0, l0) = (deg_to_rad(lat0), deg_to_rad(lon0));
    let (sp0, cp0) = p0.dsin_cos();
    points_deg
        .iter()
        .map(|&(lat, lon)| {
            let (p, l) = (deg_to_rad(lat), deg_to_rad(lon));
            let (sp, cp) = p.dsin_cos();
            let dl = l - l0;
            let cos_c = (sp0 * sp + cp0 * cp * dl.dcos()).clamp(-1.0, 1.0);
            let c = cos_c.dacos();
            let k = if c < 1e-12 { 1.0 } else { c / c.dsin() };
            let e = k * cp * dl.dsin();
            let n = k * (cp0 * sp - sp0 * cp * dl.dcos());
            (radius_km * e, radius_km * n)
        })
        .collect()
}

/// The `sigma`-σ footprint ellipse of end points `points_deg` (latitude, longitude in deg) on a
/// sphere of radius `radius_km`: the mean point (of the unit vectors), and the eigen-decomposition
/// of the 2×2 covariance of the tangent-plane offsets.
pub fn footprint(points_deg: &[(f64, f64)], radius_km: f64, sigma: f64) -> Option<Footprint> {
    if points_deg.len() < 2 {
        return None;
    }
    // The mean point: the normalised mean of the unit vectors (no longitude wrap trouble).
    let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
    for &(lat, lon) in points_deg {
        let (sp, cp) = deg_to_rad(lat).dsin_cos();
        let (sl, cl) = deg_to_rad(lon).dsin_cos();
        x += cp * cl;
        y += cp * sl;
        z += sp;
    }
    let lat0 = rad_to_deg(z.datan2(x.dhypot(y)));
    let lon0 = rad_to_deg(y.datan2(x));
    let en = tangent_plane_km(points_deg, (lat0, lon0), radius_km);
    let n = en.len() as f64;
    let (me, mn) = en
        .iter()
        .fold((0.0, 0.0), |(a, b), (e, m)| (a + e / n, b + m / n));
    let (mut cee, mut cnn, mut cen) = (0.0, 0.0, 0.0);
    for (e, m) in &en {
        cee += (e - me) * (e - me);
        cnn += (m - mn) * (m - mn);
        cen += (e - me) * (m - mn);
    }
    let d = n - 1.0;
    let (cee, cnn, cen) = (cee / d, cnn / d, cen / d);
    // Eigenvalues of [[cee, cen], [cen, cnn]].
    let tr = cee + cnn;
    let disc = ((cee - cnn) * (cee - cnn) / 4.0 + cen * cen).sqrt();
    let l1 = tr / 2.0 + disc;
    let l2 = (tr / 2.0 - disc).max(0.0);
    // The major axis direction (east, north) = (cen, l1 − cee) or (l1 − cnn, cen).
    let (ve, vn) = if cen.abs() > 1e-300 {
        (cen, l1 - cee)
    } else if cee >= cnn {
        (1.0, 0.0)
    } else {
        (0.0, 1.0)
    };
    let azimuth = rad_to_deg(ve.datan2(vn)).rem_euclid(180.0);
    Some(Footprint {
        center_latitude_deg: lat0,
        center_longitude_deg: lon0,
        semi_major_km: sigma * l1.sqrt(),
        semi_minor_km: sigma * l2.sqrt(),
        orientation_deg: azimuth,
        sigma,
        probability: ellipse_probability(sigma),
        runs: points_deg.len(),
    })
}

impl Footprint {
    /// `n` points of the ellipse in the tangent plane at its centre, (east, north) km.
    pub fn outline_km(&self, n: usize) -> Vec<(f64, f64)> {
        let az = deg_to_rad(self.orientation_deg);
        let (sa, ca) = az.dsin_cos();
        (0..n)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / (n.max(2) - 1) as f64;
                let (st, ct) = t.dsin_cos();
                let (a, b) = (self.semi_major_km * ct, self.semi_minor_km * st);
                // Along the major axis at azimuth az (clockwise from North) and across it.
                (a * sa + b * ca, a * ca - b * sa)
            })
            .collect()
    }

    /// The ellipse as (latitude, longitude) in degrees on a sphere of radius `radius_km`
    /// (the tangent plane's offsets turned back into angles; at tens of km the difference from
    /// the exact inverse projection is ~1e-5 relative).
    pub fn outline_deg(&self, n: usize, radius_km: f64) -> Vec<(f64, f64)> {
        let lat0 = deg_to_rad(self.center_latitude_deg);
        self.outline_km(n)
            .into_iter()
            .map(|(e, m)| {
                (
                    self.center_latitude_deg + rad_to_deg(m / radius_km),
                    self.center_longitude_deg + rad_to_deg(e / (radius_km * lat0.dcos())),
                )
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_are_numpy_linear() {
        let v: Vec<f64> = (1..=5).map(f64::from).collect();
        let s = statistics(&v).unwrap();
        assert_eq!((s.mean, s.p50, s.min, s.max), (3.0, 3.0, 1.0, 5.0));
        assert!((s.p01 - 1.04).abs() < 1e-12 && (s.p99 - 4.96).abs() < 1e-12);
        assert!((s.std - 2.5f64.sqrt()).abs() < 1e-12);
    }
}
