//! A Monte Carlo chunk's runs as text and back, exactly: what a chunk pickles to when it goes
//! from a worker process to the one that merges (Dask, Ray, multiprocessing).
//!
//! Each run is written as its index and, for a run that flew, its outcomes as the bits of the
//! f64s (so no decimal conversion can move a last digit) and its stop reason's id. What can be
//! drawn again is not written: a run's deviations come from its own random stream (seed and
//! index), and a refused run's error is the same validation of the same draw, done again when
//! the chunk is read.

use edla::sim::StopReason;
use edla::sim::dispersion::{MonteCarlo, Outcome, RunResult};
use serde_json::{Value, json};

fn bits<const N: usize>(v: &[f64; N]) -> Value {
    Value::Array(v.iter().map(|x| Value::from(x.to_bits())).collect())
}

fn floats<const N: usize>(v: &Value) -> Option<[f64; N]> {
    let a = v.as_array()?;
    if a.len() != N {
        return None;
    }
    let mut out = [0.0; N];
    for (o, x) in out.iter_mut().zip(a) {
        *o = f64::from_bits(x.as_u64()?);
    }
    Some(out)
}

/// The runs as JSON text: `[[index, outcomes, miss, capture, stop], …]`, outcomes null for a
/// refused run.
pub fn encode(results: &[RunResult]) -> String {
    let runs: Vec<Value> = results
        .iter()
        .map(|r| match &r.outcome {
            Ok(o) => json!([
                r.index,
                bits(&o.values),
                o.miss_km.as_ref().map(bits),
                o.capture.as_ref().map(bits),
                o.stop_reason
            ]),
            Err(_) => json!([r.index, null, null, null, null]),
        })
        .collect();
    Value::Array(runs).to_string()
}

/// The runs of `text` ([`encode`]) for the Monte Carlo `mc`: the draws drawn again, a refused
/// run validated again; an error says what in the text does not fit.
pub fn decode(mc: &MonteCarlo, text: &str) -> Result<Vec<RunResult>, String> {
    let doc: Value = serde_json::from_str(text).map_err(|e| format!("not a chunk: {e}"))?;
    let runs = doc
        .as_array()
        .ok_or("not a chunk: expected a list of runs")?;
    runs.iter()
        .map(|r| {
            let bad = || format!("not a chunk: run {r}");
            let a = r.as_array().filter(|a| a.len() == 5).ok_or_else(bad)?;
            let index = a[0].as_u64().ok_or_else(bad)? as usize;
            let draw = mc.dispersions.draw(index);
            let outcome = if a[1].is_null() {
                match mc.base.dispersed(&draw) {
                    Err(e) => Err(e),
                    Ok(_) => return Err(format!("run {index} was refused, but its draw flies")),
                }
            } else {
                let stop = a[4].as_str().ok_or_else(bad)?;
                let stop_reason = StopReason::IDS
                    .into_iter()
                    .find(|id| *id == stop)
                    .ok_or_else(|| format!("run {index}: unknown stop reason {stop:?}"))?;
                let opt = |v: &Value| -> Result<Option<[f64; 3]>, String> {
                    if v.is_null() {
                        Ok(None)
                    } else {
                        floats(v).map(Some).ok_or_else(bad)
                    }
                };
                Ok(Outcome {
                    values: floats(&a[1]).ok_or_else(bad)?,
                    miss_km: opt(&a[2])?,
                    capture: opt(&a[3])?,
                    stop_reason,
                })
            };
            Ok(RunResult {
                index,
                draw,
                outcome,
            })
        })
        .collect()
}
