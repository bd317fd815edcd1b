//! `edla render`: fly a scenario and draw its figure offscreen into a PNG.

use crate::words::StopReasonWords;
use std::path::PathBuf;
use std::time::Instant;

use clap::{Args, ValueEnum};

use super::{CliError, ScenarioSource};
use crate::render::camera_control::CameraPreset;
use crate::render::path_colour::PathQuantity;
use crate::render::plots::PlotKind;
use crate::render::{Figure, FigureOptions, Gpu, OffscreenRenderer, Theme, ThemeKind, View};
use crate::sim::Scenario;
use crate::sim::theory::report::TheoryReport;
use crate::sim::trajectory::Trajectory;

/// Largest image side accepted on the command line (px).
const MAX_SIDE_PX: u32 = 8192;

/// `edla render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The scenario.
    #[command(flatten)]
    pub source: ScenarioSource,
    /// The PNG to write.
    #[arg(long, value_name = "PNG")]
    pub out: PathBuf,
    /// Image size WIDTHxHEIGHT in pixels.
    #[arg(long, default_value = "1600x900", value_parser = parse_size)]
    pub size: (u32, u32),
    /// What to draw.
    #[arg(long, value_enum, default_value_t = ViewArg::All)]
    pub view: ViewArg,
    /// Mark this time (s since start) on the globe and the plots.
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub time: Option<f64>,
    /// Colour theme (light is the figure theme for lecture notes).
    #[arg(long, value_enum, default_value_t = ThemeArg::Light)]
    pub theme: ThemeArg,
    /// Curves overlaid on the plots: the same scenario flown with the lecture notes' other
    /// models (`models`), or none.
    #[arg(long, value_enum, default_value_t = OverlayArg::Models)]
    pub overlays: OverlayArg,
    /// The plots, comma-separated (1 to 6): altitude-speed, deceleration, heat-flux,
    /// radiative-heat-flux, total-heat-flux, heat-load, dynamic-pressure, mach, terms,
    /// nondimensional, altitude, descent-rate, throttle, propellant, descent-profile. Default:
    /// the entry's four (altitude-speed, deceleration, heat-flux, heat-load), or a descent's.
    #[arg(long, value_name = "LIST", value_parser = parse_plots)]
    pub plots: Option<PlotList>,
    /// The time axis of the time plots: linear or log (default: log when the canopy descent
    /// lasts more than twice the entry, whose minutes it would squash).
    #[arg(long, value_enum)]
    pub time_axis: Option<TimeAxisArg>,
    /// Overlay the closed form that applies (Allen–Eggers or the equilibrium glide), dotted, with
    /// its difference from the numbers written on the plot.
    #[arg(long)]
    pub theory: bool,
    /// Where the globe's camera looks from: the whole planet, the trajectory from the side, or
    /// following the vehicle at `--time` (the start without it).
    #[arg(long, value_enum, default_value_t = CameraArg::Side)]
    pub camera: CameraArg,
    /// What colours the trajectory on the globe (with a colour bar): none, speed,
    /// deceleration, heat-flux, altitude.
    #[arg(long, value_name = "QUANTITY", default_value = "none", value_parser = parse_colour_by)]
    pub colour_by: PathQuantity,
    /// How many times the globe's trajectory altitude is exaggerated (1 to 1000; default: a
    /// round factor that lifts the highest point to about an eighth of the radius).
    #[arg(long, value_name = "FACTOR", value_parser = parse_exaggeration)]
    pub exaggeration: Option<f32>,
    /// Multisample antialiasing samples (1 or 4).
    #[arg(long, default_value_t = 4, value_parser = parse_msaa)]
    pub msaa: u32,
    /// Print the graphics adapter in use.
    #[arg(long)]
    pub verbose: bool,
}

/// `--time-axis`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TimeAxisArg {
    /// Seconds.
    Linear,
    /// log₁₀ of the seconds.
    Log,
}

/// `--camera`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CameraArg {
    /// The whole planet, turned towards the trajectory.
    Planet,
    /// The trajectory from the side, so its altitude profile shows.
    Side,
    /// Behind and above the vehicle at `--time`.
    Follow,
}

/// `--view`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ViewArg {
    /// The globe alone.
    Globe,
    /// The plots alone.
    Plots,
    /// Globe and plots.
    All,
}

