//! Property tests over random scenarios (issue 12). Each case starts from a preset (so every
//! section the presets use is exercised: entry, lifting entry, parachutes, descent engines,
//! stages and guidance) and changes it at random:
//! - valid-looking changes (numbers scaled by 0.5–2, another model or gravity): the scenario
//!   either validates, and then its run never panics, ends with a stated reason, prints no
//!   non-finite number in its summary, CSV or JSON and gives the same digest twice; or it is
//!   refused with one line naming a key;
//! - hostile values (NaN, ±∞, ±1e300, a string, a boolean) in any numeric key: refused, with
//!   one line naming that key; and through the binary, exit code 2.
//!
//! `PROPTEST_CASES=N cargo test --release --test properties` runs N cases of each (256 by
//! default); with `EDLA_TALLY=1 … -- --nocapture` each valid-looking case prints whether it
//! flew (and how it stopped) or was refused (and the key).

use edla::robustness::{check_outputs, json_null_paths};
use edla::sim::dispersion::{Dispersions, MonteCarlo};
use edla::sim::scenario::{PRESETS, Scenario, ScenarioError};
use edla::words::StopReasonWords;
use proptest::prelude::*;
use proptest::sample::Index;
use toml::{Table, Value};

/// One step of a path to a value inside a TOML document.
#[derive(Debug, Clone)]
enum Step {
    Key(String),
    Item(usize),
}

/// The dotted name of a path, as the scenario errors write it (`descent.parachutes[0].x`).
fn dotted(path: &[Step]) -> String {
    let mut s = String::new();
    for step in path {
        match step {
            Step::Key(k) if s.is_empty() => s.push_str(k),
            Step::Key(k) => {
                s.push('.');
                s.push_str(k);
            }
            Step::Item(i) => s.push_str(&format!("[{i}]")),
        }
    }
    s
}

/// The paths of every number (float or integer) in a value.
fn numbers(v: &Value, path: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
    match v {
        Value::Float(_) | Value::Integer(_) => out.push(path.clone()),
        Value::Table(t) => {
            for (k, x) in t {
                path.push(Step::Key(k.clone()));
                numbers(x, path, out);
                path.pop();
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                path.push(Step::Item(i));
                numbers(x, path, out);
                path.pop();
            }
        }
        _ => {}
    }
}

fn at<'a>(v: &'a mut Value, path: &[Step]) -> &'a mut Value {
    path.iter().fold(v, |v, step| match (step, v) {
        (Step::Key(k), Value::Table(t)) => t.get_mut(k).expect("path from the document"),
        (Step::Item(i), Value::Array(a)) => &mut a[*i],
        _ => unreachable!("path from the document"),
    })
}

/// A preset as a TOML value, and the paths of its numbers.
fn preset_document(index: usize) -> (Value, Vec<Vec<Step>>) {
    let doc = Value::Table(PRESETS[index].toml.parse::<Table>().expect("presets parse"));
    let mut paths = Vec::new();
    numbers(&doc, &mut Vec::new(), &mut paths);
    (doc, paths)
}

/// A preset with some of its numbers (chosen by index) scaled by their factors.
fn scaled_preset(preset: usize, changes: &[(Index, f64)]) -> Value {
    let (mut doc, paths) = preset_document(preset);
    for (which, factor) in changes {
        if let Value::Float(x) = at(&mut doc, &paths[which.index(paths.len())]) {
            *x *= factor;
        }
    }
    doc
}

/// The properties of a valid scenario's run (the checks the fuzz harness makes too), and the
/// same digest when it is flown again.
fn check_run(scenario: &Scenario, text: &str) -> Result<(), TestCaseError> {
    let t = scenario.run();
    if let Err(e) = check_outputs(scenario, &t) {
        return Err(TestCaseError::fail(format!("{e}\nof\n{text}")));
    }
    prop_assert_eq!(scenario.run().digest(), t.digest(), "two runs differ");
    Ok(())
}

/// The properties of a refusal: one line that names a key.
fn check_refusal(e: &ScenarioError) -> Result<(), TestCaseError> {
    let line = e.to_string();
    prop_assert!(!line.contains('\n'), "{line:?} is not one line");
    prop_assert!(!e.key.is_empty(), "{line:?} names no key");
    prop_assert!(line.contains(&e.key), "{line:?} does not show its key");
    Ok(())
}

const MODELS: [&str; 3] = ["rotating", "non-rotating", "flat"];
const GRAVITY: [&str; 4] = ["constant", "inverse-square", "j2", "none"];

