//! The inputs a student can move: each names its URL key and its row of the core's parameter
//! table (`edla_core::params`), which gives its unit, its slider's range and the key of its
//! tooltip; the label and the tooltip's words (what it is, its formula) are in the string
//! tables (`i18n/<lang>.toml`, `[app.inputs]`). The sliders, the URL parameters and their
//! validation read the same row.

use crate::sim::params::{self as P, Param};

/// One adjustable input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputSpec {
    /// URL parameter and id (`speed_km_s`), units in the name.
    pub key: &'static str,
    /// Its row of the parameter table.
    pub param: &'static Param,
    /// Unit shown after the value (the row's, as the app writes it: `°` for `deg`).
    pub unit: &'static str,
    /// Smallest allowed value (the row's slider).
    pub min: f64,
    /// Largest allowed value (the row's slider).
    pub max: f64,
    /// Logarithmic slider.
    pub logarithmic: bool,
}

impl InputSpec {
    /// The input `key` over the row `param`, which must have a slider (checked when compiled).
    const fn of(key: &'static str, param: &'static Param) -> Self {
        let Some(slider) = param.slider else {
            panic!("an app input's row has no slider");
        };
        Self {
            key,
            param,
            unit: display_unit(param.unit),
            min: slider.min,
            max: slider.max,
            logarithmic: slider.logarithmic,
        }
    }
}

/// A file unit as the app shows it: `°` for `deg`, superscripts for areas and densities.
const fn display_unit(unit: &'static str) -> &'static str {
    match unit.as_bytes() {
        b"deg" => "°",
        b"kg/m2" => "kg/m²",
        b"m2" => "m²",
        b"kg/m3" => "kg/m³",
        _ => unit,
    }
}

/// Index of each input in [`INPUTS`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// Entry speed (km/s).
    Speed = 0,
    /// Flight-path angle (deg).
    FlightPath,
    /// Entry altitude (km).
    Altitude,
    /// Ballistic coefficient (kg/m²).
    Beta,
    /// Lift-to-drag ratio.
    LiftToDrag,
    /// Bank angle (deg).
    Bank,
    /// Nose radius (m).
    NoseRadius,
    /// Diameter of the last parachute of the sequence, the main (m).
    LastParachute,
    /// Full thrust of the descent engine (kN).
    EngineThrust,
    /// A launch vehicle's payload (kg).
    Payload,
    /// The gravity turn's pitch-over kick: 90° less the flight-path angle it turns to (deg).
    PitchOverKick,
    /// The first stage's thrust-to-weight ratio at lift-off.
    ThrustToWeight,
}

/// The inputs, in panel order.
pub const INPUTS: [InputSpec; 12] = [
    InputSpec::of("speed_km_s", &P::START_SPEED),
    InputSpec::of("flight_path_deg", &P::START_FLIGHT_PATH),
    InputSpec::of("altitude_km", &P::START_ALTITUDE),
    InputSpec::of(
        "ballistic_coefficient_kg_m2",
        &P::VEHICLE_BALLISTIC_COEFFICIENT,
    ),
    InputSpec::of("lift_to_drag", &P::VEHICLE_LIFT_TO_DRAG),
    InputSpec::of("bank_deg", &P::VEHICLE_BANK),
    InputSpec::of("nose_radius_m", &P::VEHICLE_NOSE_RADIUS),
    InputSpec::of("last_parachute_diameter_m", &P::PARACHUTE_DIAMETER),
    InputSpec::of("engine_thrust_kn", &P::ENGINE_THRUST),
    InputSpec::of("payload_kg", &P::VEHICLE_PAYLOAD),
    InputSpec::of("pitch_over_kick_deg", &P::APP_PITCH_OVER_KICK),
    InputSpec::of("liftoff_thrust_to_weight", &P::APP_LIFTOFF_THRUST_TO_WEIGHT),
];

impl Input {
    /// All inputs in order.
    pub const ALL: [Input; 12] = [
        Self::Speed,
        Self::FlightPath,
        Self::Altitude,
        Self::Beta,
        Self::LiftToDrag,
        Self::Bank,
        Self::NoseRadius,
        Self::LastParachute,
        Self::EngineThrust,
        Self::Payload,
        Self::PitchOverKick,
        Self::ThrustToWeight,
    ];

    /// Whether the input applies to scenario `sc`: the descent inputs need a parachute or an
    /// engine; a launch vehicle has its own (payload, kick, thrust-to-weight) instead of the
    /// entry's.
    pub fn applies(self, sc: &crate::sim::Scenario) -> bool {
        use crate::sim::ascent::LowerGuidance;
        let ascent = sc.world.ascent.as_ref();
        match self {
            Self::LastParachute => !sc.world.descent.parachutes.is_empty(),
            Self::EngineThrust => sc.world.descent.engine.is_some(),
            Self::Payload | Self::ThrustToWeight => ascent.is_some(),
            Self::PitchOverKick => ascent.is_some_and(|a| {
                matches!(
                    a.guidance.lower,
                    LowerGuidance::GravityTurn {
                        flight_path_rad: Some(_),
                        ..
                    }
                )
            }),
            _ => ascent.is_none(),
        }
    }

    /// Its specification.
    pub fn spec(self) -> &'static InputSpec {
        &INPUTS[self as usize]
    }

    /// The input with URL key `key`.
    pub fn by_key(key: &str) -> Option<Input> {
        Self::ALL.into_iter().find(|i| i.spec().key == key)
    }
}

impl Input {
    /// The label beside the slider, in `lang`.
    pub fn label(self, lang: super::i18n::Lang) -> &'static str {
        super::i18n::tr(lang, &format!("inputs.{}.label", self.spec().key))
    }

    /// The tooltip (what it is, its unit, its formula), in `lang`: the string of its row's
    /// tooltip key.
    pub fn help(self, lang: super::i18n::Lang) -> &'static str {
        super::i18n::tr(lang, self.spec().param.tooltip.unwrap_or_default())
    }
}

impl InputSpec {
    /// Checks a value against the range; the error names the key and the range.
    pub fn check(&self, v: f64) -> Result<f64, String> {
        self.check_in(v, crate::i18n::Lang::En)
    }

    /// [`Self::check`] with the refusal in `lang`.
    pub fn check_in(&self, v: f64, lang: crate::i18n::Lang) -> Result<f64, String> {
        if v.is_finite() && v >= self.min && v <= self.max {
            Ok(v)
        } else {
            Err(crate::i18n::trf(
                lang,
                "notice.out_of_range",
                &[
                    ("key", &self.key),
                    ("value", &v),
                    ("min", &self.min),
                    ("max", &self.max),
                    ("unit", &self.unit),
                ],
            ))
        }
    }
}
