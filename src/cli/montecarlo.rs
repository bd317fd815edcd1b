//! `edla montecarlo`: a scenario flown many times with its inputs dispersed, in parallel over
//! threads (rayon), each run from its own random stream so the results do not depend on the
//! thread count; the summary (statistics, footprint), the per-run table and the footprint figure.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};

use clap::Args;
use rayon::prelude::*;

use super::{CliError, ScenarioSource, write};
use crate::sim::dispersion::{
    CAPTURE_OUTCOMES, Dispersions, MAX_RUNS, MAX_THREADS, MISS_OUTCOMES, MonteCarlo, OUTCOMES,
    RunResult, statistics,
};

/// `edla montecarlo`.
#[derive(Debug, Args)]
pub struct MonteCarloArgs {
    /// The scenario (its `[dispersions]`, or the documented default spread).
    #[command(flatten)]
    pub source: ScenarioSource,
    /// Number of runs (overrides the file's).
    #[arg(long, value_name = "N")]
    pub runs: Option<u64>,
    /// Seed of the runs' random streams (overrides the file's).
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "T")]
    pub threads: Option<usize>,
    /// Folder for summary.json, runs.csv and footprint.png.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// The footprint ellipse holding this fraction of a 2-D Gaussian cloud, in (0, 1)
    /// (default: the 3σ ellipse, 98.9 %; 0.9973, a 1-D 3σ interval's fraction, gives k = 3.44).
    #[arg(long, value_name = "P")]
    pub footprint_probability: Option<f64>,
    /// Fly the same draws open loop too (the guided nominal's bank as a schedule, no
    /// feedback) and set the two side by side: miss statistics and footprints
    /// (`open_loop` in summary.json, open-loop-runs.csv).
    #[arg(long)]
    pub compare_open_loop: bool,
}

/// Flies the runs of `mc` on `threads` threads, reporting each finished run to `progress`;
/// `None` when `cancel` was raised (the runs already started finish, the rest are skipped).
pub fn run_parallel(
    mc: &MonteCarlo,
    threads: usize,
    cancel: &AtomicBool,
    progress: &(dyn Fn() + Sync),
) -> Result<Option<Vec<RunResult>>, CliError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| CliError(format!("--threads: cannot start {threads} threads: {e}")))?;
    let n = mc.dispersions.runs;
    Ok(pool.install(|| {
        (0..n)
            .into_par_iter()
            .map(|i| {
                if cancel.load(Ordering::Relaxed) {
                    return None;
                }
                let r = mc.run(i);
                progress();
                Some(r)
            })
            .collect::<Option<Vec<RunResult>>>()
    }))
}

