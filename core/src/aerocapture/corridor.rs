//! The aerocapture corridor by bisection on the entry flight-path angle (the bisection itself,
//! one pass at a time, is [`super::CorridorSearch`]).

use crate::orbit::OrbitElements;
use crate::scenario::Scenario;
use crate::trajectory::{StopReason, Trajectory};
use crate::vehicle::{Bank, Drag};

use super::corridor_search::CorridorSearch;

/// What the corridor's two passes fly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CorridorMode {
    /// Lift modulation: full lift down for the overshoot limit, full lift up for the
    /// undershoot limit, at the vehicle's L/D.
    Lift,
    /// Drag modulation (L/D = 0): the vehicle's β for the overshoot limit, β × `beta_ratio`
    /// (the drag skirt jettisoned at once) for the undershoot limit.
    DragModulation {
        /// β₂ / β₁ (> 1).
        beta_ratio: f64,
    },
}

/// How a pass leaves the atmosphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Exit {
    /// Back out through the entry interface on a closed orbit.
    Orbit(OrbitElements),
    /// Back out on a hyperbola: not captured.
    Escape(OrbitElements),
    /// It never leaves: the run ended inside the atmosphere (the stop reason's id).
    Inside(&'static str),
}

impl Exit {
    /// The exit apoapsis altitude (m) as the bisection compares it: +∞ for an escape, −∞ for
    /// a vehicle that stays in the atmosphere.
    pub fn apoapsis_m(&self) -> f64 {
        match self {
            Self::Orbit(e) => e.apogee_alt_m,
            Self::Escape(_) => f64::INFINITY,
            Self::Inside(_) => f64::NEG_INFINITY,
        }
    }
}

/// One atmospheric pass at one entry flight-path angle (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Pass {
    /// Entry flight-path angle (rad).
    pub flight_path_rad: f64,
    /// How it leaves.
    pub exit: Exit,
    /// Peak sensed deceleration (g).
    pub peak_deceleration_g: f64,
    /// Peak stagnation-point convective heat flux (W/m²).
    pub peak_heat_flux_w_m2: f64,
    /// Convective heat load (J/m²).
    pub heat_load_j_m2: f64,
    /// Time in the atmosphere (s).
    pub duration_s: f64,
}

/// One limit of the corridor: the angle, the pass flown there, the bisection's iterations.
#[derive(Debug, Clone, PartialEq)]
pub struct CorridorLimit {
    /// The limit's entry flight-path angle (rad), to [`TOLERANCE_RAD`].
    pub flight_path_rad: f64,
    /// The pass at that angle.
    pub pass: Pass,
    /// Passes flown by the bisection.
    pub iterations: usize,
}

/// The corridor (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Corridor {
    /// The target apoapsis altitude (m).
    pub target_apoapsis_m: f64,
    /// What was flown.
    pub mode: CorridorMode,
    /// The shallowest angle that still captures (full lift down, or the full drag).
    pub overshoot: CorridorLimit,
    /// The steepest angle that still reaches the target (full lift up, or the low drag).
    pub undershoot: CorridorLimit,
}

impl Corridor {
    /// The corridor's width: overshoot minus undershoot (rad; negative when the two limits
    /// cross and no angle captures to the target).
    pub fn width_rad(&self) -> f64 {
        self.overshoot.flight_path_rad - self.undershoot.flight_path_rad
    }
}

/// Why a corridor could not be found.
#[derive(Debug, Clone, PartialEq)]
pub enum CorridorError {
    /// The bracket holds no limit: the exit apoapsis at both its ends lies on the same side of
    /// the target (m, ±∞ for an escape or no exit).
    NoLimitInBracket {
        /// `overshoot` or `undershoot`.
        limit: &'static str,
        /// The exit apoapsis at the bracket's steep end and at its shallow end (m).
        apoapsis_m: (f64, f64),
    },
}

/// The largest target apoapsis altitude a corridor is asked for (m): beyond it the capture is
/// an escape in all but name (the command line and the app both refuse more).
pub const MAX_TARGET_APOAPSIS_M: f64 = 1.0e10;

/// Whether `(steep, shallow)` (rad) is a bracket of arriving entry angles the search can take:
/// −90° < steep < shallow < 0.
pub fn is_bracket((steep, shallow): (f64, f64)) -> bool {
    steep.is_finite()
        && shallow.is_finite()
        && -std::f64::consts::FRAC_PI_2 < steep
        && steep < shallow
        && shallow < 0.0
}

/// The bisection's tolerance on the flight-path angle: 1e-6° (rad).
pub const TOLERANCE_RAD: f64 = 1e-6 * std::f64::consts::PI / 180.0;