/// `--theme`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ThemeArg {
    /// White background.
    Light,
    /// Dark background.
    Dark,
}

/// `--overlays`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OverlayArg {
    /// The other models of the lecture notes (rotating / non-rotating / flat).
    Models,
    /// The other side of gliding against ballistic: the ballistic version of a lifting vehicle,
    /// or a gliding one (L/D 0.3, lift up) of a ballistic vehicle.
    GlideVsBallistic,
    /// Only the scenario itself.
    None,
}

fn parse_colour_by(s: &str) -> Result<PathQuantity, String> {
    PathQuantity::parse(s).map_err(|e| e.replace("colour must", "--colour-by must"))
}

/// Altitude exaggeration: 1 (true scale) to 1000.
pub const EXAGGERATION_RANGE: std::ops::RangeInclusive<f32> = 1.0..=1000.0;

fn parse_exaggeration(s: &str) -> Result<f32, String> {
    match s.parse::<f32>() {
        Ok(k) if EXAGGERATION_RANGE.contains(&k) => Ok(k),
        _ => Err(format!(
            "--exaggeration must be a number from 1 to 1000 (got '{s}')"
        )),
    }
}

/// `--plots`: the parsed list.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlotList(pub Vec<PlotKind>);

fn parse_plots(s: &str) -> Result<PlotList, String> {
    PlotKind::parse_list(s).map(PlotList)
}

fn parse_msaa(s: &str) -> Result<u32, String> {
    match s {
        "1" => Ok(1),
        "4" => Ok(4),
        _ => Err(format!("{s:?}: allowed 1 or 4")),
    }
}

pub(crate) fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let err = || {
        format!(
            "{s:?}: expected WIDTHxHEIGHT in pixels, each side in [64, {MAX_SIDE_PX}] (e.g. 1600x900)"
        )
    };
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(err)?;
    let (w, h): (u32, u32) = (
        w.trim().parse().map_err(|_| err())?,
        h.trim().parse().map_err(|_| err())?,
    );
    if !(64..=MAX_SIDE_PX).contains(&w) || !(64..=MAX_SIDE_PX).contains(&h) {
        return Err(err());
    }
    Ok((w, h))
}

impl RenderArgs {
    /// The default figure's options, writing to `out` (used by `simulate --png`).
    pub fn defaults_for(out: PathBuf) -> Self {
        Self {
            source: ScenarioSource::default(),
            out,
            size: (1600, 900),
            view: ViewArg::All,
            time: None,
            theme: ThemeArg::Light,
            overlays: OverlayArg::Models,
            plots: None,
            time_axis: None,
            theory: false,
            camera: CameraArg::Side,
            colour_by: PathQuantity::Plain,
            exaggeration: None,
            msaa: 4,
            verbose: false,
        }
    }
}

/// Runs `edla render`.
pub fn run(a: &RenderArgs) -> Result<String, CliError> {
    let sc = a.source.load()?;
    let traj = sc.run();
    let mut text = format!("{}: {}\n", sc.name, traj.stop_reason.describe());
    text.push_str(&render_to_file(&sc, &traj, a)?);
    Ok(text)
}

/// The model variants to overlay.
fn overlays(sc: &Scenario, which: OverlayArg) -> Vec<(String, Trajectory)> {
    match which {
        OverlayArg::None => Vec::new(),
        OverlayArg::Models => sc.model_variants(),
        OverlayArg::GlideVsBallistic => {
            let (label, run) = crate::sim::compare::glide_counterpart(sc);
            vec![(
                crate::words::run_label_in(crate::i18n::Lang::En, &label),
                run,
            )]
        }
    }
}

/// Draws the figure of `traj` and writes it to `a.out`; returns a line for the user.
pub fn render_to_file(
    sc: &Scenario,
    traj: &Trajectory,
    a: &RenderArgs,
) -> Result<String, CliError> {
    // A wrong time is refused before the device is set up.
    check_time(traj, a.time)?;
    let gpu = Gpu::headless().map_err(|e| CliError(e.to_string()))?;
    let mut text = String::new();
    if a.verbose {
        text.push_str(&gpu.describe());
        text.push('\n');
    }
    let t0 = Instant::now();
    let img = render_image(&gpu, sc, traj, a)?;
    let ms = t0.elapsed().as_secs_f64() * 1e3;
    if let Some(dir) = a.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| {
            CliError(format!(
                "--out {}: cannot create folder: {e}",
                dir.display()
            ))
        })?;
    }
    img.save_png(&a.out)
        .map_err(|e| CliError(format!("--out: {e}")))?;
    text.push_str(&format!(
        "wrote {} ({}x{} px, rendered in {ms:.0} ms after device set-up)\n",
        a.out.display(),
        img.width,
        img.height
    ));
    Ok(text)
}

