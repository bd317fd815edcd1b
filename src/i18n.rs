//! The languages: one table of user-facing strings per language (`i18n/en.toml`,
//! `i18n/it.toml`): the app's (`[app]`, keys without a prefix), the figure's (`[figure]`, keys
//! `figure.…`) and the core's (`[core]`, keys `core.…`); the lessons' strings are in
//! `i18n/lessons/`, for the lessons' build (the page's wasm does not carry them). The app's language is chosen in its menu or by the URL (`lang=it`);
//! the command line writes English. A string missing from a language falls back to English;
//! English has them all (the tests check it).

use std::collections::HashMap;
use std::sync::OnceLock;

/// A language of the interface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Lang {
    /// English (the default, and the fallback).
    #[default]
    En,
    /// Italian (the notes' course is taught in Turin).
    It,
}

impl Lang {
    /// Every language, in menu order.
    pub const ALL: [Lang; 2] = [Lang::En, Lang::It];

    /// The URL value and the table's file name (`en`, `it`).
    pub fn id(self) -> &'static str {
        match self {
            Lang::En => "en",
            Lang::It => "it",
        }
    }

    /// The language's own name (`English`, `Italiano`).
    pub fn name(self) -> &'static str {
        match self {
            Lang::En => "English",
            Lang::It => "Italiano",
        }
    }

    /// The language with URL value `id`.
    pub fn parse(id: &str) -> Option<Lang> {
        Self::ALL.into_iter().find(|l| l.id() == id)
    }

    fn source(self) -> &'static str {
        match self {
            Lang::En => include_str!("../i18n/en.toml"),
            Lang::It => include_str!("../i18n/it.toml"),
        }
    }

    /// The language's strings, flattened: `[app]`'s to `section.key`
    /// (`inputs.flight_path_deg.label`), `[figure]`'s and `[core]`'s to `figure.…`, `core.…`.
    pub fn table(self) -> &'static HashMap<String, String> {
        static TABLES: [OnceLock<HashMap<String, String>>; 2] = [OnceLock::new(), OnceLock::new()];
        TABLES[self as usize].get_or_init(|| {
            let mut out = HashMap::new();
            // The tables are compiled in and parsed by the tests: a broken one fails them.
            if let Ok(v) = self.source().parse::<toml::Table>() {
                for (section, prefix) in [("app", ""), ("figure", "figure"), ("core", "core")] {
                    if let Some(toml::Value::Table(t)) = v.get(section) {
                        let _ = flatten(prefix, t, &mut out);
                    }
                }
            }
            out
        })
    }
}

/// Every string of `t` under `prefix`, keyed `prefix.a.b`; a value that is not a string or a
/// table is an error naming its key (the tests read the whole files through this).
pub fn flatten(
    prefix: &str,
    t: &toml::Table,
    out: &mut HashMap<String, String>,
) -> Result<(), String> {
    for (k, v) in t {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            toml::Value::String(s) => {
                out.insert(key, s.clone());
            }
            toml::Value::Table(t) => flatten(&key, t, out)?,
            other => return Err(format!("{key} is {other:?}, not a string")),
        }
    }
    Ok(())
}

/// Shown for a string no table has (the tests keep every key in English).
pub const MISSING: &str = "⟨missing text⟩";

/// The string `key` of the `[app]` table in `lang`, in English where `lang` lacks it
/// ([`MISSING`] where English does too: a test keeps that from happening).
pub fn tr(lang: Lang, key: &str) -> &'static str {
    let (table, english): (&'static HashMap<String, String>, _) = (lang.table(), Lang::En.table());
    table
        .get(key)
        .or_else(|| english.get(key))
        .map_or(MISSING, String::as_str)
}

/// The string `key` in `lang` or in English, `None` where neither has it (for optional
/// entries such as the glossary of names).
pub fn lookup(lang: Lang, key: &str) -> Option<&'static str> {
    lang.table()
        .get(key)
        .or_else(|| Lang::En.table().get(key))
        .map(String::as_str)
}

/// A name written in a scenario (a vehicle, a stage, a parachute: `first stage`, `2 drogues`)
/// in `lang`: the `[figure.name]` glossary's entry, else the name as written. The glossary is
/// only in the translations: English names are the scenario files' own.
pub fn name_in(lang: Lang, name: &str) -> String {
    lookup(lang, &format!("figure.name.{name}")).map_or_else(|| name.to_string(), str::to_string)
}

/// The form of the equations `model_id` (`rotating`, `non-rotating`, `flat`) as the figure and
/// the app name it in `lang`.
pub fn model_in(lang: Lang, model_id: &str) -> &'static str {
    tr(lang, &format!("figure.model.{model_id}"))
}

/// The planet named in `lang` (`[figure.planet]` by its id), else its own name.
pub fn planet_in(lang: Lang, planet: &crate::sim::planet::Planet) -> &'static str {
    lookup(lang, &format!("figure.planet.{}", planet.id)).unwrap_or(planet.name)
}

/// `tr` with each `{name}` replaced by its value in `vars`.
pub fn trf(lang: Lang, key: &str, vars: &[(&str, &dyn std::fmt::Display)]) -> String {
    let mut s = tr(lang, key).to_string();
    for (name, value) in vars {
        s = s.replace(&format!("{{{name}}}"), &value.to_string());
    }
    s
}

/// `key` from `table`, else from `english`, else the key itself: the fallback rule.
pub fn translate<'a>(
    table: &'a HashMap<String, String>,
    english: &'a HashMap<String, String>,
    key: &'a str,
) -> &'a str {
    table
        .get(key)
        .or_else(|| english.get(key))
        .map_or(key, String::as_str)
}

/// The source text of a language's table (`i18n/<id>.toml`), for the tests and tools.
pub fn source_of(lang: Lang) -> &'static str {
    lang.source()
}

/// The source text of a language's lessons (`i18n/lessons/<id>.toml`: the pages' words, which
/// the app does not show), for the tests; only what calls it carries it (the page does not).
pub fn lessons_source_of(lang: Lang) -> &'static str {
    match lang {
        Lang::En => include_str!("../i18n/lessons/en.toml"),
        Lang::It => include_str!("../i18n/lessons/it.toml"),
    }
}
