//! The analyses beside a run, each the document the command line's `--json` writes: the closed
//! form (`edla theory`), the comparisons (`edla compare`), optimal staging (`edla staging`) and
//! the aerocapture corridor (`edla corridor`).

use edla::cli::corridor::{CorridorArgs, corridor_until};
use edla::cli::staging::{StagingArgs, solve};
use edla::cli::target::{TargetArgs, target_until};
use edla::cli::{CliError, ScenarioSource};
use edla::sim::compare;
use edla::sim::targeting::{DEFAULT_MAX_ITERATIONS, DEFAULT_TOLERANCE};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::errors::value_error;
use crate::scenario::Scenario;

/// Runs `f` with the interpreter free, handing it `stop`: whether Ctrl-C was pressed (the
/// interpreter taken back for a moment to ask). A pressed Ctrl-C is raised after `f` returns.
fn interruptible<T: Send>(
    py: Python<'_>,
    f: impl FnOnce(&mut dyn FnMut() -> bool) -> T + Send,
) -> PyResult<T> {
    let mut interrupted: Option<PyErr> = None;
    let out = py.detach(|| {
        f(&mut || {
            Python::attach(|py| py.check_signals())
                .map_err(|e| interrupted = Some(e))
                .is_err()
        })
    });
    match interrupted {
        Some(e) => Err(e),
        None => Ok(out),
    }
}

fn to_text(v: &serde_json::Value) -> PyResult<String> {
    serde_json::to_string(v).map_err(|e| PyValueError::new_err(e.to_string()))
}

/// The closed-form theory of `scenario` flown: the JSON text of `edla theory --json`.
#[pyfunction]
pub fn theory_json(py: Python<'_>, scenario: &Scenario) -> PyResult<String> {
    let sc = scenario.inner.clone();
    let traj = py.detach(|| sc.run());
    let rep = edla::sim::theory::report::TheoryReport::of(&traj);
    serde_json::to_string(&edla::words::TheoryJson::of(&rep))
        .map_err(|e| PyValueError::new_err(e.to_string()))
}

/// `scenario` compared with the lecture notes' particular cases (`kind = "models"`), or with
/// its gliding / ballistic counterpart (`"glide-vs-ballistic"`, the glide's L/D
/// `lift_to_drag`): the JSON text of `edla compare --json`.
#[pyfunction]
#[pyo3(signature = (scenario, kind = "models", lift_to_drag = None))]
pub fn compare_json(
    py: Python<'_>,
    scenario: &Scenario,
    kind: &str,
    lift_to_drag: Option<f64>,
) -> PyResult<String> {
    let sc = scenario.inner.clone();
    let cmp = match (kind, lift_to_drag) {
        ("models", None) => py.detach(|| compare::models(&sc)),
        ("models", Some(_)) => {
            return Err(PyValueError::new_err(
                "lift_to_drag: applies to kind=\"glide-vs-ballistic\"",
            ));
        }
        ("glide-vs-ballistic", ld) => py
            .detach(|| compare::glide_vs_ballistic(&sc, ld))
            .map_err(|e| PyValueError::new_err(format!("lift_to_drag: {e}")))?,
        (k, _) => {
            return Err(PyValueError::new_err(format!(
                "kind = {k:?}: allowed \"models\" or \"glide-vs-ballistic\""
            )));
        }
    };
    to_text(&edla::words::comparison_json(&cmp))
}

/// Optimal staging for the ideal Δv `dv_km_s` (km/s) with one specific impulse (s) and
/// structural ratio per stage, bottom first, and the payload (kg): the JSON text of
/// `edla staging --json`.
#[pyfunction]
pub fn staging_json(
    dv_km_s: f64,
    isp_s: Vec<f64>,
    structural: Vec<f64>,
    payload_kg: f64,
) -> PyResult<String> {
    let a = StagingArgs {
        dv_km_s,
        isp_s,
        structural,
        payload_kg,
        json: None,
    };
    let (doc, _) = solve(&a).map_err(|e| value_error(&e))?;
    to_text(&doc)
}

/// The aerocapture corridor of `scenario` to the target apoapsis `apoapsis_km` (km), searched in
/// `bracket_deg` (steep, shallow; deg), by lift or (with `beta_ratio`) drag modulation: the
/// JSON text of `edla corridor --json`. Ctrl-C stops it between two passes.
#[pyfunction]
#[pyo3(signature = (scenario, apoapsis_km, bracket_deg = (-30.0, -2.0), beta_ratio = None))]
pub fn corridor_json(
    py: Python<'_>,
    scenario: &Scenario,
    apoapsis_km: f64,
    bracket_deg: (f64, f64),
    beta_ratio: Option<f64>,
) -> PyResult<String> {
    let a = CorridorArgs {
        source: ScenarioSource::default(),
        apoapsis_km,
        bracket_deg: vec![bracket_deg.0, bracket_deg.1],
        drag_modulation: beta_ratio.is_some(),
        beta_ratio,
        json: None,
        png: None,
    };
    let sc = scenario.inner.clone();
    // Ctrl-C is heard between the bisection's passes (each one flight).
    let found = interruptible(py, |stop| corridor_until(&sc, &a, stop))?;
    match found.map_err(|e: CliError| value_error(&e))? {
        Some((_, _, doc)) => to_text(&doc),
        None => Err(PyValueError::new_err("corridor: stopped")),
    }
}

/// Shooting on `scenario`: the keys of `vary` (the parameter table's, in the file's units,
/// bounded by their ranges) moved until each output of `to` (a dotted path of the simulate JSON
/// and its target) is met within `tolerance` (relative): the JSON text of `edla target --json`
/// (`converged`, `iterations`, `solution`, `summary`, and `message` for a target out of reach).
/// Ctrl-C stops it before its next flight.
#[pyfunction]
#[pyo3(signature = (scenario, vary, to, tolerance = DEFAULT_TOLERANCE, max_iterations = DEFAULT_MAX_ITERATIONS))]
pub fn target_json(
    py: Python<'_>,
    scenario: &Scenario,
    vary: Vec<String>,
    to: Vec<(String, f64)>,
    tolerance: f64,
    max_iterations: usize,
) -> PyResult<String> {
    let a = TargetArgs {
        source: ScenarioSource::default(),
        vary,
        to: to.iter().map(|(k, v)| format!("{k}={v:?}")).collect(),
        tolerance,
        max_iterations,
        json: None,
        png: None,
    };
    let (text, dir) = (scenario.text.clone(), scenario.dir.clone());
    let found = interruptible(py, |stop| target_until(&text, dir.as_deref(), &a, stop))?;
    to_text(&found.map_err(|e: CliError| value_error(&e))?.doc)
}
