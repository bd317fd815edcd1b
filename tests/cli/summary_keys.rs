//! The summary JSON only grows (DESIGN.md): every key path that `edla simulate --preset ID
//! --json` wrote for a preset before is still written, with arrays' items as `[]`
//! (`tests/golden/summary_keys.txt`, written from `main` before the architecture issue). A new
//! key is welcome; `UPDATE_GOLDEN=1` adds it to the list. A key that goes is a broken promise
//! to every script that reads the JSON, so the test fails and names it.

use std::collections::{BTreeMap, BTreeSet};

use edla::sim::scenario::{PRESETS, preset};

const GOLDEN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/summary_keys.txt");

/// Every key path of `v` under `path` (`a.b`, `a.list[].c`).
fn key_paths(v: &serde_json::Value, path: &str, out: &mut BTreeSet<String>) {
    if !path.is_empty() {
        out.insert(path.to_string());
    }
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                let p = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                key_paths(x, &p, out);
            }
        }
        serde_json::Value::Array(a) => {
            for x in a {
                key_paths(x, &format!("{path}[]"), out);
            }
        }
        _ => {}
    }
}

/// The golden list: preset id → its key paths.
fn golden() -> BTreeMap<String, BTreeSet<String>> {
    let text = std::fs::read_to_string(GOLDEN).expect("tests/golden/summary_keys.txt");
    let mut out: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
    {
        let (id, path) = line.split_once(' ').expect("`preset path` lines");
        out.entry(id.to_string())
            .or_default()
            .insert(path.to_string());
    }
    out
}

#[test]
fn the_summary_json_keeps_every_key_of_every_preset() {
    let golden = golden();
    let mut now: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for p in PRESETS {
        let doc = edla::words::summary_json(&preset(p.id).unwrap().scenario().run());
        key_paths(&doc, "", now.entry(p.id.to_string()).or_default());
    }
    let mut gone = Vec::new();
    for (id, paths) in &golden {
        let have = now.get(id);
        assert!(have.is_some(), "{id}: a preset of the golden list is gone");
        gone.extend(
            paths
                .difference(have.unwrap())
                .map(|k| format!("{id}: {k}")),
        );
    }
    assert!(gone.is_empty(), "keys no longer written: {gone:#?}");
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        let header: String = std::fs::read_to_string(GOLDEN)
            .unwrap()
            .lines()
            .take_while(|l| l.starts_with('#'))
            .map(|l| format!("{l}\n"))
            .collect();
        let body: String = now
            .iter()
            .flat_map(|(id, ps)| ps.iter().map(move |k| format!("{id} {k}\n")))
            .collect();
        std::fs::write(GOLDEN, header + &body).unwrap();
    } else {
        let new: Vec<String> = now
            .iter()
            .flat_map(|(id, ps)| {
                let g = golden.get(id);
                ps.iter()
                    .filter(move |k| g.is_none_or(|g| !g.contains(*k)))
                    .map(move |k| format!("{id}: {k}"))
            })
            .collect();
        assert!(
            new.is_empty(),
            "new keys (welcome: add them with UPDATE_GOLDEN=1): {new:#?}"
        );
    }
}
