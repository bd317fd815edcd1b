//! The figure in Italian has no English left in its words: every text it carries (title,
//! summary, the notes under the plot titles, the legend's curves, the markers, the event lines,
//! the globe's markers, colour bar and caption, the Monte Carlo figure's) is free of the words
//! that only the English table uses. The words are found from the tables themselves, so a new
//! English string that is left untranslated, or built in the code, fails the test.

use edla::words::TheoryWords;
use std::collections::{BTreeSet, HashMap};

use edla::app::url::state_from_query;
use edla::i18n::{Lang, source_of};
use edla::render::{Figure, Theme, ThemeKind, View};
use edla::sim::PRESETS;

/// The lowercase words (letters only, three or more) of `s`; an identifier such as an input's
/// key (`flight_path_deg`) is not a word.
fn words(s: &str) -> BTreeSet<String> {
    s.split(|c: char| !(c.is_alphabetic() || c == '_'))
        .filter(|w| !w.contains('_') && w.chars().count() >= 3)
        .map(str::to_lowercase)
        .collect()
}

/// The words of the figure's and the core's strings (but its scenario errors) in `lang`'s table (the glossary of names
/// included: its English keys are not English-only words of the figure).
fn table_words(lang: Lang) -> BTreeSet<String> {
    let table: toml::Table = source_of(lang).parse().unwrap();
    let mut flat = HashMap::new();
    edla::i18n::flatten("", &table, &mut flat).unwrap();
    flat.iter()
        // The scenario errors (`core.error.`) quote the file's English values (`model =
        // "rotating"`) and are not the figure's words.
        .filter(|(k, _)| {
            (k.starts_with("figure.") || k.starts_with("core.")) && !k.starts_with("core.error.")
        })
        .flat_map(|(k, v)| {
            let mut w = words(v);
            if let Some(name) = k.strip_prefix("figure.name.") {
                w.extend(words(name));
            }
            w
        })
        .collect()
}

/// Every text the figure carries.
fn texts(fig: &Figure) -> Vec<String> {
    let mut out = vec![fig.title.clone(), fig.summary.clone(), fig.caption()];
    for p in &fig.plots {
        out.extend(p.note.clone());
        out.extend(p.curves.iter().map(|c| c.label.clone()));
        out.extend(p.markers.iter().map(|m| m.label.clone()));
        out.extend(p.events.iter().map(|(_, l)| l.clone()));
    }
    out.extend(fig.scene.markers.iter().map(|m| m.label.clone()));
    out.extend(fig.scene.colour_bar.iter().map(|(l, _, _)| l.clone()));
    out
}

fn english_only() -> BTreeSet<String> {
    let (en, it) = (table_words(Lang::En), table_words(Lang::It));
    let only: BTreeSet<String> = en.difference(&it).cloned().collect();
    // The test has teeth: the words an untranslated figure would show are in the set.
    for w in [
        "peak",
        "touchdown",
        "orbit",
        "rotating",
        "closed",
        "burnout",
        "opens",
    ] {
        assert!(only.contains(w), "{w:?} should be an English-only word");
    }
    only
}

fn leftovers(fig: &Figure, only: &BTreeSet<String>) -> Vec<String> {
    texts(fig)
        .into_iter()
        .filter(|t| words(t).iter().any(|w| only.contains(w)))
        .collect()
}

#[test]
fn no_english_word_is_left_in_any_presets_italian_figure() {
    let only = english_only();
    let mut found = Vec::new();
    for p in PRESETS {
        // The overlays of the other models, the closed form, the trajectory coloured.
        for extra in ["models=1&theory=1&colour=speed", "glide=1"] {
            let st = state_from_query(&format!("preset={}&lang=it&{extra}", p.id));
            assert!(st.notices.is_empty(), "{}: {:?}", p.id, st.notices);
            let bad = leftovers(&st.figure, &only);
            found.extend(bad.into_iter().map(|t| format!("{} ({extra}): {t}", p.id)));
        }
    }
    assert!(
        found.is_empty(),
        "English in the Italian figures:\n{}",
        found.join("\n")
    );
}

#[test]
fn the_english_figure_does_use_those_words() {
    // The same check on the English figure finds them: what the test looks for is there to see.
    let only = english_only();
    let st = state_from_query("preset=apollo&models=1&theory=1");
    assert!(!leftovers(&st.figure, &only).is_empty());
}

#[test]
fn no_english_word_is_left_in_the_italian_monte_carlo_figure() {
    use edla::sim::dispersion::{Dispersions, MonteCarlo};
    let only = english_only();
    let sc = edla::sim::preset("fire-ii").unwrap().scenario();
    let mut d = Dispersions::default_for(&sc);
    d.runs = 40;
    let mc = MonteCarlo::new(&sc, d);
    let results = mc.runs(0..40);
    let fig = |lang| {
        Figure::monte_carlo(
            &sc.run(),
            &mc,
            &results,
            &[],
            View::All,
            Theme::new(ThemeKind::Light),
            lang,
        )
    };
    let bad = leftovers(&fig(Lang::It), &only);
    assert!(
        bad.is_empty(),
        "English in the Italian Monte Carlo figure: {bad:#?}"
    );
    assert!(!leftovers(&fig(Lang::En), &only).is_empty());
}

#[test]
fn the_theory_panel_speaks_italian_for_every_preset() {
    use edla::sim::theory::report::TheoryReport;
    let only = english_only();
    let en = Lang::En.table();
    let mut found = Vec::new();
    let mut notes = 0;
    for p in PRESETS {
        let rep = TheoryReport::of(&p.scenario().run());
        let mut texts = rep.notes_in(Lang::It);
        notes += texts.len();
        texts.push(rep.label_in(Lang::It).to_string());
        texts.push(rep.assumptions_in(Lang::It).to_string());
        for t in texts {
            if words(&t).iter().any(|w| only.contains(w)) {
                found.push(format!("{}: {t}", p.id));
            }
        }
        for r in &rep.rows {
            let key = format!("analysis.row.{}", r.quantity);
            assert!(en.contains_key(&key), "i18n/en.toml lacks {key}");
        }
    }
    assert!(
        notes >= 10,
        "only {notes} notes: the check would see little"
    );
    assert!(
        found.is_empty(),
        "English in the Italian theory panel:\n{}",
        found.join("\n")
    );
}
