//! The trajectory and heating plots (egui_plot, rendered by egui-wgpu): altitude–speed,
//! deceleration, heat flux and heat load against time, each able to overlay several curves; the
//! catalogue of plots and what each shows (drawing is in `plot_draw.rs`).

use crate::i18n::{Lang, tr};
use std::sync::Arc;

use egui::Color32;

use crate::sim::nondimensional::Nondimensional;
use crate::sim::trajectory::{Sample, Trajectory};
use crate::sim::units::{j_m2_to_j_cm2, m_to_km, rad_to_deg, w_m2_to_w_cm2};

/// How a curve is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveStyle {
    /// Solid (the current run).
    Solid,
    /// Dashed (a model variant or a pinned run).
    Dashed,
    /// Dotted (a closed form).
    Dotted,
}

/// One curve to overlay: a label and the samples it comes from.
#[derive(Debug, Clone)]
pub struct Curve {
    /// Legend label.
    pub label: String,
    /// Samples (evenly resampled for smooth lines), shared by the curve's copies in every plot.
    pub samples: Arc<[Sample]>,
    /// The nondimensional variables of each sample (same length as `samples`).
    pub nondimensional: Arc<[Nondimensional]>,
    /// Line style.
    pub style: CurveStyle,
    /// What the curve draws in each plot.
    pub series: Series,
    /// The run's start speed (m/s), the reference of V/V₀.
    pub start_speed_m_s: f64,
    /// Colour override (each curve keeps its colour across plots).
    pub color: Option<Color32>,
}

/// What a curve draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Series {
    /// The plot's own quantity.
    Quantity,
    /// One acceleration term (index into [`crate::sim::trajectory::TermMagnitudes::named`]),
    /// log₁₀, against time.
    Term(usize),
    /// The Detra–Kemp–Riddell convective heat flux against time.
    DetraKempRiddell,
    /// The inertial speed (km/s) against time (beside the planet-relative one).
    InertialSpeed,
    /// The flight-path angle (deg) against time (beside the thrust pitch).
    FlightPath,
    /// The entry guidance's bank command (deg) against time (beside the bank flown).
    BankCommand,
    /// The target's crossrange (km) against time (beside the range to go).
    Crossrange,
}

impl Curve {
    /// A curve of a trajectory, resampled to `n` points.
    pub fn of(label: impl Into<String>, traj: &Trajectory, style: CurveStyle, n: usize) -> Self {
        let samples = traj.resample(n);
        let nondimensional = samples.iter().map(|s| traj.nondimensional(s)).collect();
        Self {
            label: label.into(),
            start_speed_m_s: traj.samples.first().map_or(1.0, |s| s.speed_m_s),
            samples: samples.into(),
            nondimensional,
            style,
            series: Series::Quantity,
            color: None,
        }
    }

    /// A dashed companion of this curve, drawing `series` from the same samples in `color`
    /// under `label` (the inertial speed beside the relative one, the bank commanded beside
    /// the bank flown).
    pub fn companion(&self, label: &str, series: Series, color: Color32) -> Curve {
        let mut c = self.clone();
        c.label = label.into();
        c.series = series;
        c.style = CurveStyle::Dashed;
        c.color = Some(color);
        c
    }

    /// The plotted points of this curve in a plot of `kind` (edge units; the time axis as
    /// log₁₀ t when `log_time`). Samples whose value cannot be drawn (a zero or a climb on a log
    /// axis) are left out, and where they were a `[NaN, NaN]` point breaks the line ([`GAP`]):
    /// the plot draws no segment across what it cannot show.
    pub fn points(&self, kind: PlotKind, log_time: bool) -> Vec<[f64; 2]> {
        let mut out: Vec<[f64; 2]> = Vec::with_capacity(self.samples.len());
        for p in self.drawable(kind, log_time) {
            match p {
                Some(q) => out.push(q),
                None if out.last().is_some_and(|q| !q[0].is_nan()) => out.push(GAP),
                None => {}
            }
        }
        if out.last().is_some_and(|q| q[0].is_nan()) {
            out.pop();
        }
        out
    }

