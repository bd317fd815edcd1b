//! What an ascent achieved: the burnout of each stage, the osculating orbit at the end, and the
//! Δv budget (lecture notes 3.4.3) integrated along the flight.
//!
//! The budget is written for the inertial speed v_i, whose rate is the projection of the
//! forces on the inertial velocity direction v̂_i:
//! d|v_i|/dt = T/m − (T/m)(1 − cos α) − (D/m) (V̂ · v̂_i) + g⃗ · v̂_i,
//! with α the angle between the thrust and v_i and V̂ the planet-relative velocity direction
//! (drag opposes the airspeed). Over the flight: achieved = ideal − pressure − steering − drag −
//! gravity (+ the pitch-over kick, a turn of the velocity by the file's angle, which changes
//! v_i slightly). Ideal is Σ c_vac ln(m0/mf) over every burn (mass drops between); the thrust
//! lost to the ambient pressure, ∫ p_a A_e/m dt, is its own term. Each term is a 3-point Gauss
//! quadrature on every step's continuous output. Over a held start path the force that holds
//! the path (a rail against gravity, or the balance of the Coriolis force in a vertical rise) is
//! normal to the airspeed but not to v_i: its part along v_i is the held-path term.

use super::AscentVehicle;
use crate::dense_output::GAUSS3;
use crate::dynamics::Observation;
use crate::math::DetMath;
use crate::orbit::OrbitElements;
use crate::trajectory::{EventKind, Sample, Trajectory};
use crate::units::rad_to_deg;

/// A stage's burnout.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Burnout {
    /// Stage number (1 = the bottom stage).
    pub stage: usize,
    /// Stage name.
    pub name: String,
    /// The sample at burnout (before the stage is dropped).
    pub sample: Sample,
    /// Inertial speed (m/s).
    pub inertial_speed_m_s: f64,
    /// Inertial flight-path angle (rad).
    pub inertial_flight_path_rad: f64,
}

/// The Δv budget of an ascent (m/s).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct DeltaVBudget {
    /// Σ c_vac ln(m0/mf) over the burns.
    pub ideal_m_s: f64,
    /// ∫ p_a A_e / m dt: thrust lost to the ambient pressure.
    pub pressure_loss_m_s: f64,
    /// ∫ −g⃗ · v̂_i dt (g sin γ_i for central gravity).
    pub gravity_loss_m_s: f64,
    /// ∫ (D/m) V̂ · v̂_i dt.
    pub drag_loss_m_s: f64,
    /// ∫ (T/m)(1 − cos α) dt, α from the inertial velocity.
    pub steering_loss_m_s: f64,
    /// The part of it from pointing the thrust off the planet-relative velocity,
    /// ∫ (T/m)(1 − cos α_rel) dt; the rest turns the pad's velocity (the planet's spin) into the
    /// flight direction.
    pub steering_off_airspeed_m_s: f64,
    /// Change of |v_i| at the pitch-over kick.
    pub kick_m_s: f64,
    /// ∫ a_held · v̂_i dt: what the force holding the start path added.
    pub held_path_m_s: f64,
    /// |v_i| at the start (the pad's speed on a rotating planet).
    pub start_speed_m_s: f64,
    /// |v_i| at the end minus at the start.
    pub achieved_m_s: f64,
}

impl DeltaVBudget {
    /// ideal − losses + kick − achieved: zero but for the quadrature and the held path's force.
    pub fn closure_error_m_s(&self) -> f64 {
        self.ideal_m_s
            - self.pressure_loss_m_s
            - self.gravity_loss_m_s
            - self.drag_loss_m_s
            - self.steering_loss_m_s
            + self.kick_m_s
            + self.held_path_m_s
            - self.achieved_m_s
    }
}

/// Local (up, east, north) vectors of an observation: the airspeed direction, the inertial
/// velocity and the normal (lift at zero bank) direction.
fn local_vectors(o: &Observation, omega_rad_s: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
    let s = &o.state;
    let (sg, cg) = s.flight_path_rad.dsin_cos();
    let (ss, cs) = s.heading_rad.dsin_cos();
    let along = [sg, cg * ss, cg * cs];
    let normal = [cg, -sg * ss, -sg * cs];
    let v = s.speed_m_s;
    let vi = [
        v * along[0],
        v * along[1] + omega_rad_s * s.r_m * s.lat_rad.dcos(),
        v * along[2],
    ];
    (along, vi, normal)
}

