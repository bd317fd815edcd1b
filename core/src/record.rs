//! What a run keeps of its steps: each step's segment (its continuous output) and the sample
//! at its end, with a bounded memory. Up to [`STORED_STEPS_BUDGET`] steps every step is kept
//! as the integrator took it; a longer run (a long orbit at a fixed 1 ms step reaches the
//! 200 000-step limit) is thinned: neighbouring steps in the same formulation and configuration
//! are joined into one whose continuous output is the cubic Hermite through the outer ends
//! ([`Step::joined`]), so that every kept segment spans the same number of steps (the
//! *stride*, doubled each time the budget fills).
//!
//! What the summary needs stays exact: the heat load is a state, the radiative load is added
//! up step by step before any join, the end of every action's step is kept (a join needs the
//! two steps to meet in one state and configuration), and the samples around the largest value
//! of each peak quantity so far are never joined away, so the peaks are still located on the
//! integrator's own continuous output.
//!
//! [`Step::joined`]: super::integrate::Step::joined

use super::configuration::Configuration;
use super::dense_output::{PeakOf, step_radiative_load};
use super::dynamics::{Formulation, Observation};
use super::integrate::Step;
use super::sampling::sample_of;
use super::state::SphericalState;
use super::trajectory::{Sample, Segment};
use super::world::World;

/// The most steps a run stores (each ~0.9 kB: a segment and a sample) before it thins them.
/// A power of two times the record's initial capacity (192 · 32), so the vectors never grow
/// past it: at most ~5.6 MB, and ~8.4 MB while the last growth copies.
pub const STORED_STEPS_BUDGET: usize = 6144;

/// The record of a run's steps (see the module).
pub(crate) struct Record {
    /// The stored segments; segment k runs from sample k to sample k + 1.
    pub segments: Vec<Segment>,
    /// The sample at the start and the samples at the end of each stored segment.
    pub samples: Vec<Sample>,
    /// How many integrator steps each stored segment spans.
    spans: Vec<u32>,
    /// The most steps a stored segment may span now (1 until the record is first thinned).
    stride: u32,
    /// The index of the largest sample of each [`PeakOf::ALL`] quantity (the first, on ties).
    peaks: [usize; PeakOf::ALL.len()],
    /// Integrator steps taken.
    steps: usize,
}

impl Record {
    /// A record holding the start sample, with room for `capacity` steps.
    pub fn new(start: Sample, capacity: usize) -> Self {
        let mut samples = Vec::with_capacity(capacity + 1);
        samples.push(start);
        Self {
            segments: Vec::with_capacity(capacity),
            samples,
            spans: Vec::with_capacity(capacity),
            stride: 1,
            peaks: [0; PeakOf::ALL.len()],
            steps: 0,
        }
    }

    /// Integrator steps taken so far (stored or joined).
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The index of the largest sample of each [`PeakOf::ALL`] quantity (the first, on ties).
    pub fn peak_samples(&self) -> [usize; PeakOf::ALL.len()] {
        self.peaks
    }

    /// The last sample.
    pub fn last(&self) -> &Sample {
        self.samples
            .last()
            .expect("the start sample is always there")
    }

    /// Adds a step integrated in `formulation` and `config` whose run went on from `end` (its
    /// end, or the event it was cut at), with the sample there (`start` gives the downrange
    /// origin).
    pub fn push_step(
        &mut self,
        world: &World,
        formulation: Formulation,
        config: Configuration,
        step: Step,
        end: &Observation,
        start: &SphericalState,
    ) {
        let sample = sample_of(world, formulation, &config, end, start);
        let segment = Segment {
            formulation,
            config,
            step,
        };
        self.push(world, segment, sample);
    }

