//! `edla target`: shooting on scenario parameters. The inputs are keys of the parameter table
//! (in the file's units, bounded by their ranges), the outputs any number of the simulate JSON
//! (a dotted path: `peak_deceleration.value_g`, `orbit.perigee_alt_m`); Newton's method with a
//! finite-difference Jacobian (the core's `targeting`) finds the inputs that meet the targets,
//! each iteration reported; a target out of reach is stated with the closest run found.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;

use super::{CliError, ScenarioSource, write};
use crate::sim::params::{self, Param};
use crate::sim::scenario::edit;
use crate::sim::targeting::{self, Problem, Solution, Stop};

/// `edla target`.
#[derive(Debug, Args)]
pub struct TargetArgs {
    /// The scenario: its values of the varied keys are where the search starts.
    #[command(flatten)]
    pub source: ScenarioSource,
    /// A key of the parameter table to vary, in the file's units (`start.flight_path_deg`,
    /// `guidance.pitch_over_flight_path_deg`); its range bounds the search. Repeat for several.
    #[arg(long = "vary", value_name = "KEY", required = true)]
    pub vary: Vec<String>,
    /// An output of the simulate JSON (a dotted path) and its target:
    /// `peak_deceleration.value_g=8`, `orbit.perigee_alt_m=200000`. Repeat for several.
    #[arg(
        long = "to",
        value_name = "OUTPUT=VALUE",
        required = true,
        allow_hyphen_values = true
    )]
    pub to: Vec<String>,
    /// How close each output must come, relative to its target (absolute under a target of 1).
    #[arg(long, value_name = "REL", default_value_t = targeting::DEFAULT_TOLERANCE)]
    pub tolerance: f64,
    /// The most Newton iterations.
    #[arg(long, value_name = "N", default_value_t = targeting::DEFAULT_MAX_ITERATIONS)]
    pub max_iterations: usize,
    /// Write the search (every iteration, the solution and its summary) as JSON to this file.
    #[arg(long, value_name = "OUT")]
    pub json: Option<PathBuf>,
    /// Draw the solution's figure into this PNG (1600×900, plots only), every earlier iterate
    /// overlaid dashed: the search converging on the plots the targets are read from.
    #[cfg(feature = "render")]
    #[arg(long, value_name = "PNG")]
    pub png: Option<PathBuf>,
}

/// A parsed target: the output's path and its value.
struct Target {
    path: String,
    value: f64,
}

/// The number at the dotted `path` of a JSON document.
pub fn number_at_path(doc: &serde_json::Value, path: &str) -> Option<f64> {
    path.split('.')
        .try_fold(doc, |v, k| v.get(k))
        .and_then(serde_json::Value::as_f64)
}

/// The search's result: the JSON document (`--json`) and the report for stdout; `Err` names
/// the flag at fault, or the target out of reach (after the document was made).
pub struct TargetReport {
    /// The document `--json` writes.
    pub doc: serde_json::Value,
    /// The table for stdout.
    pub text: String,
    /// Whether every target was met.
    pub converged: bool,
}

/// Runs `edla target`.
pub fn run(a: &TargetArgs) -> Result<String, CliError> {
    let (text, dir) = a.source.text()?;
    let rep = target_of(&text, dir.as_deref(), a)?;
    if let Some(p) = &a.json {
        let t =
            serde_json::to_string_pretty(&rep.doc).map_err(|e| CliError(format!("--json: {e}")))?;
        write(p, "--json", &t)?;
    }
    #[allow(unused_mut)]
    let mut out = rep.text.clone();
    #[cfg(feature = "render")]
    if let Some(p) = &a.png {
        iterations_png(&text, dir.as_deref(), &a.vary, &rep.doc, p)?;
        let _ = writeln!(out, "wrote {}", p.display());
    }
    if rep.converged {
        Ok(out)
    } else {
        // Out of reach: the iterations on stdout, the closest run in the error (and in the
        // JSON, written above when asked).
        print!("{out}");
        Err(CliError(
            rep.doc["message"].as_str().unwrap_or("").to_string(),
        ))
    }
}

