//! The closed form that applies to a scenario, beside its numerical solution: Allen–Eggers for a
//! ballistic entry, the equilibrium glide for a lifting one below circular speed. Each row holds
//! the closed-form value, the numerical one and their difference, in edge units.

use serde::Serialize;

use super::allen_eggers::BallisticEntry;
use super::fit::{ExponentialFit, fit};
use super::glide::EquilibriumGlide;
use crate::heating::{
    RadiativeGas, tauber_sutton_density_ok, tauber_sutton_min_speed_m_s,
    tauber_sutton_nose_radius_ok, tauber_sutton_speed_range_m_s,
};
use crate::math::DetMath;
use crate::trajectory::{Peak, Sample, Trajectory};
use crate::units::{G0_M_S2, j_m2_to_j_cm2, m_s2_to_g, m_to_km, w_m2_to_w_cm2};

/// Mach number at which the hypersonic C_D of a Mach table is read for β.
const HYPERSONIC_MACH_FOR_BETA: f64 = 20.0;

/// The equilibrium glide's domain: a flight that settles near γ ≈ 0. Its median |γ| over the
/// hypersonic phase (every sample above Mach 5) must be at most this (deg): the
/// glide drops sin γ and takes cos γ = 1, which at 5° is within 0.4 %. The presets' gliders
/// fly 0.6° (Shuttle), 1.6° (Soyuz), 2.5° (Apollo), 3.3° (Apollo's skip); MSL's steep lifting
/// entry (−15.5°, L/D 0.24) flies 11.9° and never settles.
pub const GLIDE_MAX_MEDIAN_FLIGHT_PATH_DEG: f64 = 5.0;

/// Allen–Eggers' domain: sin |γ| at the peak deceleration within this factor of its entry value.
/// The closed form holds γ constant and its peak deceleration is ∝ sin |γ|, so a path that turns
/// by more is off by as much. The ballistic presets keep 0.57–1.0 (Pathfinder's is the most
/// flattened); Soyuz's ballistic mode, entering at −1.35°, is turned down to −5.9° by gravity
/// (4.4×: the closed form was −57 % on its peak g).
pub const ALLEN_EGGERS_MAX_SIN_GAMMA_RATIO: f64 = 2.0;

/// Mach number that ends the hypersonic phase, where the glide's deceleration is compared.
const HYPERSONIC_END_MACH: f64 = 5.0;

/// Which closed form applies.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum ClosedForm {
    /// Allen–Eggers ballistic entry.
    Ballistic(BallisticEntry),
    /// The equilibrium glide.
    Glide(EquilibriumGlide),
}

/// One quantity: closed form, numerical solution, difference.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TheoryRow {
    /// Name with its unit, e.g. `peak_deceleration_g`.
    pub quantity: String,
    /// The closed form's value (edge units).
    pub closed_form: f64,
    /// The numerical solution's value (edge units).
    pub numerical: f64,
    /// (closed form − numerical) / numerical, in percent.
    pub difference_percent: f64,
}

/// A remark of the report in words of any language: its sentence `[core.theory] key` with the
/// values `vars`, and `outside`, the parts of a relation's range the run left (listed after
/// `[core.theory] outside`).
#[derive(Debug, Clone, PartialEq)]
pub struct Note {
    /// The sentence's key under `core.theory`.
    pub key: &'static str,
    /// Its placeholders' values, formatted.
    pub vars: Vec<(&'static str, String)>,
    /// The ranges left, each a note of its own (`nose_radius_outside`, `density_outside`).
    pub outside: Vec<Note>,
}

impl Note {
    fn new(key: &'static str, vars: Vec<(&'static str, String)>) -> Self {
        Self {
            key,
            vars,
            outside: Vec::new(),
        }
    }
}

/// A value along the closed form, at one sample of the run (edge units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TheoryPoint {
    /// Speed (m/s).
    pub speed_m_s: f64,
    /// Sensed deceleration (g).
    pub deceleration_g: f64,
    /// Sutton–Graves heat flux (W/m²).
    pub heat_flux_w_m2: f64,
}

/// The closed form of a scenario next to its run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TheoryReport {
    /// `ballistic`, `equilibrium-glide` or `none`.
    pub regime: &'static str,
    /// The closed form's source.
    pub source: &'static str,
    /// The exponential atmosphere used.
    pub fit: Option<ExponentialFit>,
    /// The closed form's inputs.
    pub closed_form: Option<ClosedForm>,
    /// Closed form against numbers.
    pub rows: Vec<TheoryRow>,
    /// Remarks (why a closed form does not apply, validity of correlations, …) as message
    /// keys with their values; the edges put them into words (`edla::words::TheoryWords`), and
    /// the JSON's `notes` and `assumptions` are their English.
    #[serde(skip)]
    pub notes: Vec<Note>,
    /// Sutton–Graves k (kg^½/m) and nose radius (m) used for the heat closed forms.
    #[serde(skip)]
    heat: Option<(f64, f64)>,
}

