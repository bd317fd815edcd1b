//! Every invalid scenario value and unknown key is an error naming the key (one line), never a
//! panic and never a silent NaN.

use edla::sim::Scenario;
use edla::words::ScenarioErrorWords;

const BASE: &str = include_str!("../../scenarios/fire-ii.toml");

fn err(text: &str) -> edla::sim::ScenarioError {
    match Scenario::from_toml(text, None) {
        Ok(_) => panic!("expected an error for:\n{text}"),
        Err(e) => e,
    }
}

fn with(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "{from:?} not in the base scenario");
    BASE.replacen(from, to, 1)
}

/// (replace this, with that, expected key, a word the message must contain)
const CASES: &[(&str, &str, &str, &str)] = &[
    (
        "mass_kg = 86.5",
        "mass_kg = -5.0",
        "vehicle.mass_kg",
        "[0.001, ",
    ),
    // Issue 12: 1e-308 kg passed and flew a 7e300 g "peak"; the lightest vehicle is 1 g, and
    // the message writes the value in exponent form, not with 300 zeros.
    (
        "mass_kg = 86.5",
        "mass_kg = 1e-308",
        "vehicle.mass_kg",
        "1e-308 is out of range: allowed [0.001, 100000000] kg",
    ),
    (
        "reference_area_m2 = 0.354",
        "reference_area_m2 = 1e-9",
        "vehicle.reference_area_m2",
        "1e-9 is out of range: allowed [1e-6, 10000] m2",
    ),
    ("mass_kg = 86.5", "mass_kg = nan", "vehicle.mass_kg", "NaN"),
    (
        "mass_kg = 86.5",
        "mass_kg = inf",
        "vehicle.mass_kg",
        "out of range",
    ),
    (
        "flight_path_deg = -14.7",
        "flight_path_deg = -95.0",
        "start.flight_path_deg",
        "[-90, 90]",
    ),
    (
        "planet = \"earth\"",
        "planet = \"pluto\"",
        "planet",
        "allowed: earth, mars",
    ),
    (
        "model = \"rotating\"",
        "model = \"spinning\"",
        "model",
        "allowed: rotating",
    ),
    (
        "gravity = \"inverse-square\"",
        "gravity = \"newton\"",
        "gravity",
        "allowed",
    ),
    (
        "kind = \"us76\"",
        "kind = \"us62\"",
        "atmosphere.kind",
        "allowed",
    ),
    (
        "speed_km_s = 11.35",
        "speed_km_s = 0.0",
        "start.speed_km_s",
        "out of range",
    ),
    (
        "speed_km_s = 11.35",
        "speed_km_s = \"fast\"",
        "start.speed_km_s",
        "invalid type",
    ),
    (
        "latitude_deg = 26.0",
        "latitude_deg = 91.0",
        "start.latitude_deg",
        "[-90, 90]",
    ),
    (
        "nose_radius_m = 0.805",
        "nose_radius_m = 0.0",
        "vehicle.nose_radius_m",
        "[0.001, 100] m",
    ),
    (
        "drag_coefficient = 1.357",
        "drag_coefficient = 1.357\nballistic_coefficient_kg_m2 = 100.0",
        "vehicle.drag_coefficient",
        "one of",
    ),
    (
        "reference_area_m2 = 0.354",
        "reference_area_m2 = -1.0",
        "vehicle.reference_area_m2",
        "out of range",
    ),
    (
        "lift_to_drag = 0.0",
        "lift_to_drag = 9.0",
        "vehicle.lift_to_drag",
        "[-5, 5]",
    ),
    (
        "bank_deg = 0.0",
        "bank_deg = 270.0",
        "vehicle.bank_deg",
        "[-180, 180]",
    ),
    (
        "mass_kg = 86.5",
        "mas_kg = 86.5",
        "vehicle.mas_kg",
        "unknown key",
    ),
    (
        "planet = \"earth\"",
        "planet = \"earth\"\ncolour = \"red\"",
        "colour",
        "unknown key",
    ),
    (
        "[stop]\naltitude_km = 10.0",
        "[stop]\naltitude_km = 500.0",
        "stop.altitude_km",
        "start altitude",
    ),
    (
        "[stop]\naltitude_km = 10.0",
        "[stop]\ntime_s = -1.0",
        "stop.time_s",
        "out of range",
    ),
    (
        "kind = \"us76\"",
        "kind = \"us76\"\nscale_height_km = 7.0",
        "atmosphere.scale_height_km",
        "does not apply",
    ),
    (
        "kind = \"us76\"",
        "kind = \"table\"\ntable = \"jupiter\"",
        "atmosphere.table",
        "allowed: earth-gram",
    ),
    (
        "[vehicle]",
        "[vehicle]\nbank_schedule_time = [[10.0, 5.0], [5.0, 0.0]]",
        "vehicle.bank_deg",
        "one of",
    ),
];

#[test]
fn every_case_names_its_key_on_one_line() {
    assert!(CASES.len() >= 10);
    for (from, to, key, word) in CASES {
        let e = err(&with(from, to));
        let line = e.to_string();
        assert_eq!(&e.key, key, "for {to:?}: {line}");
        assert!(line.contains(word), "for {to:?}: {line:?} lacks {word:?}");
        assert!(!line.contains('\n'), "one line: {line:?}");
    }
}

