//! The page API: the values a course page reads from the simulator and the inputs it sets, by
//! name. In the browser it is `window.edla` (`get`, `set`, `keys`, the `edla:update` event;
//! documented in `web/API.md`); lessons use it to compare a student's prediction with the run.
//!
//! Names carry their units, as in the URL and the simulate JSON: inputs are the URL's slider
//! keys (`flight_path_deg`), outputs are the run's outcomes (`peak_deceleration_g`), and the
//! closed form's value of an outcome, where the theory panel has one, is `theory_` + its name.

use super::inputs::{INPUTS, Input};
use super::state::AppState;
use crate::sim::trajectory::{Peak, Summary};
use crate::sim::units::{j_m2_to_j_cm2, m_to_km, rad_to_deg, w_m2_to_w_cm2};

/// One output the API gives: its name (with its unit) and what it is.
#[derive(Debug, Clone, Copy)]
pub struct OutputSpec {
    /// Name, units in it (`peak_deceleration_g`).
    pub key: &'static str,
    /// What it is, in a sentence (English).
    pub description: &'static str,
    value: fn(&AppState) -> Option<f64>,
}

fn summary(st: &AppState) -> &Summary {
    &st.current.summary
}

/// The orbit an ascent ends in (an entry's end state is not one).
fn ascent_orbit(st: &AppState) -> Option<crate::sim::orbit::OrbitElements> {
    st.current.world.ascent.as_ref()?;
    st.current.final_orbit()
}

fn peak(p: &Peak) -> Option<f64> {
    (p.value > 0.0).then_some(p.value)
}

impl OutputSpec {
    /// Its value in the run of `st` (`None` where the run has none).
    pub fn value_of(&self, st: &AppState) -> Option<f64> {
        (self.value)(st)
    }
}