    /// Each sample's plotted point, `None` where it cannot be drawn.
    fn drawable(
        &self,
        kind: PlotKind,
        log_time: bool,
    ) -> impl Iterator<Item = Option<[f64; 2]>> + '_ {
        let x = move |t: f64| time_x(t, log_time);
        self.samples
            .iter()
            .zip(self.nondimensional.iter())
            .map(move |(s, nd)| match self.series {
                Series::Term(i) => {
                    let v = s.terms.named()[i].1;
                    (v > 0.0).then(|| [x(s.t_s), v.log10()])
                }
                Series::DetraKempRiddell => Some([x(s.t_s), w_m2_to_w_cm2(s.heat_flux_dkr_w_m2)]),
                Series::InertialSpeed => Some([x(s.t_s), m_to_km(s.inertial_speed_m_s)]),
                Series::FlightPath => Some([x(s.t_s), rad_to_deg(s.flight_path_rad)]),
                Series::BankCommand => Some([x(s.t_s), rad_to_deg(s.bank_command_rad)]),
                Series::Crossrange => Some([x(s.t_s), m_to_km(s.crossrange_m)]),
                Series::Quantity => kind.point_on(s, nd, self.start_speed_m_s, log_time),
            })
    }
}

/// The point that breaks a curve's line where it cannot be drawn (see [`Curve::points`]).
pub const GAP: [f64; 2] = [f64::NAN, f64::NAN];

/// Earliest time drawn on a log time axis (s): the first second is drawn at 1 s.
pub const LOG_TIME_FLOOR_S: f64 = 1.0;

/// The x coordinate of time `t_s` on a time axis: seconds, or log₁₀ of them.
pub fn time_x(t_s: f64, log_time: bool) -> f64 {
    if log_time {
        t_s.max(LOG_TIME_FLOOR_S).log10()
    } else {
        t_s
    }
}

/// A tick label of a log₁₀ axis: the value itself with two significant digits.
pub(crate) fn log_tick(exponent: f64, unit: &str) -> String {
    let v = 10f64.powf(exponent);
    let digits = if v >= 10.0 {
        0
    } else if v >= 1.0 {
        1
    } else {
        2
    };
    format!("{v:.digits$}{unit}")
}

/// Which quantity a plot shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotKind {
    /// Altitude (km) against speed (km/s).
    AltitudeSpeed,
    /// Sensed deceleration (g) against time (s).
    Deceleration,
    /// Stagnation-point convective heat flux (W/cm²) against time (s).
    HeatFlux,
    /// Stagnation-point radiative heat flux (W/cm²) against time (s).
    RadiativeHeatFlux,
    /// Convective + radiative heat flux (W/cm²) against time (s).
    TotalHeatFlux,
    /// Integrated convective heat load (J/cm²) against time (s).
    HeatLoad,
    /// Dynamic pressure (kPa) against time (s).
    DynamicPressure,
    /// Mach number against time (s).
    Mach,
    /// The size of each acceleration term of the equations (log scale) against time (s).
    Terms,
    /// V/V₀ against the Allen–Eggers density variable ρH/(β sin|γ₀|) (log scale).
    Nondimensional,
    /// Altitude (km) against time (s): the descent's timeline.
    Altitude,
    /// Descent rate −V sin γ (m/s, log scale) against time (s).
    DescentRate,
    /// Descent-engine throttle (% of full thrust) against time (s).
    Throttle,
    /// Propellant left (kg) against time (s).
    Propellant,
    /// Altitude (km) against downrange (km): the descent profile, with the approach gate.
    DescentProfile,
    /// Altitude (km) against downrange (km) of an ascent, with the burnouts.
    AltitudeDownrange,
    /// Planet-relative and inertial speed (km/s) against time (s).
    Speed,
    /// Sensed acceleration (g) against time (s): thrust and drag over g0.
    Acceleration,
    /// Mass (t) against time (s), with its drops at staging.
    Mass,
    /// Thrust pitch and flight-path angle (deg) against time (s).
    Pitch,
    /// The Δv budget as a waterfall: ideal, each loss, achieved (km/s).
    DeltaVBudget,
    /// Bank angle flown and commanded (deg) against time (s), with the reversals.
    Bank,
    /// Range to go to the target and its crossrange (km) against time (s).
    RangeToGo,
    /// Monte Carlo: the end points in the local tangent plane (km) with the 3σ ellipse.
    McFootprint,
    /// Monte Carlo: histogram of the peak deceleration (g).
    McPeakG,
    /// Monte Carlo: histogram of the heat load (J/cm²).
    McHeatLoad,
    /// Monte Carlo: the peak deceleration against the dispersed input it follows most.
    McScatter,
    /// Aerocapture corridor: the exit apoapsis (km) against the entry flight-path angle (deg).
    CorridorApoapsis,
    /// Aerocapture corridor: the peak deceleration (g) against the entry flight-path angle.
    CorridorPeakG,
}

