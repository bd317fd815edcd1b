//! Launch and ascent (lecture notes chapter 3): a multi-stage vehicle, its staging sequence and
//! its guidance.
//!
//! The stages burn bottom first. Each burns at a constant mass flow from its ignition until its
//! burn time is over; at burnout its dry mass (and any unburned propellant) is dropped, and the
//! next stage lights after its coast. The fairing goes at an altitude. All of these are events:
//! the configuration the equations see ([`AscentStatus`]) changes only there.

mod guidance;
mod report;
mod stage;

pub use guidance::{
    AscentGuidance, AscentView, LowerGuidance, PitchOver, TIME_TO_GO_FLOOR_S, UpperLaw,
    explicit_pitch_rad,
};
pub use report::{Burnout, DeltaVBudget};
pub use stage::Stage;

use crate::math::DetMath;

/// At most this many stages.
pub const MAX_STAGES: usize = 6;

/// The payload fairing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fairing {
    /// Mass (kg).
    pub mass_kg: f64,
    /// Jettisoned when the altitude rises through this value (m).
    pub jettison_altitude_m: f64,
}

/// A launch vehicle: stages bottom first, payload, fairing, guidance.
#[derive(Debug, Clone, PartialEq)]
pub struct AscentVehicle {
    /// Stages, bottom first (at most [`MAX_STAGES`]).
    pub stages: Vec<Stage>,
    /// Payload (kg).
    pub payload_kg: f64,
    /// Fairing, if any.
    pub fairing: Option<Fairing>,
    /// Guidance.
    pub guidance: AscentGuidance,
}

/// Where the vehicle is in its staging sequence: a small value carried by every step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AscentStatus {
    /// The stage burning, or the next one to light (0-based).
    pub stage: usize,
    /// Its engine is burning.
    pub burning: bool,
    /// When that stage lights, if it is not burning (s).
    pub next_ignition_s: f64,
    /// Ignition time of the stage burning (s).
    pub ignited_s: f64,
    /// Mass at its ignition (kg).
    pub ignition_mass_kg: f64,
    /// Mass at which its burn ends (kg).
    pub cutoff_mass_kg: f64,
    /// The fairing is gone.
    pub fairing_jettisoned: bool,
    /// The held start path is over (pitch-over done).
    pub pitched_over: bool,
    /// Every burn is over (last burnout, or cutoff at orbit insertion).
    pub done: bool,
}

impl AscentVehicle {
    /// Lift-off mass: payload + fairing + every stage loaded (kg).
    pub fn liftoff_mass_kg(&self) -> f64 {
        self.payload_kg
            + self.fairing.map_or(0.0, |f| f.mass_kg)
            + self.stages.iter().map(Stage::loaded_kg).sum::<f64>()
    }

    /// The upper-stage law in force in status `st`, if any.
    pub fn upper_law(&self, st: &AscentStatus) -> Option<UpperLaw> {
        self.guidance
            .upper
            .and_then(|(k, law)| (st.stage >= k).then_some(law))
    }

    /// Whether any stage flies the explicit law (it needs the inertial horizontal speed).
    pub fn has_explicit_law(&self) -> bool {
        matches!(self.guidance.upper, Some((_, UpperLaw::Explicit { .. })))
    }

    /// Thrust direction as (cos ε, sin ε), ε the angle from the planet-relative velocity in its
    /// vertical plane (towards up), at flight-path angle with sine and cosine `sg`, `cg`, mass
    /// `mass_kg`, in status `st`, seen as `v`; `mu` is the planet's gravitational parameter and
    /// `radius_m` its radius.
    pub fn thrust_direction(
        &self,
        st: &AscentStatus,
        v: &AscentView,
        (sg, cg): (f64, f64),
        mass_kg: f64,
        (mu, radius_m): (f64, f64),
    ) -> (f64, f64) {
        let pitch = match self.upper_law(st) {
            Some(UpperLaw::FixedAttitude { pitch_rad }) => Some(pitch_rad),
            Some(UpperLaw::Explicit { target_altitude_m }) => {
                let vt = (mu / (radius_m + target_altitude_m)).sqrt();
                let dv = (vt - v.inertial_horizontal_speed_m_s).dhypot(v.vertical_speed_m_s);
                let t_go = self.time_to_go_s(st, mass_kg, dv);
                Some(explicit_pitch_rad(v, target_altitude_m, t_go))
            }
            None if !st.pitched_over => None,
            None => match &self.guidance.lower {
                LowerGuidance::PitchTable { points, .. } => {
                    Some(LowerGuidance::table_pitch_rad(points, v.t_s))
                }
                LowerGuidance::AlongVelocity | LowerGuidance::GravityTurn { .. } => None,
            },
        };
        match pitch {
            None => (1.0, 0.0),
            Some(p) => {
                let (sp, cp) = p.dsin_cos();
                (cp * cg + sp * sg, sp * cg - cp * sg)
            }
        }
    }

    /// The time (s) the stages left need to gain `dv_m_s` from mass `mass_kg` in status `st`: the
    /// rocket equation stage by stage, with the coasts between them; all the burns if they cannot.
    pub fn time_to_go_s(&self, st: &AscentStatus, mass_kg: f64, dv_m_s: f64) -> f64 {
        let mut t = 0.0;
        let mut dv = dv_m_s.max(0.0);
        let mut m = mass_kg;
        for (k, s) in self.stages.iter().enumerate().skip(st.stage) {
            let flow = s.mass_flow_kg_s();
            let c = s.exhaust_speed_vacuum_m_s();
            let m_cut = if k == st.stage && st.burning {
                st.cutoff_mass_kg
            } else {
                if k > st.stage {
                    t += s.coast_before_s;
                }
                m - s.propellant_burned_kg()
            };
            if m_cut <= 0.0 || m <= m_cut {
                continue;
            }
            let dv_k = c * (m / m_cut).dln();
            if dv <= dv_k {
                return t + m / flow * (1.0 - (-dv / c).dexp());
            }
            t += (m - m_cut) / flow;
            dv -= dv_k;
            m = m_cut - s.dry_kg - (s.propellant_kg - s.propellant_burned_kg());
        }
        t
    }
}
