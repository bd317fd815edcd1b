//! The core's message keys put into words. The core (`edla-core`) returns keys with their
//! values (a stop reason's `core.stop.<id>`, a theory note's `core.theory.<key>`, a range
//! error's value and range, what a compared run is); this module says them in English or
//! Italian from the string tables ([`crate::i18n`]), for the command line, the figure and the
//! app. The command line and the JSON documents speak English.

use serde::Serialize;

use crate::i18n::{Lang, model_in, tr, trf};
use crate::sim::compare::{Comparison, ComparisonKind, Outcome, RunLabel};
use crate::sim::scenario::ScenarioError;
use crate::sim::scenario::error::fill;
use crate::sim::theory::fit::ExponentialFit;
use crate::sim::theory::report::{ClosedForm, Note, TheoryReport, TheoryRow};
use crate::sim::trajectory::{StopReason, Trajectory};

/// A stop reason in words.
pub trait StopReasonWords {
    /// A sentence for people, in English.
    fn describe(&self) -> String {
        self.describe_in(Lang::En)
    }
    /// A sentence for people in `lang` (`i18n/<lang>.toml`, `[core.stop]`).
    fn describe_in(&self, lang: Lang) -> String;
}

impl StopReasonWords for StopReason {
    fn describe_in(&self, lang: Lang) -> String {
        let key = self.message_key();
        match self.detail() {
            Some(m) => trf(lang, &key, &[("detail", &m)]),
            None => tr(lang, &key).to_string(),
        }
    }
}

/// A scenario error in words.
pub trait ScenarioErrorWords {
    /// The error in `lang`: its key, then its message `[core.error] <id>` with its values; in
    /// English the core's own words (its message templates), and so where a language lacks one.
    fn describe_in(&self, lang: Lang) -> String;
}

impl ScenarioErrorWords for ScenarioError {
    fn describe_in(&self, lang: Lang) -> String {
        match lang.table().get(&format!("core.error.{}", self.id)) {
            Some(template) => format!("{}: {}", self.key, fill(template, &self.vars)),
            None => self.to_string(),
        }
    }
}

/// A theory note in words.
pub trait NoteWords {
    /// The note in `lang`: its sentence `[core.theory] key` with its values, and the ranges
    /// the run left listed after `[core.theory] outside`.
    fn text_in(&self, lang: Lang) -> String;
}

impl NoteWords for Note {
    fn text_in(&self, lang: Lang) -> String {
        let outside = if self.outside.is_empty() {
            String::new()
        } else {
            let list: Vec<String> = self.outside.iter().map(|n| n.text_in(lang)).collect();
            trf(lang, "core.theory.outside", &[("list", &list.join(", "))])
        };
        let mut vars: Vec<(&str, &dyn std::fmt::Display)> =
            self.vars.iter().map(|(k, v)| (*k, v as _)).collect();
        vars.push(("outside", &outside));
        trf(lang, &format!("core.theory.{}", self.key), &vars)
    }
}

/// The theory report in words.
pub trait TheoryWords {
    /// The remarks in `lang`.
    fn notes_in(&self, lang: Lang) -> Vec<String>;
    /// What the closed form assumes, in `lang` (empty without one).
    fn assumptions_in(&self, lang: Lang) -> &'static str;
    /// The closed form's short name in `lang` (Allen–Eggers, equilibrium glide).
    fn label_in(&self, lang: Lang) -> &'static str;
    /// The closed form's short name in English, for plot legends.
    fn label(&self) -> &'static str {
        self.label_in(Lang::En)
    }
}

impl TheoryWords for TheoryReport {
    fn notes_in(&self, lang: Lang) -> Vec<String> {
        self.notes.iter().map(|n| n.text_in(lang)).collect()
    }

    fn assumptions_in(&self, lang: Lang) -> &'static str {
        match self.regime {
            "ballistic" => tr(lang, "core.theory.assumes_ballistic"),
            "equilibrium-glide" => tr(lang, "core.theory.assumes_glide"),
            _ => "",
        }
    }

    fn label_in(&self, lang: Lang) -> &'static str {
        tr(
            lang,
            match self.regime {
                "ballistic" => "figure.theory.allen_eggers",
                "equilibrium-glide" => "figure.theory.equilibrium_glide",
                _ => "figure.theory.none",
            },
        )
    }
}