/// Every output, in the order `keys()` lists them.
pub const OUTPUTS: &[OutputSpec] = &[
    OutputSpec {
        key: "peak_deceleration_g",
        description: "largest sensed deceleration (g, Earth's standard gravity)",
        value: |s| Some(summary(s).peak_deceleration.value),
    },
    OutputSpec {
        key: "speed_at_peak_deceleration_km_s",
        description: "planet-relative speed at the peak deceleration (km/s)",
        value: |s| Some(summary(s).peak_deceleration.speed_m_s / 1e3),
    },
    OutputSpec {
        key: "altitude_at_peak_deceleration_km",
        description: "altitude at the peak deceleration (km)",
        value: |s| Some(m_to_km(summary(s).peak_deceleration.alt_m)),
    },
    OutputSpec {
        key: "time_of_peak_deceleration_s",
        description: "time of the peak deceleration since the start (s)",
        value: |s| Some(summary(s).peak_deceleration.t_s),
    },
    OutputSpec {
        key: "peak_heat_flux_w_cm2",
        description: "largest stagnation-point convective heat flux, Sutton-Graves (W/cm²)",
        value: |s| peak(&summary(s).peak_heat_flux).map(w_m2_to_w_cm2),
    },
    OutputSpec {
        key: "speed_at_peak_heat_flux_km_s",
        description: "planet-relative speed at the peak convective heat flux (km/s)",
        value: |s| {
            peak(&summary(s).peak_heat_flux).map(|_| summary(s).peak_heat_flux.speed_m_s / 1e3)
        },
    },
    OutputSpec {
        key: "altitude_at_peak_heat_flux_km",
        description: "altitude at the peak convective heat flux (km)",
        value: |s| {
            peak(&summary(s).peak_heat_flux).map(|_| m_to_km(summary(s).peak_heat_flux.alt_m))
        },
    },
    OutputSpec {
        key: "peak_radiative_heat_flux_w_cm2",
        description: "largest stagnation-point radiative heat flux, Tauber-Sutton (W/cm²)",
        value: |s| Some(w_m2_to_w_cm2(summary(s).peak_radiative_heat_flux.value)),
    },
    OutputSpec {
        key: "heat_load_j_cm2",
        description: "stagnation-point convective heat load over the flight (J/cm²)",
        value: |s| Some(j_m2_to_j_cm2(summary(s).heat_load_j_m2)),
    },
    OutputSpec {
        key: "total_heat_load_j_cm2",
        description: "convective plus radiative heat load over the flight (J/cm²)",
        value: |s| Some(j_m2_to_j_cm2(summary(s).total_heat_load_j_m2)),
    },
    OutputSpec {
        key: "peak_dynamic_pressure_kpa",
        description: "largest dynamic pressure ½ρV² (kPa)",
        value: |s| Some(summary(s).peak_dynamic_pressure.value / 1e3),
    },
    OutputSpec {
        key: "final_time_s",
        description: "time at the end of the run (s)",
        value: |s| Some(summary(s).final_sample.t_s),
    },
    OutputSpec {
        key: "final_speed_m_s",
        description: "planet-relative speed at the end of the run (m/s)",
        value: |s| Some(summary(s).final_sample.speed_m_s),
    },
    OutputSpec {
        key: "final_altitude_km",
        description: "altitude at the end of the run (km)",
        value: |s| Some(m_to_km(summary(s).final_sample.alt_m)),
    },
    OutputSpec {
        key: "final_flight_path_deg",
        description: "flight-path angle at the end of the run (deg, positive up)",
        value: |s| Some(rad_to_deg(summary(s).final_sample.flight_path_rad)),
    },
    OutputSpec {
        key: "downrange_km",
        description: "great-circle distance from the start to the end of the run (km)",
        value: |s| Some(m_to_km(summary(s).final_sample.downrange_m)),
    },
    OutputSpec {
        key: "touchdown_speed_m_s",
        description: "speed at touchdown (m/s); absent when the run does not land",
        value: |s| s.current.touchdown().map(|t| t.speed_m_s),
    },
    OutputSpec {
        key: "orbit_perigee_km",
        description: "perigee altitude of the orbit at the end of an ascent (km)",
        value: |s| ascent_orbit(s).map(|o| m_to_km(o.perigee_alt_m)),
    },
    OutputSpec {
        key: "orbit_apogee_km",
        description: "apogee altitude of the orbit at the end of an ascent (km; absent on an escape)",
        value: |s| {
            ascent_orbit(s)
                .filter(|o| o.eccentricity < 1.0)
                .map(|o| m_to_km(o.apogee_alt_m))
        },
    },
    OutputSpec {
        key: "ideal_delta_v_m_s",
        description: "an ascent's ideal (Tsiolkovsky) velocity increment, all stages (m/s)",
        value: |s| s.delta_v_budget.as_ref().map(|b| b.ideal_m_s),
    },
    OutputSpec {
        key: "gravity_loss_m_s",
        description: "an ascent's gravity loss, the integral of g sin γ (m/s)",
        value: |s| s.delta_v_budget.as_ref().map(|b| b.gravity_loss_m_s),
    },
    OutputSpec {
        key: "drag_loss_m_s",
        description: "an ascent's drag loss, the integral of D/m (m/s)",
        value: |s| s.delta_v_budget.as_ref().map(|b| b.drag_loss_m_s),
    },
    OutputSpec {
        key: "miss_distance_km",
        description: "distance from the [target] where its condition is met (km); absent without a target",
        value: |s| {
            s.current
                .guidance_report()
                .map(|g| m_to_km(g.miss_distance_m))
        },
    },
    OutputSpec {
        key: "exit_apoapsis_km",
        description: "a guided aerocapture's exit apoapsis altitude (km); absent unless captured",
        value: |s| {
            s.current
                .aerocapture_report()
                .and_then(|a| a.apoapsis_error_m.map(|e| m_to_km(a.target_apoapsis_m + e)))
        },
    },
    OutputSpec {
        key: "periapsis_raise_dv_m_s",
        description: "a guided aerocapture's burn at the first apoapsis raising the periapsis to the target's (m/s); absent unless captured",
        value: |s| {
            s.current
                .aerocapture_report()
                .and_then(|a| a.periapsis_raise_dv_m_s)
        },
    },
];

/// A value the API gives: a number, or a word (`stop_reason`, `preset`, `planet`, `model`).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number in the unit its name says.
    Number(f64),
    /// A word.
    Text(String),
}

/// Keys that give words.
pub const TEXT_KEYS: [&str; 4] = ["stop_reason", "preset", "planet", "model"];