/// At most this many plots in a figure.
pub const MAX_PLOTS: usize = 8;

impl PlotKind {
    /// The default four, in figure order.
    pub const DEFAULT: [PlotKind; 4] = [
        Self::AltitudeSpeed,
        Self::Deceleration,
        Self::HeatFlux,
        Self::HeatLoad,
    ];

    /// The defaults of a parachute descent: the entry, the altitude and descent rate through
    /// the whole descent, and the loads with the canopies' opening shocks.
    pub const DESCENT: [PlotKind; 4] = [
        Self::AltitudeSpeed,
        Self::Altitude,
        Self::DescentRate,
        Self::Deceleration,
    ];

    /// The defaults of a powered descent.
    pub const POWERED: [PlotKind; 4] = [
        Self::DescentProfile,
        Self::DescentRate,
        Self::Throttle,
        Self::Propellant,
    ];

    /// The defaults of an ascent.
    pub const ASCENT: [PlotKind; 7] = [
        Self::AltitudeDownrange,
        Self::Speed,
        Self::Acceleration,
        Self::DynamicPressure,
        Self::Mass,
        Self::Pitch,
        Self::DeltaVBudget,
    ];

    /// The defaults of a guided entry: the path, the loads, the bank and the range to go.
    pub const GUIDED: [PlotKind; 4] = [
        Self::AltitudeSpeed,
        Self::Deceleration,
        Self::Bank,
        Self::RangeToGo,
    ];

    /// The defaults of a guided aerocapture: the pass, the loads, the bank the guidance flew.
    pub const AEROCAPTURE: [PlotKind; 4] = [
        Self::AltitudeSpeed,
        Self::Deceleration,
        Self::HeatFlux,
        Self::Bank,
    ];

    /// The default plots of a run: the entry's four, a guided entry's or aerocapture's, a
    /// descent's, or an ascent's.
    pub fn defaults_for(traj: &Trajectory) -> Vec<PlotKind> {
        let d = &traj.world.descent;
        if traj.aerocapture_report().is_some() {
            Self::AEROCAPTURE.to_vec()
        } else if traj.world.entry_guidance.is_some() {
            Self::GUIDED.to_vec()
        } else if traj.world.ascent.is_some() {
            Self::ASCENT.to_vec()
        } else if d.engine.is_some() && d.parachutes.is_empty() {
            Self::POWERED.to_vec()
        } else if !d.parachutes.is_empty() {
            Self::DESCENT.to_vec()
        } else {
            Self::DEFAULT.to_vec()
        }
    }

    /// Whether a run's time plots read best on a log time axis: a canopy descent that lasts
    /// more than twice the entry before it (the hypersonic minutes and the hours under a
    /// canopy).
    pub fn log_time_for(traj: &Trajectory) -> bool {
        let end = traj.summary.final_sample.t_s;
        traj.event(crate::sim::trajectory::EventKind::ParachuteDeploy)
            .is_some_and(|e| end - e.t_s > 2.0 * e.t_s)
    }

    /// Every plot, in menu order.
    pub const ALL: [PlotKind; 23] = [
        Self::AltitudeSpeed,
        Self::Deceleration,
        Self::HeatFlux,
        Self::RadiativeHeatFlux,
        Self::TotalHeatFlux,
        Self::HeatLoad,
        Self::DynamicPressure,
        Self::Mach,
        Self::Terms,
        Self::Nondimensional,
        Self::Altitude,
        Self::DescentRate,
        Self::Throttle,
        Self::Propellant,
        Self::DescentProfile,
        Self::AltitudeDownrange,
        Self::Speed,
        Self::Acceleration,
        Self::Mass,
        Self::Pitch,
        Self::DeltaVBudget,
        Self::Bank,
        Self::RangeToGo,
    ];

