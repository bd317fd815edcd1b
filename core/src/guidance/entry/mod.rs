//! Closed-loop entry guidance: the bank angle commanded from the flight itself, towards a
//! [`Target`].
//!
//! Three laws fly it ([`EntryLaw`]). The first is MSL's entry terminal point controller (Mendeck & Craig, "Entry guidance for the
//! 2011 Mars Science Laboratory mission", AIAA 2011-6639), which is the Apollo final-phase law
//! (Morth 1966; Moseley 1969) with a pre-bank and a heading alignment:
//!
//! 1. **pre-bank**: the reference bank, towards the target's side, until the drag reaches the
//!    range-control start (0.2 g₀);
//! 2. **range control**: the range to go predicted from the reference and its gains,
//!    R_p = R_ref + F1 (D − D_ref) + F2 (ṙ − ṙ_ref); the vertical lift-to-drag commanded
//!    (L/D)_c = (L/D)_ref + K3 (R − R_p) / F3 (K3 the over-control gain, Apollo's 4), the bank
//!    magnitude cos σ = (L/D)_c / (L/D); its sign from a crossrange corridor that narrows with
//!    the speed (a **bank reversal** when the target leaves it on the far side); full lift up
//!    above an optional deceleration limit;
//! 3. **heading alignment** below a speed (MSL: 1.1 km/s): the bank turns the heading onto the
//!    target, σ = k Δψ within ±30°.
//!
//! The second is a numerical predictor-corrector after FNPEG (Lu 2014,
//! [`PredictedRange`]): the bank linear in energy, its start value corrected each cycle by a
//! secant search on the range the [`Predictor`] flies to the target speed. The third steers an
//! aerocapture pass to a target apoapsis ([`crate::aerocapture::ApoapsisControl`]). Both
//! numerical laws can fly a density estimate from the sensed drag ([`density_filter`]).
//!
//! The computer runs once per guidance cycle (1 s); between cycles the vehicle slews from the
//! bank it has to the one commanded, under the rate and acceleration limits ([`BankSlew`]).
//! The reference and its gains are computed from the nominal flight ([`Reference`]).

pub mod density_filter;
pub mod predictor;
mod predictor_corrector;
mod range_control;
mod reference;
mod report;
mod slew;
mod steering;
mod target;

pub use predictor::{Prediction, PredictionEnd, Predictor, Until};
pub use predictor_corrector::{MAX_PREDICTIONS, PredictedRange, RANGE_TOLERANCE_M, energy_j_kg};
pub use range_control::RangeControl;
pub use reference::{Aim, HINT_HALF_WIDTH, Reference, ReferenceRow, Unreachable};
pub use report::{GuidanceReport, Reversal};
pub use slew::BankSlew;
pub use steering::TargetSteering;
pub use target::{Bearing, Target, azimuth_rad, central_angle_rad, wrap_pi};

use crate::aerocapture::ApoapsisControl;
use crate::dynamics::Observation;
use crate::world::World;

/// The entry guidance laws, each with what it flies by.
#[derive(Debug, Clone, PartialEq)]
pub enum EntryLaw {
    /// MSL's entry terminal point controller: pre-bank, Apollo final-phase range control over
    /// a reference and its gains, heading alignment.
    Msl(RangeControl),
    /// The Apollo final phase itself (Morth 1966; Moseley 1969): the same range control from
    /// the 0.05 g discrete, without MSL's heading alignment.
    Apollo(RangeControl),
    /// The numerical predictor-corrector (FNPEG-like): pre-bank, the bank linear in energy
    /// corrected on the predicted range, heading alignment.
    PredictorCorrector(PredictedRange),
    /// Aerocapture to a target apoapsis: a constant bank corrected on the predicted exit orbit.
    Aerocapture(ApoapsisControl),
}