/// The value named `key`: an input, an output, `theory_` + an output the closed form gives,
/// or a word. The error says why there is none (an unknown name lists where names are; a
/// known one the run has no value for says so).
pub fn get(st: &AppState, key: &str) -> Result<Value, String> {
    if let Some(i) = Input::by_key(key) {
        return Ok(Value::Number(st.input(i)));
    }
    match key {
        "stop_reason" => return Ok(Value::Text(st.current.stop_reason.id().to_string())),
        "preset" => return Ok(Value::Text(st.preset_id.clone())),
        "planet" => return Ok(Value::Text(st.planet.clone())),
        "model" => return Ok(Value::Text(st.model.id().to_string())),
        _ => {}
    }
    if let Some(o) = OUTPUTS.iter().find(|o| o.key == key) {
        return (o.value)(st)
            .filter(|v| v.is_finite())
            .map(Value::Number)
            .ok_or_else(|| format!("{key}: this run has no value for it ({})", o.description));
    }
    if let Some(name) = key.strip_prefix("theory_") {
        let row = st
            .theory_report
            .as_ref()
            .and_then(|r| r.rows.iter().find(|r| r.quantity == name));
        return match row {
            Some(r) => Ok(Value::Number(r.closed_form)),
            None => Err(format!(
                "{key}: the closed form of this run (see the theory panel) gives no {name}"
            )),
        };
    }
    Err(format!(
        "unknown key {key:?}: allowed an input ({}), an output ({}), theory_ + an output, or {}",
        INPUTS.iter().map(|s| s.key).collect::<Vec<_>>().join(", "),
        OUTPUTS.iter().map(|o| o.key).collect::<Vec<_>>().join(", "),
        TEXT_KEYS.join(", ")
    ))
}

/// Sets the input named `key` to `value` (in its unit) and re-simulates; the error names the
/// key and its allowed range, and leaves the state as it was.
pub fn set(st: &mut AppState, key: &str, value: f64) -> Result<(), String> {
    let i = Input::by_key(key).ok_or_else(|| {
        format!(
            "unknown input {key:?}: allowed {}",
            INPUTS.iter().map(|s| s.key).collect::<Vec<_>>().join(", ")
        )
    })?;
    i.spec().check(value)?;
    st.set_input(i, value);
    st.resimulate(false);
    Ok(())
}

/// Sets `key` to `value`: a number for an input ([`set`]), a word for `model` (rotating,
/// non-rotating, flat) or `planet` (a planet's id); re-simulates. The error names the key and
/// what it allows, and leaves the state as it was.
pub fn set_value(st: &mut AppState, key: &str, value: &Value) -> Result<(), String> {
    match (key, value) {
        ("model", Value::Text(v)) => {
            st.model = crate::sim::world::PlanetModel::by_id(v)
                .ok_or_else(|| format!("model = {v:?}: allowed rotating, non-rotating, flat"))?;
        }
        ("planet", Value::Text(v)) => {
            // Exactly as the URL's `planet=` takes it (an id, case and all).
            let p = crate::sim::planet::PLANETS
                .iter()
                .find(|p| p.id == v)
                .ok_or_else(|| {
                    format!(
                        "planet = {v:?}: allowed {}",
                        crate::sim::planet::PLANETS.map(|p| p.id).join(", ")
                    )
                })?;
            st.planet = p.id.to_string();
        }
        (_, Value::Number(x)) => return set(st, key, *x),
        (_, Value::Text(v)) => {
            return Err(format!(
                "{key} = {v:?}: a word is allowed only for model and planet; {key} takes a number"
            ));
        }
    }
    st.resimulate(false);
    Ok(())
}

/// Every output's value now, as a JSON object (`null` where the run has none): what the
/// `edla:update` event carries.
pub fn outputs_json(st: &AppState) -> String {
    let mut m = serde_json::Map::new();
    for i in Input::ALL {
        m.insert(i.spec().key.into(), json_number(Some(st.input(i))));
    }
    for o in OUTPUTS {
        m.insert(o.key.into(), json_number((o.value)(st)));
    }
    if let Some(r) = &st.theory_report {
        for row in &r.rows {
            m.insert(
                format!("theory_{}", row.quantity),
                json_number(Some(row.closed_form)),
            );
        }
    }
    for k in TEXT_KEYS {
        if let Ok(Value::Text(t)) = get(st, k) {
            m.insert(k.into(), t.into());
        }
    }
    m.insert(
        "error".into(),
        st.error.clone().map_or(serde_json::Value::Null, Into::into),
    );
    serde_json::Value::Object(m).to_string()
}

fn json_number(v: Option<f64>) -> serde_json::Value {
    v.filter(|v| v.is_finite())
        .and_then(serde_json::Number::from_f64)
        .map_or(serde_json::Value::Null, serde_json::Value::Number)
}

/// The names the API knows, as JSON: `{"inputs": [{key, unit, min, max}], "outputs": [{key,
/// description}], "text": [...]}`.
pub fn keys_json() -> String {
    let inputs: Vec<_> = INPUTS
        .iter()
        .map(|s| serde_json::json!({"key": s.key, "unit": s.unit, "min": s.min, "max": s.max}))
        .collect();
    let outputs: Vec<_> = OUTPUTS
        .iter()
        .map(|o| serde_json::json!({"key": o.key, "description": o.description}))
        .collect();
    serde_json::json!({"inputs": inputs, "outputs": outputs, "text": TEXT_KEYS}).to_string()
}
