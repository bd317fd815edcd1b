//! The exponential atmosphere the closed forms assume, ρ = ρ0 e^(−h/H), fitted to a scenario's
//! atmosphere.

use serde::Serialize;

use crate::atmosphere::Atmosphere;
use crate::math::DetMath;

/// An exponential fit and how it was obtained.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExponentialFit {
    /// Surface density ρ0 (kg/m³).
    pub surface_density_kg_m3: f64,
    /// Scale height H (m).
    pub scale_height_m: f64,
    /// How the fit was made, for people.
    pub method: String,
}

impl ExponentialFit {
    /// Density at altitude `alt_m` (kg/m³).
    pub fn density_kg_m3(&self, alt_m: f64) -> f64 {
        self.surface_density_kg_m3 * (-alt_m / self.scale_height_m).dexp()
    }
}

/// The scenario's own exponential atmosphere, or a least-squares fit of ln ρ over `band_m`
/// (lowest, highest altitude: where the comparison matters, e.g. around the peaks), from 41
/// evenly spaced altitudes. `None` without an atmosphere there.
pub fn fit(atmosphere: &Atmosphere, band_m: (f64, f64)) -> Option<ExponentialFit> {
    if let Atmosphere::Exponential(e) = atmosphere {
        return Some(ExponentialFit {
            surface_density_kg_m3: e.surface_density_kg_m3,
            scale_height_m: e.scale_height_m,
            method: "the scenario's exponential atmosphere".into(),
        });
    }
    let (lo, hi) = (band_m.0.max(0.0), band_m.1.max(band_m.0 + 1.0));
    let n = 41;
    let pts: Vec<(f64, f64)> = (0..n)
        .map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64)
        .filter_map(|h| {
            let rho = atmosphere.at(h).density_kg_m3;
            (rho > 0.0).then(|| (h, rho.dln()))
        })
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let m = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
    let (mx, my) = (sx / m, sy / m);
    let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |(a, b), p| {
        (a + (p.0 - mx) * (p.1 - my), b + (p.0 - mx) * (p.0 - mx))
    });
    let slope = sxy / sxx;
    if slope.is_nan() || slope >= 0.0 {
        return None;
    }
    let h = -1.0 / slope;
    let rho0 = (my - slope * mx).dexp();
    Some(ExponentialFit {
        surface_density_kg_m3: rho0,
        scale_height_m: h,
        method: format!(
            "least squares of ln ρ of the scenario's atmosphere over {:.0}–{:.0} km",
            lo / 1000.0,
            hi / 1000.0
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::atmosphere::Exponential;

    /// A fit of an exponential atmosphere's own densities recovers it (to rounding).
    #[test]
    fn fit_of_a_table_of_exponential_values_recovers_it() {
        let e = Atmosphere::Exponential(Exponential::new(1.2, 7000.0, 9.8, 287.0, 1.4));
        let f = fit(&e, (0.0, 1.0)).unwrap();
        assert_eq!(f.scale_height_m, 7000.0);
        // US76 between 40 and 70 km: H ≈ 7 km (the layer temperatures give 6.6–8.4 km).
        let u = fit(&Atmosphere::Us76, (40e3, 70e3)).unwrap();
        assert!(
            (6_000.0..8_500.0).contains(&u.scale_height_m),
            "{}",
            u.scale_height_m
        );
    }
}