/// The acceleration (m/s², in the vertical plane towards up and sideways) that holds γ and ψ on
/// a held path over the sphere: what makes γ̇ = ψ̇ = 0 in the spherical equations.
fn held_force(
    w: &crate::world::World,
    o: &Observation,
    g: crate::gravity::LocalGravity,
) -> (f64, f64) {
    let s = &o.state;
    let om = w.omega_rad_s();
    let (v, r) = (s.speed_m_s, s.r_m);
    let (sg, cg) = s.flight_path_rad.dsin_cos();
    let (sp, cp) = s.lat_rad.dsin_cos();
    let (ss, cs) = s.heading_rad.dsin_cos();
    let n_v = -(v * v / r - g.down_m_s2) * cg + g.north_m_s2 * sg * cs
        - 2.0 * om * v * cp * ss
        - om * om * r * cp * (cg * cp + sg * sp * cs);
    let n_s = -(v * v / r) * cg * cg * ss * (sp / cp)
        + g.north_m_s2 * ss
        + 2.0 * om * v * (sg * cp * cs - cg * sp)
        - om * om * r * sp * cp * ss;
    (n_v, n_s)
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: &[f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

impl Trajectory {
    /// The launch vehicle, if this run flew one.
    pub fn launch_vehicle(&self) -> Option<&AscentVehicle> {
        self.world.ascent.as_ref()
    }

    /// Each stage's burnout, in order.
    pub fn burnouts(&self) -> Vec<Burnout> {
        let Some(a) = self.launch_vehicle() else {
            return Vec::new();
        };
        self.events
            .iter()
            .filter(|e| matches!(e.kind, EventKind::StageBurnout | EventKind::OrbitInsertion))
            .filter_map(|e| {
                let k = e.index?;
                let sample = *self.samples.iter().find(|s| s.t_s == e.t_s)?;
                let vi = self.inertial_velocity(&sample);
                Some(Burnout {
                    stage: k + 1,
                    name: a.stages[k].name.clone(),
                    sample,
                    inertial_speed_m_s: vi.speed_m_s,
                    inertial_flight_path_rad: vi.flight_path_rad,
                })
            })
            .collect()
    }

    /// The osculating orbit at the end of the run (none on the flat model).
    pub fn final_orbit(&self) -> Option<OrbitElements> {
        let f = self.samples.last()?;
        self.world.osculating_orbit(&self.state_of(f))
    }

    /// The planet-relative state of a sample.
    pub fn state_of(&self, x: &Sample) -> crate::state::SphericalState {
        crate::state::SphericalState {
            r_m: self.world.planet.radius_m + x.alt_m,
            lon_rad: x.lon_rad,
            lat_rad: x.lat_rad,
            speed_m_s: x.speed_m_s,
            flight_path_rad: x.flight_path_rad,
            heading_rad: x.heading_rad,
            mass_kg: x.mass_kg,
            heat_load_j_m2: x.heat_load_j_m2,
        }
    }

    /// The highest altitude of the run (m): samples and the apoapsis events.
    pub fn max_altitude_m(&self) -> f64 {
        let samples = self.samples.iter().map(|s| s.alt_m);
        let events = self
            .events
            .iter()
            .filter(|e| e.kind == EventKind::Apoapsis)
            .map(|e| e.alt_m);
        samples.chain(events).fold(f64::NEG_INFINITY, f64::max)
    }

    /// The Δv budget of an ascent, integrated along the run.
    pub fn delta_v_budget(&self) -> Option<DeltaVBudget> {
        let a = self.launch_vehicle()?;
        let w = &self.world;
        let omega = w.omega_rad_s();
        let mut b = DeltaVBudget::default();
        let end_t = self.samples.last()?.t_s;
        let n = self.segments.len();
        let mut previous_end: Option<f64> = None;
        for (i, seg) in self.segments.iter().enumerate() {
            let t0 = seg.step.t0_s;
            let t1 = if i + 1 < n {
                self.segments[i + 1].step.t0_s
            } else {
                end_t
            }
            .min(seg.step.t1_s());
            let observe = |t: f64| w.observe_in(seg.formulation, &seg.config, t, &seg.step.at(t));
            let speed_i = |o: &Observation| norm(&local_vectors(o, omega).1);
            let start = observe(t0);
            if let Some(prev) = previous_end {
                b.kick_m_s += speed_i(&start) - prev;
            } else {
                b.start_speed_m_s = speed_i(&start);
            }
            let end = observe(t1);
            previous_end = Some(speed_i(&end));
            if t1 <= t0 {
                continue;
            }
            let st = &seg.config.ascent;
            if st.burning {
                let s = &a.stages[st.stage];
                b.ideal_m_s +=
                    s.exhaust_speed_vacuum_m_s() * (start.state.mass_kg / end.state.mass_kg).dln();
            }
            let (mid, half) = (0.5 * (t0 + t1), 0.5 * (t1 - t0));
            for &(x, wt) in &GAUSS3 {
                let o = observe(mid + half * x);
                let c = &o.conditions;
                let (along, vi, normal) = local_vectors(&o, omega);
                let vn = norm(&vi);
                if vn == 0.0 {
                    continue;
                }
                let vhat = [vi[0] / vn, vi[1] / vn, vi[2] / vn];
                let m = o.state.mass_kg;
                let (ss, cs) = o.state.heading_rad.dsin_cos();
                let side = [0.0, cs, -ss];
                let thrust_i = c.thrust_along_m_s2 * dot(&along, &vhat)
                    + c.thrust_normal_m_s2 * dot(&normal, &vhat)
                    + c.thrust_side_m_s2 * dot(&side, &vhat);
                b.steering_loss_m_s += wt * half * (c.thrust_m_s2 - thrust_i);
                b.steering_off_airspeed_m_s += wt * half * (c.thrust_m_s2 - c.thrust_along_m_s2);
                b.drag_loss_m_s += wt * half * c.drag_m_s2 * dot(&along, &vhat);
                let g = crate::gravity::local(w.gravity, &w.planet, o.state.r_m, o.state.lat_rad);
                b.gravity_loss_m_s += wt * half * (g.down_m_s2 * vhat[0] - g.north_m_s2 * vhat[2]);
                if st.burning {
                    let s = &a.stages[st.stage];
                    b.pressure_loss_m_s += wt * half * (s.vacuum_thrust_n / m - c.thrust_m_s2);
                }
                if let crate::dynamics::Formulation::HeldPath { flat: false } = seg.formulation {
                    let (n_v, n_s) = held_force(w, &o, g);
                    b.held_path_m_s +=
                        wt * half * (n_v * dot(&normal, &vhat) + n_s * dot(&side, &vhat));
                }
            }
        }
        b.achieved_m_s = previous_end? - b.start_speed_m_s;
        Some(b)
    }

    /// The ascent's part of the JSON summary: burnouts, highest altitude, max-Q, the orbit at
    /// the end (when reached) and the Δv budget; `null`s for a run without a launch vehicle.
    pub fn ascent_json(&self) -> serde_json::Value {
        let Some(budget) = self.delta_v_budget() else {
            return serde_json::Value::Null;
        };
        let burnouts: Vec<_> = self
            .burnouts()
            .iter()
            .map(|b| {
                serde_json::json!({
                    "stage": b.stage,
                    "name": b.name,
                    "time_s": b.sample.t_s,
                    "altitude_m": b.sample.alt_m,
                    "speed_m_s": b.sample.speed_m_s,
                    "inertial_speed_m_s": b.inertial_speed_m_s,
                    "flight_path_deg": rad_to_deg(b.sample.flight_path_rad),
                    "inertial_flight_path_deg": rad_to_deg(b.inertial_flight_path_rad),
                    "mass_kg": b.sample.mass_kg,
                    "downrange_m": b.sample.downrange_m,
                })
            })
            .collect();
        let orbit = self.final_orbit();
        let reached = orbit.is_some_and(|o| o.is_orbit(&self.world));
        let q = &self.summary.peak_dynamic_pressure;
        serde_json::json!({
            "burnouts": burnouts,
            "max_altitude_m": self.max_altitude_m(),
            "max_dynamic_pressure": {
                "value_pa": q.value,
                "time_s": q.t_s,
                "altitude_m": q.alt_m,
            },
            "orbit_reached": reached,
            "orbit": orbit.filter(|_| reached).map(|o| orbit_json(&o, true)),
            "final_osculating_orbit": orbit.map(|o| orbit_json(&o, false)),
            "delta_v_budget": {
                "ideal_m_s": budget.ideal_m_s,
                "pressure_loss_m_s": budget.pressure_loss_m_s,
                "gravity_loss_m_s": budget.gravity_loss_m_s,
                "drag_loss_m_s": budget.drag_loss_m_s,
                "steering_loss_m_s": budget.steering_loss_m_s,
                "steering_off_airspeed_m_s": budget.steering_off_airspeed_m_s,
                "pitch_over_kick_m_s": budget.kick_m_s,
                "held_path_m_s": budget.held_path_m_s,
                "start_speed_m_s": budget.start_speed_m_s,
                "achieved_m_s": budget.achieved_m_s,
                "closure_error_m_s": budget.closure_error_m_s(),
            },
        })
    }
}

/// An orbit's JSON: perigee, apogee and eccentricity (and, `in_full`, the inclination, period
/// and semi-major axis). An escape orbit (e ≥ 1) has no apogee and no period: those keys are
/// left out and `"escape": true` says why.
fn orbit_json(o: &OrbitElements, in_full: bool) -> serde_json::Value {
    let mut doc = serde_json::json!({
        "perigee_alt_m": o.perigee_alt_m,
        "eccentricity": o.eccentricity,
        "escape": !o.apogee_alt_m.is_finite(),
    });
    if let serde_json::Value::Object(m) = &mut doc {
        if o.apogee_alt_m.is_finite() {
            m.insert("apogee_alt_m".into(), o.apogee_alt_m.into());
        }
        if in_full {
            m.insert(
                "inclination_deg".into(),
                rad_to_deg(o.inclination_rad).into(),
            );
            m.insert("semi_major_axis_m".into(), o.semi_major_axis_m.into());
            if o.period_s.is_finite() {
                m.insert("period_s".into(), o.period_s.into());
            }
        }
    }
    doc
}
