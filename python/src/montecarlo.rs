//! A Monte Carlo for Python: the runs of a range of indices (`start`, `runs`), flown on a pool
//! of threads with the interpreter free and Ctrl-C heard between batches; its summary (the
//! command line's `summary.json`), its runs table (`runs.csv`) and its figure; and `merge`, which
//! puts chunks flown apart (another process, another machine) together into exactly the
//! summary of one call over all their runs.

use std::path::PathBuf;

use edla::sim::dispersion::{
    DEFAULT_RUNS, Dispersions, MAX_RUNS, MAX_THREADS, MonteCarlo as Campaign, RunResult,
};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyTuple};
use rayon::prelude::*;

use crate::chunk_state;
use crate::scenario::Scenario;

/// Runs flown between two looks at Ctrl-C and the progress callback, per thread, at first; then
/// as many as fly in about [`BATCH_S`] (a batch waits for its slowest run, so short batches of
/// quick runs leave threads idle).
const BATCH_PER_THREAD: usize = 16;

/// The wall time a batch aims at (s): Ctrl-C is heard within about that.
const BATCH_S: f64 = 0.05;

/// The runs of a Monte Carlo over the indices `start .. start + runs`.
#[pyclass(module = "edla._edla", frozen)]
pub struct MonteCarlo {
    /// The scenario (its text, so that a chunk pickles).
    scenario: Scenario,
    /// The campaign: the nominal run, the spreads and the seed.
    campaign: Campaign,
    /// The footprint's probability when one was asked.
    footprint_probability: Option<f64>,
    /// The runs, in index order.
    results: Vec<RunResult>,
    /// The wall time of the runs (s; merged chunks: the sum of theirs).
    elapsed_s: f64,
    /// Threads used (merged chunks: the largest).
    threads: usize,
}

/// The campaign of `sc`: its `[dispersions]` (or the default spread) with `runs` and `seed`
/// when given, its footprint ellipse holding `footprint_probability` when given.
fn campaign_of(
    sc: &Scenario,
    runs: usize,
    seed: Option<u64>,
    footprint_probability: Option<f64>,
) -> PyResult<Campaign> {
    let mut d = Dispersions::of(&sc.inner);
    d.runs = runs;
    if let Some(s) = seed {
        d.seed = s;
    }
    let mut c = Campaign::new(&sc.inner, d);
    if let Some(p) = footprint_probability {
        c = c
            .with_footprint_probability(p)
            .map_err(|e| PyValueError::new_err(format!("footprint_probability: {e}")))?;
    }
    Ok(c)
}

/// `v` checked to lie in `[lo, hi]`, the error naming `name`.
fn in_range(name: &str, v: i64, lo: i64, hi: i64) -> PyResult<usize> {
    if (lo..=hi).contains(&v) {
        Ok(v as usize)
    } else {
        Err(PyValueError::new_err(format!(
            "{name}: {v} is out of range: allowed [{lo}, {hi}]"
        )))
    }
}

