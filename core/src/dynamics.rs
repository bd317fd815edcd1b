//! The equations of motion: the spherical rotating-planet system of the lecture notes (and its
//! particular cases), and an independent Cartesian inertial formulation.
//!
//! Spherical form (DESIGN.md), with D, L, T accelerations, gravity g_d down and g_n north:
//! ```text
//! ṙ = V sin γ
//! λ̇ = V cos γ sin ψ / (r cos φ)
//! φ̇ = V cos γ cos ψ / r
//! V̇ = T_V − D − g_d sin γ + g_n cos γ cos ψ + ω² r cos φ (sin γ cos φ − cos γ sin φ cos ψ)
//! γ̇ = [L cos σ + T_n + (V²/r − g_d) cos γ − g_n sin γ cos ψ] / V + 2ω cos φ sin ψ
//!      + ω² r cos φ (cos γ cos φ + sin γ sin φ cos ψ) / V
//! ψ̇ = [(L sin σ + T_s) / cos γ + (V²/r) cos γ sin ψ tan φ − g_n sin ψ / cos γ] / V
//!      − 2ω (tan γ cos φ cos ψ − sin φ) + ω² r sin φ cos φ sin ψ / (V cos γ)
//! ṁ = −T / (Isp g0),   Q̇ = q_conv
//! ```
//! T_V, T_n, T_s are the thrust's components along V, normal to it in the vertical plane and
//! sideways (T cos ε, T sin ε cos σ, T sin ε sin σ for an engine rolled with the lift).
//! The flat form keeps ṙ, V̇ and γ̇ without V²/r and the rotation, with λ, φ the east and north
//! distances over R. The Cartesian form integrates Newton's law in the inertial frame.

use crate::math::DetMath;
use nalgebra::Vector3;

use super::configuration::Configuration;
use super::forces::{FlightConditions, Kinematics};
use super::gravity;
use super::state::{STATE_DIM, SphericalState, StateVector, rotate_z};
use super::world::{PlanetModel, World};

/// Which set of state variables and equations is integrated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Formulation {
    /// `[r, λ, φ, V, γ, ψ, m, Q]` with the spherical equations (rotating or not, per the model).
    Spherical,
    /// `[R + h, x/R, y/R, V, γ, ψ, m, Q]` with the flat non-rotating equations.
    Flat,
    /// `[x, y, z, vx, vy, vz, m, Q]`, Newton's law in the inertial frame.
    Cartesian,
    /// `[r, x, y, v_up, v_east, v_north, m, Q]`: the flat model near the vertical, where the
    /// flat equations' 1/cos γ is singular: Newton's law in the flat frame (x east, y north,
    /// r = R + h up), the same forces and gravity as [`Formulation::Flat`].
    FlatCartesian,
    /// The quasi-steady terminal descent under a fully open canopy: the spherical (or, `flat`,
    /// the flat) layout, but the vehicle sinks vertically at the local terminal speed
    /// V_t = √(2 m g_eff / (ρ C_D S)), so only r (and m, Q) change. Valid once the speed has
    /// relaxed to V_t (its time constant V_t/(2g) is seconds, while V_t changes over minutes):
    /// the lag it neglects is V_t²/(4 g H) relative, 10⁻⁴ for a capsule under its main.
    Terminal {
        /// The flat model's layout (λ, φ as distances over R).
        flat: bool,
    },
    /// A held path: the spherical (or, `flat`, the flat) layout with γ and ψ held, as the thrust
    /// (or a launch rail) holds them from the pad until the pitch-over. Only r, λ, φ, V, m, Q
    /// change: V̇ = T − D − g sin γ (+ the planet's spin along the path), with no 1/V term, so
    /// it starts from rest. The force that holds the path is normal to it.
    HeldPath {
        /// The flat model's layout.
        flat: bool,
    },
}

impl Formulation {
    /// The natural formulation of a planet model.
    pub fn for_model(model: PlanetModel) -> Self {
        match model {
            PlanetModel::Flat => Formulation::Flat,
            PlanetModel::Rotating | PlanetModel::NonRotating => Formulation::Spherical,
        }
    }

