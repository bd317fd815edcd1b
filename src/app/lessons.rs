//! The lessons' manifest (`web/lessons/lessons.toml`): one page per section of the notes, each
//! a sequence of text, equations, embedded simulators (URL states of the app) and
//! predict-then-check tasks. The web build (`web/lessons/build.mjs`) writes the pages from it;
//! `edla figures --lessons` renders its simulators; [`Manifest::check`] says what in it is
//! wrong (an unknown key, a URL state the app would correct, a task on a simulator that is not
//! there), so a broken lesson fails the tests, not a student.

use serde::Deserialize;

use super::page_api as api;
use super::state::AppState;
use super::url::state_from_query;

/// The manifest's text, compiled in.
pub const MANIFEST_TOML: &str = include_str!("../../web/lessons/lessons.toml");

/// All lessons, in course order.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// The lessons.
    pub lesson: Vec<Lesson>,
}

/// One lesson page.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lesson {
    /// Page id (file name, and the key of its strings table in `i18n/<lang>.toml`).
    pub id: String,
    /// The section of the notes it follows (`2.6`).
    pub section: String,
    /// The page, in order.
    pub content: Vec<Block>,
    /// Its embedded simulators.
    #[serde(default)]
    pub sim: Vec<Sim>,
    /// Its tasks.
    #[serde(default)]
    pub task: Vec<Task>,
}

/// One block of a page.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "lowercase")]
pub enum Block {
    /// A paragraph: the key of a string in the lesson's table.
    Text(String),
    /// A displayed equation, in TeX.
    Eq(String),
    /// An embedded simulator, by id.
    Sim(String),
    /// A task, by id.
    Task(String),
}

/// An embedded simulator: the app at a URL state.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sim {
    /// Id within the lesson (the figure is `<lesson>-<id>.png`).
    pub id: String,
    /// The app's query string (`preset=fire-ii&view=plots`).
    pub query: String,
    /// The string key of its caption.
    pub title: String,
}

/// A predict-then-check task: predict `output` with the inputs at the values in `when`, then
/// move the sliders there and compare.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Task {
    /// Id within the lesson (its prompt is the string `task_<id>`).
    pub id: String,
    /// The simulator it uses.
    pub sim: String,
    /// The inputs the student moves (URL keys) and where to: a number in the input's unit, or
    /// a word for `model` and `planet`.
    pub when: std::collections::BTreeMap<String, Setting>,
    /// What to predict (an API output key).
    pub output: String,
    /// A prediction within this many percent of the simulator's value is good.
    pub good_percent: f64,
}

/// Where a task puts an input: a number, or a word (`model = "flat"`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Setting {
    /// A number in the input's unit.
    Number(f64),
    /// A word (`model`, `planet`).
    Text(String),
}

impl Setting {
    /// As the page API's value.
    pub fn value(&self) -> api::Value {
        match self {
            Setting::Number(x) => api::Value::Number(*x),
            Setting::Text(t) => api::Value::Text(t.clone()),
        }
    }
}

impl std::fmt::Display for Setting {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Setting::Number(x) => write!(f, "{x}"),
            Setting::Text(t) => write!(f, "{t:?}"),
        }
    }
}

impl Lesson {
    /// Where task `t`'s answer is defined: its simulator's URL state with the task's inputs
    /// set (what the page's "set the simulator for me" does), and the sets refused; `None`
    /// when the lesson has no such simulator.
    pub fn state_for(&self, t: &Task) -> Option<(AppState, Vec<String>)> {
        let mut st = state_from_query(&self.sim_of(t)?.query);
        let refused = t
            .when
            .iter()
            .filter_map(|(key, at)| api::set_value(&mut st, key, &at.value()).err())
            .collect();
        Some((st, refused))
    }

    /// The simulator a task uses.
    pub fn sim_of(&self, t: &Task) -> Option<&Sim> {
        self.sim.iter().find(|s| s.id == t.sim)
    }
}

impl Manifest {
    /// The compiled-in manifest.
    pub fn load() -> Result<Self, String> {
        toml::from_str(MANIFEST_TOML).map_err(|e| format!("web/lessons/lessons.toml: {e}"))
    }

    /// Everything wrong with the manifest, one line each (empty when it is sound).
    pub fn check(&self) -> Vec<String> {
        let mut errors = Vec::new();
        let mut ids = std::collections::HashSet::new();
        for l in &self.lesson {
            let at = |what: &str| format!("lesson {}: {what}", l.id);
            if !ids.insert(&l.id) {
                errors.push(at("the id is used twice"));
            }
            for s in &l.sim {
                let st = state_from_query(&s.query);
                for n in &st.notices {
                    errors.push(at(&format!("sim {}: {n}", s.id)));
                }
            }
            for b in &l.content {
                match b {
                    Block::Sim(id) if !l.sim.iter().any(|s| &s.id == id) => errors.push(at(
                        &format!("content names sim {id:?}, which is not defined"),
                    )),
                    Block::Task(id) if !l.task.iter().any(|t| &t.id == id) => errors.push(at(
                        &format!("content names task {id:?}, which is not defined"),
                    )),
                    _ => {}
                }
            }
            for t in &l.task {
                errors.extend(self.check_task(l, t).into_iter().map(|e| at(&e)));
            }
        }
        errors
    }

    fn check_task(&self, l: &Lesson, t: &Task) -> Vec<String> {
        let mut errors = Vec::new();
        let Some((st, refused)) = l.state_for(t) else {
            return vec![format!("task {}: no sim {:?}", t.id, t.sim)];
        };
        if t.when.is_empty() {
            errors.push(format!("task {}: `when` names no input", t.id));
        }
        if !(t.good_percent > 0.0 && t.good_percent <= 100.0) {
            errors.push(format!("task {}: good_percent must be in (0, 100]", t.id));
        }
        // The answer must exist where the student is sent: fly it (a set refused names its key
        // and what it allows: an input out of range, a word for a slider, a number for a model).
        errors.extend(refused.into_iter().map(|e| format!("task {}: {e}", t.id)));
        let place = t
            .when
            .iter()
            .map(|(k, v)| format!("{k} = {v}"))
            .collect::<Vec<_>>()
            .join(", ");
        if let Err(e) = api::get(&st, &t.output) {
            errors.push(format!("task {}: at {place}: {e}", t.id));
        }
        if let Some(e) = &st.error {
            errors.push(format!("task {}: at {place}: {e}", t.id));
        }
        errors
    }

    /// Every simulator of every lesson as (figure name `<lesson>-<sim>`, query).
    pub fn figures(&self) -> Vec<(String, String)> {
        self.lesson
            .iter()
            .flat_map(|l| {
                l.sim
                    .iter()
                    .map(move |s| (format!("{}-{}", l.id, s.id), s.query.clone()))
            })
            .collect()
    }
}
