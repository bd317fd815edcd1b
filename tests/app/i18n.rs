//! The string tables (`i18n/<lang>.toml`, and the lessons' `i18n/lessons/<lang>.toml`): all parse, Italian has no key English lacks and
//! lacks none of English's (a missing one would fall back to English, which the fallback test
//! shows), every string a lesson names exists, and a `{name}` placeholder in English is in the
//! translation too.

use std::collections::{BTreeMap, HashMap};

use edla::app::i18n::{Lang, source_of, tr, translate};
use edla::app::lessons::{Block, Manifest};
use edla::i18n::lessons_source_of;

/// Every string of a table, flattened to `a.b.c` (a value that is not a string fails).
fn strings(lang: Lang) -> BTreeMap<String, String> {
    let mut out = HashMap::new();
    for (file, source) in [
        (format!("i18n/{}.toml", lang.id()), source_of(lang)),
        (
            format!("i18n/lessons/{}.toml", lang.id()),
            lessons_source_of(lang),
        ),
    ] {
        let table: toml::Table = source.parse().unwrap_or_else(|e| panic!("{file}: {e}"));
        edla::i18n::flatten("", &table, &mut out).unwrap_or_else(|e| panic!("{file}: {e}"));
    }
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
    // The glossary of the presets' names is only in the translations (English names are the
    // scenario files' own); `the_glossary_names_only_what_the_presets_write` checks it.
    let extra: Vec<_> = it
        .keys()
        .filter(|k| {
            !en.contains_key(*k)
                && !k.starts_with("figure.name.")
                && !k.starts_with("app.preset.")
                && !k.starts_with("core.error.")
        })
        .collect();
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

/// The core's scenario errors have their English in the core (`core/src/scenario/messages/`);
/// Italian has each of them, with the same placeholders, and none the core lacks.
#[test]
fn every_core_error_is_in_italian_with_its_placeholders() {
    use edla::sim::scenario::messages;
    let it = strings(Lang::It);
    let mut missing = Vec::new();
    for (id, english) in messages::all() {
        let key = format!("core.error.{id}");
        match it.get(&key) {
            Some(t) => assert_eq!(placeholders(english), placeholders(t), "{key}"),
            None => missing.push(key),
        }
    }
    assert!(missing.is_empty(), "it.toml lacks: {missing:?}");
    let stray: Vec<_> = it
        .keys()
        .filter_map(|k| k.strip_prefix("core.error."))
        .filter(|id| messages::english(id).is_none())
        .collect();
    assert!(
        stray.is_empty(),
        "it.toml has errors the core lacks: {stray:?}"
    );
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
        "figure",
        "core",
    ];
    let mut missing = Vec::new();
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/src");
    let mut files = Vec::new();
    let mut dirs = vec![std::path::PathBuf::from(root)];
    while let Some(d) = dirs.pop() {
        for f in std::fs::read_dir(d).unwrap() {
            let path = f.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                files.push(path);
            }
        }
    }
    assert!(files.len() > 50, "the source files were not found");
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        for lit in text.split('"').skip(1).step_by(2) {
            let Some((section, rest)) = lit.split_once('.') else {
                continue;
            };
            let key_like = !rest.is_empty()
                && rest
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || "_-.".contains(c));
            // Outside the app a dotted literal may be a scenario's field (`descent.engine`):
            // there only the figure's and the core's tables are looked for.
            let in_app = path.components().any(|c| c.as_os_str() == "app");
            if (sections.contains(&section) && (in_app || ["figure", "core"].contains(&section)))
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
    for r in edla::sim::StopReason::IDS {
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
        let mut keys = vec![format!("globe.colour_{}", q.id())];
        if q != edla::render::path_colour::PathQuantity::Plain {
            keys.push(format!("figure.colour.{}", q.id()));
        }
        missing.extend(keys.into_iter().filter(|k| !en.contains_key(k)));
    }
    // The names the figure builds from an identifier.
    let mut built: Vec<String> = edla::sim::world::PlanetModel::ALL
        .iter()
        .map(|m| format!("figure.model.{}", m.id()))
        .collect();
    built.extend(
        edla::sim::planet::PLANETS
            .iter()
            .map(|p| format!("figure.planet.{}", p.id)),
    );
    built.extend(
        [
            "ideal", "pressure", "gravity", "drag", "steering", "achieved",
        ]
        .iter()
        .map(|b| format!("figure.waterfall.{b}")),
    );
    built.extend(
        ["gravity-turn", "constant-thrust", "apollo"]
            .iter()
            .map(|g| format!("figure.guidance.{g}")),
    );
    built.extend(
        edla::sim::trajectory::EventKind::ALL
            .iter()
            .map(|e| format!("event.{}", e.id())),
    );
    missing.extend(built.into_iter().filter(|k| !en.contains_key(k)));
    assert!(missing.is_empty(), "i18n/en.toml [app] lacks {missing:#?}");
}