/// Runs `edla montecarlo`.
pub fn run(a: &MonteCarloArgs) -> Result<String, CliError> {
    let sc = a.source.load()?;
    let from_file = sc.dispersions.is_some();
    let mut d = Dispersions::of(&sc);
    if let Some(n) = a.runs {
        if n == 0 || n > MAX_RUNS as u64 {
            return Err(CliError(format!(
                "--runs: {n} is out of range: allowed [1, {MAX_RUNS}]"
            )));
        }
        d.runs = n as usize;
    }
    if let Some(s) = a.seed {
        d.seed = s;
    }
    let threads = match a.threads {
        Some(t) if !(1..=MAX_THREADS).contains(&t) => {
            return Err(CliError(format!(
                "--threads: {t} is out of range: allowed [1, {MAX_THREADS}]"
            )));
        }
        Some(t) => t,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    std::fs::create_dir_all(&a.out)
        .map_err(|e| CliError(format!("--out: cannot create {}: {e}", a.out.display())))?;
    let t0 = std::time::Instant::now();
    let mut mc = MonteCarlo::new(&sc, d);
    if let Some(p) = a.footprint_probability {
        mc = mc
            .with_footprint_probability(p)
            .map_err(|e| CliError(format!("--footprint-probability: {e}")))?;
    }
    let bar = indicatif::ProgressBar::new(mc.dispersions.runs as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {per_sec}, eta {eta}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let cancel = AtomicBool::new(false);
    let results = run_parallel(&mc, threads, &cancel, &|| bar.inc(1))?
        .ok_or_else(|| CliError("cancelled".into()))?;
    bar.finish_and_clear();
    let elapsed = t0.elapsed().as_secs_f64();
    let mut summary = mc.summary_json(&results);
    let open = if a.compare_open_loop {
        if sc.world.entry_guidance.is_none() {
            return Err(CliError(
                "--compare-open-loop: the scenario has no entry guidance ([guidance] kind = \"msl\", \"apollo\", \"predictor-corrector\" or \"aerocapture\") to compare with".into(),
            ));
        }
        let mut open = MonteCarlo::new(&sc.open_loop(), mc.dispersions.clone());
        open.footprint_sigma = mc.footprint_sigma;
        let r = run_parallel(&open, threads, &cancel, &|| {})?
            .ok_or_else(|| CliError("cancelled".into()))?;
        summary["open_loop"] = open.summary_json(&r);
        write(
            &a.out.join("open-loop-runs.csv"),
            "--out",
            &open.runs_csv(&r),
        )?;
        Some((open, r))
    } else {
        None
    };
    let text = serde_json::to_string_pretty(&summary).unwrap_or_default();
    write(&a.out.join("summary.json"), "--out", &text)?;
    write(&a.out.join("runs.csv"), "--out", &mc.runs_csv(&results))?;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{}: {} runs, seed {}, {} thread{} in {:.2} s ({:.0} µs per run){}",
        sc.name,
        results.len(),
        mc.dispersions.seed,
        threads,
        if threads == 1 { "" } else { "s" },
        elapsed,
        1e6 * elapsed * threads as f64 / results.len() as f64,
        if from_file {
            ""
        } else {
            " — the default spread (no [dispersions] in the scenario)"
        }
    );
    let _ = writeln!(
        o,
        "\n{:<28} {:>12} {:>10} {:>12} {:>12} {:>12} {:>12}",
        "outcome", "nominal", "mean", "std", "p01", "p50", "p99"
    );
    for name in OUTCOMES.iter().chain(&MISS_OUTCOMES) {
        let v: Option<Vec<f64>> = crate::sim::dispersion::flown(&results)
            .map(|o| o.value(name))
            .collect();
        if let (Some(s), Some(nominal)) =
            (v.as_deref().and_then(statistics), mc.nominal.value(name))
        {
            let _ = writeln!(
                o,
                "{name:<28} {nominal:>12.4} {:>10.4} {:>12.4} {:>12.4} {:>12.4} {:>12.4}",
                s.mean, s.std, s.p01, s.p50, s.p99
            );
        }
    }
    // A guided aerocapture: the captured runs' exit orbits and burns, and how many captured.
    for name in CAPTURE_OUTCOMES {
        let v: Vec<f64> = crate::sim::dispersion::flown(&results)
            .filter_map(|o| o.value(name))
            .filter(|x| x.is_finite())
            .collect();
        if let (Some(s), Some(nominal)) = (statistics(&v), mc.nominal.value(name)) {
            let _ = writeln!(
                o,
                "{name:<28} {nominal:>12.4} {:>10.4} {:>12.4} {:>12.4} {:>12.4} {:>12.4}",
                s.mean, s.std, s.p01, s.p50, s.p99
            );
        }
    }
    if let Some(c) = summary.get("aerocapture") {
        let _ = writeln!(
            o,
            "\naerocapture: {} of {} flown runs captured ({:.1} %)",
            c["captured"],
            c["flown"],
            100.0 * c["captured_fraction"].as_f64().unwrap_or(0.0)
        );
    }
    if let Some((open, r)) = &open {
        open_loop_text(&mut o, (&mc, &results), (open, r));
    }
    if let Some(f) = mc.footprint(&results, mc.footprint_sigma) {
        let _ = writeln!(
            o,
            "\nfootprint ({:.2}σ, {:.1} % of a Gaussian cloud; {} runs that landed or reached the stop): centre {:.4}°, {:.4}°, {:.2} × {:.2} km, major axis {:.1}° from North",
            f.sigma,
            100.0 * f.probability,
            f.runs,
            f.center_latitude_deg,
            f.center_longitude_deg,
            f.semi_major_km,
            f.semi_minor_km,
            f.orientation_deg
        );
    }
    let refused = &summary["refused"];
    if let Some(by_key) = refused.as_object().filter(|m| !m.is_empty()) {
        let n: u64 = by_key.values().filter_map(serde_json::Value::as_u64).sum();
        let keys: Vec<String> = by_key.iter().map(|(k, v)| format!("{k}: {v}")).collect();
        let _ = writeln!(
            o,
            "\n{n} runs refused, a dispersed value out of its range ({}); the statistics are the {} flown",
            keys.join(", "),
            summary["flown"]
        );
    }
    let _ = writeln!(
        o,
        "wrote {}, {}",
        a.out.join("summary.json").display(),
        a.out.join("runs.csv").display()
    );
    #[cfg(feature = "render")]
    {
        let png = a.out.join("footprint.png");
        footprint_png(
            &mc,
            &results,
            open.as_ref().map(|(m, r)| (m, r.as_slice())),
            &png,
        )?;
        let _ = writeln!(o, "wrote {}", png.display());
    }
    Ok(o)
}

/// The guided and the open-loop runs side by side: the miss's median and 99th percentile, and
/// the footprints' sizes (their areas' ratio).
fn open_loop_text(
    o: &mut String,
    (guided, g_runs): (&MonteCarlo, &[RunResult]),
    (open, o_runs): (&MonteCarlo, &[RunResult]),
) {
    let miss = |runs: &[RunResult]| {
        let v: Option<Vec<f64>> = crate::sim::dispersion::flown(runs)
            .map(|x| x.value("miss_distance_km"))
            .collect();
        v.as_deref().and_then(statistics)
    };
    let _ = writeln!(
        o,
        "\n{:<12} {:>14} {:>14} {:>26}",
        "the same draws", "miss p50 (km)", "miss p99 (km)", "footprint (km × km)"
    );
    let mut areas = Vec::new();
    for (name, mc, runs) in [("guided", guided, g_runs), ("open loop", open, o_runs)] {
        let m = miss(runs);
        let f = mc.footprint(runs, mc.footprint_sigma);
        if let Some(f) = &f {
            areas.push(f.semi_major_km * f.semi_minor_km);
        }
        let _ = writeln!(
            o,
            "{name:<12} {:>14} {:>14} {:>26}",
            m.map_or("—".into(), |s| format!("{:.2}", s.p50)),
            m.map_or("—".into(), |s| format!("{:.2}", s.p99)),
            f.map_or("—".into(), |f| format!(
                "{:.2} × {:.2}",
                f.semi_major_km, f.semi_minor_km
            )),
        );
    }
    if let [g, op] = areas[..]
        && g > 0.0
    {
        let _ = writeln!(
            o,
            "the guided footprint is {:.1}× smaller in area than the open-loop one",
            op / g
        );
    }
}

/// Runs drawn faintly behind the nominal one in the footprint figure.
#[cfg(feature = "render")]
const FAINT_RUNS: usize = 40;

/// The Monte Carlo figure (1600×900): the nominal run with the first runs faint behind it, the
/// end points and ellipse on the globe, the footprint, the histograms and the scatter; with the
/// open loop (`--compare-open-loop`) its end points and ellipse beside the guided ones.
#[cfg(feature = "render")]
fn footprint_png(
    mc: &MonteCarlo,
    results: &[RunResult],
    open: Option<(&MonteCarlo, &[RunResult])>,
    path: &std::path::Path,
) -> Result<(), CliError> {
    let gpu =
        crate::render::Gpu::headless().map_err(|e| CliError(format!("footprint.png: {e}")))?;
    footprint_image(&gpu, mc, results, open)?
        .save_png(path)
        .map_err(|e| CliError(format!("--out: {e}")))
}

/// The Monte Carlo figure of [`footprint_png`] drawn on `gpu` (what the Python package's
/// `MonteCarlo.figure` returns).
#[cfg(feature = "render")]
pub fn footprint_image(
    gpu: &crate::render::Gpu,
    mc: &MonteCarlo,
    results: &[RunResult],
    open: Option<(&MonteCarlo, &[RunResult])>,
) -> Result<crate::render::Image, CliError> {
    use crate::render::{Figure, Theme, ThemeKind, View};
    let nominal = mc.base.run();
    let faint: Vec<_> = results
        .iter()
        .take(FAINT_RUNS)
        .filter_map(|r| mc.trajectory(r.index))
        .collect();
    let (theme, lang) = (Theme::new(ThemeKind::Light), crate::i18n::Lang::En);
    let fig = match open {
        Some((open, open_results)) => Figure::monte_carlo_compared(
            &nominal,
            mc,
            results,
            open,
            open_results,
            &faint,
            View::All,
            theme,
            lang,
        ),
        None => Figure::monte_carlo(&nominal, mc, results, &faint, View::All, theme, lang),
    };
    super::render::figure_image(gpu, &fig, (1600, 900))
        .map_err(|e| CliError(format!("footprint.png: {e}")))
}
