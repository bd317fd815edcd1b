//! A flown run for Python: its summary (the simulate JSON), its samples as NumPy arrays (the
//! CSV's columns, the arrays handed over without a copy), the CSV itself, and its figure drawn
//! by the offscreen renderer as PNG bytes.

use std::sync::{Arc, OnceLock};

use clap::Parser;
use edla::cli::render::{RenderArgs, render_image};
use edla::render::Gpu;
use edla::sim::Trajectory;
use numpy::PyArray1;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

use crate::errors::render_error;
use crate::scenario::Scenario;

/// A run: the scenario as it was flown and its trajectory.
#[pyclass(module = "edla._edla", frozen)]
pub struct Run {
    /// The scenario flown.
    pub scenario: Arc<edla::sim::Scenario>,
    /// What it flew.
    pub trajectory: Arc<Trajectory>,
}

/// Flies `scenario` (the interpreter is free meanwhile: other Python threads run).
#[pyfunction]
pub fn simulate(py: Python<'_>, scenario: &Scenario) -> Run {
    let sc = scenario.inner.clone();
    let trajectory = py.detach(|| sc.run());
    Run {
        scenario: sc,
        trajectory: Arc::new(trajectory),
    }
}

/// The run the app flies for the address query `query` (`preset=fire-ii&flight_path_deg=-12&…`,
/// the URL state of the browser and the notebook widget): its scenario as the app validated it
/// from the preset and the inputs, its trajectory, and a message for every parameter of the
/// query the app ignored (an unknown key, a value out of its range), in the query's language.
#[pyfunction]
pub fn app_run(py: Python<'_>, query: String) -> (Run, Vec<String>) {
    py.detach(move || {
        let st = edla::app::url::state_from_query(&query);
        let run = Run {
            scenario: Arc::new(st.scenario.clone()),
            trajectory: Arc::new(st.current.clone()),
        };
        (run, st.notices.clone())
    })
}

/// The figure's command line: `edla render`'s flags, parsed by the same parser, so that a
/// figure asked from Python takes the same values and gives the same errors.
#[derive(Parser)]
#[command(name = "figure", no_binary_name = true)]
struct FigureCommand {
    #[command(flatten)]
    args: RenderArgs,
}

/// The headless GPU, set up once for the process (the first figure pays for it).
pub fn gpu() -> PyResult<&'static Gpu> {
    static GPU: OnceLock<Result<Gpu, String>> = OnceLock::new();
    GPU.get_or_init(|| Gpu::headless().map_err(|e| e.to_string()))
        .as_ref()
        .map_err(|e| PyRuntimeError::new_err(format!("the offscreen renderer: {e}")))
}

#[pymethods]
impl Run {
    /// The summary as the JSON text of `edla simulate --json`.
    fn summary_json(&self) -> PyResult<String> {
        serde_json::to_string(&edla::words::summary_json(&self.trajectory))
            .map_err(|e| PyRuntimeError::new_err(format!("summary: {e}")))
    }

    /// The samples as `{column: numpy.ndarray}`, the columns of the CSV (units in the names).
    fn samples<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for c in self.trajectory.sample_columns() {
            // The vector becomes the array's buffer: no copy.
            d.set_item(c.name, PyArray1::from_vec(py, c.values))?;
        }
        Ok(d)
    }

    /// The samples as the CSV text of `edla simulate --csv`.
    fn csv(&self) -> String {
        self.trajectory.to_csv()
    }

    /// The number of samples.
    fn __len__(&self) -> usize {
        self.trajectory.samples.len()
    }

    /// The sample digest (FNV-1a over every sample's bits, hex-count): equal digests, equal
    /// trajectories.
    #[getter]
    fn digest(&self) -> String {
        self.trajectory.digest()
    }

    /// The closed-form theory beside the numbers: the JSON text of `edla theory --json`.
    fn theory_json(&self) -> PyResult<String> {
        let rep = edla::sim::theory::report::TheoryReport::of(&self.trajectory);
        serde_json::to_string(&edla::words::TheoryJson::of(&rep))
            .map_err(|e| PyRuntimeError::new_err(format!("theory: {e}")))
    }

    /// The figure as PNG bytes, drawn offscreen: `args` are `edla render`'s flags (`--view`,
    /// `--plots`, `--size`, `--theme`, `--theory`, `--time`, `--overlays`, `--camera`,
    /// `--colour-by`, `--exaggeration`, `--time-axis`, `--msaa`), with their ranges and errors.
    fn figure_png<'py>(&self, py: Python<'py>, args: Vec<String>) -> PyResult<Bound<'py, PyBytes>> {
        let mut argv = vec!["--out".to_string(), "figure.png".to_string()];
        argv.extend(args);
        let cmd = FigureCommand::try_parse_from(&argv).map_err(|e| {
            let text = e.to_string();
            let first: Vec<&str> = text
                .lines()
                .map(str::trim)
                .filter(|l| {
                    !l.is_empty()
                        && !l.starts_with("For more information")
                        && !l.starts_with("Usage:")
                })
                .collect();
            PyValueError::new_err(first.join(" ").trim_start_matches("error: ").to_string())
        })?;
        edla::cli::render::check_time(&self.trajectory, cmd.args.time)
            .map_err(|e| crate::errors::value_error(&e))?;
        let gpu = gpu()?;
        let (sc, traj) = (self.scenario.clone(), self.trajectory.clone());
        let png = py.detach(move || {
            render_image(gpu, &sc, &traj, &cmd.args).and_then(|img| {
                img.to_png()
                    .map_err(|e| edla::cli::CliError(format!("figure: {e}")))
            })
        });
        let png = png.map_err(|e| render_error(&e))?;
        Ok(PyBytes::new(py, &png))
    }

    fn __repr__(&self) -> String {
        format!(
            "<edla.Run {:?}: {} samples, {}>",
            self.scenario.name,
            self.trajectory.samples.len(),
            self.trajectory.stop_reason.id()
        )
    }
}