/// Flies the runs `start .. start + runs` of `scenario` (its `[dispersions]`, or the default
/// spread; `runs` and `seed` override the file's) on `threads` threads (default: one per core).
/// Each run draws from its own random stream (seed, index), so the runs do not depend on the
/// threads or on how a campaign is cut into chunks. `progress(done, total)` is called between
/// batches; Ctrl-C stops the call (`KeyboardInterrupt`) within a batch.
#[pyfunction]
#[pyo3(signature = (scenario, runs = None, seed = None, threads = None, start = 0, footprint_probability = None, progress = None))]
#[allow(clippy::too_many_arguments)]
pub fn montecarlo(
    py: Python<'_>,
    scenario: &Scenario,
    runs: Option<i64>,
    seed: Option<u64>,
    threads: Option<i64>,
    start: i64,
    footprint_probability: Option<f64>,
    progress: Option<Bound<'_, PyAny>>,
) -> PyResult<MonteCarlo> {
    let file_runs = scenario
        .inner
        .dispersions
        .as_ref()
        .map_or(DEFAULT_RUNS, |d| d.runs);
    let runs = match runs {
        Some(n) => in_range("runs", n, 1, MAX_RUNS as i64)?,
        None => file_runs,
    };
    let start = in_range("start", start, 0, (MAX_RUNS - runs) as i64)?;
    let threads = match threads {
        Some(t) => in_range("threads", t, 1, MAX_THREADS as i64)?,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let sc = scenario.clone();
    let campaign = py.detach(|| campaign_of(&sc, runs, seed, footprint_probability))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| PyRuntimeError::new_err(format!("threads: cannot start {threads}: {e}")))?;
    let t0 = std::time::Instant::now();
    let mut results: Vec<RunResult> = Vec::with_capacity(runs);
    let first = BATCH_PER_THREAD * threads;
    let mut batch = first;
    let end = start + runs;
    let mut next = start;
    while next < end {
        let upto = (next + batch).min(end);
        let t = std::time::Instant::now();
        let part: Vec<RunResult> = py.detach(|| {
            pool.install(|| {
                (next..upto)
                    .into_par_iter()
                    .map(|i| campaign.run(i))
                    .collect()
            })
        });
        let took_s = t.elapsed().as_secs_f64().max(1e-6);
        batch = ((batch as f64 * BATCH_S / took_s) as usize).clamp(first, 64 * first);
        results.extend(part);
        next = upto;
        py.check_signals()?;
        if let Some(f) = &progress {
            f.call1((next - start, runs))?;
        }
    }
    Ok(MonteCarlo {
        scenario: sc,
        campaign,
        footprint_probability,
        results,
        elapsed_s: t0.elapsed().as_secs_f64(),
        threads,
    })
}

/// Chunks of one campaign (the same scenario, seed and footprint) put together: their runs in
/// index order, which must follow one another without a gap or a repeat; the summary is then
/// exactly that of one `montecarlo` call over all of them.
#[pyfunction]
pub fn merge(chunks: Vec<PyRef<'_, MonteCarlo>>) -> PyResult<MonteCarlo> {
    let first = chunks
        .first()
        .ok_or_else(|| PyValueError::new_err("merge: give at least one chunk"))?;
    for (i, c) in chunks.iter().enumerate() {
        let what = if c.scenario.text != first.scenario.text {
            Some("scenario")
        } else if (c.campaign.dispersions.seed, &c.campaign.dispersions.spreads)
            != (
                first.campaign.dispersions.seed,
                &first.campaign.dispersions.spreads,
            )
        {
            Some("dispersions or seed")
        } else if c.campaign.footprint_sigma != first.campaign.footprint_sigma {
            Some("footprint probability")
        } else {
            None
        };
        if let Some(w) = what {
            return Err(PyValueError::new_err(format!(
                "merge: chunk {i} has another {w} than chunk 0: chunks of one campaign only"
            )));
        }
    }
    let mut results: Vec<RunResult> = chunks
        .iter()
        .flat_map(|c| c.results.iter().cloned())
        .collect();
    results.sort_by_key(|r| r.index);
    for w in results.windows(2) {
        let (a, b) = (w[0].index, w[1].index);
        if b == a {
            return Err(PyValueError::new_err(format!(
                "merge: run {a} is in two chunks"
            )));
        }
        if b != a + 1 {
            return Err(PyValueError::new_err(format!(
                "merge: runs {} to {} are in no chunk (the chunks must follow one another)",
                a + 1,
                b - 1
            )));
        }
    }
    let mut campaign = first.campaign.clone();
    campaign.dispersions.runs = results.len();
    Ok(MonteCarlo {
        scenario: first.scenario.clone(),
        campaign,
        footprint_probability: first.footprint_probability,
        elapsed_s: chunks.iter().map(|c| c.elapsed_s).sum(),
        threads: chunks.iter().map(|c| c.threads).max().unwrap_or(1),
        results,
    })
}

