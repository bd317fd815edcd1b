//! The inputs a student can move: each with its key, unit and range here, and its label and a
//! tooltip that says what it is and its formula in the string tables (`i18n/<lang>.toml`,
//! `[app.inputs]`). One table serves the sliders, the URL parameters and their validation.

/// One adjustable input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputSpec {
    /// URL parameter and id (`speed_km_s`), units in the name.
    pub key: &'static str,
    /// Unit shown after the value.
    pub unit: &'static str,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// Logarithmic slider.
    pub logarithmic: bool,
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
    InputSpec {
        key: "speed_km_s",
        unit: "km/s",
        min: 0.5,
        max: 16.0,
        logarithmic: false,
    },
    InputSpec {
        key: "flight_path_deg",
        unit: "°",
        min: -90.0,
        max: 10.0,
        logarithmic: false,
    },
    InputSpec {
        key: "altitude_km",
        unit: "km",
        min: 20.0,
        max: 1500.0,
        logarithmic: false,
    },
    InputSpec {
        key: "ballistic_coefficient_kg_m2",
        unit: "kg/m²",
        min: 1.0,
        max: 20000.0,
        logarithmic: true,
    },
    InputSpec {
        key: "lift_to_drag",
        unit: "",
        min: 0.0,
        max: 3.0,
        logarithmic: false,
    },
    InputSpec {
        key: "bank_deg",
        unit: "°",
        min: -180.0,
        max: 180.0,
        logarithmic: false,
    },
    InputSpec {
        key: "nose_radius_m",
        unit: "m",
        min: 0.01,
        max: 10.0,
        logarithmic: true,
    },
    InputSpec {
        key: "last_parachute_diameter_m",
        unit: "m",
        min: 0.5,
        max: 80.0,
        logarithmic: true,
    },
    InputSpec {
        key: "engine_thrust_kn",
        unit: "kN",
        min: 0.1,
        max: 500.0,
        logarithmic: true,
    },
    InputSpec {
        key: "payload_kg",
        unit: "kg",
        min: 1.0,
        max: 200000.0,
        logarithmic: true,
    },
    InputSpec {
        key: "pitch_over_kick_deg",
        unit: "°",
        min: 0.01,
        max: 10.0,
        logarithmic: true,
    },
    InputSpec {
        key: "liftoff_thrust_to_weight",
        unit: "",
        min: 1.02,
        max: 5.0,
        logarithmic: false,
    },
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

    /// The tooltip (what it is, its unit, its formula), in `lang`.
    pub fn help(self, lang: super::i18n::Lang) -> &'static str {
        super::i18n::tr(lang, &format!("inputs.{}.help", self.spec().key))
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
