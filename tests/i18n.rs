//! The string tables (`i18n/<lang>.toml`): both parse, Italian has no key English lacks and
//! lacks none of English's (a missing one would fall back to English, which the fallback test
//! shows), every string a lesson names exists, and a `{name}` placeholder in English is in the
//! translation too.

use std::collections::{BTreeMap, HashMap};

use edla::app::i18n::{Lang, source_of, tr, translate};
use edla::app::lessons::{Block, Manifest};

/// Every string of a table, flattened to `a.b.c` (a value that is not a string fails).
fn strings(lang: Lang) -> BTreeMap<String, String> {
    let table: toml::Table = source_of(lang)
        .parse()
        .unwrap_or_else(|e| panic!("i18n/{}.toml: {e}", lang.id()));
    let mut out = HashMap::new();
    edla::i18n::flatten("", &table, &mut out)
        .unwrap_or_else(|e| panic!("i18n/{}.toml: {e}", lang.id()));
    out.into_iter().collect()
}

fn placeholders(s: &str) -> Vec<String> {
    let mut prose = String::new();
    let mut rest = s;
    while let Some(i) = rest.find("\\(") {
        prose.push_str(&rest[..i]);
        rest = rest[i..].find("\\)").map_or("", |j| &rest[i + j + 2..]);
    }
    prose.push_str(rest);
    let s = prose.as_str();
    let mut v: Vec<String> = s
        .match_indices('{')
        .filter_map(|(i, _)| s[i + 1..].find('}').map(|j| &s[i + 1..i + 1 + j]))
        .filter(|p| p.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'))
        .map(str::to_string)
        .collect();
    v.sort_unstable();
    v
}

#[test]
fn italian_has_exactly_the_english_keys_and_placeholders() {
    let (en, it) = (strings(Lang::En), strings(Lang::It));
    let extra: Vec<_> = it.keys().filter(|k| !en.contains_key(*k)).collect();
    assert!(
        extra.is_empty(),
        "it.toml has keys en.toml lacks: {extra:?}"
    );
    let missing: Vec<_> = en.keys().filter(|k| !it.contains_key(*k)).collect();
    assert!(
        missing.is_empty(),
        "it.toml lacks (they fall back to English): {missing:?}"
    );
    for (k, e) in &en {
        assert_eq!(
            placeholders(e),
            placeholders(&it[k]),
            "{k}: placeholders differ"
        );
        assert!(
            e.trim().is_empty() || !it[k].trim().is_empty(),
            "{k}: empty in Italian"
        );
    }
}

#[test]
fn a_missing_translation_falls_back_to_english() {
    let en: HashMap<String, String> =
        [("a".into(), "Lessons".into()), ("b".into(), "Check".into())].into();
    let it: HashMap<String, String> = [("a".into(), "Lezioni".into())].into();
    assert_eq!(translate(&it, &en, "a"), "Lezioni");
    assert_eq!(translate(&it, &en, "b"), "Check");
    assert_eq!(
        translate(&it, &en, "c"),
        "c",
        "a key English lacks shows itself"
    );
    assert_eq!(tr(Lang::It, "top.lessons"), "lezioni");
    assert_eq!(tr(Lang::En, "top.lessons"), "lessons");
    assert_eq!(tr(Lang::It, "no.such.key"), edla::app::i18n::MISSING);
}

#[test]
fn every_string_a_lesson_names_is_in_english() {
    let en = strings(Lang::En);
    let m = Manifest::load().unwrap();
    let mut missing = Vec::new();
    for l in &m.lesson {
        let mut need = vec!["title".to_string()];
        for b in &l.content {
            match b {
                Block::Text(k) => need.push(k.clone()),
                // An equation's words: {{key}}.
                Block::Eq(tex) => need.extend(
                    tex.split("{{")
                        .skip(1)
                        .filter_map(|p| p.split_once("}}").map(|(k, _)| k.to_string())),
                ),
                _ => {}
            }
        }
        need.extend(l.sim.iter().map(|s| s.title.clone()));
        need.extend(l.task.iter().map(|t| format!("task_{}", t.id)));
        for k in need {
            let key = format!("lessons.{}.{k}", l.id);
            if !en.contains_key(&key) {
                missing.push(key);
            }
        }
        for t in &l.task {
            for input in t.when.keys() {
                let key = format!("lessons.common.inputs.{input}");
                if !en.contains_key(&key) {
                    missing.push(key);
                }
            }
        }
    }
    assert!(missing.is_empty(), "i18n/en.toml lacks {missing:?}");
}

#[test]
fn every_key_the_app_names_is_in_english() {
    // The keys written in the app's code (any "section.key" literal of a table section), and
    // those it builds: each input's label and help, each camera and path colour.
    let en = edla::app::i18n::Lang::En.table();
    let sections = [
        "top",
        "panel",
        "summary",
        "timeline",
        "analysis",
        "montecarlo",
        "globe",
        "plots",
        "about",
        "inputs",
        "equations",
        "ascent",
        "descent",
        "stop",
        "events",
    ];
    let mut missing = Vec::new();
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/src/app");
    for f in std::fs::read_dir(dir).unwrap() {
        let path = f.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        for lit in text.split('"').skip(1).step_by(2) {
            let Some((section, rest)) = lit.split_once('.') else {
                continue;
            };
            let key_like = !rest.is_empty()
                && rest
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || "_-.".contains(c));
            if sections.contains(&section)
                && key_like
                && !lit.ends_with('.')
                && !en.contains_key(lit)
            {
                missing.push(format!("{}: {lit}", path.display()));
            }
        }
    }
    for i in edla::app::inputs::INPUTS {
        for part in ["label", "help"] {
            let k = format!("inputs.{}.{part}", i.key);
            if !en.contains_key(&k) {
                missing.push(k);
            }
        }
    }
    for c in edla::render::camera_control::CameraPreset::ALL {
        for k in [
            format!("globe.camera_{}", c.id()),
            format!("globe.camera_{}_tip", c.id()),
        ] {
            if !en.contains_key(&k) {
                missing.push(k);
            }
        }
    }
    // Every stop reason's sentence (the core's, in English for the command line too).
    for r in [
        "altitude-reached",
        "ground-impact",
        "touchdown",
        "propellant-depleted",
        "speed-reached",
        "skip-out",
        "time-limit",
        "step-limit",
        "integration-failure",
        "orbit-insertion",
        "orbit-not-reached",
        "apogee",
    ] {
        let key = format!("core.stop.{r}");
        if !en.contains_key(&key) {
            missing.push(key);
        }
    }
    for k in edla::render::plots::PlotKind::ALL {
        for part in ["title", "x", "y"] {
            let key = format!("figure.plot.{}.{part}", k.id());
            if !en.contains_key(&key) {
                missing.push(key);
            }
        }
    }
    for phase in ["upper_atmosphere", "hypersonic_entry", "descent"] {
        let key = format!("figure.phase.{phase}");
        if !en.contains_key(&key) {
            missing.push(key);
        }
    }
    for q in edla::render::path_colour::PathQuantity::ALL {
        let k = format!("globe.colour_{}", q.id());
        if !en.contains_key(&k) {
            missing.push(k);
        }
    }
    assert!(missing.is_empty(), "i18n/en.toml [app] lacks {missing:#?}");
}
