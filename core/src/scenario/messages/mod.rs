//! The English of every scenario error, by message id: one table per part of the scenario
//! format. A message's id is its key in the string tables' `[core.error]`; its `{name}`
//! placeholders are the values [`super::ScenarioError`] carries.

mod ascent;
mod descent;
mod dispersions;
mod general;
mod guidance;
mod start;
mod vehicle;

/// Every message table.
const TABLES: &[&[(&str, &str)]] = &[
    general::MESSAGES,
    start::MESSAGES,
    vehicle::MESSAGES,
    descent::MESSAGES,
    ascent::MESSAGES,
    guidance::MESSAGES,
    dispersions::MESSAGES,
];

/// Every message: (id, English template).
pub fn all() -> impl Iterator<Item = (&'static str, &'static str)> {
    TABLES.iter().flat_map(|t| t.iter().copied())
}

/// The English template of message `id`.
pub fn english(id: &str) -> Option<&'static str> {
    all().find(|(i, _)| *i == id).map(|(_, t)| t)
}

/// The placeholder names of `template` (`{name}`), sorted.
pub fn placeholders(template: &str) -> Vec<&str> {
    let mut names: Vec<&str> = template
        .match_indices('{')
        .filter_map(|(i, _)| {
            template[i + 1..]
                .find('}')
                .map(|j| &template[i + 1..i + 1 + j])
        })
        .filter(|p| !p.is_empty() && p.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'))
        .collect();
    names.sort_unstable();
    names.dedup();
    names
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sources that raise scenario errors (compiled in: the core reads no files).
    const SOURCES: &[&str] = &[
        include_str!("../approach.rs"),
        include_str!("../ascent.rs"),
        include_str!("../checks.rs"),
        include_str!("../descent.rs"),
        include_str!("../dispersions.rs"),
        include_str!("../entry_guidance.rs"),
        include_str!("../entry_guidance/aerocapture.rs"),
        include_str!("../mod.rs"),
        include_str!("../validate.rs"),
        include_str!("../vehicle_and_atmosphere.rs"),
        include_str!("../../params/mod.rs"),
    ];

    #[test]
    fn every_template_is_raised_somewhere() {
        // A message no site names is dead text (and a translation nobody reads).
        let unused: Vec<&str> = all()
            .map(|(id, _)| id)
            .filter(|id| !SOURCES.iter().any(|s| s.contains(&format!("\"{id}\""))))
            .collect();
        assert!(unused.is_empty(), "templates no source names: {unused:?}");
    }

    #[test]
    fn placeholders_are_the_braced_identifiers() {
        assert_eq!(
            placeholders("{b} and {a}, { normal = σ }, {a}"),
            ["a", "b"],
            "sorted, deduplicated, prose braces left alone"
        );
    }

    #[test]
    fn every_id_is_written_once() {
        let mut ids: Vec<&str> = all().map(|(i, _)| i).collect();
        let n = ids.len();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), n, "a message id is in two tables");
    }
}