/// The search of `a` over the scenario `text` (its files read from `dir`).
pub fn target_of(text: &str, dir: Option<&Path>, a: &TargetArgs) -> Result<TargetReport, CliError> {
    target_until(text, dir, a, &mut || false)
}

/// [`target_of`], asking `stop` before every flight whether to give up (the Python package
/// hears Ctrl-C there): the search then fails with `stopped`.
pub fn target_until(
    text: &str,
    dir: Option<&Path>,
    a: &TargetArgs,
    stop: &mut dyn FnMut() -> bool,
) -> Result<TargetReport, CliError> {
    if !(a.tolerance.is_finite() && a.tolerance > 0.0 && a.tolerance < 1.0) {
        return Err(CliError(format!(
            "--tolerance: {} is out of range: allowed (0, 1)",
            a.tolerance
        )));
    }
    if !(1..=100).contains(&a.max_iterations) {
        return Err(CliError(format!(
            "--max-iterations: {} is out of range: allowed [1, 100]",
            a.max_iterations
        )));
    }
    let fly_text = |t: &str| -> Result<(crate::sim::Scenario, serde_json::Value), String> {
        let sc = super::scenario_in_folder(t, dir).map_err(|e| e.to_string())?;
        let traj = sc.run();
        Ok((sc, crate::words::summary_json(&traj)))
    };
    let (base_sc, base_doc) = fly_text(text).map_err(CliError)?;
    // The inputs: table keys the scenario gives a number.
    let mut rows: Vec<&'static Param> = Vec::new();
    let mut x0 = Vec::new();
    for key in &a.vary {
        let row = params::param(key).ok_or_else(|| {
            CliError(format!(
                "--vary {key}: not a key of the parameter table (e.g. start.flight_path_deg, vehicle.mass_kg, guidance.pitch_over_flight_path_deg)"
            ))
        })?;
        let v = edit::number_at(text, key).ok_or_else(|| {
            CliError(format!(
                "--vary {key}: the scenario gives no number there (write the key into the file to start the search from it)"
            ))
        })?;
        if a.vary.iter().filter(|k| *k == key).count() > 1 {
            return Err(CliError(format!("--vary {key}: given twice")));
        }
        rows.push(row);
        x0.push(v);
    }
    let mut targets = Vec::new();
    for t in &a.to {
        let (path, value) = t.split_once('=').ok_or_else(|| {
            CliError(format!(
                "--to {t}: expected OUTPUT=VALUE (e.g. peak_deceleration.value_g=8)"
            ))
        })?;
        let value: f64 = value
            .trim()
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| CliError(format!("--to {t}: {value:?} is not a finite number")))?;
        let path = path.trim().to_string();
        if number_at_path(&base_doc, &path).is_none() {
            return Err(CliError(format!(
                "--to {t}: the run's summary has no number at {path} (a dotted path of the simulate JSON, e.g. peak_deceleration.value_g, final.speed_m_s, orbit.perigee_alt_m)"
            )));
        }
        targets.push(Target { path, value });
    }
    let problem = Problem::new(
        rows.iter().map(|r| lower_bound(r)).collect(),
        rows.iter().map(|r| r.range.hi).collect(),
        targets.iter().map(|t| t.value).collect(),
        a.tolerance,
        a.max_iterations,
    );
    let keys = a.vary.clone();
    // Every flight's summary, by its inputs: the solution's is one of them (not flown again).
    let mut flown: Vec<(Vec<f64>, serde_json::Value)> = Vec::new();
    let mut eval = |x: &[f64]| -> Result<Vec<f64>, String> {
        if stop() {
            return Err("stopped".into());
        }
        let edited = with_inputs(text, &keys, x).map_err(|e| e.to_string())?;
        let (_, doc) = fly_text(&edited)?;
        let y = targets
            .iter()
            .map(|t| {
                number_at_path(&doc, &t.path).ok_or_else(|| {
                    format!(
                        "{} is not in the run's summary at {} (the run: {})",
                        t.path,
                        describe(&keys, x),
                        doc["stop_reason"].as_str().unwrap_or("?")
                    )
                })
            })
            .collect();
        flown.push((x.to_vec(), doc));
        y
    };
    let t0 = std::time::Instant::now();
    let sol =
        targeting::solve(&x0, &problem, &mut eval).map_err(|e| CliError(format!("target: {e}")))?;
    let solve_s = t0.elapsed().as_secs_f64();
    let best = sol.best();
    let summary = flown
        .into_iter()
        .find(|(x, _)| *x == best.x)
        .map(|(_, doc)| doc)
        .ok_or_else(|| CliError("target: the solution was never flown".into()))?;
    let converged = sol.stop == Stop::Converged;
    let message = if converged {
        String::new()
    } else {
        let closest: Vec<String> = targets
            .iter()
            .zip(&best.y)
            .map(|(t, y)| format!("{} = {y} (target {})", t.path, t.value))
            .collect();
        format!(
            "target out of reach ({}): the closest run found has {} at {}",
            stop_words(sol.stop, &rows, &best.x),
            closest.join(", "),
            describe(&keys, &best.x)
        )
    };
    let doc = document(
        &keys,
        &targets,
        a.tolerance,
        &sol,
        solve_s,
        summary,
        &message,
    );
    let text_out = report_text(&base_sc.name, &keys, &targets, &sol);
    Ok(TargetReport {
        doc,
        text: text_out,
        converged,
    })
}