/// The document of `edla theory --json`: the report with its assumptions and notes in English
/// (the fields in the order the report had them when it carried its words).
#[derive(Serialize)]
pub struct TheoryJson<'a> {
    regime: &'static str,
    source: &'static str,
    assumptions: &'static str,
    fit: &'a Option<ExponentialFit>,
    closed_form: &'a Option<ClosedForm>,
    rows: &'a [TheoryRow],
    notes: Vec<String>,
}

impl<'a> TheoryJson<'a> {
    /// The report's document.
    pub fn of(rep: &'a TheoryReport) -> Self {
        Self {
            regime: rep.regime,
            source: rep.source,
            assumptions: rep.assumptions_in(Lang::En),
            fit: &rep.fit,
            closed_form: &rep.closed_form,
            rows: &rep.rows,
            notes: rep.notes_in(Lang::En),
        }
    }
}

/// The summary as the JSON document of `edla simulate --json`: the core's numbers and keys,
/// with `stop_detail`, the stop reason's English sentence.
pub fn summary_json(traj: &Trajectory) -> serde_json::Value {
    let mut doc = traj.summary_json();
    if let serde_json::Value::Object(d) = &mut doc {
        d.insert(
            "stop_detail".into(),
            serde_json::Value::String(traj.stop_reason.describe()),
        );
    }
    doc
}

/// The name of the run flown at L/D `ld` with the lift up, in `lang`: ballistic at 0, else
/// gliding.
pub fn counterpart_label(lang: Lang, ld: f64) -> String {
    if ld == 0.0 {
        tr(lang, "figure.ballistic_run").to_string()
    } else {
        trf(lang, "figure.gliding_run", &[("ld", &ld)])
    }
}

/// What a compared run is, in `lang`: a model's id (`rotating`, the overlays' and the
/// comparison JSON's label) in English, its name in another language; a counterpart's name.
pub fn run_label_in(lang: Lang, label: &RunLabel) -> String {
    match label {
        RunLabel::Model(m) if lang == Lang::En => m.id().to_string(),
        RunLabel::Model(m) => model_in(lang, m.id()).to_string(),
        RunLabel::Lift { lift_to_drag } => counterpart_label(lang, *lift_to_drag),
    }
}

/// An overlay's label (a model's id, or a counterpart's English label) in `lang`; any other
/// label as it is.
pub fn overlay_label_in(lang: Lang, label: &str) -> String {
    if let Some(m) = crate::sim::world::PlanetModel::by_id(label) {
        return model_in(lang, m.id()).to_string();
    }
    for ld in [0.0, crate::sim::compare::COUNTERPART_LIFT_TO_DRAG] {
        if label == counterpart_label(Lang::En, ld) {
            return counterpart_label(lang, ld);
        }
    }
    label.to_string()
}

/// What a comparison compares, in English (the command line's title and the JSON's).
pub fn comparison_title(kind: ComparisonKind) -> &'static str {
    match kind {
        ComparisonKind::Models => {
            "the lecture notes' particular cases (1.4): rotating, non-rotating, flat"
        }
        ComparisonKind::GlideVsBallistic => {
            "gliding against ballistic entry (2.8): same vehicle, same entry state"
        }
    }
}

/// A comparison's outcomes, each run named in English.
pub fn comparison_outcomes(cmp: &Comparison) -> Vec<Outcome> {
    cmp.outcomes(|l| run_label_in(Lang::En, l))
}

/// The comparison as JSON (`edla compare --json`): outcomes and percent differences from the
/// first run.
pub fn comparison_json(cmp: &Comparison) -> serde_json::Value {
    let o = comparison_outcomes(cmp);
    let reference = o[0].clone();
    serde_json::json!({
        "comparison": comparison_title(cmp.kind),
        "reference": reference.label,
        "runs": o.iter().map(|x| serde_json::json!({
            "label": x.label,
            "outcome": x,
            "difference_percent": x.differences_percent(&reference)
                .into_iter()
                .map(|(k, v)| (k.to_string(), serde_json::json!(v)))
                .collect::<serde_json::Map<_, _>>(),
        })).collect::<Vec<_>>(),
    })
}

/// Text as one printed line: control characters (a newline in a file name given on the
/// command line, or in a page address's parameter) written as escapes.
pub fn one_line(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}