    /// Whether λ and φ are the flat model's distances over R rather than angles.
    pub fn is_flat(self) -> bool {
        matches!(
            self,
            Self::Flat
                | Self::FlatCartesian
                | Self::Terminal { flat: true }
                | Self::HeldPath { flat: true }
        )
    }
}

/// One instant seen in the lecture notes' variables, with the flight conditions there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// Time since start (s).
    pub t_s: f64,
    /// Planet-relative state.
    pub state: SphericalState,
    /// Altitude above the reference sphere (m).
    pub alt_m: f64,
    /// Flight conditions.
    pub conditions: FlightConditions,
}

impl Observation {
    /// The observation at `t_s` of the planet-relative `state` with its flight `conditions`
    /// (the altitude above `world`'s sphere derived from the radius).
    pub(crate) fn new(
        world: &World,
        t_s: f64,
        state: SphericalState,
        conditions: FlightConditions,
    ) -> Self {
        Self {
            t_s,
            alt_m: state.r_m - world.planet.radius_m,
            state,
            conditions,
        }
    }
}

impl World {
    /// Time derivative of the state vector `y` at time `t_s` in the formulation `f`, with nothing
    /// of the descent system deployed.
    pub fn derivative(&self, f: Formulation, t_s: f64, y: &StateVector) -> StateVector {
        self.derivative_in(f, &Configuration::default(), t_s, y)
    }

    /// Time derivative of the state vector `y` at time `t_s` in the formulation `f` and the
    /// descent configuration `cfg`.
    pub fn derivative_in(
        &self,
        f: Formulation,
        cfg: &Configuration,
        t_s: f64,
        y: &StateVector,
    ) -> StateVector {
        match f {
            Formulation::Spherical => self.spherical_derivative(cfg, t_s, y),
            Formulation::Flat => self.flat_derivative(cfg, t_s, y),
            Formulation::Cartesian => self.cartesian_derivative(cfg, t_s, y),
            Formulation::FlatCartesian => self.flat_cartesian_derivative(cfg, t_s, y),
            Formulation::Terminal { .. } => self.terminal_derivative(cfg, t_s, y),
            Formulation::HeldPath { flat } => self.held_derivative(cfg, t_s, y, flat),
        }
    }

    /// The planet-relative state and flight conditions of `y` at `t_s` in formulation `f`, with
    /// nothing of the descent system deployed.
    pub fn observe(&self, f: Formulation, t_s: f64, y: &StateVector) -> Observation {
        self.observe_in(f, &Configuration::default(), t_s, y)
    }

    /// The planet-relative state and flight conditions of `y` at `t_s` in formulation `f` and
    /// the descent configuration `cfg`.
    pub fn observe_in(
        &self,
        f: Formulation,
        cfg: &Configuration,
        t_s: f64,
        y: &StateVector,
    ) -> Observation {
        let state = match f {
            Formulation::Spherical | Formulation::Flat | Formulation::HeldPath { .. } => {
                SphericalState::from_vector(y)
            }
            Formulation::Cartesian => SphericalState::from_cartesian(y, t_s, self.omega_rad_s()),
            Formulation::FlatCartesian => {
                SphericalState::from_flat_cartesian(y, self.planet.radius_m)
            }
            Formulation::Terminal { .. } => self.terminal_state(cfg, t_s, y),
        };
        let k = self.kinematics(t_s, &state, state.flight_path_rad.dsin());
        // The spherical and Cartesian forms carry the heading that the yaw steering needs.
        let oriented = matches!(f, Formulation::Spherical | Formulation::Cartesian);
        let conditions = self.conditions_oriented(cfg, &k, oriented.then_some(&state));
        Observation::new(self, t_s, state, conditions)
    }

    /// [`Self::derivative_in`] and, where the formulation carries the state as it is observed
    /// (the spherical one), the flight conditions it computed on the way: identical to those
    /// of [`Self::observe_in`] at the same `t_s` and `y`, so the propagation reuses the last
    /// stage's (f at the step's end) instead of computing them again.
    pub(crate) fn derivative_and_conditions(
        &self,
        f: Formulation,
        cfg: &Configuration,
        t_s: f64,
        y: &StateVector,
    ) -> (StateVector, Option<FlightConditions>) {
        match f {
            Formulation::Spherical => {
                let (d, c) = self.spherical_derivative_and_conditions(cfg, t_s, y);
                (d, Some(c))
            }
            _ => (self.derivative_in(f, cfg, t_s, y), None),
        }
    }

