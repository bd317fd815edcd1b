//! [`PlotSpec`]: everything one plot shows (its kind, curves, markers, bands, events and the
//! special plots' data), with its title and its curves' points worked out once.

use std::sync::OnceLock;

use super::plots::{Curve, PlotKind, PlotMarker};
use crate::i18n::Lang;
use crate::sim::ascent::DeltaVBudget;
use crate::sim::phases::PhaseBand;

/// Everything one plot shows.
#[derive(Debug, Clone)]
pub struct PlotSpec {
    /// Which plot.
    pub kind: PlotKind,
    /// Curves, the first being the current run.
    pub curves: Vec<Curve>,
    /// Peak markers.
    pub markers: Vec<PlotMarker>,
    /// The current time's point on the first curve (a cursor).
    pub cursor: Option<[f64; 2]>,
    /// Whether this plot carries the legend (the curves are the same in every plot of a
    /// figure, so one legend serves them all).
    pub legend: bool,
    /// A line under the title (the closed form's difference from the numbers).
    pub note: Option<String>,
    /// Phase bands, drawn on time plots.
    pub bands: Vec<PhaseBand>,
    /// Events of the descent sequence, drawn as labelled lines on time plots: (time s, label).
    pub events: Vec<(f64, String)>,
    /// Time on a log₁₀ axis.
    pub log_time: bool,
    /// The Δv budget a waterfall plot draws.
    pub budget: Option<DeltaVBudget>,
    /// What a Monte Carlo plot draws.
    pub mc: Option<super::montecarlo_view::McPlotData>,
    /// What an aerocapture corridor plot draws.
    pub corridor: Option<super::corridor_view::CorridorPlotData>,
    /// The curves' plotted points, worked out on the first draw and kept for the next frames
    /// (see [`PlotSpec::curve_points`]); empty when the spec is built.
    pub points_cache: OnceLock<Vec<Vec<[f64; 2]>>>,
    /// The language of its title and axes.
    pub lang: Lang,
    /// A title of its own instead of the kind's (a plot that draws the kind's quantity for
    /// something else: the bank histories of a Monte Carlo's runs).
    pub title: Option<String>,
}

impl PlotSpec {
    /// The title shown: its own, else its kind's in its language.
    pub fn title_text(&self) -> &str {
        self.title
            .as_deref()
            .unwrap_or_else(|| self.kind.title_in(self.lang))
    }

    /// The plotted points of each curve (parallel to `curves`, edge units), computed once per
    /// spec: the app draws the same spec every frame until the next re-simulation.
    pub fn curve_points(&self) -> &[Vec<[f64; 2]>] {
        self.points_cache.get_or_init(|| {
            self.curves
                .iter()
                .map(|c| c.points(self.kind, self.log_time))
                .collect()
        })
    }
}