    /// Identifier (`edla render --plots`, URL `plots=`).
    pub fn id(self) -> &'static str {
        match self {
            Self::AltitudeSpeed => "altitude-speed",
            Self::Deceleration => "deceleration",
            Self::HeatFlux => "heat-flux",
            Self::RadiativeHeatFlux => "radiative-heat-flux",
            Self::TotalHeatFlux => "total-heat-flux",
            Self::HeatLoad => "heat-load",
            Self::DynamicPressure => "dynamic-pressure",
            Self::Mach => "mach",
            Self::Terms => "terms",
            Self::Nondimensional => "nondimensional",
            Self::Altitude => "altitude",
            Self::DescentRate => "descent-rate",
            Self::Throttle => "throttle",
            Self::Propellant => "propellant",
            Self::DescentProfile => "descent-profile",
            Self::AltitudeDownrange => "altitude-downrange",
            Self::Speed => "speed",
            Self::Acceleration => "acceleration",
            Self::Mass => "mass",
            Self::Pitch => "pitch",
            Self::DeltaVBudget => "delta-v",
            Self::Bank => "bank",
            Self::RangeToGo => "range-to-go",
            Self::McFootprint => "footprint",
            Self::McPeakG => "peak-g-histogram",
            Self::McHeatLoad => "heat-load-histogram",
            Self::McScatter => "scatter",
            Self::CorridorApoapsis => "corridor-apoapsis",
            Self::CorridorPeakG => "corridor-peak-g",
        }
    }

    /// Parses a comma-separated list of plot ids (1 to [`MAX_PLOTS`] plots); the error names the
    /// bad id and the allowed ones.
    pub fn parse_list(list: &str) -> Result<Vec<PlotKind>, String> {
        let ids: Vec<&str> = list
            .split(',')
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .collect();
        if ids.is_empty() || ids.len() > MAX_PLOTS {
            return Err(format!(
                "{list:?}: give 1 to {MAX_PLOTS} plot ids separated by commas (allowed: {})",
                Self::ALL.map(|k| k.id()).join(", ")
            ));
        }
        ids.iter()
            .map(|id| {
                Self::ALL
                    .into_iter()
                    .find(|k| k.id() == *id)
                    .ok_or_else(|| {
                        format!(
                            "unknown plot {id:?} (allowed: {})",
                            Self::ALL.map(|k| k.id()).join(", ")
                        )
                    })
            })
            .collect()
    }

    /// The title, in English (the command line's figures).
    pub fn title(self) -> &'static str {
        self.title_in(Lang::En)
    }

    /// The title in `lang` (`i18n/<lang>.toml`, `[figure.plot.<id>]`).
    pub fn title_in(self, lang: Lang) -> &'static str {
        tr(lang, &format!("figure.plot.{}.title", self.id()))
    }

    /// Axis labels with units (x, y), in English.
    pub fn axis_labels(self) -> (&'static str, &'static str) {
        self.axis_labels_in(Lang::En)
    }

    /// Axis labels with units (x, y) in `lang`.
    pub fn axis_labels_in(self, lang: Lang) -> (&'static str, &'static str) {
        (
            tr(lang, &format!("figure.plot.{}.x", self.id())),
            tr(lang, &format!("figure.plot.{}.y", self.id())),
        )
    }

    /// The x-axis label in `lang`, saying when time is on a log scale.
    pub fn x_label_in(self, log_time: bool, lang: Lang) -> String {
        let (x, _) = self.axis_labels_in(lang);
        if log_time && self.time_axis() {
            tr(lang, "figure.time_log").into()
        } else {
            x.into()
        }
    }

    /// Whether the plot keeps room above its curves for marker labels (the ascent's plots).
    pub fn ascent_headroom(self) -> bool {
        matches!(
            self,
            Self::AltitudeDownrange
                | Self::Acceleration
                | Self::DynamicPressure
                | Self::Speed
                | Self::Mass
                | Self::Pitch
        )
    }

    /// Whether the y values are log₁₀ of the quantity.
    pub fn log_y(self) -> bool {
        matches!(self, Self::Terms | Self::DescentRate)
    }

    /// Whether the x axis is time (phase bands and the time cursor's line apply).
    pub fn time_axis(self) -> bool {
        !matches!(
            self,
            Self::AltitudeSpeed
                | Self::Nondimensional
                | Self::DescentProfile
                | Self::AltitudeDownrange
                | Self::DeltaVBudget
                | Self::McFootprint
                | Self::McPeakG
                | Self::McHeatLoad
                | Self::McScatter
                | Self::CorridorApoapsis
                | Self::CorridorPeakG
        )
    }

    /// Where the legend goes: a corner the curves of an entry leave free.
    pub fn legend_corner(self) -> egui_plot::Corner {
        match self {
            Self::AltitudeSpeed | Self::Mach | Self::Propellant => egui_plot::Corner::LeftTop,
            Self::AltitudeDownrange | Self::Speed => egui_plot::Corner::RightBottom,
            Self::HeatLoad => egui_plot::Corner::RightBottom,
            Self::Nondimensional => egui_plot::Corner::LeftBottom,
            _ => egui_plot::Corner::RightTop,
        }
    }

    /// The plotted point of a sample (edge units), with its nondimensional variables `nd` and
    /// the run's start speed `v0_m_s`; `None` where it cannot be drawn on a log axis. The term
    /// plot places a sample at its drag (the cursor's and markers' reference).
    pub fn point(self, s: &Sample, nd: &Nondimensional, v0_m_s: f64) -> Option<[f64; 2]> {
        let log = |v: f64| (v > 0.0).then(|| v.log10());
        Some(match self {
            Self::AltitudeSpeed => [m_to_km(s.speed_m_s), m_to_km(s.alt_m)],
            Self::Deceleration => [s.t_s, s.deceleration_g],
            Self::HeatFlux => [s.t_s, w_m2_to_w_cm2(s.heat_flux_w_m2)],
            Self::RadiativeHeatFlux => [s.t_s, w_m2_to_w_cm2(s.radiative_heat_flux_w_m2)],
            Self::TotalHeatFlux => [s.t_s, w_m2_to_w_cm2(s.total_heat_flux_w_m2())],
            Self::HeatLoad => [s.t_s, j_m2_to_j_cm2(s.heat_load_j_m2)],
            Self::DynamicPressure => [s.t_s, s.dynamic_pressure_pa / 1000.0],
            Self::Mach => [s.t_s, s.mach],
            Self::Terms => [s.t_s, log(s.terms.drag_m_s2)?],
            Self::Nondimensional => [log(nd.density_ballistic)?, s.speed_m_s / v0_m_s],
            Self::Altitude => [s.t_s, m_to_km(s.alt_m)],
            Self::DescentRate => [s.t_s, log(-s.vertical_speed_m_s())?],
            Self::Throttle => [s.t_s, 100.0 * s.throttle],
            Self::Propellant => [s.t_s, s.propellant_kg],
            Self::DescentProfile | Self::AltitudeDownrange => {
                [m_to_km(s.downrange_m), m_to_km(s.alt_m)]
            }
            Self::Speed => [s.t_s, m_to_km(s.speed_m_s)],
            Self::Acceleration => [s.t_s, s.deceleration_g],
            Self::Mass => [s.t_s, s.mass_kg / 1000.0],
            Self::Pitch => [s.t_s, rad_to_deg(s.pitch_rad)],
            Self::Bank => [s.t_s, rad_to_deg(s.bank_rad)],
            Self::RangeToGo => [s.t_s, m_to_km(s.range_to_go_m)],
            Self::DeltaVBudget
            | Self::McFootprint
            | Self::McPeakG
            | Self::McHeatLoad
            | Self::McScatter
            | Self::CorridorApoapsis
            | Self::CorridorPeakG => return None,
        })
    }

    /// [`PlotKind::point`] with the time axis as log₁₀ t when `log_time`.
    pub fn point_on(
        self,
        s: &Sample,
        nd: &Nondimensional,
        v0_m_s: f64,
        log_time: bool,
    ) -> Option<[f64; 2]> {
        let mut p = self.point(s, nd, v0_m_s)?;
        if self.time_axis() {
            p[0] = time_x(p[0], log_time);
        }
        Some(p)
    }
}

/// A labelled point in a plot (a peak).
#[derive(Debug, Clone)]
pub struct PlotMarker {
    /// Label.
    pub label: String,
    /// Position (plot units).
    pub at: [f64; 2],
    /// Colour.
    pub color: Color32,
}

pub use super::plot_draw::show_plot;
pub use super::plot_spec::PlotSpec;