impl EntryLaw {
    /// The scenario file's name of the law.
    pub fn id(&self) -> &'static str {
        match self {
            Self::Msl(_) => "msl",
            Self::Apollo(_) => "apollo",
            Self::PredictorCorrector(_) => "predictor-corrector",
            Self::Aerocapture(_) => "aerocapture",
        }
    }

    /// The target steering of a law that flies to a point on the ground.
    pub fn steering(&self) -> Option<&TargetSteering> {
        match self {
            Self::Msl(l) | Self::Apollo(l) => Some(&l.steering),
            Self::PredictorCorrector(l) => Some(&l.steering),
            Self::Aerocapture(_) => None,
        }
    }

    /// The reference trajectory of the Apollo final-phase law.
    pub fn reference(&self) -> Option<&Reference> {
        match self {
            Self::Msl(l) | Self::Apollo(l) => Some(&l.reference),
            _ => None,
        }
    }

    /// The world a numerical law's predictor flies.
    pub fn model(&self) -> Option<&World> {
        match self {
            Self::Msl(_) | Self::Apollo(_) => None,
            Self::PredictorCorrector(l) => Some(&l.model),
            Self::Aerocapture(l) => Some(&l.model),
        }
    }
}

/// The phase of the entry guidance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum EntryPhase {
    /// The start bank, held until the drag builds up.
    #[default]
    PreBank,
    /// Range control with lateral reversals (the Apollo final phase, or the corrector).
    RangeControl,
    /// The heading turned onto the target.
    HeadingAlignment,
    /// Aerocapture: the bank corrected on the predicted exit apoapsis.
    ApoapsisControl,
}

/// A guided vehicle's entry guidance (SI): its law, limits and cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct EntryGuidance {
    /// The law.
    pub law: EntryLaw,
    /// Largest bank rate (rad/s).
    pub max_bank_rate_rad_s: f64,
    /// Largest bank acceleration (rad/s²).
    pub max_bank_accel_rad_s2: f64,
    /// Guidance cycle (s).
    pub cycle_s: f64,
    /// Above this sensed deceleration (m/s²) the vehicle flies full lift up.
    pub max_deceleration_m_s2: Option<f64>,
    /// The density estimate's filter gain per cycle (a numerical law's; `None`: the model's
    /// density is flown).
    pub density_filter_gain: Option<f64>,
}

/// The guidance computer's state: a small value carried by the configuration of every
/// integration step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GuidanceState {
    /// The phase.
    pub phase: EntryPhase,
    /// The bank commanded at the last cycle (rad, signed).
    pub commanded_rad: f64,
    /// The bank slew flown towards it.
    pub slew: BankSlew,
    /// The next cycle's time (s).
    pub next_cycle_s: f64,
    /// Bank reversals commanded so far.
    pub reversals: u16,
    /// The vertical L/D the range control commanded at the last cycle (the reference's in the
    /// other phases).
    pub lift_to_drag_commanded: f64,
    /// The density estimate K = ρ_sensed / ρ_model (1 until the filter updates it).
    pub density_ratio: f64,
    /// A numerical law's solution at the last cycle: σ0 of the predictor-corrector, the
    /// constant bank of the aerocapture (rad).
    pub bank_parameter_rad: f64,
    /// The slope of the corrector's function against that bank, last measured (per rad).
    pub bank_slope: f64,
}

/// The corrector's first slope guesses: the predicted range's (m per rad of bank) and the
/// aerocapture's r_a*/r_a − 1 (per rad); the first secant step replaces them with a measured
/// one.
const RANGE_SLOPE_GUESS_M_RAD: f64 = 1.0e5;
const APOAPSIS_SLOPE_GUESS_RAD: f64 = 0.5;

/// How much coarser [`EntryGuidance::coarse`] is: its cycle and its predictor's step, times.
pub const COARSE_FACTOR: f64 = 2.0;

