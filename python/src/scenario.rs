//! A scenario for Python: the validated core scenario with the text it was read from (so that
//! it can be changed by key, pickled to another process and read back the same), the folder
//! its `atmosphere.file` is read from, and where it came from.

use std::path::PathBuf;
use std::sync::Arc;

use edla::cli::{preset_of, read_scenario_file, scenario_in_folder};
use edla::sim::scenario::{DEFAULT_PRESET, PRESETS, edit};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

use crate::errors::{keyed_error, scenario_error, value_error};

/// A validated scenario: `Scenario.from_preset(id)`, `.from_file(path)`, `.from_toml(text)`,
/// and `.with_values({key: value})` for a copy with keys of the scenario format changed.
#[pyclass(module = "edla._edla", frozen)]
#[derive(Clone)]
pub struct Scenario {
    /// The TOML text it was validated from (with any values changed).
    pub text: String,
    /// The folder its `atmosphere.file` is read from (a file's own folder).
    pub dir: Option<PathBuf>,
    /// Where it came from, for `repr`: `preset fire-ii`, a file's path, `TOML text`.
    pub origin: String,
    /// The validated scenario (SI inside).
    pub inner: Arc<edla::sim::Scenario>,
}

impl Scenario {
    /// `text` validated with its files read from `dir`, the error prefixed with `prefix` (a
    /// file's path, as the command line writes it).
    pub fn parse(
        py: Python<'_>,
        text: String,
        dir: Option<PathBuf>,
        origin: String,
        prefix: Option<&str>,
    ) -> PyResult<Self> {
        let sc = scenario_in_folder(&text, dir.as_deref())
            .map_err(|e| scenario_error(py, &e, prefix))?;
        Ok(Self {
            text,
            dir,
            origin,
            inner: Arc::new(sc),
        })
    }
}

#[pymethods]
impl Scenario {
    /// The built-in scenario `id` (see `edla.presets()`); an unknown id raises
    /// `ScenarioError` (key `preset`) listing the ids.
    #[staticmethod]
    #[pyo3(signature = (id = DEFAULT_PRESET))]
    fn from_preset(py: Python<'_>, id: &str) -> PyResult<Self> {
        // An unknown id: the command line's message for `--preset`.
        let p = preset_of(Some(id))
            .map_err(|e| keyed_error(py, &e.line(), "preset", "unknown_preset"))?;
        Self::parse(
            py,
            p.toml.to_string(),
            None,
            format!("preset {}", p.id),
            None,
        )
    }

    /// The scenario file at `path` (its `atmosphere.file` read from its folder); the error
    /// names the file, as the command line's does.
    #[staticmethod]
    fn from_file(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let text = read_scenario_file(&path).map_err(|e| value_error(&e))?;
        let dir = path.parent().map(PathBuf::from).unwrap_or_default();
        let shown = path.display().to_string();
        Self::parse(py, text, Some(dir), shown.clone(), Some(&shown))
    }

    /// A scenario from TOML text (the scenario file format); `base_dir` is where a file it
    /// names (`atmosphere.file`) is read from.
    #[staticmethod]
    #[pyo3(signature = (text, base_dir = None))]
    fn from_toml(py: Python<'_>, text: String, base_dir: Option<PathBuf>) -> PyResult<Self> {
        Self::parse(py, text, base_dir, "TOML text".into(), None)
    }

    /// A copy with the keys of `values` set (`{"vehicle.mass_kg": 3000, "start.flight_path_deg":
    /// -12}`; an array's item as `parachutes[0].diameter_m`), in the file's units, validated as a
    /// file is: a value out of its range raises `ScenarioError` naming the key and the range of
    /// the parameter table.
    fn with_values(&self, py: Python<'_>, values: &Bound<'_, PyDict>) -> PyResult<Self> {
        let mut changed: Vec<(String, toml::Value)> = Vec::new();
        for (k, v) in values.iter() {
            let key: String = k.extract().map_err(|_| {
                PyTypeError::new_err(
                    "with_values: the keys are strings such as \"vehicle.mass_kg\"",
                )
            })?;
            let numeric = edla::sim::params::param(&key).is_some();
            let value = to_toml(&key, &v, numeric)?;
            changed.push((key, value));
        }
        let text = edit::with_values(&self.text, &changed)
            .map_err(|e| keyed_error(py, &e.to_string(), &e.key, "unknown_key"))?;
        let keys: Vec<&str> = changed.iter().map(|(k, _)| k.as_str()).collect();
        let origin = format!("{} with {}", self.origin, keys.join(", "));
        Self::parse(py, text, self.dir.clone(), origin, None)
    }

