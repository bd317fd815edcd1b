//! The phases of an entry (lecture notes 2.4): entry interface, onset of significant
//! deceleration, peak heat flux, peak deceleration, end of the hypersonic phase (Mach 5) and the
//! descent below it; and the first skip of a skip entry with its apogee.

use serde::Serialize;

use super::trajectory::{EventKind, Trajectory};
use crate::math::DetMath;

/// A marked instant of an entry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Phase {
    /// `entry-interface`, `deceleration-onset`, `peak-heat-flux` (the convective,
    /// Sutton–Graves, peak), `peak-total-heat-flux` (convective plus radiative, where the
    /// planet has a radiative relation and the run met radiation), `peak-deceleration`,
    /// `hypersonic-end`, `subsonic` or `end`.
    pub name: &'static str,
    /// Time (s).
    pub time_s: f64,
    /// Altitude (m).
    pub altitude_m: f64,
    /// Speed (m/s).
    pub speed_m_s: f64,
}

/// A stretch of time between two phase marks, drawn as a band on the time plots.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhaseBand {
    /// `upper atmosphere`, `hypersonic entry` or `descent`.
    pub name: &'static str,
    /// Start (s).
    pub t0_s: f64,
    /// End (s).
    pub t1_s: f64,
}

/// The first skip of a skip entry: the vehicle climbed after a first pull-up.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Skip {
    /// Time of the bottom of the first dive (γ = 0 going up) (s).
    pub pull_up_time_s: f64,
    /// Altitude of the bottom of the first dive (m).
    pub pull_up_altitude_m: f64,
    /// Time of the apogee of the skip (s); `None` when it lies after the run (skip-out).
    pub apogee_time_s: Option<f64>,
    /// Apogee altitude (m): found on the trajectory, or after a skip-out the apoapsis of the
    /// osculating Kepler orbit at the stop; `None` when that orbit is open (escape).
    pub apogee_altitude_m: Option<f64>,
    /// Whether the apogee is beyond the entry interface (the vehicle left the atmosphere).
    pub left_atmosphere: bool,
    /// Whether the skip-out leaves on an open (hyperbolic or parabolic) orbit: it has no
    /// apogee, so `apogee_altitude_m` and `apogee_time_s` are null (the orbit section says it
    /// the same way).
    pub escape: bool,
}

impl Trajectory {
    /// The entry's phase marks in time order (only those the run reached).
    pub fn phases(&self) -> Vec<Phase> {
        let Some(first) = self.samples.first() else {
            return Vec::new();
        };
        let last = self.summary.final_sample;
        let mut out = Vec::new();
        if first.flight_path_rad <= 0.0 {
            out.push(Phase {
                name: "entry-interface",
                time_s: first.t_s,
                altitude_m: first.alt_m,
                speed_m_s: first.speed_m_s,
            });
        }
        let mut ev = |name, kind| {
            if let Some(e) = self.event(kind) {
                out.push(Phase {
                    name,
                    time_s: e.t_s,
                    altitude_m: e.alt_m,
                    speed_m_s: e.speed_m_s,
                });
            }
        };
        ev("deceleration-onset", EventKind::DecelerationOnset);
        ev("hypersonic-end", EventKind::HypersonicEnd);
        ev("subsonic", EventKind::Subsonic);
        let s = &self.summary;
        // The total's peak is a mark of its own only where radiation adds to the convection.
        let radiative = s.peak_radiative_heat_flux.value > 0.0;
        for (name, p, shown) in [
            ("peak-heat-flux", &s.peak_heat_flux, true),
            ("peak-total-heat-flux", &s.peak_total_heat_flux, radiative),
            ("peak-deceleration", &s.peak_deceleration, true),
        ] {
            if shown && p.value > 0.0 {
                out.push(Phase {
                    name,
                    time_s: p.t_s,
                    altitude_m: p.alt_m,
                    speed_m_s: p.speed_m_s,
                });
            }
        }
        out.push(Phase {
            name: "end",
            time_s: last.t_s,
            altitude_m: last.alt_m,
            speed_m_s: last.speed_m_s,
        });
        out.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
        out
    }

    /// The bands between the phase marks: upper atmosphere (entry interface to the onset of
    /// deceleration), hypersonic entry (onset to Mach 5), descent (Mach 5 to the end).
    pub fn phase_bands(&self) -> Vec<PhaseBand> {
        let end = self.summary.final_sample.t_s;
        let t0 = self.samples.first().map_or(0.0, |s| s.t_s);
        let onset = self.event(EventKind::DecelerationOnset).map(|e| e.t_s);
        let hyper_end = self.event(EventKind::HypersonicEnd).map(|e| e.t_s);
        let mut out = Vec::new();
        if let Some(on) = onset {
            out.push(PhaseBand {
                name: "upper atmosphere",
                t0_s: t0,
                t1_s: on,
            });
            out.push(PhaseBand {
                name: "hypersonic entry",
                t0_s: on,
                t1_s: hyper_end.unwrap_or(end),
            });
        }
        if let Some(h) = hyper_end {
            out.push(PhaseBand {
                name: "descent",
                t0_s: h,
                t1_s: end,
            });
        }
        out
    }

    /// The first skip, if the vehicle pulled up and climbed (a periapsis inside the run after
    /// which the flight-path angle stayed positive for a while).
    pub fn first_skip(&self) -> Option<Skip> {
        let pull = self
            .events
            .iter()
            .find(|e| e.kind == EventKind::Periapsis && e.t_s > 0.0)?;
        let apo = self
            .events
            .iter()
            .find(|e| e.kind == EventKind::Apoapsis && e.t_s > pull.t_s);
        let start_alt = self.samples.first().map_or(0.0, |s| s.alt_m);
        if let Some(a) = apo {
            return Some(Skip {
                pull_up_time_s: pull.t_s,
                pull_up_altitude_m: pull.alt_m,
                apogee_time_s: Some(a.t_s),
                apogee_altitude_m: Some(a.alt_m),
                left_atmosphere: a.alt_m >= start_alt,
                escape: false,
            });
        }
        // Climbing at the end: the apoapsis of the osculating orbit (inertial velocity).
        let f = self.summary.final_sample;
        if f.flight_path_rad <= 0.0 {
            return None;
        }
        let r = f.alt_m + self.world.planet.radius_m;
        let vi = self.inertial_velocity(&f);
        let mu = self.world.planet.mu_m3_s2;
        let energy = 0.5 * vi.speed_m_s * vi.speed_m_s - mu / r;
        let apogee = if energy < 0.0 {
            let a = -mu / (2.0 * energy);
            let h = r * vi.speed_m_s * vi.flight_path_rad.dcos();
            let e = (1.0 - h * h / (mu * a)).max(0.0).sqrt();
            Some(a * (1.0 + e) - self.world.planet.radius_m)
        } else {
            None
        };
        Some(Skip {
            pull_up_time_s: pull.t_s,
            pull_up_altitude_m: pull.alt_m,
            apogee_time_s: None,
            apogee_altitude_m: apogee,
            left_atmosphere: true,
            escape: apogee.is_none(),
        })
    }
}