#[test]
fn missing_blocks_and_keys() {
    let no_start = BASE.replace("[start]", "[startx]");
    assert_eq!(err(&no_start).key, "startx");
    let start_end = BASE.find("[start]").unwrap();
    let vehicle_at = BASE.find("[vehicle]").unwrap();
    let without_start = format!("{}{}", &BASE[..start_end], &BASE[vehicle_at..]);
    let e = err(&without_start);
    assert_eq!(e.key, "start");
    assert!(e.message().contains("missing"));
    let e = err(&with("mass_kg = 86.5\n", ""));
    assert_eq!(e.key, "vehicle.mass_kg");
}

#[test]
fn unsorted_schedules_and_toml_syntax_errors() {
    let e = err(&with(
        "bank_deg = 0.0",
        "bank_schedule_time = [[10.0, 5.0], [5.0, 0.0]]",
    ));
    assert_eq!(e.key, "vehicle.bank_schedule_time");
    assert!(e.message().contains("increasing"));
    let e = err("name = \"x\"\n[start\naltitude_km = 1");
    assert_eq!(e.key, "scenario");
    assert!(e.message().contains("line 2"), "{e}");
}

#[test]
fn other_planets_defaults_and_us76_elsewhere() {
    let mars = with("planet = \"earth\"", "planet = \"mars\"");
    let e = err(&mars);
    assert_eq!(e.key, "atmosphere.kind");
    let moon = with("planet = \"earth\"", "planet = \"moon\"")
        .replace("kind = \"us76\"", "kind = \"none\"")
        .replace("speed_km_s = 11.35", "speed_km_s = 1.0");
    let sc = Scenario::from_toml(&moon, None).unwrap();
    // 1 km/s is below the Moon's escape speed (2.4 km/s at the surface): it comes down.
    assert_eq!(sc.run().stop_reason.id(), "altitude-reached");
    // 11.35 km/s is far above it: a hyperbolic fly-by that only the time limit ends.
    let fast = moon.replace("speed_km_s = 1.0", "speed_km_s = 11.35");
    assert_eq!(
        Scenario::from_toml(&fast, None)
            .unwrap()
            .run()
            .stop_reason
            .id(),
        "time-limit"
    );
}

/// Extreme values at every numeric key either validate and fly to a stated stop with finite
/// numbers, or give an error naming that key; nothing panics.
#[test]
fn extreme_values_never_panic_or_give_nan() {
    let keys = [
        "altitude_km = 120.0",
        "speed_km_s = 11.35",
        "flight_path_deg = -14.7",
        "heading_deg = 117.0",
        "latitude_deg = 26.0",
        "longitude_deg = -78.0",
        "mass_kg = 86.5",
        "reference_area_m2 = 0.354",
        "drag_coefficient = 1.357",
        "lift_to_drag = 0.0",
        "bank_deg = 0.0",
        "nose_radius_m = 0.805",
        "altitude_km = 10.0",
    ];
    let values = [
        "0.0", "-0.0", "1e-300", "-1.0", "1e300", "nan", "-inf", "90.0", "-90.0", "5.0", "1e6",
    ];
    for k in keys {
        let (name, _) = k.split_once(" = ").unwrap();
        for v in values {
            let text = with(k, &format!("{name} = {v}"));
            match Scenario::from_toml(&text, None) {
                Err(e) => assert!(e.key.ends_with(name), "{name} = {v}: error names {}", e.key),
                Ok(sc) => {
                    let mut sc = sc;
                    sc.stop.max_steps = sc.stop.max_steps.min(20_000);
                    let t = sc.run();
                    let f = t.summary.final_sample;
                    assert!(
                        f.alt_m.is_finite() && f.speed_m_s.is_finite(),
                        "{name} = {v}: {:?}",
                        t.stop_reason
                    );
                    assert!(
                        t.summary.peak_deceleration.value.is_finite(),
                        "{name} = {v}"
                    );
                }
            }
        }
    }
}

/// A value out of range is said in the app's language too (`[core.error]`), naming the same
/// key and range; in English it is the core's own message.
#[test]
fn a_range_error_is_said_in_italian_with_its_key_and_range() {
    use edla::i18n::Lang;
    let e = err(&with("mass_kg = 86.5", "mass_kg = -5.0"));
    assert_eq!(e.describe_in(Lang::En), e.to_string());
    let it = e.describe_in(Lang::It);
    assert!(it.starts_with("vehicle.mass_kg: -5 "), "{it}");
    assert!(
        it.contains("fuori dall'intervallo ammesso [0.001, "),
        "{it}"
    );
    assert!(it.contains(" kg"), "{it}");
}

/// Every error of the catalogue above is said in Italian: its key, then the message
/// `[core.error] <id>` of `it.toml` (not the English), with every value the English shows.
#[test]
fn every_case_is_said_in_italian_with_its_values() {
    use edla::i18n::Lang;
    for (from, to, _, _) in CASES {
        let e = err(&with(from, to));
        let (en, it) = (e.describe_in(Lang::En), e.describe_in(Lang::It));
        assert_eq!(en, e.to_string());
        assert!(it.starts_with(&format!("{}: ", e.key)), "{it}");
        assert_ne!(it, en, "{}: not translated ({})", e.id, en);
        for (name, value) in &e.vars {
            assert!(
                it.contains(value.as_str()),
                "{it:?} lacks {name} = {value:?}"
            );
        }
    }
}
