//! The exceptions: a scenario that cannot fly raises `ScenarioError` (a `ValueError`) with the
//! command line's one-line message, `.key` (the scenario key at fault) and `.id` (the message's
//! id in the string tables); a wrong argument raises `ValueError` with the message the command
//! line gives for its flag; a renderer that cannot start raises `RuntimeError`.

use edla::cli::CliError;
use edla::sim::scenario::ScenarioError as CoreScenarioError;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    edla,
    ScenarioError,
    PyValueError,
    "A scenario that cannot fly: the message is the command line's, `key` names the scenario key at fault and `id` the message (`out_of_range`, `unknown_key`, …)."
);

/// `e` as a `ScenarioError`, its message `prefix: message` (the file's path, as the command
/// line writes it) on one line.
pub fn scenario_error(py: Python<'_>, e: &CoreScenarioError, prefix: Option<&str>) -> PyErr {
    let text = match prefix {
        Some(p) => format!("{p}: {e}"),
        None => e.to_string(),
    };
    let err = ScenarioError::new_err(edla::words::one_line(&text));
    let value = err.value(py);
    // Setting two attributes on a fresh exception cannot fail but for memory.
    let _ = value.setattr("key", e.key.as_str());
    let _ = value.setattr("id", e.id);
    err
}

/// A command-line error (a flag out of range, a bracket without a limit) as a `ValueError`.
pub fn value_error(e: &CliError) -> PyErr {
    PyValueError::new_err(e.line())
}

/// The renderer's failure (no adapter, a failed readback) as a `RuntimeError`.
pub fn render_error(e: &CliError) -> PyErr {
    PyRuntimeError::new_err(e.line())
}

/// A `ScenarioError` from a message of the command line's (`message`), with its key and id.
pub fn keyed_error(py: Python<'_>, message: &str, key: &str, id: &str) -> PyErr {
    let err = ScenarioError::new_err(edla::words::one_line(message));
    let value = err.value(py);
    let _ = value.setattr("key", key);
    let _ = value.setattr("id", id);
    err
}
