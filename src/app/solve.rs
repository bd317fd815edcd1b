//! "Solve for" beside the sliders: the value of one input (a slider) that gives one output of
//! the run (a page-API output, e.g. `peak_deceleration_g`) a target value, found by the core's
//! targeting search (Newton's method, a forward-difference derivative, the step kept inside the
//! slider's range and halved until the miss falls: `edla target`'s), one flight per step so
//! that the student watches the curves converge; the result in words, or the closest run when
//! the target is out of reach. `solve=INPUT,OUTPUT,VALUE` in the address.

use egui::RichText;
use web_time::Instant;

use super::i18n::{Lang, tr, trf};
use super::inputs::Input;
use super::page_api::OUTPUTS;
use super::state::AppState;
use crate::sim::targeting::{Problem, Search, Stop};

/// How close the output must come, relative to its target (absolute under 1): the command
/// line's default.
pub const TOLERANCE: f64 = crate::sim::targeting::DEFAULT_TOLERANCE;
/// The most Newton iterations: the command line's default.
pub const MAX_ITERATIONS: usize = crate::sim::targeting::DEFAULT_MAX_ITERATIONS;

/// What to solve for: an input, an output and its target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveRequest {
    /// The input moved (a slider).
    pub input: Input,
    /// The output's page-API key (`peak_deceleration_g`).
    pub output: &'static str,
    /// The output's target, in its unit.
    pub target: f64,
}

impl Default for SolveRequest {
    /// The flight-path angle for a peak deceleration of 8 g (the lessons' example).
    fn default() -> Self {
        Self {
            input: Input::FlightPath,
            output: "peak_deceleration_g",
            target: 8.0,
        }
    }
}

impl SolveRequest {
    /// `INPUT,OUTPUT,VALUE` (the address's `solve=`), checked: the input and the output by name,
    /// the value a finite number; the error, in `lang`, says what is allowed.
    pub fn parse(text: &str, lang: Lang) -> Result<Self, String> {
        let bad = || trf(lang, "solve.bad_request", &[("text", &text)]);
        let mut parts = text.split(',');
        let (Some(i), Some(o), Some(v), None) =
            (parts.next(), parts.next(), parts.next(), parts.next())
        else {
            return Err(bad());
        };
        let input = Input::by_key(i.trim()).ok_or_else(bad)?;
        let output = OUTPUTS
            .iter()
            .find(|s| s.key == o.trim())
            .map(|s| s.key)
            .ok_or_else(bad)?;
        let target: f64 = v
            .trim()
            .parse()
            .ok()
            .filter(|x: &f64| x.is_finite())
            .ok_or_else(bad)?;
        Ok(Self {
            input,
            output,
            target,
        })
    }

    /// The address's form, `INPUT,OUTPUT,VALUE`.
    pub fn query_value(&self) -> String {
        format!("{},{},{}", self.input.spec().key, self.output, self.target)
    }
}

/// How a search ended.
#[derive(Debug, Clone, PartialEq)]
pub enum SolveOutcome {
    /// The output within the tolerance of its target at `value`.
    Solved {
        /// The input's value found.
        value: f64,
        /// The output there.
        output: f64,
    },
    /// Out of reach: the closest run found, at `value` (a bound of the slider, or where no step
    /// helped).
    OutOfReach {
        /// The input's value of the closest run.
        value: f64,
        /// The output there.
        output: f64,
    },
    /// A run of the search failed (the message, in the app's language).
    Failed(String),
}

/// A search in progress or done.
#[derive(Debug, Clone)]
pub struct SolveRun {
    /// What is solved for.
    pub request: SolveRequest,
    search: Search,
    /// The input's value before the search (restored on cancel).
    start_value: f64,
    /// How it ended, once it has.
    pub outcome: Option<SolveOutcome>,
}

impl SolveRun {
    /// Iterations accepted and flights flown so far.
    pub fn progress(&self) -> (usize, usize) {
        (
            self.search.iterations().len().saturating_sub(1),
            self.search.flights(),
        )
    }
}

