//! Ascent guidance: where the thrust points (lecture notes 3.4).
//!
//! - **Vertical rise and gravity turn** (3.4.2): from the pad the thrust holds the start
//!   flight-path angle (the vehicle rises along it); at the pitch-over the velocity is turned to
//!   the pitch-over flight-path angle (the "kick" of the textbook gravity turn, e.g. Curtis,
//!   *Orbital Mechanics for Engineering Students*, §11.4: 89.85° at 130 m), then the thrust
//!   stays along the planet-relative velocity (zero angle of attack) and gravity turns the path.
//! - **Pitch table**: the thrust's pitch above the local horizontal against time, interpolated
//!   linearly, in the vertical plane of the velocity.
//! - **Upper stages**: an explicit law that flies to a target altitude with zero vertical speed
//!   at the time to go, the linear-acceleration two-point law of E-guidance (Cherry, "A general,
//!   explicit, optimizing guidance law for rocket-propelled spaceflight", AIAA 64-638, 1964;
//!   the vertical channel of Apollo's and the Shuttle's powered-flight guidance):
//!   a_r = 6 (h_T − h)/t_go² − 4 ḣ/t_go, and the thrust pitch θ with T sin θ /m = a_r + g − v_h²/r
//!   (v_h the inertial horizontal speed), the rest of the thrust horizontal. The time to go is
//!   the time for the remaining stages to gain the missing speed (the rocket equation, stage by
//!   stage); it is floored at [`TIME_TO_GO_FLOOR_S`], below which the law acts as a damped
//!   feedback. Cutoff is at the energy of the circular orbit at the target altitude. Or a fixed
//!   attitude: a constant pitch above the horizon.

/// What ends the vertical rise of a gravity turn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PitchOver {
    /// The altitude (m) rising through the value.
    Altitude(f64),
    /// The time (s) since lift-off.
    Time(f64),
    /// The planet-relative speed (m/s) rising through the value.
    Speed(f64),
}

/// The guidance of the first stages, from the pad.
#[derive(Debug, Clone, PartialEq)]
pub enum LowerGuidance {
    /// Thrust along the velocity from the start: a vertical start stays vertical (a sounding
    /// rocket), an inclined one turns under gravity.
    AlongVelocity,
    /// The held start path until the pitch-over, then zero angle of attack.
    GravityTurn {
        /// What ends the held path.
        pitch_over: PitchOver,
        /// Flight-path angle (rad) the velocity is turned to at the pitch-over; `None` keeps it.
        flight_path_rad: Option<f64>,
    },
    /// Pitch against time, `(t_s, pitch_rad)` in increasing time; the held start path lasts
    /// until the pitch first falls below the start flight-path angle.
    PitchTable {
        /// The table.
        points: Vec<(f64, f64)>,
        /// Flight-path angle (rad) the velocity is turned to as the table leaves a vertical start.
        kick_flight_path_rad: f64,
    },
}

/// The law of the upper stages.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum UpperLaw {
    /// E-guidance to a circular orbit at the target altitude (m).
    Explicit {
        /// Target altitude (m above the reference sphere).
        target_altitude_m: f64,
    },
    /// Constant pitch above the local horizontal (rad).
    FixedAttitude {
        /// Pitch (rad).
        pitch_rad: f64,
    },
}

/// Where the thrust points during an ascent.
#[derive(Debug, Clone, PartialEq)]
pub struct AscentGuidance {
    /// From the pad.
    pub lower: LowerGuidance,
    /// From stage `from_stage` (0-based) on, if any.
    pub upper: Option<(usize, UpperLaw)>,
}

/// The time to go of the explicit law is never taken below this (s): near cutoff the 1/t_go
/// terms would grow without bound; with a floor the law is a feedback of time constant ~t_go.
pub const TIME_TO_GO_FLOOR_S: f64 = 10.0;

/// What the guidance sees of the motion at one instant (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AscentView {
    /// Time (s).
    pub t_s: f64,
    /// Altitude (m).
    pub alt_m: f64,
    /// Distance from the planet centre (m).
    pub r_m: f64,
    /// Vertical speed ḣ (m/s).
    pub vertical_speed_m_s: f64,
    /// Inertial horizontal speed (m/s).
    pub inertial_horizontal_speed_m_s: f64,
    /// Thrust acceleration T/m (m/s²).
    pub thrust_m_s2: f64,
    /// Gravity, downwards (m/s²).
    pub gravity_m_s2: f64,
}

impl LowerGuidance {
    /// The table's pitch (rad) at `t_s`, held beyond its ends.
    pub fn table_pitch_rad(points: &[(f64, f64)], t_s: f64) -> f64 {
        let Some(first) = points.first() else {
            return std::f64::consts::FRAC_PI_2;
        };
        if t_s <= first.0 {
            return first.1;
        }
        for w in points.windows(2) {
            let ((t0, p0), (t1, p1)) = (w[0], w[1]);
            if t_s <= t1 {
                return p0 + (p1 - p0) * (t_s - t0) / (t1 - t0);
            }
        }
        points[points.len() - 1].1
    }

    /// The time (s) at which the pitch table first falls below `held_rad` (the end of the held
    /// start path): the start of the first interval that descends below it.
    pub fn table_leaves_s(points: &[(f64, f64)], held_rad: f64) -> f64 {
        let tol = 1e-12;
        if points.first().is_some_and(|p| p.1 < held_rad - tol) {
            return points[0].0;
        }
        for w in points.windows(2) {
            if w[1].1 < held_rad - tol {
                return w[0].0;
            }
        }
        f64::INFINITY
    }
}

/// The explicit law's commanded pitch (rad) for the target altitude `target_alt_m` and time to
/// go `t_go_s`.
pub fn explicit_pitch_rad(v: &AscentView, target_alt_m: f64, t_go_s: f64) -> f64 {
    let t = t_go_s.max(TIME_TO_GO_FLOOR_S);
    let a_r = 6.0 * (target_alt_m - v.alt_m) / (t * t) - 4.0 * v.vertical_speed_m_s / t;
    let vh = v.inertial_horizontal_speed_m_s;
    let need = a_r + v.gravity_m_s2 - vh * vh / v.r_m;
    if v.thrust_m_s2 <= 0.0 {
        return 0.0;
    }
    crate::math::DetMath::dasin((need / v.thrust_m_s2).clamp(-1.0, 1.0))
}
