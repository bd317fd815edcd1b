//! The `edla` command line: `simulate` and `presets` (the render and app subcommands join as
//! those layers land). Errors are one line on stderr and a non-zero exit; nothing panics on
//! bad input.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::{Args, Parser, Subcommand};

use crate::sim::scenario::{DEFAULT_PRESET, PRESETS, Scenario, preset};
use crate::sim::trajectory::Trajectory;
use crate::sim::units::{j_m2_to_j_cm2, m_to_km, rad_to_deg, w_m2_to_w_cm2};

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
}

/// Where the scenario comes from.
#[derive(Debug, Args)]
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
}

/// A one-line error for the user.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct CliError(pub String);

impl ScenarioSource {
    /// Loads and validates the scenario.
    pub fn load(&self) -> Result<Scenario, CliError> {
        match (&self.file, &self.preset) {
            (Some(path), _) => load_file(path),
            (None, id) => {
                let id = id.as_deref().unwrap_or(DEFAULT_PRESET);
                let p = preset(id).ok_or_else(|| {
                    CliError(format!(
                        "--preset: unknown preset {id:?} (allowed: {})",
                        PRESETS.map(|p| p.id).join(", ")
                    ))
                })?;
                Ok(p.scenario())
            }
        }
    }
}

/// Reads a scenario file; `atmosphere.file` is resolved relative to its folder.
pub fn load_file(path: &Path) -> Result<Scenario, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError(format!("{}: cannot read: {e}", path.display())))?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let reader = move |rel: &str| -> Result<String, String> {
        std::fs::read_to_string(dir.join(rel)).map_err(|e| e.to_string())
    };
    Scenario::from_toml(&text, Some(&reader))
        .map_err(|e| CliError(format!("{}: {e}", path.display())))
}

/// Runs the command line; returns the text for stdout.
pub fn run(cli: Cli) -> Result<String, CliError> {
    match cli.command {
        Command::Presets => Ok(presets_text()),
        Command::Simulate(a) => {
            let sc = a.source.load()?;
            let traj = sc.run();
            if let Some(p) = &a.json {
                let text = serde_json::to_string_pretty(&traj.summary_json())
                    .map_err(|e| CliError(format!("--json: {e}")))?;
                write(p, "--json", &text)?;
            }
            if let Some(p) = &a.csv {
                write(p, "--csv", &traj.to_csv())?;
            }
            Ok(summary_text(&sc, &traj))
        }
    }
}

fn write(path: &Path, flag: &str, text: &str) -> Result<(), CliError> {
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

/// The readable summary table of a run (units in the headers).
pub fn summary_text(sc: &Scenario, t: &Trajectory) -> String {
    let w = &sc.world;
    let s = &t.summary;
    let f = &s.final_sample;
    let mut o = String::new();
    let _ = writeln!(o, "{} — {}", sc.name, sc.description);
    let _ = writeln!(
        o,
        "planet {}, model {}, gravity {}, atmosphere {}",
        w.planet.id,
        w.model.id(),
        w.gravity.id(),
        w.atmosphere.kind_id()
    );
    let _ = writeln!(
        o,
        "stop: {} ({}), {} steps, {} evaluations\n",
        t.stop_reason.describe(),
        t.stop_reason.id(),
        t.segments.len(),
        t.evaluations
    );
    let _ = writeln!(
        o,
        "{:<28} {:>12} {:>10} {:>14} {:>13}",
        "peak", "value", "time (s)", "altitude (km)", "speed (km/s)"
    );
    let rows = [
        ("deceleration (g)", &s.peak_deceleration, 1.0),
        ("heat flux (W/cm²)", &s.peak_heat_flux, w_m2_to_w_cm2(1.0)),
        (
            "dynamic pressure (kPa)",
            &s.peak_dynamic_pressure,
            m_to_km(1.0),
        ),
    ];
    for (name, p, k) in rows {
        let _ = writeln!(
            o,
            "{:<28} {:>12.4} {:>10.3} {:>14.3} {:>13.4}",
            name,
            p.value * k,
            p.t_s,
            m_to_km(p.alt_m),
            m_to_km(p.speed_m_s)
        );
    }
    let _ = writeln!(
        o,
        "{:<28} {:>12.1}\n",
        "heat load (J/cm²)",
        j_m2_to_j_cm2(s.heat_load_j_m2)
    );
    let _ = writeln!(
        o,
        "{:<10} {:>14} {:>13} {:>15} {:>13} {:>14} {:>15}",
        "final",
        "altitude (km)",
        "speed (km/s)",
        "flight path (°)",
        "latitude (°)",
        "longitude (°)",
        "downrange (km)"
    );
    let _ = writeln!(
        o,
        "t={:<8.2} {:>14.3} {:>13.4} {:>15.3} {:>13.4} {:>14.4} {:>15.2}",
        f.t_s,
        m_to_km(f.alt_m),
        m_to_km(f.speed_m_s),
        rad_to_deg(f.flight_path_rad),
        rad_to_deg(f.lat_rad),
        rad_to_deg(f.lon_rad),
        m_to_km(f.downrange_m)
    );
    if !t.events.is_empty() {
        let _ = writeln!(
            o,
            "\n{:<24} {:>10} {:>14} {:>13}",
            "event", "time (s)", "altitude (km)", "speed (km/s)"
        );
        for e in &t.events {
            let kind = serde_json::to_value(e.kind)
                .ok()
                .and_then(|v| v.as_str().map(String::from))
                .unwrap_or_default();
            let _ = writeln!(
                o,
                "{:<24} {:>10.3} {:>14.3} {:>13.4}",
                kind,
                e.t_s,
                m_to_km(e.alt_m),
                m_to_km(e.speed_m_s)
            );
        }
    }
    o
}
