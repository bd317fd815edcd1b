//! Closed-loop entry guidance: the bank angle commanded from the flight itself, towards a
//! [`Target`].
//!
//! The law is MSL's entry terminal point controller (Mendeck & Craig, "Entry guidance for the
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
//! The computer runs once per guidance cycle (1 s); between cycles the vehicle slews from the
//! bank it has to the one commanded, under the rate and acceleration limits ([`BankSlew`]).
//! The reference and its gains are computed from the nominal flight ([`Reference`]).

mod reference;
mod report;
mod slew;
mod target;

pub use reference::{Aim, HINT_HALF_WIDTH, Reference, ReferenceRow, Unreachable};
pub use report::{GuidanceReport, Reversal};
pub use slew::BankSlew;
pub use target::{Bearing, Target, azimuth_rad, central_angle_rad, wrap_pi};

use crate::dynamics::Observation;
use crate::math::DetMath;
use crate::world::World;

/// The entry guidance laws.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EntryLaw {
    /// MSL's entry terminal point controller: pre-bank, Apollo final-phase range control,
    /// heading alignment.
    Msl,
}

impl EntryLaw {
    /// The scenario file's name of the law.
    pub fn id(self) -> &'static str {
        match self {
            Self::Msl => "msl",
        }
    }
}

/// The phase of the entry guidance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum EntryPhase {
    /// The reference bank, held until the drag builds up.
    #[default]
    PreBank,
    /// The Apollo final-phase range control with lateral reversals.
    RangeControl,
    /// The heading turned onto the target.
    HeadingAlignment,
}

/// A guided vehicle's entry guidance (SI): its law, limits, cycle, target and reference.
#[derive(Debug, Clone, PartialEq)]
pub struct EntryGuidance {
    /// The law.
    pub law: EntryLaw,
    /// Where it steers to.
    pub target: Target,
    /// The speed where the target condition is met (m/s).
    pub target_speed_m_s: f64,
    /// Largest bank rate (rad/s).
    pub max_bank_rate_rad_s: f64,
    /// Largest bank acceleration (rad/s²).
    pub max_bank_accel_rad_s2: f64,
    /// Guidance cycle (s).
    pub cycle_s: f64,
    /// K3: the over-control gain of the range control.
    pub overcontrol_gain: f64,
    /// The drag acceleration (m/s²) from which range control flies.
    pub range_control_start_m_s2: f64,
    /// Below this speed (m/s) the heading is aligned with the target.
    pub heading_alignment_speed_m_s: f64,
    /// Heading alignment: bank per heading error (rad/rad).
    pub heading_alignment_gain: f64,
    /// Heading alignment: largest bank (rad).
    pub heading_alignment_max_bank_rad: f64,
    /// The crossrange corridor's half-width (rad of arc) at the start speed and at the target
    /// speed, linear in speed between.
    pub corridor_rad: (f64, f64),
    /// The start speed (m/s), the corridor's upper end.
    pub start_speed_m_s: f64,
    /// Above this sensed deceleration (m/s²) the vehicle flies full lift up.
    pub max_deceleration_m_s2: Option<f64>,
    /// The reference trajectory and its gains.
    pub reference: Reference,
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
}

impl EntryGuidance {
    /// The state at the start of the run, at time 0 and latitude, longitude and heading of the
    /// start: the pre-bank, already flown, towards the target's side.
    pub fn initial_state(&self, lat_rad: f64, lon_rad: f64, heading_rad: f64) -> GuidanceState {
        let b = self.target.bearing(lat_rad, lon_rad, heading_rad);
        let side = if b.crossrange_rad < 0.0 { -1.0 } else { 1.0 };
        let sigma = side * self.reference.bank_rad;
        GuidanceState {
            phase: EntryPhase::PreBank,
            commanded_rad: sigma,
            slew: BankSlew::hold(0.0, sigma),
            next_cycle_s: self.cycle_s,
            reversals: 0,
            lift_to_drag_commanded: self.reference.lift_to_drag_vertical,
        }
    }

    /// The crossrange corridor's half-width (rad) at speed `speed_m_s`.
    pub fn corridor_at_rad(&self, speed_m_s: f64) -> f64 {
        let (hi, lo) = self.corridor_rad;
        let span = self.start_speed_m_s - self.target_speed_m_s;
        let f = if span > 0.0 {
            ((speed_m_s - self.target_speed_m_s) / span).clamp(0.0, 1.0)
        } else {
            1.0
        };
        lo + f * (hi - lo)
    }

    /// One guidance cycle at observation `o`: the new command and the slew towards it, the
    /// next cycle's time. Returns whether the command reversed the bank.
    pub fn cycle(&self, world: &World, o: &Observation, st: &mut GuidanceState) -> bool {
        let s = &o.state;
        let v = s.speed_m_s;
        let drag = o.conditions.drag_m_s2;
        let b = self.target.bearing(s.lat_rad, s.lon_rad, s.heading_rad);
        if st.phase == EntryPhase::PreBank && drag >= self.range_control_start_m_s2 {
            st.phase = EntryPhase::RangeControl;
        }
        if st.phase == EntryPhase::RangeControl && v < self.heading_alignment_speed_m_s {
            st.phase = EntryPhase::HeadingAlignment;
        }
        let before = st.commanded_rad;
        let command = match st.phase {
            EntryPhase::PreBank => before,
            EntryPhase::RangeControl => {
                let ld = world.vehicle.lift_to_drag;
                let range_m = b.range_rad * world.planet.radius_m;
                let row = self.reference.at(v);
                let predicted = row.range_m
                    + row.range_per_drag_s2 * (drag - row.drag_m_s2)
                    + row.range_per_altitude_rate_s
                        * (v * s.flight_path_rad.dsin() - row.altitude_rate_m_s);
                let mut ld_c = self.reference.lift_to_drag_vertical
                    + self.overcontrol_gain * (range_m - predicted)
                        / row.range_per_lift_to_drag_m.max(f64::MIN_POSITIVE);
                if self
                    .max_deceleration_m_s2
                    .is_some_and(|g| o.conditions.sensed_acceleration_m_s2() >= g)
                {
                    ld_c = ld;
                }
                st.lift_to_drag_commanded = ld_c;
                let magnitude = (ld_c / ld).clamp(-1.0, 1.0).dacos();
                // The lateral logic: keep the side unless the target leaves the corridor on
                // the other one.
                let mut side = if before < 0.0 { -1.0 } else { 1.0 };
                let corridor = self.corridor_at_rad(v);
                if b.crossrange_rad > corridor {
                    side = 1.0;
                } else if b.crossrange_rad < -corridor {
                    side = -1.0;
                }
                side * magnitude
            }
            EntryPhase::HeadingAlignment => (self.heading_alignment_gain * b.heading_error_rad)
                .clamp(
                    -self.heading_alignment_max_bank_rad,
                    self.heading_alignment_max_bank_rad,
                ),
        };
        let reversed = st.phase == EntryPhase::RangeControl
            && before != 0.0
            && command != 0.0
            && before.signum() != command.signum();
        if reversed {
            st.reversals = st.reversals.saturating_add(1);
        }
        let (sigma, rate) = st.slew.angle_and_rate(o.t_s);
        st.slew = BankSlew::plan(
            o.t_s,
            sigma,
            rate.clamp(-self.max_bank_rate_rad_s, self.max_bank_rate_rad_s),
            command,
            self.max_bank_rate_rad_s,
            self.max_bank_accel_rad_s2,
        );
        st.commanded_rad = command;
        st.next_cycle_s = o.t_s + self.cycle_s;
        reversed
    }
}
