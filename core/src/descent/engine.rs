//! The descent engine (powered descent, retro-rockets) and its guidance laws.
//!
//! Thrust acts in the vertical plane of the velocity: a command gives the throttle and the
//! direction as the cosine and sine of the angle ε from the velocity (ε = 180° is retro-thrust).
//!
//! Guidance modes:
//! - **gravity turn**: thrust against the velocity, throttle chosen so that a constant deceleration
//!   brings the speed to zero at the ground (the suicide-burn solution). Along a straight path to
//!   the ground of length s = h / sin|γ|, that deceleration is V²/(2s) + g sin|γ|.
//! - **constant thrust**: the largest throttle, against the velocity (solid retro-rockets).
//! - **Apollo**: the lunar module's explicit guidance (Klumpp, "Apollo lunar descent guidance",
//!   Automatica 10, 1974): the commanded acceleration of each axis is the polynomial that reaches
//!   the gate at a fixed time. Vertically it targets altitude, rate and zero acceleration,
//!   a = a_T + 12 (r_T − r)/t² − 6 (v_T + v)/t with t the time to go; horizontally it targets
//!   zero speed, a = −v/t (a constant deceleration, as the braking phase flew near full throttle).
//!   From the gate the descent is vertical, its rate falling linearly with altitude from the gate
//!   rate to the touchdown rate (Apollo's rate-of-descent mode, P66), tracked with a 2 s lag.

use crate::math::DetMath;

/// What lights the engine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Ignition {
    /// At the start of the run.
    AtStart,
    /// The altitude (m) falling through the value (at once if already below it).
    Altitude(f64),
    /// The planet-relative speed (m/s) falling through the value.
    Speed(f64),
    /// The gravity-turn law's required throttle rising through the value: a suicide burn lit
    /// with the margin 1/value.
    RequiredThrottle(f64),
}

/// The vertical-gate targets of the Apollo law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApolloTargets {
    /// Gate height above the terrain (m).
    pub gate_height_m: f64,
    /// Descent rate at the gate (m/s, downwards), the speed being vertical there.
    pub gate_speed_m_s: f64,
    /// Time from ignition to the gate (s); `None`: the time to null the horizontal speed at 85 %
    /// of the largest thrust acceleration at ignition.
    pub gate_time_s: Option<f64>,
    /// Descent rate at touchdown (m/s).
    pub touchdown_speed_m_s: f64,
}

/// How the engine is steered and throttled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EngineLaw {
    /// Retro-thrust with the suicide-burn throttle.
    GravityTurn,
    /// Retro-thrust at the largest throttle.
    ConstantThrust,
    /// Apollo explicit guidance to a gate, then vertical descent.
    Apollo(ApolloTargets),
}

impl EngineLaw {
    /// Scenario-file name.
    pub fn id(&self) -> &'static str {
        match self {
            Self::GravityTurn => "gravity-turn",
            Self::ConstantThrust => "constant-thrust",
            Self::Apollo(_) => "apollo",
        }
    }
}

/// A throttleable descent engine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DescentEngine {
    /// Thrust at full throttle (N).
    pub max_thrust_n: f64,
    /// Smallest throttle while burning (fraction of full thrust).
    pub min_throttle: f64,
    /// Largest throttle (fraction of full thrust).
    pub max_throttle: f64,
    /// Specific impulse (s).
    pub isp_s: f64,
    /// Propellant carried (kg).
    pub propellant_kg: f64,
    /// What lights it.
    pub ignition: Ignition,
    /// How it is steered.
    pub guidance: EngineLaw,
}

/// The flight state a guidance law sees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DescentView {
    /// Time (s).
    pub t_s: f64,
    /// Height above the terrain (m).
    pub alt_m: f64,
    /// Planet-relative speed (m/s).
    pub speed_m_s: f64,
    /// Aerodynamic drag acceleration (m/s², along −V): the guidance counts on it.
    pub drag_m_s2: f64,
    /// sin γ.
    pub sin_gamma: f64,
    /// cos γ (≥ 0).
    pub cos_gamma: f64,
    /// Mass (kg).
    pub mass_kg: f64,
    /// Gravity, downwards (m/s²).
    pub gravity_m_s2: f64,
    /// Centrifugal relief of the horizontal motion V² cos²γ / r (m/s²; 0 on a flat planet).
    pub curvature_m_s2: f64,
}

/// A thrust command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EngineCommand {
    /// Throttle (fraction of full thrust).
    pub throttle: f64,
    /// Thrust (N).
    pub thrust_n: f64,
    /// cos ε: component of the thrust direction along the velocity.
    pub along: f64,
    /// sin ε: component normal to the velocity in the vertical plane (towards up).
    pub normal: f64,
}

/// Lag of the vertical-descent rate tracking (s).
const VERTICAL_LAG_S: f64 = 2.0;
/// The braking phase hands over to the vertical descent this long before the polynomial's
/// arrival time (s), as Apollo's programs handed over before their time to go reached zero:
/// the law's terms grow as 1/t² and cancel, and a finite time keeps them well conditioned.
pub const GATE_HANDOVER_S: f64 = 3.0;
/// Fraction of the largest thrust acceleration that the default gate time assumes.
const GATE_TIME_THRUST_FRACTION: f64 = 0.85;