fn output_value(st: &AppState, key: &str) -> Option<f64> {
    OUTPUTS
        .iter()
        .find(|o| o.key == key)
        .and_then(|o| o.value_of(st))
        .filter(|v| v.is_finite())
}

impl AppState {
    /// Starts solving for `req` from the input's current value; the error (in the app's
    /// language) says why the current run cannot be searched (an input it does not use, an
    /// output it has not).
    pub fn start_solve(&mut self, req: SolveRequest) -> Result<(), String> {
        let l = self.lang;
        if !req.input.applies(&self.scenario) {
            return Err(trf(l, "solve.no_input", &[("input", &req.input.label(l))]));
        }
        if output_value(self, req.output).is_none() {
            return Err(trf(l, "solve.no_output", &[("output", &req.output)]));
        }
        let s = req.input.spec();
        let problem = Problem {
            lo: vec![s.min],
            hi: vec![s.max],
            targets: vec![req.target],
            tolerances: vec![TOLERANCE * req.target.abs().max(1.0)],
            max_iterations: MAX_ITERATIONS,
        };
        let x0 = self.input(req.input);
        self.solve = Some(SolveRun {
            request: req,
            search: Search::new(&[x0], problem),
            start_value: x0,
            outcome: None,
        });
        Ok(())
    }

    /// Whether a search is under way.
    pub fn solve_under_way(&self) -> bool {
        self.solve.as_ref().is_some_and(|r| r.outcome.is_none())
    }

    /// Flies the search's next points for up to `budget_ms` (one at least); each is the
    /// current run while it flies. Returns whether work remains.
    pub fn step_solve(&mut self, budget_ms: f64) -> bool {
        let t0 = Instant::now();
        loop {
            let Some(run) = self.solve.as_ref().filter(|r| r.outcome.is_none()) else {
                return false;
            };
            let req = run.request;
            let Some(x) = run.search.next() else {
                self.finish_solve();
                return false;
            };
            self.set_input(req.input, x[0]);
            self.resimulate(false);
            let y = match (&self.error, output_value(self, req.output)) {
                (None, Some(y)) => y,
                (Some(e), _) => {
                    let e = e.clone();
                    self.fail_solve(e);
                    return false;
                }
                (None, None) => {
                    let l = self.lang;
                    let e = trf(l, "solve.no_output", &[("output", &req.output)]);
                    self.fail_solve(e);
                    return false;
                }
            };
            if let Some(run) = self.solve.as_mut() {
                run.search.tell(vec![y]);
            }
            if t0.elapsed().as_secs_f64() * 1e3 >= budget_ms {
                return true;
            }
        }
    }

    /// Stops the search and puts the input back where it was.
    pub fn cancel_solve(&mut self) {
        if let Some(run) = self.solve.take() {
            self.set_input(run.request.input, run.start_value);
            self.resimulate(false);
        }
    }

    fn fail_solve(&mut self, message: String) {
        if let Some(run) = self.solve.as_mut() {
            let start = run.start_value;
            let input = run.request.input;
            run.outcome = Some(SolveOutcome::Failed(message));
            self.set_input(input, start);
            self.resimulate(false);
        }
    }

    /// The search done: the input at the closest point found, flown as the current run.
    fn finish_solve(&mut self) {
        let Some(run) = self.solve.as_ref() else {
            return;
        };
        let Some(sol) = run.search.solution() else {
            return;
        };
        let req = run.request;
        let best = sol.best().clone();
        self.set_input(req.input, best.x[0]);
        self.resimulate(false);
        let outcome = match sol.stop {
            Stop::Converged => SolveOutcome::Solved {
                value: best.x[0],
                output: best.y[0],
            },
            Stop::Stalled | Stop::IterationLimit => SolveOutcome::OutOfReach {
                value: best.x[0],
                output: best.y[0],
            },
        };
        if let Some(run) = self.solve.as_mut() {
            run.outcome = Some(outcome);
        }
    }
}