/// Draws the figure of `traj` as `a` asks (view, plots, size, theme, …; not `a.out`) on
/// `gpu`: what `edla render` writes and the Python package's `Run.figure` returns.
pub fn render_image(
    gpu: &Gpu,
    sc: &Scenario,
    traj: &Trajectory,
    a: &RenderArgs,
) -> Result<crate::render::Image, CliError> {
    check_time(traj, a.time)?;
    let extra = overlays(sc, a.overlays);
    let refs: Vec<(String, &Trajectory)> = extra.iter().map(|(l, t)| (l.clone(), t)).collect();
    let view = match a.view {
        ViewArg::Globe => View::Globe,
        ViewArg::Plots => View::Plots,
        ViewArg::All => View::All,
    };
    let theme = Theme::new(match a.theme {
        ThemeArg::Light => ThemeKind::Light,
        ThemeArg::Dark => ThemeKind::Dark,
    });
    let options = FigureOptions {
        plots: a.plots.as_ref().map(|p| p.0.clone()).unwrap_or_default(),
        theory: a.theory.then(|| TheoryReport::of(traj)),
        log_time: a.time_axis.map(|x| x == TimeAxisArg::Log),
        colour_by: a.colour_by,
        exaggeration: a.exaggeration,
        lang: crate::i18n::Lang::En,
        camera: match a.camera {
            CameraArg::Planet => CameraPreset::Planet,
            CameraArg::Side => CameraPreset::Side,
            CameraArg::Follow => CameraPreset::Follow,
        },
    };
    // The follow view needs a vehicle to follow: at `--time`, else at the start.
    let time = match (a.camera, a.time) {
        (CameraArg::Follow, None) => Some(0.0),
        (_, t) => t,
    };
    let figure = Figure::with_options(traj, &refs, time, view, theme, &options);
    let mut r = OffscreenRenderer::new(gpu, a.size.0, a.size.1, a.msaa)
        .map_err(|e| CliError(e.to_string()))?;
    r.render(gpu, &figure).map_err(|e| CliError(e.to_string()))
}

/// `--time` checked against the run: inside [0, its duration] s.
pub fn check_time(traj: &Trajectory, time: Option<f64>) -> Result<(), CliError> {
    let end = traj.summary.final_sample.t_s;
    match time {
        Some(t) if !(t.is_finite() && (0.0..=end).contains(&t)) => Err(CliError(format!(
            "--time {t}: out of range: allowed [0, {end:.3}] s (the run's duration)"
        ))),
        _ => Ok(()),
    }
}

/// `fig` drawn offscreen on `gpu` at `width`×`height` px with 4× multisampling (the figures
/// the command line writes besides `edla render`'s: corridor, Monte Carlo, targeting).
pub fn figure_image(
    gpu: &Gpu,
    fig: &Figure,
    (width, height): (u32, u32),
) -> Result<crate::render::Image, CliError> {
    let mut r =
        OffscreenRenderer::new(gpu, width, height, 4).map_err(|e| CliError(e.to_string()))?;
    r.render(gpu, fig).map_err(|e| CliError(e.to_string()))
}

/// [`figure_image`] on the headless device, written to `path` (its folder created); the errors
/// name `flag`.
pub fn write_figure_png(
    fig: &Figure,
    size: (u32, u32),
    path: &std::path::Path,
    flag: &str,
) -> Result<(), CliError> {
    let fail = |e: &dyn std::fmt::Display| CliError(format!("{flag}: {e}"));
    let gpu = Gpu::headless().map_err(|e| fail(&e))?;
    let img = figure_image(&gpu, fig, size).map_err(|e| fail(&e))?;
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d)
            .map_err(|e| CliError(format!("{flag} {}: cannot create folder: {e}", d.display())))?;
    }
    img.save_png(path).map_err(|e| fail(&e))
}
