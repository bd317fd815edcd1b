//! The trajectory on the globe coloured by a quantity (speed, deceleration, heat flux,
//! altitude): the quantities, their values along the drawn path, and the colour scale with its
//! bar.

use egui::Color32;

use crate::i18n::{Lang, tr};
use crate::sim::trajectory::{Sample, Trajectory};
use crate::sim::units::{m_to_km, w_m2_to_w_cm2};

/// What colours the trajectory on the globe.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PathQuantity {
    /// One colour (the theme's trajectory colour).
    #[default]
    Plain,
    /// Planet-relative speed (km/s).
    Speed,
    /// Sensed deceleration (g).
    Deceleration,
    /// Total stagnation-point heat flux (W/cm²).
    HeatFlux,
    /// Altitude (km).
    Altitude,
}

impl PathQuantity {
    /// Every choice, in the order the UI offers them.
    pub const ALL: [PathQuantity; 5] = [
        Self::Plain,
        Self::Speed,
        Self::Deceleration,
        Self::HeatFlux,
        Self::Altitude,
    ];

    /// The identifier of `--colour-by` and `colour=`.
    pub fn id(self) -> &'static str {
        match self {
            Self::Plain => "none",
            Self::Speed => "speed",
            Self::Deceleration => "deceleration",
            Self::HeatFlux => "heat-flux",
            Self::Altitude => "altitude",
        }
    }

    /// The name and unit on the colour bar, in `lang` (`[figure.colour]`; empty for none).
    pub fn label_in(self, lang: Lang) -> &'static str {
        match self {
            Self::Plain => "",
            q => tr(lang, &format!("figure.colour.{}", q.id())),
        }
    }

    /// The choice of an identifier; the error names the allowed ones.
    pub fn parse(s: &str) -> Result<Self, String> {
        Self::ALL.into_iter().find(|q| q.id() == s).ok_or_else(|| {
            format!(
                "colour must be one of none, speed, deceleration, heat-flux, altitude (got '{s}')"
            )
        })
    }

    /// The quantity of a sample, in the bar's unit.
    pub fn of(self, s: &Sample) -> f64 {
        match self {
            Self::Plain => 0.0,
            Self::Speed => m_to_km(s.speed_m_s),
            Self::Deceleration => s.deceleration_g,
            Self::HeatFlux => w_m2_to_w_cm2(s.total_heat_flux_w_m2()),
            Self::Altitude => m_to_km(s.alt_m),
        }
    }

    /// The quantity at `n` times evenly spread over the run (the drawn path's), interpolated
    /// linearly between the run's samples (one per integration step: fine for a colour).
    pub fn along(self, traj: &Trajectory, n: usize) -> Vec<f32> {
        let s = &traj.samples;
        let (Some(first), Some(last)) = (s.first(), s.last()) else {
            return Vec::new();
        };
        let n = n.max(2);
        let mut j = 0;
        (0..n)
            .map(|k| {
                let t = first.t_s + (last.t_s - first.t_s) * k as f64 / (n - 1) as f64;
                while j + 2 < s.len() && s[j + 1].t_s < t {
                    j += 1;
                }
                let (a, b) = (&s[j], &s[(j + 1).min(s.len() - 1)]);
                let w = if b.t_s > a.t_s {
                    ((t - a.t_s) / (b.t_s - a.t_s)).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (self.of(a) * (1.0 - w) + self.of(b) * w) as f32
            })
            .collect()
    }
}

/// The colour scale: dark blue through cyan, green and yellow to red, each step distinct on
/// the dark oceans and the bright deserts of the maps alike.
const SCALE: [[u8; 3]; 6] = [
    [48, 18, 160],
    [30, 150, 230],
    [40, 200, 120],
    [240, 230, 40],
    [250, 140, 30],
    [200, 20, 30],
];

/// The scale's colour at `x` in 0..1 (clamped).
pub fn scale_colour(x: f32) -> Color32 {
    let x = if x.is_finite() {
        x.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let f = x * (SCALE.len() - 1) as f32;
    let i = (f.floor() as usize).min(SCALE.len() - 2);
    let w = f - i as f32;
    let c = |k: usize| (SCALE[i][k] as f32 * (1.0 - w) + SCALE[i + 1][k] as f32 * w).round() as u8;
    Color32::from_rgb(c(0), c(1), c(2))
}

/// The range a bar spans for `values`: their minimum and maximum (a flat run gets a unit
/// span, so the colour is the scale's first).
pub fn range_of(values: &[f32]) -> (f32, f32) {
    let (lo, hi) = values
        .iter()
        .filter(|v| v.is_finite())
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-9 {
        (lo, lo + 1.0)
    } else {
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scale_runs_from_blue_to_red_and_clamps() {
        assert_eq!(scale_colour(0.0), Color32::from_rgb(48, 18, 160));
        assert_eq!(scale_colour(1.0), Color32::from_rgb(200, 20, 30));
        assert_eq!(scale_colour(-3.0), scale_colour(0.0));
        assert_eq!(scale_colour(f32::NAN), scale_colour(0.0));
        assert_eq!(range_of(&[3.0, 3.0]), (3.0, 4.0));
        assert_eq!(range_of(&[2.0, -1.0, 5.0]), (-1.0, 5.0));
    }

    #[test]
    fn values_along_the_path_follow_the_samples() {
        let traj = crate::sim::preset("fire-ii").unwrap().scenario().run();
        let v = PathQuantity::Speed.along(&traj, 50);
        assert_eq!(v.len(), 50);
        let first = m_to_km(traj.samples[0].speed_m_s) as f32;
        let last = m_to_km(traj.summary.final_sample.speed_m_s) as f32;
        assert!((v[0] - first).abs() < 1e-5 && (v[49] - last).abs() < 1e-5);
        // Against the continuous output at the middle: within the step's linear error.
        let mid = traj.samples[0].t_s
            + (traj.summary.final_sample.t_s - traj.samples[0].t_s) * 25.0 / 49.0;
        let exact = m_to_km(traj.sample_at(mid).unwrap().speed_m_s) as f32;
        assert!((v[25] - exact).abs() < 0.01 * exact, "{} vs {exact}", v[25]);
        for q in PathQuantity::ALL {
            assert_eq!(PathQuantity::parse(q.id()), Ok(q));
        }
        assert!(
            PathQuantity::parse("mach")
                .unwrap_err()
                .contains("heat-flux")
        );
    }
}