fn row(quantity: &str, closed_form: f64, numerical: f64) -> TheoryRow {
    TheoryRow {
        quantity: quantity.to_string(),
        closed_form,
        numerical,
        difference_percent: if numerical != 0.0 {
            100.0 * (closed_form - numerical) / numerical
        } else {
            0.0
        },
    }
}

/// The rows of a peak: its value (closed form, numerical, in the unit named), altitude and speed
/// (closed form) against the run's `peak`.
fn peak_rows(
    (name, unit): (&str, &str),
    (closed, numerical): (f64, f64),
    (alt_m, speed_m_s): (f64, f64),
    peak: &Peak,
) -> Vec<TheoryRow> {
    vec![
        row(&format!("{name}_{unit}"), closed, numerical),
        row(
            &format!("{name}_altitude_km"),
            m_to_km(alt_m),
            m_to_km(peak.alt_m),
        ),
        row(
            &format!("{name}_speed_km_s"),
            m_to_km(speed_m_s),
            m_to_km(peak.speed_m_s),
        ),
    ]
}

/// The radiative heating of a run in one line, with where it lies outside Tauber & Sutton's
/// fitted ranges.
fn radiative_note(traj: &Trajectory, gas: RadiativeGas) -> Note {
    let (w, s) = (&traj.world, &traj.summary);
    let p = &s.peak_radiative_heat_flux;
    if p.value == 0.0 {
        let v = format!("{:.1}", m_to_km(tauber_sutton_min_speed_m_s(gas)));
        return Note::new("radiative_none", vec![("v", v)]);
    }
    let rn = w.vehicle.nose_radius_m;
    let rho = w.atmosphere.at(p.alt_m).density_kg_m3;
    let mut note = Note::new(
        "radiative",
        vec![
            ("q", format!("{:.2}", w_m2_to_w_cm2(p.value))),
            ("h", format!("{:.1}", m_to_km(p.alt_m))),
            (
                "total_q",
                format!("{:.1}", w_m2_to_w_cm2(s.peak_total_heat_flux.value)),
            ),
            (
                "total_load",
                format!("{:.1}", j_m2_to_j_cm2(s.total_heat_load_j_m2)),
            ),
        ],
    );
    if !tauber_sutton_nose_radius_ok(rn) {
        note.outside.push(Note::new(
            "nose_radius_outside",
            vec![("rn", rn.to_string())],
        ));
    }
    let (v_lo, v_hi) = tauber_sutton_speed_range_m_s(gas);
    if !(v_lo..=v_hi).contains(&p.speed_m_s) {
        note.outside.push(Note::new(
            "speed_outside",
            vec![
                ("v", format!("{:.2}", m_to_km(p.speed_m_s))),
                ("lo", format!("{}", m_to_km(v_lo))),
                ("hi", format!("{}", m_to_km(v_hi))),
            ],
        ));
    }
    if !tauber_sutton_density_ok(gas, rho) {
        note.outside.push(Note::new(
            "density_outside",
            vec![("rho", format!("{rho:.2e}"))],
        ));
    }
    note
}