    fn spherical_derivative(&self, cfg: &Configuration, t_s: f64, y: &StateVector) -> StateVector {
        self.spherical_derivative_and_conditions(cfg, t_s, y).0
    }

    // Inlined into both callers, so that the one that drops the conditions never copies them.
    #[inline(always)]
    fn spherical_derivative_and_conditions(
        &self,
        cfg: &Configuration,
        t_s: f64,
        y: &StateVector,
    ) -> (StateVector, FlightConditions) {
        let s = SphericalState::from_vector(y);
        let (r, v) = (s.r_m, s.speed_m_s);
        let (sg, cg) = s.flight_path_rad.dsin_cos();
        let c = self.conditions_oriented(cfg, &self.kinematics(t_s, &s, sg), Some(&s));
        let g = gravity::local(self.gravity, &self.planet, r, s.lat_rad);
        let w = self.omega_rad_s();
        let (sp, cp) = s.lat_rad.dsin_cos();
        let (ss, cs) = s.heading_rad.dsin_cos();
        let (n_vertical, n_side) = c.normal_components();
        let w2r = w * w * r;
        // Four reciprocals instead of a dozen divisions (the right-hand side is the hot path).
        let (inv_v, inv_r, inv_cg, inv_cp) = (1.0 / v, 1.0 / r, 1.0 / cg, 1.0 / cp);
        let v2_r = v * v * inv_r;

        let v_dot = c.thrust_along_m_s2 - c.drag_m_s2 - g.down_m_s2 * sg
            + g.north_m_s2 * cg * cs
            + w2r * cp * (sg * cp - cg * sp * cs);
        let gamma_dot = (n_vertical + (v2_r - g.down_m_s2) * cg - g.north_m_s2 * sg * cs) * inv_v
            + 2.0 * w * cp * ss
            + w2r * cp * (cg * cp + sg * sp * cs) * inv_v;
        let psi_dot =
            (n_side * inv_cg + v2_r * cg * ss * (sp * inv_cp) - g.north_m_s2 * ss * inv_cg) * inv_v
                - 2.0 * w * ((sg * inv_cg) * cp * cs - sp)
                + w2r * sp * cp * ss * inv_v * inv_cg;
        let d = StateVector::from([
            v * sg,
            v * cg * ss * inv_r * inv_cp,
            v * cg * cs * inv_r,
            v_dot,
            gamma_dot,
            psi_dot,
            -c.mass_flow_kg_s,
            c.heat_flux_w_m2,
        ]);
        (d, c)
    }

    /// The state of a terminal-descent vector: sinking vertically at the terminal speed.
    fn terminal_state(&self, cfg: &Configuration, t_s: f64, y: &StateVector) -> SphericalState {
        let mut s = SphericalState::from_vector(y);
        s.speed_m_s = self.terminal_speed_m_s(cfg, t_s, s.r_m, s.lat_rad, s.mass_kg);
        s.flight_path_rad = -std::f64::consts::FRAC_PI_2;
        s
    }

    /// The terminal speed V_t = √(2 m g_eff / (ρ C_D S)) (m/s) at radius `r_m`, latitude
    /// `lat_rad` and mass `mass_kg` in configuration `cfg`: gravity less the centrifugal part of
    /// the planet's spin along the vertical, the drag area of the body and the open canopies at
    /// the Mach number of that speed (one fixed-point pass: C_D barely changes at these speeds).
    pub fn terminal_speed_m_s(
        &self,
        cfg: &Configuration,
        t_s: f64,
        r_m: f64,
        lat_rad: f64,
        mass_kg: f64,
    ) -> f64 {
        let alt = r_m - self.planet.radius_m;
        let air = self.air_at(alt);
        let w = self.omega_rad_s();
        let cp = lat_rad.dcos();
        let g = gravity::local(self.gravity, &self.planet, r_m, lat_rad).down_m_s2
            - w * w * r_m * cp * cp;
        let area = |speed: f64| {
            let k = Kinematics {
                t_s,
                alt_m: alt,
                r_m,
                speed_m_s: speed,
                sin_gamma: -1.0,
                mass_kg,
                inertial_horizontal_speed_m_s: 0.0,
            };
            self.conditions(cfg, &k).drag_area_m2
        };
        let rho = air.density_kg_m3.max(1e-30);
        let v0 = (2.0 * mass_kg * g.max(0.0) / (rho * area(0.0))).sqrt();
        (2.0 * mass_kg * g.max(0.0) / (rho * area(v0))).sqrt()
    }