/// The retro-thrust acceleration that brings the speed to zero at the ground with a constant
/// deceleration along a straight path of length s = h / sin|γ|: from V̇ = −T − D + g sin|γ|,
/// T = sin|γ| (V²/(2h) + g) − D (m/s²); zero while climbing or when drag alone suffices.
pub fn gravity_turn_required_acceleration_m_s2(i: &DescentView) -> f64 {
    let descending = -i.sin_gamma;
    if descending <= 0.0 {
        return 0.0;
    }
    let h = i.alt_m.max(1e-3);
    (descending * (i.speed_m_s * i.speed_m_s / (2.0 * h) + i.gravity_m_s2) - i.drag_m_s2).max(0.0)
}

impl DescentEngine {
    /// Mass flow (kg/s) at thrust `thrust_n`: T / (Isp g0).
    pub fn mass_flow_kg_s(&self, thrust_n: f64) -> f64 {
        thrust_n / (self.isp_s * super::super::units::G0_M_S2)
    }

    /// The throttle the gravity-turn law asks for (unclamped).
    pub fn required_throttle(&self, i: &DescentView) -> f64 {
        i.mass_kg * gravity_turn_required_acceleration_m_s2(i) / self.max_thrust_n
    }

    /// The default time from ignition to the gate of the Apollo law (s).
    pub fn default_gate_time_s(&self, i: &DescentView) -> f64 {
        let a = GATE_TIME_THRUST_FRACTION * self.max_throttle * self.max_thrust_n / i.mass_kg;
        (i.speed_m_s * i.cos_gamma / a).max(1.0)
    }

    fn retro(&self, throttle: f64) -> EngineCommand {
        let throttle = throttle.clamp(self.min_throttle, self.max_throttle);
        EngineCommand {
            throttle,
            thrust_n: throttle * self.max_thrust_n,
            along: -1.0,
            normal: 0.0,
        }
    }

    /// A command from a thrust acceleration wanted in (up, along the horizontal velocity),
    /// clamped to the throttle range keeping its direction.
    fn vectored(&self, i: &DescentView, up_m_s2: f64, horizontal_m_s2: f64) -> EngineCommand {
        let a = up_m_s2.dhypot(horizontal_m_s2);
        let (u, h) = if a > 0.0 {
            (up_m_s2 / a, horizontal_m_s2 / a)
        } else {
            (1.0, 0.0)
        };
        let throttle =
            (i.mass_kg * a / self.max_thrust_n).clamp(self.min_throttle, self.max_throttle);
        EngineCommand {
            throttle,
            thrust_n: throttle * self.max_thrust_n,
            along: u * i.sin_gamma + h * i.cos_gamma,
            normal: u * i.cos_gamma - h * i.sin_gamma,
        }
    }

    /// The command of the guidance law in `phase` for the flight state `i`.
    pub fn law_command(&self, phase: super::BurnPhase, i: &DescentView) -> EngineCommand {
        use super::BurnPhase;
        let vz = i.speed_m_s * i.sin_gamma;
        let vx = i.speed_m_s * i.cos_gamma;
        let weight = i.gravity_m_s2 - i.curvature_m_s2;
        // The drag already decelerates along −V: the thrust supplies the rest.
        let (drag_up, drag_back) = (-i.drag_m_s2 * i.sin_gamma, -i.drag_m_s2 * i.cos_gamma);
        match (self.guidance, phase) {
            (EngineLaw::ConstantThrust, _) => self.retro(self.max_throttle),
            (EngineLaw::GravityTurn, _) => self.retro(self.required_throttle(i)),
            (EngineLaw::Apollo(g), BurnPhase::Braking { gate_s }) => {
                let t = (gate_s - i.t_s).max(0.5 * GATE_HANDOVER_S);
                let az = 12.0 * (g.gate_height_m - i.alt_m) / (t * t)
                    - 6.0 * (-g.gate_speed_m_s + vz) / t;
                let ax = -vx / t;
                self.vectored(i, az + weight - drag_up, ax - drag_back)
            }
            (EngineLaw::Apollo(g), _) => {
                let slope = (g.gate_speed_m_s - g.touchdown_speed_m_s) / g.gate_height_m;
                let above = i.alt_m.clamp(0.0, g.gate_height_m);
                let rate = g.touchdown_speed_m_s + slope * above;
                // The commanded vertical velocity −rate(h) changes as h does: feed that forward.
                let feed = if i.alt_m < g.gate_height_m {
                    -slope * vz
                } else {
                    0.0
                };
                let az = feed + (-rate - vz) / VERTICAL_LAG_S;
                let ax = -vx / VERTICAL_LAG_S;
                // Descending vertically the engine never pushes down: at the smallest throttle
                // it holds its direction rather than flip (the validation keeps that thrust
                // below the dry weight).
                self.vectored(i, (az + weight - drag_up).max(0.0), ax - drag_back)
            }
        }
    }
}