    /// The scenario's name (its `name`, or the preset's).
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }

    /// Its description.
    #[getter]
    fn description(&self) -> String {
        self.inner.description.clone()
    }

    /// The planet's id (`earth`, `mars`, …).
    #[getter]
    fn planet(&self) -> &'static str {
        self.inner.world.planet.id
    }

    /// The model of the equations: `rotating`, `non-rotating` or `flat`.
    #[getter]
    fn model(&self) -> &'static str {
        self.inner.world.model.id()
    }

    /// The TOML text it was validated from (a file with the changed values written in).
    #[getter]
    fn toml(&self) -> String {
        self.text.clone()
    }

    /// Where it came from: `preset ID`, a file's path or `TOML text`, and the keys changed.
    #[getter]
    fn origin(&self) -> String {
        self.origin.clone()
    }

    fn __repr__(&self) -> String {
        format!("<edla.Scenario {:?} ({})>", self.inner.name, self.origin)
    }

    /// Pickled as its text, folder and origin, validated again when read back.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let me = slf.get();
        let restore = py.get_type::<Self>().getattr("_restore")?;
        let args = (me.text.clone(), me.dir.clone(), me.origin.clone());
        PyTuple::new(py, [restore, args.into_pyobject(py)?.into_any()])
    }

    /// The scenario of a pickle (`__reduce__`).
    #[staticmethod]
    fn _restore(
        py: Python<'_>,
        text: String,
        dir: Option<PathBuf>,
        origin: String,
    ) -> PyResult<Self> {
        Self::parse(py, text, dir, origin, None)
    }
}

/// A Python value as a TOML value for `key`; a number for a key of the parameter table
/// (`numeric`) is a float, as the file's would be.
fn to_toml(key: &str, v: &Bound<'_, PyAny>, numeric: bool) -> PyResult<toml::Value> {
    let wrong = || {
        PyTypeError::new_err(format!(
            "with_values: {key} = {v}: give a number, a string, a bool, a list or a dict"
        ))
    };
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        if numeric {
            return Ok(toml::Value::Float(v.extract()?));
        }
        return Ok(toml::Value::Integer(v.extract().map_err(|_| wrong())?));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(v.extract()?));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        return v
            .try_iter()?
            .map(|x| to_toml(key, &x?, numeric))
            .collect::<PyResult<Vec<_>>>()
            .map(toml::Value::Array);
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, x) in d.iter() {
            let k: String = k.extract().map_err(|_| wrong())?;
            let inner = edla::sim::params::param(&format!("{key}.{k}")).is_some();
            t.insert(k.clone(), to_toml(&format!("{key}.{k}"), &x, inner)?);
        }
        return Ok(toml::Value::Table(t));
    }
    // A NumPy scalar and the like: a float if it reads as one.
    v.extract::<f64>()
        .map(toml::Value::Float)
        .map_err(|_| wrong())
}

/// The built-in scenarios: `[{"id", "planet", "model", "description", "default"}]`.
#[pyfunction]
pub fn presets(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let list = PyList::empty(py);
    for p in &PRESETS {
        let s = p.scenario();
        let d = PyDict::new(py);
        d.set_item("id", p.id)?;
        d.set_item("name", &s.name)?;
        d.set_item("planet", s.world.planet.id)?;
        d.set_item("model", s.world.model.id())?;
        d.set_item("description", &s.description)?;
        d.set_item("default", p.id == DEFAULT_PRESET)?;
        list.append(d)?;
    }
    Ok(list)
}