impl EntryGuidance {
    /// The same guidance, cheaper to fly: a cycle and a predictor step [`COARSE_FACTOR`] times
    /// longer (about a quarter of a numerical law's work). What the app flies while a slider
    /// moves and a full run would not fit in a frame; the exact guidance flies on release.
    pub fn coarse(&self) -> Self {
        let mut g = self.clone();
        g.cycle_s *= COARSE_FACTOR;
        match &mut g.law {
            EntryLaw::PredictorCorrector(l) => l.predictor.step_s *= COARSE_FACTOR,
            EntryLaw::Aerocapture(l) => l.predictor.step_s *= COARSE_FACTOR,
            EntryLaw::Msl(_) | EntryLaw::Apollo(_) => {}
        }
        g
    }

    /// The state at the start of the run, at time 0 and latitude, longitude and heading of the
    /// start: the pre-bank, already flown, towards the target's side.
    pub fn initial_state(&self, lat_rad: f64, lon_rad: f64, heading_rad: f64) -> GuidanceState {
        let side = |steer: &TargetSteering| {
            let b = steer.target.bearing(lat_rad, lon_rad, heading_rad);
            if b.crossrange_rad < 0.0 { -1.0 } else { 1.0 }
        };
        let (sigma, parameter, slope, ld) = match &self.law {
            EntryLaw::Msl(l) | EntryLaw::Apollo(l) => (
                side(&l.steering) * l.reference.bank_rad,
                0.0,
                0.0,
                l.reference.lift_to_drag_vertical,
            ),
            EntryLaw::PredictorCorrector(l) => (
                side(&l.steering) * l.final_bank_rad,
                l.final_bank_rad,
                RANGE_SLOPE_GUESS_M_RAD,
                0.0,
            ),
            EntryLaw::Aerocapture(_) => {
                let s = std::f64::consts::FRAC_PI_2;
                (s, s, APOAPSIS_SLOPE_GUESS_RAD, 0.0)
            }
        };
        GuidanceState {
            phase: EntryPhase::PreBank,
            commanded_rad: sigma,
            slew: BankSlew::hold(0.0, sigma),
            next_cycle_s: self.cycle_s,
            reversals: 0,
            lift_to_drag_commanded: ld,
            density_ratio: 1.0,
            bank_parameter_rad: parameter,
            bank_slope: slope,
        }
    }

    /// One guidance cycle at observation `o`: the new command and the slew towards it, the
    /// next cycle's time. Returns whether the command reversed the bank.
    pub fn cycle(&self, world: &World, o: &Observation, st: &mut GuidanceState) -> bool {
        if let (Some(gain), Some(model)) = (self.density_filter_gain, self.law.model()) {
            st.density_ratio = density_filter::update(model, o, gain, st.density_ratio);
        }
        let before = st.commanded_rad;
        let limit = self.max_deceleration_m_s2;
        let command = match &self.law {
            EntryLaw::Msl(l) | EntryLaw::Apollo(l) => l.command(world, o, st, limit),
            EntryLaw::PredictorCorrector(l) => l.command(o, st, limit),
            EntryLaw::Aerocapture(l) => l.command(o, st, limit),
        };
        let reversed = matches!(
            st.phase,
            EntryPhase::RangeControl | EntryPhase::ApoapsisControl
        ) && before != 0.0
            && command != 0.0
            && before.signum() != command.signum();
        if reversed {
            st.reversals = st.reversals.saturating_add(1);
        }
        let (sigma, rate) = st.slew.angle_and_rate(o.t_s);
        // Banked beyond 90°, the aerocapture reverses through lift down: the command's turn
        // nearest the bank flown (σ and σ ± 2π are the same attitude). The entry laws reverse
        // through lift up, as MSL and Apollo did.
        let planned = match self.law {
            EntryLaw::Aerocapture(_) => {
                command
                    + std::f64::consts::TAU * ((sigma - command) / std::f64::consts::TAU).round()
            }
            _ => command,
        };
        st.slew = BankSlew::plan(
            o.t_s,
            sigma,
            rate.clamp(-self.max_bank_rate_rad_s, self.max_bank_rate_rad_s),
            planned,
            self.max_bank_rate_rad_s,
            self.max_bank_accel_rad_s2,
        );
        st.commanded_rad = command;
        st.next_cycle_s = o.t_s + self.cycle_s;
        reversed
    }
}
