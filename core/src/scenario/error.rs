//! A scenario error as the core returns it: the key it concerns, a message id and the message's
//! values, as the theory's notes are. The English of every message is the core's own (its
//! templates in [`super::messages`], for the command line, the JSON and a library user); the
//! app and the figure say it in another language from the string tables' `[core.error]`
//! (`edla::words`), with the same values.

use std::fmt;

/// A scenario error: which key, which message, with which values.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    /// Dotted key path, e.g. `vehicle.mass_kg` (or `scenario` for file-level problems).
    pub key: String,
    /// The message's id, e.g. `out_of_range` (`[core.error] <id>` in the string tables).
    pub id: &'static str,
    /// The message's values by placeholder name, written as the message shows them (a number
    /// with its precision, a list joined, a name quoted).
    pub vars: Vec<(&'static str, String)>,
}

impl ScenarioError {
    /// An error at `key` with message `id` and its values; every placeholder of the id's
    /// template must be given (checked in debug builds).
    pub(crate) fn new(
        key: impl Into<String>,
        id: &'static str,
        vars: &[(&'static str, &dyn fmt::Display)],
    ) -> Self {
        let e = Self {
            key: key.into(),
            id,
            vars: vars.iter().map(|(k, v)| (*k, v.to_string())).collect(),
        };
        debug_assert!(
            super::messages::english(id).is_some(),
            "scenario error id {id:?} has no template"
        );
        debug_assert_eq!(
            super::messages::placeholders(e.template()),
            {
                let mut names: Vec<&str> = e.vars.iter().map(|(k, _)| *k).collect();
                names.sort_unstable();
                names
            },
            "scenario error {id:?}: the values given and the template's placeholders"
        );
        e
    }

    /// The message's English template, with `{name}` placeholders.
    pub fn template(&self) -> &'static str {
        super::messages::english(self.id).unwrap_or("{detail}")
    }

    /// The value of placeholder `name`, if the message has it.
    pub fn value(&self, name: &str) -> Option<&str> {
        self.vars
            .iter()
            .find(|(k, _)| *k == name)
            .map(|(_, v)| v.as_str())
    }

    /// What is wrong, in English, with the values in (without the key).
    pub fn message(&self) -> String {
        fill(self.template(), &self.vars)
    }
}

/// `template` with each `{name}` replaced by its value in `vars`.
pub fn fill(template: &str, vars: &[(&'static str, String)]) -> String {
    let mut s = template.to_string();
    for (name, value) in vars {
        s = s.replace(&format!("{{{name}}}"), value);
    }
    s
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.key, self.message())
    }
}

impl std::error::Error for ScenarioError {}