/// The lowest value a row allows (an open bound moved in by a hair).
fn lower_bound(r: &Param) -> f64 {
    if r.range.lo_open {
        let lo = r.range.lo;
        lo + 1e-9 * lo.abs().max(1e-3)
    } else {
        r.range.lo
    }
}

fn describe(keys: &[String], x: &[f64]) -> String {
    keys.iter()
        .zip(x)
        .map(|(k, v)| format!("{k} = {v}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn stop_words(stop: Stop, rows: &[&Param], x: &[f64]) -> String {
    match stop {
        Stop::Stalled => {
            let at: Vec<String> = rows
                .iter()
                .zip(x)
                .filter(|(r, v)| **v <= lower_bound(r) || **v >= r.range.hi)
                .map(|(r, v)| format!("{} at its bound {v} {}", r.key, r.unit))
                .collect();
            if at.is_empty() {
                "no step brings the outputs closer".into()
            } else {
                at.join(", ")
            }
        }
        Stop::IterationLimit => "the iteration limit (--max-iterations)".into(),
        Stop::Converged => String::new(),
    }
}

fn document(
    keys: &[String],
    targets: &[Target],
    tolerance: f64,
    sol: &Solution,
    solve_s: f64,
    summary: serde_json::Value,
    message: &str,
) -> serde_json::Value {
    let point = |x: &[f64], y: &[f64]| {
        let inputs: serde_json::Map<String, serde_json::Value> = keys
            .iter()
            .zip(x)
            .map(|(k, v)| (k.clone(), (*v).into()))
            .collect();
        let outputs: serde_json::Map<String, serde_json::Value> = targets
            .iter()
            .zip(y)
            .map(|(t, v)| (t.path.clone(), (*v).into()))
            .collect();
        (inputs, outputs)
    };
    let iterations: Vec<serde_json::Value> = sol
        .iterations
        .iter()
        .enumerate()
        .map(|(i, it)| {
            let (inputs, outputs) = point(&it.x, &it.y);
            serde_json::json!({"iteration": i, "inputs": inputs, "outputs": outputs, "residual": it.residual})
        })
        .collect();
    let best = sol.best();
    let (inputs, outputs) = point(&best.x, &best.y);
    let goal: serde_json::Map<String, serde_json::Value> = targets
        .iter()
        .map(|t| (t.path.clone(), t.value.into()))
        .collect();
    serde_json::json!({
        "converged": sol.stop == Stop::Converged,
        "stop": sol.stop.id(),
        "message": message,
        "targets": goal,
        "tolerance": tolerance,
        "iterations": iterations,
        "flights": sol.flights,
        "solve_time_s": solve_s,
        "solution": {"inputs": inputs, "outputs": outputs, "residual": best.residual},
        "summary": summary,
    })
}

fn report_text(name: &str, keys: &[String], targets: &[Target], sol: &Solution) -> String {
    let mut o = String::new();
    let goals: Vec<String> = targets
        .iter()
        .map(|t| format!("{} = {}", t.path, t.value))
        .collect();
    let _ = writeln!(
        o,
        "{name}: vary {} so that {}",
        keys.join(", "),
        goals.join(", ")
    );
    let _ = write!(o, "\n{:>4}", "iter");
    for k in keys {
        let _ = write!(o, " {k:>28}");
    }
    for t in targets {
        let _ = write!(o, " {:>28}", t.path);
    }
    let _ = writeln!(o, " {:>12}", "|r|/tol");
    for (i, it) in sol.iterations.iter().enumerate() {
        let _ = write!(o, "{i:>4}");
        for v in &it.x {
            let _ = write!(o, " {v:>28.9}");
        }
        for v in &it.y {
            let _ = write!(o, " {v:>28.9}");
        }
        let _ = writeln!(o, " {:>12.3e}", it.residual);
    }
    let best = sol.best();
    let _ = writeln!(
        o,
        "\n{} after {} iterations, {} flights: {}",
        match sol.stop {
            Stop::Converged => "converged",
            Stop::Stalled => "stalled",
            Stop::IterationLimit => "stopped at the iteration limit",
        },
        sol.iterations.len() - 1,
        sol.flights,
        describe(keys, &best.x)
    );
    o
}

/// `text` with each key of `keys` set to its value in `x` (file units).
fn with_inputs(text: &str, keys: &[String], x: &[f64]) -> Result<String, edit::EditError> {
    let values: Vec<(String, toml::Value)> = keys
        .iter()
        .zip(x)
        .map(|(k, v)| (k.clone(), toml::Value::Float(*v)))
        .collect();
    edit::with_values(text, &values)
}

/// The figure of `--png`: the solution's plots with each earlier iterate of `doc` overlaid,
/// labelled by its inputs (the trajectories flown again: the search keeps only summaries).
#[cfg(feature = "render")]
fn iterations_png(
    text: &str,
    dir: Option<&Path>,
    keys: &[String],
    doc: &serde_json::Value,
    path: &Path,
) -> Result<(), CliError> {
    use crate::render::{Figure, FigureOptions, Theme, ThemeKind, View};
    let inputs_of = |point: &serde_json::Value| -> Vec<f64> {
        keys.iter()
            .map(|k| point["inputs"][k].as_f64().unwrap_or(f64::NAN))
            .collect()
    };
    let fly = |x: &[f64]| -> Result<crate::sim::Trajectory, CliError> {
        let edited = with_inputs(text, keys, x).map_err(|e| CliError(e.to_string()))?;
        let sc =
            super::scenario_in_folder(&edited, dir).map_err(|e| CliError(format!("--png: {e}")))?;
        Ok(sc.run())
    };
    let iterations = doc["iterations"].as_array().cloned().unwrap_or_default();
    let solution = fly(&inputs_of(&doc["solution"]))?;
    let mut earlier = Vec::new();
    for it in iterations.iter().take(iterations.len().saturating_sub(1)) {
        let x = inputs_of(it);
        let label = format!(
            "iteration {}: {}",
            it["iteration"],
            keys.iter()
                .zip(&x)
                .map(|(k, v)| format!("{} {v:.4}", k.rsplit('.').next().unwrap_or(k)))
                .collect::<Vec<_>>()
                .join(", ")
        );
        earlier.push((label, fly(&x)?));
    }
    let refs: Vec<(String, &crate::sim::Trajectory)> =
        earlier.iter().map(|(l, t)| (l.clone(), t)).collect();
    let fig = Figure::with_options(
        &solution,
        &refs,
        None,
        View::Plots,
        Theme::new(ThemeKind::Light),
        &FigureOptions::default(),
    );
    super::render::write_figure_png(&fig, (1600, 900), path, "--png")
}