/// The panel's section: the input and the output chosen, the target, the button; progress
/// while the search flies; the result in words.
pub fn solve_panel(ui: &mut egui::Ui, st: &mut AppState) {
    let l = st.lang;
    ui.add_space(6.0);
    ui.label(RichText::new(tr(l, "solve.title")).strong())
        .on_hover_text(tr(l, "solve.title_tip"));
    if st.solve_under_way() {
        if let Some(run) = &st.solve {
            let (it, flights) = run.progress();
            ui.label(trf(
                l,
                "solve.progress",
                &[("iterations", &it), ("flights", &flights)],
            ));
        }
        if ui
            .button(tr(l, "solve.cancel"))
            .on_hover_text(tr(l, "solve.cancel_tip"))
            .clicked()
        {
            st.cancel_solve();
        }
        return;
    }
    let mut req = st.solve_request;
    let inputs: Vec<Input> = Input::ALL
        .into_iter()
        .filter(|i| i.applies(&st.scenario))
        .collect();
    if !inputs.contains(&req.input)
        && let Some(first) = inputs.first()
    {
        req.input = *first;
    }
    ui.horizontal(|ui| {
        ui.label(tr(l, "solve.vary"));
        egui::ComboBox::from_id_salt("solve_input")
            .selected_text(req.input.label(l))
            .show_ui(ui, |ui| {
                for i in &inputs {
                    ui.selectable_value(&mut req.input, *i, i.label(l));
                }
            })
            .response
            .on_hover_text(tr(l, "solve.vary_tip"));
    });
    ui.horizontal(|ui| {
        ui.label(tr(l, "solve.so_that"));
        egui::ComboBox::from_id_salt("solve_output")
            .selected_text(req.output)
            .show_ui(ui, |ui| {
                for o in OUTPUTS
                    .iter()
                    .filter(|o| o.value_of(st).is_some_and(f64::is_finite))
                {
                    ui.selectable_value(&mut req.output, o.key, o.key)
                        .on_hover_text(o.description);
                }
            })
            .response
            .on_hover_text(tr(l, "solve.output_tip"));
    });
    ui.horizontal(|ui| {
        ui.label("=");
        ui.add(
            egui::DragValue::new(&mut req.target)
                .speed(0.1)
                .max_decimals(6),
        )
        .on_hover_text(tr(l, "solve.target_tip"));
        if ui
            .button(tr(l, "solve.start"))
            .on_hover_text(tr(l, "solve.start_tip"))
            .clicked()
        {
            st.solve_error = st.start_solve(req).err();
        }
    });
    st.solve_request = req;
    if let Some(run) = &st.solve {
        let r = run.request;
        let unit = r.input.spec().unit;
        let text = match &run.outcome {
            Some(SolveOutcome::Solved { value, output }) => trf(
                l,
                "solve.solved",
                &[
                    ("input", &r.input.label(l)),
                    ("value", &format!("{value:.6}")),
                    ("unit", &unit),
                    ("output", &r.output),
                    ("got", &format!("{output:.6}")),
                    ("iterations", &run.progress().0),
                    ("flights", &run.progress().1),
                ],
            ),
            Some(SolveOutcome::OutOfReach { value, output }) => trf(
                l,
                "solve.out_of_reach",
                &[
                    ("input", &r.input.label(l)),
                    ("value", &format!("{value:.6}")),
                    ("unit", &unit),
                    ("output", &r.output),
                    ("got", &format!("{output:.6}")),
                    ("target", &r.target),
                ],
            ),
            Some(SolveOutcome::Failed(e)) => trf(l, "solve.failed", &[("error", e)]),
            None => String::new(),
        };
        ui.label(RichText::new(text).small());
    }
    if let Some(e) = &st.solve_error {
        ui.colored_label(egui::Color32::from_rgb(200, 30, 30), e);
    }
}
