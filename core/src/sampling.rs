//! The output sample of an observation: the state in the edge frame, downrange, the flight
//! conditions, heating, propellant left, the thrust pitch, the inertial speed and the size of
//! each acceleration term (what the samples, the CSV and the plots carry).

use super::configuration::Configuration;
use super::descent::EngineStatus;
use super::dynamics::{Formulation, Observation};
use super::gravity;
use super::guidance::entry::central_angle_rad;
use super::heating::radiative_equilibrium_wall_k;
use super::state::SphericalState;
use super::trajectory::{Sample, TermMagnitudes};
use super::units::G0_M_S2;
use super::world::World;
use crate::math::DetMath;

/// Builds the output sample of an observation (`start` gives the downrange origin).
pub(crate) fn sample_of(
    world: &World,
    f: Formulation,
    cfg: &Configuration,
    o: &Observation,
    start: &SphericalState,
) -> Sample {
    // The flat form's λ, φ are distances over R, not angles: only the sphere's are wrapped.
    let s = &if f.is_flat() {
        o.state
    } else {
        o.state.normalized()
    };
    let big_r = world.planet.radius_m;
    let (sg, cg) = s.flight_path_rad.dsin_cos();
    let (sp, cp) = s.lat_rad.dsin_cos();
    let (ss, cs) = s.heading_rad.dsin_cos();
    let (lon, downrange) = match f {
        _ if f.is_flat() => (
            s.lon_rad,
            big_r * (s.lon_rad - start.lon_rad).dhypot(s.lat_rad - start.lat_rad),
        ),
        _ => {
            let lon = (s.lon_rad + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            let angle = central_angle_rad(start.lat_rad, start.lon_rad, s.lat_rad, s.lon_rad);
            (lon, big_r * angle)
        }
    };
    let c = &o.conditions;
    let rad = world.radiative_heat_flux_w_m2(c.air.density_kg_m3, s.speed_m_s);
    let bearing = world
        .target
        .filter(|_| !f.is_flat())
        .map(|t| t.bearing(s.lat_rad, s.lon_rad, s.heading_rad));
    let terms = term_magnitudes(world, o, (sg, cg), (sp, cp), cs);
    Sample {
        t_s: o.t_s,
        alt_m: o.alt_m,
        speed_m_s: s.speed_m_s,
        flight_path_rad: s.flight_path_rad,
        heading_rad: s.heading_rad,
        lat_rad: s.lat_rad,
        lon_rad: lon,
        downrange_m: downrange,
        mach: c.mach,
        density_kg_m3: c.air.density_kg_m3,
        dynamic_pressure_pa: c.dynamic_pressure_pa,
        deceleration_g: c.sensed_acceleration_m_s2() / G0_M_S2,
        heat_flux_w_m2: c.heat_flux_w_m2,
        heat_load_j_m2: s.heat_load_j_m2,
        heat_flux_dkr_w_m2: world.heat_flux_dkr_w_m2(c.air.density_kg_m3, s.speed_m_s),
        radiative_heat_flux_w_m2: rad,
        radiative_heat_load_j_m2: 0.0,
        wall_temperature_k: radiative_equilibrium_wall_k(
            c.heat_flux_w_m2 + rad,
            world.vehicle.emissivity,
        ),
        mass_kg: s.mass_kg,
        thrust_n: c.thrust_m_s2 * s.mass_kg,
        throttle: c.throttle,
        propellant_kg: propellant_left_kg(world, cfg, s.mass_kg),
        drag_area_m2: c.drag_area_m2,
        pitch_rad: if c.thrust_m_s2 > 0.0 {
            s.flight_path_rad + c.thrust_normal_m_s2.datan2(c.thrust_along_m_s2)
        } else {
            s.flight_path_rad
        },
        inertial_speed_m_s: if f.is_flat() {
            s.speed_m_s
        } else {
            s.inertial_speed_m_s(world.omega_rad_s(), cg, ss, cp)
        },
        bank_rad: c.bank_rad,
        bank_command_rad: if world.entry_guidance.is_some() {
            cfg.guidance.commanded_rad
        } else {
            c.bank_rad
        },
        range_to_go_m: bearing.map_or(0.0, |b| b.range_rad * big_r),
        crossrange_m: bearing.map_or(0.0, |b| b.crossrange_rad * big_r),
        terms,
    }
}

/// Propellant left (kg): a launch vehicle's on board (the stage burning and those above it);
/// the descent engine's (all of it before ignition); none without either.
fn propellant_left_kg(world: &World, cfg: &Configuration, mass_kg: f64) -> f64 {
    if let Some(a) = &world.ascent {
        let st = &cfg.ascent;
        let current = if st.done {
            0.0
        } else if st.burning {
            (mass_kg - st.cutoff_mass_kg).max(0.0)
        } else {
            a.stages[st.stage].propellant_burned_kg()
        };
        let above: f64 = a
            .stages
            .iter()
            .skip(st.stage + 1)
            .map(|s| s.propellant_burned_kg())
            .sum();
        return current + if st.done { 0.0 } else { above };
    }
    match (&world.descent.engine, cfg.engine) {
        (None, _) => 0.0,
        (Some(e), EngineStatus::Off) => e.propellant_kg,
        (
            Some(_),
            EngineStatus::Burning {
                burnout_mass_kg, ..
            }
            | EngineStatus::Stopped {
                burnout_mass_kg, ..
            },
        ) => (mass_kg - burnout_mass_kg).max(0.0),
    }
}

/// The size of each acceleration term of the full equations at an observation, given the sine
/// and cosine of its γ and φ and the cosine of its ψ.
fn term_magnitudes(
    world: &World,
    o: &Observation,
    (sg, cg): (f64, f64),
    (sp, cp): (f64, f64),
    cos_psi: f64,
) -> TermMagnitudes {
    let s = &o.state;
    let c = &o.conditions;
    let g = gravity::local(world.gravity, &world.planet, s.r_m, s.lat_rad);
    let w = world.planet.rotation_rad_s.abs();
    // |ẑ × v̂| with ẑ = (sin φ, 0, cos φ) and v̂ = (sin γ, cos γ sin ψ, cos γ cos ψ) in (up,
    // east, north).
    let along = sp * sg + cp * cg * cos_psi;
    let sin_angle = (1.0 - along * along).max(0.0).sqrt();
    TermMagnitudes {
        lift_m_s2: c.lift_m_s2.abs(),
        drag_m_s2: c.drag_m_s2,
        gravity_m_s2: g.down_m_s2.dhypot(g.north_m_s2),
        centrifugal_m_s2: s.speed_m_s * s.speed_m_s / s.r_m,
        coriolis_m_s2: 2.0 * w * s.speed_m_s * sin_angle,
        transport_m_s2: w * w * s.r_m * cp.abs(),
    }
}