    fn terminal_derivative(&self, cfg: &Configuration, t_s: f64, y: &StateVector) -> StateVector {
        let s = self.terminal_state(cfg, t_s, y);
        let c = self.conditions(
            cfg,
            &Kinematics {
                t_s,
                alt_m: s.r_m - self.planet.radius_m,
                r_m: s.r_m,
                speed_m_s: s.speed_m_s,
                sin_gamma: -1.0,
                mass_kg: s.mass_kg,
                inertial_horizontal_speed_m_s: 0.0,
            },
        );
        let mut d = StateVector::zeros();
        d[0] = -s.speed_m_s;
        d[STATE_DIM - 2] = -c.mass_flow_kg_s;
        d[STATE_DIM - 1] = c.heat_flux_w_m2;
        d
    }

    /// The motion the forces see in a planet-relative state `s` at `t_s`, with sin γ `sin_gamma`
    /// (already at hand where it is called); the inertial horizontal speed only when a law
    /// needs it.
    fn kinematics(&self, t_s: f64, s: &SphericalState, sin_gamma: f64) -> Kinematics {
        Kinematics {
            t_s,
            alt_m: s.r_m - self.planet.radius_m,
            r_m: s.r_m,
            speed_m_s: s.speed_m_s,
            sin_gamma,
            mass_kg: s.mass_kg,
            inertial_horizontal_speed_m_s: if self.needs_inertial_horizontal_speed() {
                self.inertial_horizontal_speed_m_s(s)
            } else {
                0.0
            },
        }
    }

    /// The inertial horizontal speed (m/s) of a planet-relative state: the relative velocity's
    /// horizontal part plus the surface's speed ω r cos φ eastwards (none on a flat planet).
    pub fn inertial_horizontal_speed_m_s(&self, s: &SphericalState) -> f64 {
        let cg = s.flight_path_rad.dcos();
        if self.model == PlanetModel::Flat {
            return (s.speed_m_s * cg).abs();
        }
        let (ss, cs) = s.heading_rad.dsin_cos();
        let east = s.speed_m_s * cg * ss + self.omega_rad_s() * s.r_m * s.lat_rad.dcos();
        east.dhypot(s.speed_m_s * cg * cs)
    }

    /// The held path's derivative: γ and ψ fixed, the speed along the path driven by the thrust,
    /// drag and the components of gravity and of the planet's spin along it.
    fn held_derivative(
        &self,
        cfg: &Configuration,
        t_s: f64,
        y: &StateVector,
        flat: bool,
    ) -> StateVector {
        let s = SphericalState::from_vector(y);
        let (r, v) = (s.r_m, s.speed_m_s);
        let (sg, cg) = s.flight_path_rad.dsin_cos();
        let (ss, cs) = s.heading_rad.dsin_cos();
        let c = self.conditions(cfg, &self.kinematics(t_s, &s, sg));
        let along = c.thrust_along_m_s2 - c.drag_m_s2;
        let (lon_dot, lat_dot, v_dot) = if flat {
            let g = gravity::local(self.gravity, &self.planet, r, 0.0).down_m_s2;
            let big_r = self.planet.radius_m;
            (v * cg * ss / big_r, v * cg * cs / big_r, along - g * sg)
        } else {
            let g = gravity::local(self.gravity, &self.planet, r, s.lat_rad);
            let w = self.omega_rad_s();
            let (sp, cp) = s.lat_rad.dsin_cos();
            (
                v * cg * ss / (r * cp),
                v * cg * cs / r,
                along - g.down_m_s2 * sg
                    + g.north_m_s2 * cg * cs
                    + w * w * r * cp * (sg * cp - cg * sp * cs),
            )
        };
        StateVector::from([
            v * sg,
            lon_dot,
            lat_dot,
            v_dot,
            0.0,
            0.0,
            -c.mass_flow_kg_s,
            c.heat_flux_w_m2,
        ])
    }

