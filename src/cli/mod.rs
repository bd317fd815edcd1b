//! The `edla` command line, ten subcommands: `simulate` (summary, JSON, CSV), `presets`,
//! `theory` (the closed form beside the numbers), `compare` (the particular cases, gliding
//! against ballistic), `staging` (optimal staging), `montecarlo` (dispersions, footprint),
//! `target` (shooting on scenario parameters),
//! `render` (the figure offscreen to PNG, feature `render`), `figures` (the lessons' and
//! presets' figure kit) and `app` (the window; both feature `app`). Words come from
//! [`crate::words`]; errors are one line on stderr and a non-zero exit; nothing panics on bad
//! input.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::{Args, Parser, Subcommand};

use crate::sim::scenario::{DEFAULT_PRESET, PRESETS, Scenario, preset};

mod ascent_summary;
#[cfg(not(target_arch = "wasm32"))]
pub mod corridor;
#[cfg(all(feature = "app", not(target_arch = "wasm32")))]
mod figures;
mod guidance_summary;
#[cfg(not(target_arch = "wasm32"))]
pub mod montecarlo;
#[cfg(feature = "render")]
pub mod render;
pub mod staging;
mod summary;
#[cfg(not(target_arch = "wasm32"))]
pub mod target;
mod theory;

pub use summary::summary_text;

/// EDLA: a teaching simulator of atmospheric entry, descent, landing and ascent.
#[derive(Debug, Parser)]
#[command(name = "edla", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Fly a scenario and print a summary (optionally write JSON and CSV).
    Simulate(SimulateArgs),
    /// List the built-in scenarios.
    Presets,
    /// Print the closed form that applies (Allen–Eggers, equilibrium glide) beside the
    /// numerical solution, with their differences.
    Theory(theory::TheoryArgs),
    /// Fly a scenario several ways and tabulate the differences: `--models` (rotating,
    /// non-rotating, flat) or `--glide-vs-ballistic`.
    Compare(theory::CompareArgs),
    /// Solve the optimal staging of a multistage rocket (Lagrange multiplier): per-stage mass
    /// ratios and masses for a Δv and a payload.
    Staging(staging::StagingArgs),
    /// The aerocapture corridor to a target apoapsis: the overshoot and undershoot limits of
    /// the entry flight-path angle, by bisection to 1e-6°.
    #[cfg(not(target_arch = "wasm32"))]
    Corridor(corridor::CorridorArgs),
    /// Shooting: vary keys of the parameter table (`--vary start.flight_path_deg`) until
    /// outputs of the summary meet their targets (`--to peak_deceleration.value_g=8`), by
    /// Newton's method within the keys' ranges; each iteration reported.
    #[cfg(not(target_arch = "wasm32"))]
    Target(target::TargetArgs),
    /// Fly a scenario many times with its inputs dispersed (`[dispersions]`, or a default
    /// spread): statistics of the outcomes, the landing footprint, the per-run table.
    #[cfg(not(target_arch = "wasm32"))]
    Montecarlo(montecarlo::MonteCarloArgs),
    /// Fly a scenario and draw the figure (globe, trajectory, plots) into a PNG, offscreen.
    #[cfg(feature = "render")]
    Render(render::RenderArgs),
    /// Render every figure the lessons use, and every preset's, into PNGs (the lecturer's
    /// figure kit: one command rebuilds a course's slides).
    #[cfg(all(feature = "app", not(target_arch = "wasm32")))]
    Figures(figures::FiguresArgs),
    /// Open the interactive simulator in a window.
    #[cfg(all(feature = "app", not(target_arch = "wasm32")))]
    App {
        /// Start with this preset, or with a query string like the web page's
        /// (`preset=apollo-skip&bank_deg=60`).
        #[arg(long, default_value = "")]
        query: String,
    },
}

/// Where the scenario comes from (`Default`: neither, the default preset; for the callers that
/// hand a command's arguments a scenario of their own, as the Python package does).
#[derive(Debug, Default, Args)]
pub struct ScenarioSource {
    /// Scenario file (TOML).
    #[arg(conflicts_with = "preset")]
    pub file: Option<PathBuf>,
    /// A built-in scenario (see `edla presets`); the default when no file is given.
    #[arg(long)]
    pub preset: Option<String>,
}

/// `edla simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// The scenario.
    #[command(flatten)]
    pub source: ScenarioSource,
    /// Write the summary as JSON to this file.
    #[arg(long, value_name = "OUT")]
    pub json: Option<PathBuf>,
    /// Write the samples as CSV to this file.
    #[arg(long, value_name = "OUT")]
    pub csv: Option<PathBuf>,
    /// Also draw the default figure (1600x900, globe and plots) into this PNG.
    #[cfg(feature = "render")]
    #[arg(long, value_name = "OUT")]
    pub png: Option<PathBuf>,
}

/// A one-line error for the user.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct CliError(pub String);

impl CliError {
    /// The error as printed: one line (see [`one_line`]).
    pub fn line(&self) -> String {
        one_line(&self.0)
    }
}

pub use crate::words::one_line;

impl ScenarioSource {
    /// The scenario's text and the folder its files are read from (a preset's: none); the
    /// errors are [`ScenarioSource::load`]'s.
    pub fn text(&self) -> Result<(String, Option<PathBuf>), CliError> {
        match (&self.file, &self.preset) {
            (Some(path), _) => Ok((
                read_scenario_file(path)?,
                Some(path.parent().map(Path::to_path_buf).unwrap_or_default()),
            )),
            (None, id) => Ok((preset_of(id.as_deref())?.toml.to_string(), None)),
        }
    }