proptest! {
    #![proptest_config(ProptestConfig {
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    /// Valid-looking changes to a preset: refused with a line naming a key, or flown cleanly.
    #[test]
    fn random_scenarios_are_refused_with_a_key_or_fly_cleanly(
        preset in 0..PRESETS.len(),
        changes in prop::collection::vec((any::<Index>(), 0.5f64..2.0), 0..6),
        model in prop::option::weighted(0.2, prop::sample::select(MODELS.to_vec())),
        gravity in prop::option::weighted(0.2, prop::sample::select(GRAVITY.to_vec())),
    ) {
        let mut doc = scaled_preset(preset, &changes);
        if let Value::Table(t) = &mut doc {
            if let Some(m) = model {
                t.insert("model".into(), Value::String(m.into()));
            }
            if let Some(g) = gravity {
                t.insert("gravity".into(), Value::String(g.into()));
            }
            // A bounded run whatever the changes (a step limit is a stated stop too).
            if let Some(Value::Table(stop)) = t.get_mut("stop") {
                stop.entry("max_steps").or_insert(Value::Integer(20_000));
            }
        }
        let text = toml::to_string(&doc).expect("serialises");
        let tally = std::env::var_os("EDLA_TALLY").is_some();
        match Scenario::from_toml(&text, None) {
            Ok(s) => {
                check_run(&s, &text)?;
                if tally {
                    let t = s.run();
                    eprintln!("TALLY flown {}", t.stop_reason.id());
                    if t.stop_reason.id() == "integration-failure" {
                        eprintln!("FAILED RUN {}\n{text}", t.stop_reason.describe());
                    }
                }
            }
            Err(e) => {
                check_refusal(&e)?;
                if tally {
                    eprintln!("TALLY refused {}", e.key);
                }
            }
        }
    }

    /// A hostile value in any numeric key of any preset is refused, naming that key.
    #[test]
    fn hostile_values_are_refused_naming_their_key(
        preset in 0..PRESETS.len(),
        which in any::<Index>(),
        hostile in 0usize..7,
    ) {
        let (mut doc, paths) = preset_document(preset);
        let path = &paths[which.index(paths.len())];
        *at(&mut doc, path) = hostile_value(hostile);
        let text = toml::to_string(&doc).expect("serialises");
        let name = dotted(path);
        match Scenario::from_toml(&text, None) {
            Ok(_) => prop_assert!(false, "{name} = {} was accepted", hostile_value(hostile)),
            Err(e) => {
                check_refusal(&e)?;
                prop_assert!(
                    e.key.starts_with(&name) || name.starts_with(&e.key) && e.key.contains('.'),
                    "{name} = {}: the error names {:?}: {e}",
                    hostile_value(hostile),
                    e.key
                );
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        // A quarter of the cases of the others (each is seven runs); PROPTEST_CASES scales it.
        cases: ProptestConfig::default().cases / 4,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    /// A Monte Carlo of a changed preset (its `[dispersions]` or the default spread, 6 runs,
    /// a random seed): its summary JSON has no null (a statistic of a NaN would be one) and
    /// its per-run CSV no NaN or ∞.
    #[test]
    fn monte_carlo_outputs_are_finite(
        preset in 0..PRESETS.len(),
        changes in prop::collection::vec((any::<Index>(), 0.7f64..1.4), 0..4),
        seed in any::<u64>(),
    ) {
        let doc = scaled_preset(preset, &changes);
        let text = toml::to_string(&doc).expect("serialises");
        let Ok(s) = Scenario::from_toml(&text, None) else {
            return Ok(());
        };
        let mut d = s.dispersions.clone().unwrap_or_else(|| Dispersions::default_for(&s));
        d.runs = 6;
        d.seed = seed;
        let mc = MonteCarlo::new(&s, d);
        let runs = mc.runs(0..6);
        let json = mc.summary_json(&runs);
        // The footprint needs two end points: null when fewer runs landed or reached the stop
        // (the others refused, a dispersed value out of its key's range, or excluded: a
        // skip-out, a time limit).
        let flown = json["flown"].as_u64().unwrap_or(0);
        let excluded: u64 = json["footprint_excluded"]
            .as_object()
            .map_or(0, |m| m.values().filter_map(serde_json::Value::as_u64).sum());
        let in_footprint = flown.saturating_sub(excluded);
        let nulls: Vec<String> = json_null_paths(&json)
            .into_iter()
            .filter(|p| !(p == "footprint" && in_footprint < 2))
            .collect();
        prop_assert!(nulls.is_empty(), "nulls at {nulls:?} in the Monte Carlo of\n{text}");
        for (row, line) in mc.runs_csv(&runs).lines().enumerate().skip(1) {
            for field in line.split(',') {
                prop_assert!(
                    !field.parse::<f64>().is_ok_and(|x| !x.is_finite()),
                    "{field} in row {row} of the runs of\n{text}"
                );
            }
        }
    }
}

/// A value no numeric key accepts.
fn hostile_value(k: usize) -> Value {
    match k {
        0 => Value::Float(f64::NAN),
        1 => Value::Float(f64::INFINITY),
        2 => Value::Float(f64::NEG_INFINITY),
        3 => Value::Float(1e300),
        4 => Value::Float(-1e300),
        5 => Value::String("fast".into()),
        _ => Value::Boolean(true),
    }
}

/// Through the binary: a hostile value is exit code 2 with one line on stderr naming the key.
#[test]
fn the_binary_refuses_a_hostile_file_with_exit_code_2_and_one_line() {
    for (preset, hostile) in [(0, 0), (3, 1), (9, 3), (11, 5), (14, 4), (15, 6)] {
        let (mut doc, paths) = preset_document(preset);
        let path = &paths[paths.len() / 2];
        *at(&mut doc, path) = hostile_value(hostile);
        let file = crate::common::cli::tmp("properties", &format!("hostile-{preset}.toml"));
        std::fs::write(&file, toml::to_string(&doc).expect("serialises")).expect("write");
        let out = crate::common::cli::edla(&["simulate", file.to_str().expect("utf-8")]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        let last = path
            .iter()
            .rev()
            .find_map(|s| match s {
                Step::Key(k) => Some(k.clone()),
                Step::Item(_) => None,
            })
            .expect("a key");
        assert_eq!(out.status.code(), Some(2), "{}: {stderr}", dotted(path));
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(stderr.contains(&last), "{}: {stderr}", dotted(path));
    }
}