/// `base` prepared for a corridor pass: no guidance, no target, no parachutes, the bank and the
/// drag of `mode`'s limit (`overshoot`), stopping at the exit (the skip-out through the entry
/// interface) or inside.
pub fn pass_scenario(base: &Scenario, mode: CorridorMode, overshoot: bool) -> Scenario {
    let mut sc = base.clone();
    let w = &mut sc.world;
    w.entry_guidance = None;
    w.target = None;
    w.descent = Default::default();
    w.vehicle.drag_area_under_canopy_m2 = None;
    match mode {
        CorridorMode::Lift => {
            w.vehicle.bank = Bank::Constant(if overshoot { std::f64::consts::PI } else { 0.0 });
        }
        CorridorMode::DragModulation { beta_ratio } => {
            w.vehicle.lift_to_drag = 0.0;
            w.vehicle.bank = Bank::Constant(0.0);
            if !overshoot {
                // β × R with the same mass: the drag coefficient over R.
                w.vehicle.drag = match &w.vehicle.drag {
                    Drag::Constant(cd) => Drag::Constant(cd / beta_ratio),
                    Drag::MachTable(t) => {
                        let mut t = t.clone();
                        t.y.iter_mut().for_each(|y| *y /= beta_ratio);
                        Drag::MachTable(t)
                    }
                };
            }
        }
    }
    sc.stop.skip_out = true;
    sc.stop.altitude_m = None;
    sc.stop.speed_m_s = None;
    sc.stop.lands = false;
    sc
}

/// The pass of `sc` stops, captured below the target, once its specific energy falls under
/// −μ / r_t (r_t the target apoapsis radius): its orbit's major axis 2a is then below r_t, so
/// its apoapsis, which is at most 2a, can no longer reach the target whatever the rest of the
/// pass does (drag only takes energy away). A steep pass that would fall to the ground (hours
/// at Titan) ends in seconds.
pub(super) fn with_energy_stop(mut sc: Scenario, target_apoapsis_m: f64) -> Scenario {
    let r_t = sc.world.planet.radius_m + target_apoapsis_m;
    sc.stop.energy_j_kg = Some(-sc.world.planet.mu_m3_s2 / r_t);
    sc
}

/// The passes of `mode`'s overshoot (`overshoot`) or undershoot configuration of `base` at
/// each entry angle of `angles_rad`, each stopped only once it can no longer leave the
/// atmosphere (its energy under −μ/r_EI: the major axis 2a below the interface radius): the
/// curve of exit apoapsis against entry angle that the corridor cuts at its target (the
/// corridor figure). Also returns each pass's trajectory.
pub fn sweep(
    base: &Scenario,
    mode: CorridorMode,
    overshoot: bool,
    angles_rad: &[f64],
) -> Vec<(Pass, Trajectory)> {
    let sc = sweep_scenario(base, mode, overshoot);
    angles_rad.iter().map(|&g| fly_pass(&sc, g)).collect()
}

/// `base` prepared for a sweep pass of `mode`'s overshoot (`overshoot`) or undershoot
/// configuration: stopped only once it can no longer leave the atmosphere (see [`sweep`]).
pub fn sweep_scenario(base: &Scenario, mode: CorridorMode, overshoot: bool) -> Scenario {
    let mut sc = pass_scenario(base, mode, overshoot);
    sc.stop.energy_j_kg = Some(-sc.world.planet.mu_m3_s2 / sc.start.r_m);
    sc
}

/// Flies `sc` from its start at entry flight-path angle `gamma_rad` and reads the pass.
pub fn fly_pass(sc: &Scenario, gamma_rad: f64) -> (Pass, Trajectory) {
    let mut s = sc.clone();
    s.start.flight_path_rad = gamma_rad;
    let t = s.run();
    let f = t.summary.final_sample;
    let exit = if t.stop_reason == StopReason::SkipOut {
        match s.world.osculating_orbit(&t.state_of(&f)) {
            Some(e) if e.eccentricity < 1.0 && e.energy_j_kg < 0.0 => Exit::Orbit(e),
            Some(e) => Exit::Escape(e),
            None => Exit::Inside("no-orbit"),
        }
    } else {
        // Ended inside: fell to the ground, ran out of time, or lost the energy to reach the
        // target (the corridor's early stop).
        Exit::Inside(t.stop_reason.id())
    };
    let pass = Pass {
        flight_path_rad: gamma_rad,
        exit,
        peak_deceleration_g: t.summary.peak_deceleration.value,
        peak_heat_flux_w_m2: t.summary.peak_heat_flux.value,
        heat_load_j_m2: t.summary.heat_load_j_m2,
        duration_s: f.t_s,
    };
    (pass, t)
}

/// The corridor of `base` (its start state but for the flight-path angle) to a target apoapsis
/// altitude `target_apoapsis_m`, each limit bisected within `bracket_rad` (steep, shallow) to
/// [`TOLERANCE_RAD`].
pub fn corridor(
    base: &Scenario,
    target_apoapsis_m: f64,
    bracket_rad: (f64, f64),
    mode: CorridorMode,
) -> Result<Corridor, CorridorError> {
    let mut search = CorridorSearch::new(base, target_apoapsis_m, bracket_rad, mode);
    loop {
        if let Some(found) = search.step() {
            return found;
        }
    }
}