    /// Loads and validates the scenario.
    pub fn load(&self) -> Result<Scenario, CliError> {
        match (&self.file, &self.preset) {
            (Some(path), _) => load_file(path),
            (None, id) => Ok(preset_of(id.as_deref())?.scenario()),
        }
    }
}

/// The preset `id` (the default one for `None`); an unknown id is `--preset`'s error, listing
/// the ids.
pub fn preset_of(id: Option<&str>) -> Result<&'static crate::sim::scenario::Preset, CliError> {
    let id = id.unwrap_or(DEFAULT_PRESET);
    preset(id).ok_or_else(|| {
        CliError(format!(
            "--preset: unknown preset {id:?} (allowed: {})",
            PRESETS.map(|p| p.id).join(", ")
        ))
    })
}

/// Reads a scenario file; `atmosphere.file` is resolved relative to its folder.
pub fn load_file(path: &Path) -> Result<Scenario, CliError> {
    let text = read_scenario_file(path)?;
    scenario_in_folder(&text, Some(path.parent().unwrap_or(Path::new(""))))
        .map_err(|e| CliError(format!("{}: {e}", path.display())))
}

/// The text of a scenario file, refused (the error naming the file) when it is over the size
/// limit or cannot be read.
pub fn read_scenario_file(path: &Path) -> Result<String, CliError> {
    // A file over the limit is refused before it is read (the parse refuses it too).
    if let Ok(meta) = std::fs::metadata(path) {
        crate::sim::scenario::check_scenario_size(meta.len())
            .map_err(|e| CliError(format!("{}: {e}", path.display())))?;
    }
    // Read through a limit: a device or a file that grows (/dev/zero) ends at the limit too.
    let mut text = String::new();
    std::fs::File::open(path)
        .and_then(|f| {
            use std::io::Read;
            f.take(crate::sim::scenario::MAX_SCENARIO_BYTES as u64 + 1)
                .read_to_string(&mut text)
        })
        .map_err(|e| CliError(format!("{}: cannot read: {e}", path.display())))?;
    Ok(text)
}

/// Scenario text validated with the files it names (`atmosphere.file`) read from `dir`; with
/// no folder (a preset's text, TOML from a program) such a file is an error naming it.
pub fn scenario_in_folder(
    text: &str,
    dir: Option<&Path>,
) -> Result<Scenario, crate::sim::scenario::ScenarioError> {
    let Some(dir) = dir else {
        return Scenario::from_toml(text, None);
    };
    let dir = dir.to_path_buf();
    let reader = move |rel: &str| -> Result<String, String> {
        std::fs::read_to_string(dir.join(rel)).map_err(|e| e.to_string())
    };
    Scenario::from_toml(text, Some(&reader))
}

/// Runs the command line; returns the text for stdout.
pub fn run(cli: Cli) -> Result<String, CliError> {
    match cli.command {
        Command::Presets => Ok(presets_text()),
        Command::Theory(a) => theory::run_theory(&a),
        Command::Compare(a) => theory::run_compare(&a),
        Command::Staging(a) => staging::run(&a),
        #[cfg(not(target_arch = "wasm32"))]
        Command::Corridor(a) => corridor::run(&a),
        #[cfg(not(target_arch = "wasm32"))]
        Command::Montecarlo(a) => montecarlo::run(&a),
        #[cfg(not(target_arch = "wasm32"))]
        Command::Target(a) => target::run(&a),
        Command::Simulate(a) => {
            let sc = a.source.load()?;
            let traj = sc.run();
            if let Some(p) = &a.json {
                let text = serde_json::to_string_pretty(&crate::words::summary_json(&traj))
                    .map_err(|e| CliError(format!("--json: {e}")))?;
                write(p, "--json", &text)?;
            }
            if let Some(p) = &a.csv {
                write(p, "--csv", &traj.to_csv())?;
            }
            #[allow(unused_mut)]
            let mut text = summary_text(&sc, &traj);
            #[cfg(feature = "render")]
            if let Some(p) = &a.png {
                let opts = render::RenderArgs::defaults_for(p.clone());
                text.push_str(&render::render_to_file(&sc, &traj, &opts)?);
            }
            Ok(text)
        }
        #[cfg(feature = "render")]
        Command::Render(a) => render::run(&a),
        #[cfg(all(feature = "app", not(target_arch = "wasm32")))]
        Command::Figures(a) => figures::run(&a),
        #[cfg(all(feature = "app", not(target_arch = "wasm32")))]
        Command::App { query } => {
            let st = crate::app::url::state_from_query(&query);
            crate::app::native::run(st).map_err(|e| CliError(format!("app: {e}")))?;
            Ok(String::new())
        }
    }
}

/// Writes `text` to `path`, creating its folder; errors name the flag.
pub(crate) fn write(path: &Path, flag: &str, text: &str) -> Result<(), CliError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| {
            CliError(format!(
                "{flag} {}: cannot create folder: {e}",
                dir.display()
            ))
        })?;
    }
    std::fs::write(path, text)
        .map_err(|e| CliError(format!("{flag} {}: cannot write: {e}", path.display())))
}

fn presets_text() -> String {
    let mut out = String::from("id               planet  model         description\n");
    for p in &PRESETS {
        let s = p.scenario();
        let _ = writeln!(
            out,
            "{:<16} {:<7} {:<13} {}{}",
            p.id,
            s.world.planet.id,
            s.world.model.id(),
            s.description,
            if p.id == DEFAULT_PRESET {
                " (default)"
            } else {
                ""
            }
        );
    }
    out
}
