//! `edla._edla`: the native module of the Python package `edla` (`python/edla/` is its Python
//! part). It holds no physics of its own: each call goes to the functions the command line
//! calls (`edla::cli`, `edla::words`, the core), so that a Python result is the command line's
//! document, number for number.
//!
//! - [`scenario`]: a scenario from a preset, a file or TOML text, and with values changed;
//! - [`run`]: a run flown (`simulate`), its summary, samples as NumPy arrays, its figure;
//! - [`analysis`]: the closed-form theory, the comparisons, staging and the aerocapture corridor;
//! - [`montecarlo`]: a Monte Carlo over a range of run indices, merged from chunks;
//! - [`chunk_state`]: a Monte Carlo chunk as text, exactly, for pickling to another process;
//! - [`errors`]: the exceptions, carrying the command line's one-line message and the key.

use pyo3::prelude::*;

pub mod analysis;
pub mod chunk_state;
pub mod errors;
pub mod montecarlo;
pub mod run;
pub mod scenario;

/// The native module: classes and functions the Python package wraps.
#[pymodule]
mod _edla {
    use pyo3::prelude::*;

    #[pymodule_export]
    use super::scenario::{Scenario, presets};

    #[pymodule_export]
    use super::run::{Run, app_run, simulate};

    #[pymodule_export]
    use super::analysis::{compare_json, corridor_json, staging_json, target_json, theory_json};

    #[pymodule_export]
    use super::montecarlo::{MonteCarlo, merge, montecarlo};

    /// The exceptions and the parameter table's size, added at import.
    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        m.add(
            "ScenarioError",
            m.py().get_type::<super::errors::ScenarioError>(),
        )?;
        m.add("MAX_RUNS", edla::sim::dispersion::MAX_RUNS)?;
        m.add("__version__", env!("CARGO_PKG_VERSION"))?;
        Ok(())
    }
}