    fn flat_derivative(&self, cfg: &Configuration, t_s: f64, y: &StateVector) -> StateVector {
        let s = SphericalState::from_vector(y);
        let big_r = self.planet.radius_m;
        let v = s.speed_m_s;
        let (sg, cg) = s.flight_path_rad.dsin_cos();
        let c = self.conditions(
            cfg,
            &Kinematics {
                t_s,
                alt_m: s.r_m - big_r,
                r_m: s.r_m,
                speed_m_s: v,
                sin_gamma: sg,
                mass_kg: s.mass_kg,
                inertial_horizontal_speed_m_s: v * cg,
            },
        );
        let g = gravity::local(self.gravity, &self.planet, s.r_m, 0.0).down_m_s2;
        let (ss, cs) = s.heading_rad.dsin_cos();
        let (n_vertical, n_side) = c.normal_components();
        // In vertical flight the heading is undefined and a side force cannot turn it: hold it.
        let psi_dot = if cg.abs() > 1e-12 {
            n_side / (v * cg)
        } else {
            0.0
        };
        StateVector::from([
            v * sg,
            v * cg * ss / big_r,
            v * cg * cs / big_r,
            c.thrust_along_m_s2 - c.drag_m_s2 - g * sg,
            (n_vertical - g * cg) / v,
            psi_dot,
            -c.mass_flow_kg_s,
            c.heat_flux_w_m2,
        ])
    }

    /// The flat model's equations in its Cartesian form (x east, y north, r up): the position's
    /// rate is the velocity; the flat form's forces (thrust and drag along the velocity, the normal
    /// force split into the vertical plane and the side) with gravity down. Regular in vertical
    /// flight, where the lift's reference (up, made normal to the velocity) is undefined and
    /// North stands in for it, as in the spherical Cartesian form.
    fn flat_cartesian_derivative(
        &self,
        cfg: &Configuration,
        t_s: f64,
        y: &StateVector,
    ) -> StateVector {
        let big_r = self.planet.radius_m;
        let r = y[0];
        // Components in the order (up, east, north): a right-handed basis, as east × north = up.
        let vel = Vector3::new(y[3], y[4], y[5]);
        let speed = vel.norm();
        let horizontal = y[4].dhypot(y[5]);
        let c = self.conditions(
            cfg,
            &Kinematics {
                t_s,
                alt_m: r - big_r,
                r_m: r,
                speed_m_s: speed,
                sin_gamma: if speed > 0.0 { y[3] / speed } else { -1.0 },
                mass_kg: y[6],
                inertial_horizontal_speed_m_s: horizontal,
            },
        );
        let g = gravity::local(self.gravity, &self.planet, r, 0.0).down_m_s2;
        let up = Vector3::new(1.0, 0.0, 0.0);
        let mut accel = -up * g;
        if speed > 0.0 {
            let along = vel / speed;
            let l = up - along * up.dot(&along);
            let sin_from_vertical = l.norm();
            let lift0 = if sin_from_vertical > 1e-12 {
                l / sin_from_vertical
            } else {
                let north = Vector3::new(0.0, 0.0, 1.0);
                let l = north - along * north.dot(&along);
                l / l.norm()
            };
            let side = along.cross(&lift0);
            let (n_vertical, n_side) = faded_normal(&c, sin_from_vertical);
            accel +=
                along * (c.thrust_along_m_s2 - c.drag_m_s2) + lift0 * n_vertical + side * n_side;
        }
        StateVector::from([
            y[3],
            y[4],
            y[5],
            accel.x,
            accel.y,
            accel.z,
            -c.mass_flow_kg_s,
            c.heat_flux_w_m2,
        ])
    }