#[pymethods]
impl MonteCarlo {
    /// The summary as the JSON text of `edla montecarlo`'s `summary.json`: `runs`, `seed`,
    /// `statistics` (per outcome {mean, std, p01, p50, p99, min, max}), `footprint`,
    /// `stop_reasons`, `refused`, `nominal`, `dispersions`, …
    fn summary_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.campaign.summary_json(&self.results))
            .map_err(|e| PyRuntimeError::new_err(format!("summary: {e}")))
    }

    /// The per-run table as the CSV text of `runs.csv`: index, each deviation, each outcome,
    /// the stop reason (a refused run: the key out of range).
    fn runs_csv(&self) -> String {
        self.campaign.runs_csv(&self.results)
    }

    /// The footprint figure as PNG bytes (1600×900, the figure of `footprint.png`).
    fn figure_png<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        let gpu = crate::run::gpu()?;
        let png = py.detach(|| {
            edla::cli::montecarlo::footprint_image(gpu, &self.campaign, &self.results, None)
                .and_then(|img| {
                    img.to_png()
                        .map_err(|e| edla::cli::CliError(format!("figure: {e}")))
                })
        });
        let png = png.map_err(|e| crate::errors::render_error(&e))?;
        Ok(PyBytes::new(py, &png))
    }

    /// The first run index.
    #[getter]
    fn start(&self) -> usize {
        self.results.first().map_or(0, |r| r.index)
    }

    /// The number of runs.
    fn __len__(&self) -> usize {
        self.results.len()
    }

    /// The seed of the runs' random streams.
    #[getter]
    fn seed(&self) -> u64 {
        self.campaign.dispersions.seed
    }

    /// The wall time of the runs (s).
    #[getter]
    fn elapsed_s(&self) -> f64 {
        self.elapsed_s
    }

    /// The threads the runs were flown on.
    #[getter]
    fn threads(&self) -> usize {
        self.threads
    }

    /// The scenario flown.
    #[getter]
    fn scenario(&self) -> Scenario {
        self.scenario.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "<edla.MonteCarlo {:?}: runs {}..{} of seed {}>",
            self.campaign.base.name,
            self.start(),
            self.start() + self.results.len(),
            self.seed()
        )
    }

    /// Pickled as its scenario, seed, footprint probability and runs (exact bits,
    /// [`chunk_state`]): a chunk flown in a worker process comes back whole.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let me = slf.get();
        let restore = py.get_type::<Self>().getattr("_restore")?;
        let args = (
            me.scenario.text.clone(),
            me.scenario.dir.clone(),
            me.scenario.origin.clone(),
            me.campaign.dispersions.seed,
            me.footprint_probability,
            chunk_state::encode(&me.results),
            me.elapsed_s,
            me.threads,
        );
        PyTuple::new(py, [restore, args.into_pyobject(py)?.into_any()])
    }

    /// The chunk of a pickle (`__reduce__`).
    #[staticmethod]
    #[allow(clippy::too_many_arguments)]
    fn _restore(
        py: Python<'_>,
        text: String,
        dir: Option<PathBuf>,
        origin: String,
        seed: u64,
        footprint_probability: Option<f64>,
        runs: String,
        elapsed_s: f64,
        threads: usize,
    ) -> PyResult<Self> {
        let scenario = Scenario::parse(py, text, dir, origin, None)?;
        let mut campaign = campaign_of(&scenario, 1, Some(seed), footprint_probability)?;
        let results = chunk_state::decode(&campaign, &runs).map_err(PyValueError::new_err)?;
        campaign.dispersions.runs = results.len();
        Ok(Self {
            scenario,
            campaign,
            footprint_probability,
            results,
            elapsed_s,
            threads,
        })
    }
}