/// Every `name = "…"` string of a scenario file, at any depth.
fn names_in(v: &toml::Value, out: &mut Vec<String>) {
    match v {
        toml::Value::Table(t) => {
            for (k, x) in t {
                match (k.as_str(), x) {
                    ("name", toml::Value::String(s)) => out.push(s.clone()),
                    _ => names_in(x, out),
                }
            }
        }
        toml::Value::Array(a) => a.iter().for_each(|x| names_in(x, out)),
        _ => {}
    }
}

#[test]
fn the_glossary_names_only_what_the_presets_write() {
    let mut names = Vec::new();
    for p in edla::sim::PRESETS {
        let t: toml::Table = p.toml.parse().unwrap();
        names_in(&toml::Value::Table(t), &mut names);
    }
    assert!(names.len() > 30, "the presets' names were not found");
    let it = strings(Lang::It);
    let glossary: Vec<&str> = it
        .keys()
        .filter_map(|k| k.strip_prefix("figure.name."))
        .collect();
    assert!(!glossary.is_empty());
    for g in &glossary {
        assert!(
            names.iter().any(|n| n == g),
            "it.toml [figure.name] translates {g:?}, which no preset writes"
        );
    }
    // The generic words of the presets' stages and parachutes are translated.
    for n in ["first stage", "second stage", "main", "drogue", "3 mains"] {
        assert!(glossary.contains(&n), "[figure.name] lacks {n:?}");
        assert_ne!(edla::i18n::name_in(Lang::It, n), n);
    }
    assert_eq!(edla::i18n::name_in(Lang::It, "Hayabusa"), "Hayabusa");
    // Every preset's description is translated, and only the presets'.
    let described: Vec<&str> = it
        .keys()
        .filter_map(|k| k.strip_prefix("app.preset."))
        .collect();
    let ids: Vec<&str> = edla::sim::PRESETS.iter().map(|p| p.id).collect();
    for d in &described {
        assert!(
            ids.contains(d),
            "it.toml [app.preset] describes {d:?}, no preset"
        );
    }
    for id in &ids {
        assert!(described.contains(id), "it.toml [app.preset] lacks {id:?}");
    }
    assert_eq!(edla::i18n::name_in(Lang::En, "first stage"), "first stage");
}

#[test]
fn a_links_notices_are_in_the_links_language() {
    use edla::app::url::state_from_query;
    // `lang=` may stand anywhere in the link: the notices before it are in its language too.
    let q = "flight_path_deg=-95&view=map&fuel=3&lang=it";
    let it = state_from_query(q).notices;
    let en = state_from_query(&q.replace("lang=it", "lang=en")).notices;
    assert_eq!(it.len(), 3, "{it:?}");
    assert_eq!(en.len(), 3, "{en:?}");
    assert!(
        it[0].starts_with("flight_path_deg = -95: fuori intervallo: ammesso ["),
        "{}",
        it[0]
    );
    assert!(it[0].ends_with("; ignorato"), "{}", it[0]);
    assert!(en[0].contains("out of range: allowed ["), "{}", en[0]);
    assert_eq!(it[1], "view=\"map\": ammessi: globe, plots, all; ignorato");
    assert!(
        it[2].starts_with("fuel: parametro sconosciuto (ammessi: "),
        "{}",
        it[2]
    );
    // The range itself is the same in both.
    let range = |s: &str| s[s.find('[').unwrap()..=s.find(']').unwrap()].to_string();
    assert_eq!(range(&it[0]), range(&en[0]));
}

#[test]
fn every_tooltip_of_the_parameter_table_is_in_both_languages() {
    // The core's table names its tooltips by key; the words are the app's.
    let (en, it) = (strings(Lang::En), strings(Lang::It));
    let mut rows = 0;
    for p in edla::sim::params::PARAMS {
        if let Some(k) = p.tooltip {
            rows += 1;
            // The app's strings are the `[app]` table's, named without its prefix.
            let full = format!("app.{k}");
            assert!(
                en.contains_key(&full),
                "{}: i18n/en.toml lacks {full}",
                p.key
            );
            assert!(
                it.contains_key(&full),
                "{}: i18n/it.toml lacks {full}",
                p.key
            );
        }
    }
    // Every app input has a row with a tooltip.
    assert_eq!(rows, edla::app::inputs::INPUTS.len());
}