    /// Adds a step ending at `end`: its radiative load is added to the cumulative one, then it
    /// is stored, or joined to the last stored segment when the record is thinned.
    fn push(&mut self, world: &World, segment: Segment, mut end: Sample) {
        self.steps += 1;
        let before = self.last();
        end.radiative_heat_load_j_m2 =
            before.radiative_heat_load_j_m2 + step_radiative_load(world, &segment, before, &end);
        let index = self.samples.len();
        for (k, q) in self.peaks.iter_mut().zip(PeakOf::ALL) {
            if q.of_sample(&end) > q.of_sample(&self.samples[*k]) {
                *k = index;
            }
        }
        // Joining the new step to the last segment drops the sample between them.
        if let Some(last) = self.segments.len().checked_sub(1)
            && self.stride > 1
            && self.spans[last] < self.stride
            && joinable(&self.segments[last], &segment)
            && ends_at(&segment, &end)
            && self.may_drop(index - 1)
        {
            let joined = self.segments[last].step.joined(&segment.step);
            self.segments[last].step = joined;
            self.spans[last] += 1;
            self.samples[index - 1] = end;
            return;
        }
        self.segments.push(segment);
        self.spans.push(1);
        self.samples.push(end);
        if self.segments.len() >= STORED_STEPS_BUDGET {
            self.thin();
        }
    }

    /// Whether sample `j` may be joined away: it is not next to the largest sample of a peak
    /// quantity (the peak search brackets that sample with its neighbours and reads the two
    /// segments around it).
    fn may_drop(&self, j: usize) -> bool {
        self.peaks.iter().all(|&k| j.abs_diff(k) > 1)
    }

    /// Doubles the stride and joins neighbouring segments in pairs up to it, until the record
    /// is down to three quarters of the budget (one pass halves it, but for the segments
    /// that cannot be joined: those between actions, those around the peaks).
    fn thin(&mut self) {
        for _ in 0..u32::BITS - 1 {
            self.stride = self.stride.saturating_mul(2);
            self.thin_once();
            if self.segments.len() <= STORED_STEPS_BUDGET * 3 / 4 {
                break;
            }
        }
    }

    /// One pass: joins each pair of neighbouring segments whose spans add up to at most the
    /// stride.
    fn thin_once(&mut self) {
        let n = self.segments.len();
        let mut keep_segment = vec![true; n];
        let mut i = 0;
        while i + 1 < n {
            let pair = self.spans[i].saturating_add(self.spans[i + 1]) <= self.stride
                && joinable(&self.segments[i], &self.segments[i + 1])
                && ends_at(&self.segments[i + 1], &self.samples[i + 2])
                && self.may_drop(i + 1);
            if pair {
                let joined = self.segments[i].step.joined(&self.segments[i + 1].step);
                self.segments[i].step = joined;
                self.spans[i] += self.spans[i + 1];
                keep_segment[i + 1] = false;
                i += 2;
            } else {
                i += 1;
            }
        }
        // Segment k dropped (joined to k − 1) = sample k, where it started, dropped.
        let mut keep = keep_segment.iter();
        self.segments.retain(|_| *keep.next().unwrap_or(&true));
        let mut keep = keep_segment.iter();
        self.spans.retain(|_| *keep.next().unwrap_or(&true));
        let mut k = 0;
        self.samples.retain(|_| {
            let kept = keep_segment.get(k).is_none_or(|&s| s);
            k += 1;
            kept
        });
        self.reindex_peaks();
    }

    /// The peaks' sample indices after samples were dropped (the samples themselves stay).
    fn reindex_peaks(&mut self) {
        for (k, q) in self.peaks.iter_mut().zip(PeakOf::ALL) {
            *k = self
                .samples
                .iter()
                .enumerate()
                .fold((0, f64::NEG_INFINITY), |(bk, bv), (i, x)| {
                    let v = q.of_sample(x);
                    if v > bv { (i, v) } else { (bk, bv) }
                })
                .0;
        }
    }
}

/// Whether two consecutive segments can be joined: the same formulation and configuration, and
/// the second starting in the state the first ends in (not across an action, which changes
/// the state, the equations or both).
pub(crate) fn joinable(a: &Segment, b: &Segment) -> bool {
    a.formulation == b.formulation
        && a.config == b.config
        && a.step.y1 == b.step.y0
        && (a.step.t1_s() - b.step.t0_s).abs() <= 1e-12 * b.step.t0_s.abs().max(1.0)
}

/// Whether a segment's step ends at the sample (a step cut at an event ends earlier: its
/// continuous output reaches past the run's state there and is not joined).
fn ends_at(segment: &Segment, end: &Sample) -> bool {
    segment.step.t1_s() == end.t_s
}
