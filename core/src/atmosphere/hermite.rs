//! An atmosphere profile on a uniform grid for cubic Hermite interpolation: per interval the
//! values and slopes of density, pressure, speed of sound and temperature at both ends. A
//! lookup is an index and four cubics (no search, no logarithm or exponential), for the hot path
//! of the equations of motion; the grid is built from an exact model, whose slopes are taken on
//! each interval's own side so that kinks at grid nodes are kept exactly.

use super::AirState;

/// Density, pressure, speed of sound and temperature: the profile's quantities, in this order.
pub(crate) const QUANTITIES: usize = 4;

/// A uniform-grid Hermite profile over x (m) from `start_m` in steps of `spacing_m`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct HermiteProfile {
    start_m: f64,
    spacing_m: f64,
    /// 1 / spacing (1/m): the lookup multiplies rather than divides.
    inv_spacing_per_m: f64,
    /// Per interval and quantity: (value, d/dx) at the interval's start, then at its end.
    intervals: Vec<[[f64; 4]; QUANTITIES]>,
}

impl HermiteProfile {
    /// `n` intervals from `start_m`, `spacing_m` apart; `node(k, x)` gives (value, d/dx) of
    /// each quantity at x on interval k's side.
    pub(crate) fn build(
        start_m: f64,
        spacing_m: f64,
        n: usize,
        node: impl Fn(usize, f64) -> [(f64, f64); QUANTITIES],
    ) -> Self {
        let intervals = (0..n)
            .map(|k| {
                let x0 = start_m + k as f64 * spacing_m;
                let (a, b) = (node(k, x0), node(k, x0 + spacing_m));
                std::array::from_fn(|q| [a[q].0, a[q].1, b[q].0, b[q].1])
            })
            .collect();
        Self {
            start_m,
            spacing_m,
            inv_spacing_per_m: 1.0 / spacing_m,
            intervals,
        }
    }

    /// The end of the grid (m).
    pub(crate) fn end_m(&self) -> f64 {
        self.start_m + self.intervals.len() as f64 * self.spacing_m
    }

    /// The interval holding `x_m` (clamped to the grid) and the fraction of it.
    fn locate(&self, x_m: f64) -> (usize, f64) {
        let x = (x_m - self.start_m) * self.inv_spacing_per_m;
        let k = (x.max(0.0) as usize).min(self.intervals.len() - 1);
        (k, x - k as f64)
    }

    /// The four quantities at `x_m`, as an [`AirState`].
    pub(crate) fn at(&self, x_m: f64) -> AirState {
        let (k, s) = self.locate(x_m);
        let c = &self.intervals[k];
        let (s2, s3) = (s * s, s * s * s);
        let (h00, h01) = (2.0 * s3 - 3.0 * s2 + 1.0, -2.0 * s3 + 3.0 * s2);
        let (h10, h11) = (
            (s3 - 2.0 * s2 + s) * self.spacing_m,
            (s3 - s2) * self.spacing_m,
        );
        let cubic = |q: &[f64; 4]| h00 * q[0] + h10 * q[1] + h01 * q[2] + h11 * q[3];
        AirState {
            density_kg_m3: cubic(&c[0]),
            pressure_pa: cubic(&c[1]),
            speed_of_sound_m_s: cubic(&c[2]),
            temperature_k: cubic(&c[3]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cubics_are_reproduced_exactly_and_kinks_at_nodes_kept() {
        // y = x³ − 2x on every quantity: a cubic Hermite interpolant is exact for it.
        let p = HermiteProfile::build(-1.0, 0.5, 4, |_, x| {
            [(x * x * x - 2.0 * x, 3.0 * x * x - 2.0); QUANTITIES]
        });
        for x in [-1.0, -0.9, -0.25, 0.3, 0.99] {
            assert!((p.at(x).density_kg_m3 - (x * x * x - 2.0 * x)).abs() < 1e-14);
        }
        assert_eq!(p.end_m(), 1.0);
        // |x| with a node at 0: each interval takes its own side's slope, the corner stays.
        let v = HermiteProfile::build(-1.0, 1.0, 2, |k, x| {
            let slope = if k == 0 { -1.0 } else { 1.0 };
            [(x.abs(), slope); QUANTITIES]
        });
        assert!((v.at(-0.5).pressure_pa - 0.5).abs() < 1e-15);
        assert!((v.at(0.25).pressure_pa - 0.25).abs() < 1e-15);
    }
}