    fn cartesian_derivative(&self, cfg: &Configuration, t_s: f64, y: &StateVector) -> StateVector {
        let pos = Vector3::new(y[0], y[1], y[2]);
        let vel = Vector3::new(y[3], y[4], y[5]);
        let mass = y[6];
        let omega = Vector3::new(0.0, 0.0, self.omega_rad_s());
        let w = vel - omega.cross(&pos);
        let speed = w.norm();
        let r = pos.norm();
        let up = pos / r;
        // The yaw steering needs the heading: converted only while a stage burns.
        let oriented = (self.ascent.is_some() && cfg.ascent.burning)
            .then(|| SphericalState::from_cartesian(y, t_s, self.omega_rad_s()));
        let c = self.conditions_oriented(
            cfg,
            &Kinematics {
                t_s,
                alt_m: r - self.planet.radius_m,
                r_m: r,
                speed_m_s: speed,
                sin_gamma: if speed > 0.0 {
                    (up.dot(&w) / speed).clamp(-1.0, 1.0)
                } else {
                    -1.0
                },
                mass_kg: mass,
                inertial_horizontal_speed_m_s: if self.needs_inertial_horizontal_speed() {
                    (vel - up * up.dot(&vel)).norm()
                } else {
                    0.0
                },
            },
            oriented.as_ref(),
        );
        let mut accel = gravity::cartesian(self.gravity, &self.planet, &pos);
        if speed > 0.0 {
            let along = w / speed;
            let (lift0, sin_from_vertical) =
                lift_reference(&up, &along, t_s, self.omega_rad_s(), &pos);
            let side = along.cross(&lift0);
            let (n_vertical, n_side) = faded_normal(&c, sin_from_vertical);
            accel +=
                along * (c.thrust_along_m_s2 - c.drag_m_s2) + lift0 * n_vertical + side * n_side;
        }
        let mut d = StateVector::zeros();
        d.fixed_rows_mut::<3>(0).copy_from(&vel);
        d.fixed_rows_mut::<3>(3).copy_from(&accel);
        d[STATE_DIM - 2] = -c.mass_flow_kg_s;
        d[STATE_DIM - 1] = c.heat_flux_w_m2;
        d
    }
}

/// Within this sine of the angle from the vertical (|cos γ|: the Cartesian switch's own bound)
/// the lift's reference, up made normal to the velocity, turns over as the velocity passes the
/// vertical, and a bank that pulls towards the vertical would chatter across it. There the lift
/// is faded in proportion to the angle: such a flight settles onto the vertical (the sliding
/// motion a Filippov solution gives), and the force stays continuous. The thrust's normal part
/// is not faded (a pitch-over starts from the vertical).
const LIFT_FADE_SIN: f64 = crate::sequence::SINGULARITY_COS;

/// The normal acceleration (m/s²; in the lift reference's plane, sideways) of `c`, its lift
/// faded within [`LIFT_FADE_SIN`] of the vertical (`sin_from_vertical`).
fn faded_normal(c: &FlightConditions, sin_from_vertical: f64) -> (f64, f64) {
    if sin_from_vertical >= LIFT_FADE_SIN || c.lift_m_s2 == 0.0 {
        return c.normal_components();
    }
    let lift = c.lift_m_s2 * sin_from_vertical / LIFT_FADE_SIN;
    let (sb, cb) = c.bank_rad.dsin_cos();
    (
        lift * cb + c.thrust_normal_m_s2,
        lift * sb + c.thrust_side_m_s2,
    )
}

/// The lift direction at zero bank, and the sine of the velocity's angle from the vertical: the
/// local up direction made perpendicular to the airspeed direction `along`. In exactly vertical
/// flight it is undefined; local North (rotated into the inertial frame) stands in for it, which
/// keeps the force model continuous in the limit of a heading of 0.
fn lift_reference(
    up: &Vector3<f64>,
    along: &Vector3<f64>,
    t_s: f64,
    omega_rad_s: f64,
    pos: &Vector3<f64>,
) -> (Vector3<f64>, f64) {
    let l = up - along * up.dot(along);
    let n = l.norm();
    if n > 1e-12 {
        return (l / n, n);
    }
    let pr = rotate_z(pos, -omega_rad_s * t_s);
    let r = pr.norm();
    let (sp, cp) = ((pr.z / r), (pr.x.dhypot(pr.y) / r));
    let lon = pr.y.datan2(pr.x);
    let north = Vector3::new(-sp * lon.dcos(), -sp * lon.dsin(), cp);
    let north_i = rotate_z(&north, omega_rad_s * t_s);
    let l = north_i - along * north_i.dot(along);
    (l / l.norm(), n)
}