impl TheoryReport {
    /// The closed form that applies to the run `traj`, against its numbers.
    pub fn of(traj: &Trajectory) -> Self {
        let w = &traj.world;
        let v = &w.vehicle;
        let s = &traj.summary;
        let start = traj.samples[0];
        let h0 = start.alt_m;
        let beta = v.ballistic_coefficient_kg_m2(HYPERSONIC_MACH_FOR_BETA);
        let heat = w.planet.sutton_graves_k.map(|k| (k, v.nose_radius_m));
        let mut notes: Vec<Note> = Vec::new();
        let none = |why: Note, notes: Vec<Note>| TheoryReport {
            regime: "none",
            source: "",
            fit: None,
            closed_form: None,
            rows: Vec::new(),
            notes: [vec![why], notes].concat(),
            heat,
        };
        let why = |key: &'static str| Note::new(key, Vec::new());
        if w.ascent.is_some() {
            return none(why("ascent"), notes);
        }
        if !w.atmosphere.at(0.0).density_kg_m3.is_finite()
            || w.atmosphere.at(0.0).density_kg_m3 <= 0.0
        {
            return none(why("no_atmosphere"), notes);
        }
        if start.flight_path_rad >= 0.0 {
            return none(why("not_descending"), notes);
        }
        // Fit the atmosphere around the run's peak deceleration, ±1.5 planet scale heights.
        let hp = s.peak_deceleration.alt_m;
        let band = 1.5 * w.planet.exp_scale_height_m;
        let Some(fit) = fit(
            &w.atmosphere,
            ((hp - band).max(0.0), (hp + band).min(h0.max(1.0))),
        ) else {
            return none(why("no_fit"), notes);
        };
        let bank0 = v.bank_rad(0.0, start.speed_m_s);
        let vertical_ld = v.lift_to_drag * bank0.dcos();
        let f = &s.final_sample;
        if s.peak_heat_flux_dkr.value > 0.0 {
            notes.push(Note::new(
                "dkr",
                vec![
                    (
                        "dkr",
                        format!("{:.1}", w_m2_to_w_cm2(s.peak_heat_flux_dkr.value)),
                    ),
                    (
                        "sg",
                        format!("{:.1}", w_m2_to_w_cm2(s.peak_heat_flux.value)),
                    ),
                ],
            ));
        }
        if let Some(gas) = w.planet.radiative_gas {
            notes.push(radiative_note(traj, gas));
        }
        if v.lift_to_drag == 0.0 {
            // Allen–Eggers' domain: a flight-path angle that stays near its entry value, as
            // the closed form holds it (no gravity to turn the path).
            if let Some(at_peak) = traj.sample_at(s.peak_deceleration.t_s) {
                let ratio = at_peak.flight_path_rad.dsin() / start.flight_path_rad.dsin();
                if !(1.0 / ALLEN_EGGERS_MAX_SIN_GAMMA_RATIO..=ALLEN_EGGERS_MAX_SIN_GAMMA_RATIO)
                    .contains(&ratio)
                {
                    return none(
                        Note::new(
                            "ballistic_path_turns",
                            vec![
                                (
                                    "g0",
                                    format!("{:.2}", start.flight_path_rad.to_degrees().abs()),
                                ),
                                (
                                    "g1",
                                    format!("{:.2}", at_peak.flight_path_rad.to_degrees().abs()),
                                ),
                            ],
                        ),
                        notes,
                    );
                }
            }
            let e = BallisticEntry {
                entry_speed_m_s: 0.0,
                flight_path_rad: start.flight_path_rad,
                ballistic_coefficient_kg_m2: beta,
                surface_density_kg_m3: fit.surface_density_kg_m3,
                scale_height_m: fit.scale_height_m,
            }
            .with_speed_at(h0, start.speed_m_s);
            let mut rows = peak_rows(
                ("peak_deceleration", "g"),
                (
                    m_s2_to_g(e.peak_deceleration_m_s2()),
                    s.peak_deceleration.value,
                ),
                (
                    e.altitude_at_peak_deceleration_m(),
                    e.speed_at_peak_deceleration_m_s(),
                ),
                &s.peak_deceleration,
            );
            if let Some((k, rn)) = heat {
                rows.extend(peak_rows(
                    ("peak_heat_flux", "w_cm2"),
                    (
                        w_m2_to_w_cm2(e.peak_heat_flux_w_m2(k, rn)),
                        w_m2_to_w_cm2(s.peak_heat_flux.value),
                    ),
                    (
                        e.altitude_at_peak_heating_m(),
                        e.speed_at_peak_heating_m_s(),
                    ),
                    &s.peak_heat_flux,
                ));
                rows.push(row(
                    "heat_load_j_cm2",
                    j_m2_to_j_cm2(e.heat_load_j_m2(k, rn, f.alt_m) - e.heat_load_j_m2(k, rn, h0)),
                    j_m2_to_j_cm2(s.heat_load_j_m2),
                ));
            }
            return TheoryReport {
                regime: "ballistic",
                source: "Allen & Eggers, NACA Report 1381 (1958)",
                fit: Some(fit),
                closed_form: Some(ClosedForm::Ballistic(e)),
                rows,
                notes,
                heat,
            };
        }
        if vertical_ld <= 0.0 {
            return none(
                Note::new(
                    "no_vertical_lift",
                    vec![("ld", format!("{vertical_ld:.3}"))],
                ),
                notes,
            );
        }
        // The glide's domain: a flight that settles near γ ≈ 0 through its hypersonic phase.
        let mut gammas: Vec<f64> = traj
            .samples
            .iter()
            .filter(|x| x.mach > HYPERSONIC_END_MACH)
            .map(|x| x.flight_path_rad.abs().to_degrees())
            .collect();
        gammas.sort_by(f64::total_cmp);
        if let Some(&median) = gammas.get(gammas.len() / 2)
            && median > GLIDE_MAX_MEDIAN_FLIGHT_PATH_DEG
        {
            return none(
                Note::new(
                    "glide_not_settled",
                    vec![
                        ("gamma", format!("{median:.1}")),
                        ("max", format!("{GLIDE_MAX_MEDIAN_FLIGHT_PATH_DEG}")),
                    ],
                ),
                notes,
            );
        }
        if !matches!(v.bank, crate::vehicle::Bank::Constant(_)) {
            // The closed form flies one bank; the run a programme.
            notes.push(Note::new(
                "bank_varies",
                vec![("bank", format!("{:.1}", bank0.to_degrees()))],
            ));
        }
        let g = EquilibriumGlide {
            vertical_lift_to_drag: vertical_ld,
            lift_to_drag: v.lift_to_drag,
            ballistic_coefficient_kg_m2: beta,
            fit,
            planet_radius_m: w.planet.radius_m,
            mu_m3_s2: w.planet.mu_m3_s2,
            reference_altitude_m: hp,
        };
        let v0 = start.speed_m_s;
        if g.u(v0) >= 1.0 {
            notes.push(Note::new(
                "above_circular",
                vec![("u", format!("{:.3}", g.u(v0)))],
            ));
        }
        let v0c = v0.min(0.999 * g.circular_speed_m_s());
        let vf = f.speed_m_s;
        // Where the run first slows to the glide's start speed: range, time and heat load are
        // compared from there, the closed form's start. A run that never gets there (a skip-out
        // above circular speed) has no glide to compare with.
        let Some((t0c, d0c, q0c)) = traj
            .samples
            .iter()
            .find(|x| x.speed_m_s <= v0c)
            .filter(|_| vf < v0c)
            .map(|x| (x.t_s, x.downrange_m, x.heat_load_j_m2))
        else {
            // What said how the comparison starts below circular speed no longer applies.
            notes.retain(|n| n.key != "above_circular");
            return none(
                Note::new(
                    "glide_never_starts",
                    vec![
                        ("v", format!("{:.3}", m_to_km(vf))),
                        ("vc", format!("{:.3}", m_to_km(v0c))),
                    ],
                ),
                notes,
            );
        };
        let mut rows = Vec::new();
        if let (Some(r), Some(t)) = (g.range_m(v0c, vf), g.time_s(v0c, vf)) {
            rows.push(row("range_km", m_to_km(r), m_to_km(f.downrange_m - d0c)));
            rows.push(row("time_s", t, f.t_s - t0c));
        }
        // The deceleration where the hypersonic phase ends (Mach 5), the glide's last
        // stretch: at the stop it would be a canopy's or the ground's.
        let end = traj
            .event(crate::event::EventKind::HypersonicEnd)
            .and_then(|e| traj.sample_at(e.t_s))
            .unwrap_or(*f);
        rows.push(row(
            "hypersonic_end_deceleration_g",
            m_s2_to_g(g.sensed_deceleration_m_s2(end.alt_m)),
            end.deceleration_g,
        ));
        if let Some((k, rn)) = heat {
            let (q, vq) = g.peak_heat_flux(k, rn, v0c);
            rows.extend([
                row(
                    "peak_heat_flux_w_cm2",
                    w_m2_to_w_cm2(q),
                    w_m2_to_w_cm2(s.peak_heat_flux.value),
                ),
                row(
                    "peak_heat_flux_speed_km_s",
                    m_to_km(vq),
                    m_to_km(s.peak_heat_flux.speed_m_s),
                ),
                row(
                    "heat_load_j_cm2",
                    j_m2_to_j_cm2(g.heat_load_j_m2(k, rn, v0c, vf)),
                    j_m2_to_j_cm2(s.heat_load_j_m2 - q0c),
                ),
            ]);
        }
        TheoryReport {
            regime: "equilibrium-glide",
            source: "equilibrium glide, NACA Report 1382 (Eggers, Allen & Neice, 1958)",
            fit: Some(g.fit.clone()),
            closed_form: Some(ClosedForm::Glide(g)),
            rows,
            notes,
            heat,
        }
    }

    /// The closed form at the altitude (ballistic) or speed (glide) of a sample of the run, for
    /// the overlays; `None` without a closed form.
    pub fn at(&self, x: &Sample) -> Option<TheoryPoint> {
        let (k, rn) = self.heat.unwrap_or((0.0, 1.0));
        match self.closed_form.as_ref()? {
            ClosedForm::Ballistic(e) => Some(TheoryPoint {
                speed_m_s: e.speed_m_s(x.alt_m),
                deceleration_g: e.deceleration_m_s2(x.alt_m) / G0_M_S2,
                heat_flux_w_m2: e.heat_flux_w_m2(k, rn, x.alt_m),
            }),
            ClosedForm::Glide(g) => {
                let v = g.speed_m_s(x.alt_m);
                Some(TheoryPoint {
                    speed_m_s: v,
                    deceleration_g: g.sensed_deceleration_m_s2(x.alt_m) / G0_M_S2,
                    heat_flux_w_m2: g.heat_flux_w_m2(k, rn, v),
                })
            }
        }
    }

    /// A row by quantity name.
    pub fn row(&self, quantity: &str) -> Option<&TheoryRow> {
        self.rows.iter().find(|r| r.quantity == quantity)
    }
}
