//! The page API (`window.edla`, `src/app/api.rs`): what a lesson reads after setting an input
//! is what the same state built from its URL flies, the closed form's value is the theory
//! panel's, and bad names and values get one-line errors that leave the state as it was.

use edla::app::lessons::Setting;
use edla::app::page_api::{self as api, OUTPUTS, Value};
use edla::app::url::state_from_query;

fn number(v: Result<Value, String>) -> f64 {
    match v {
        Ok(Value::Number(x)) => x,
        other => panic!("not a number: {other:?}"),
    }
}

#[test]
fn set_then_get_flies_what_the_url_state_flies() {
    // Two routes to γ = −30°: the API's set on a −12° state, and the URL. The same scenario
    // flies bit for bit the same (the core is deterministic), so the peaks are equal exactly.
    let mut st = state_from_query("preset=fire-ii");
    let shallow = number(api::get(&st, "peak_deceleration_g"));
    api::set(&mut st, "flight_path_deg", -30.0).unwrap();
    let via_url = state_from_query("preset=fire-ii&flight_path_deg=-30");
    for o in OUTPUTS {
        assert_eq!(api::get(&st, o.key), api::get(&via_url, o.key), "{}", o.key);
    }
    assert_eq!(number(api::get(&st, "flight_path_deg")), -30.0);
    // Allen–Eggers: the peak deceleration grows with sin|γ| (×2.3 from FIRE II's −14.7°).
    let steep = number(api::get(&st, "peak_deceleration_g"));
    assert!(steep > 1.5 * shallow, "{shallow} g → {steep} g");
}

#[test]
fn theory_values_are_the_theory_panels() {
    let st = state_from_query("preset=fire-ii&flight_path_deg=-30");
    let report = st
        .theory_report
        .as_ref()
        .expect("a ballistic entry has a closed form");
    let row = report
        .rows
        .iter()
        .find(|r| r.quantity == "peak_deceleration_g")
        .expect("Allen–Eggers gives the peak deceleration");
    assert_eq!(
        number(api::get(&st, "theory_peak_deceleration_g")),
        row.closed_form
    );
    // And a quantity the closed form does not give is an error naming it.
    let e = api::get(&st, "theory_touchdown_speed_m_s").unwrap_err();
    assert!(e.contains("theory_touchdown_speed_m_s"), "{e}");
}

#[test]
fn bad_names_and_values_are_refused_naming_them() {
    let mut st = state_from_query("preset=fire-ii");
    let before = st.current.digest();
    let e = api::get(&st, "peak_g").unwrap_err();
    assert!(
        e.contains("\"peak_g\"") && e.contains("peak_deceleration_g"),
        "{e}"
    );
    let e = api::set(&mut st, "flight_path_deg", -120.0).unwrap_err();
    assert!(
        e.contains("flight_path_deg") && e.contains("allowed"),
        "{e}"
    );
    let e = api::set(&mut st, "flight_path_deg", f64::NAN).unwrap_err();
    assert!(e.contains("flight_path_deg"), "{e}");
    let e = api::set(&mut st, "peak_deceleration_g", 3.0).unwrap_err();
    assert!(e.contains("unknown input"), "{e}");
    assert_eq!(st.current.digest(), before, "a refused set changes nothing");
    // A known output the run has no value for: an entry has no orbit.
    let e = api::get(&st, "orbit_perigee_km").unwrap_err();
    assert!(e.contains("no value"), "{e}");
}

#[test]
fn the_update_payload_has_every_key_with_null_where_the_run_has_none() {
    for (query, with, without) in [
        (
            "preset=fire-ii",
            "theory_peak_deceleration_g",
            "orbit_perigee_km",
        ),
        ("preset=saturn-v", "orbit_perigee_km", "touchdown_speed_m_s"),
        (
            "preset=pathfinder",
            "touchdown_speed_m_s",
            "ideal_delta_v_m_s",
        ),
    ] {
        let st = state_from_query(query);
        let v: serde_json::Value = serde_json::from_str(&api::outputs_json(&st)).unwrap();
        for o in OUTPUTS {
            assert!(v.get(o.key).is_some(), "{query}: {} missing", o.key);
        }
        assert!(v[with].is_number(), "{query}: {with} = {}", v[with]);
        assert!(v[without].is_null(), "{query}: {without} = {}", v[without]);
        assert_eq!(v["preset"], query.trim_start_matches("preset="));
        let g = number(api::get(&st, "peak_deceleration_g"));
        assert_eq!(v["peak_deceleration_g"].as_f64(), Some(g));
    }
    let keys: serde_json::Value = serde_json::from_str(&api::keys_json()).unwrap();
    assert_eq!(keys["outputs"].as_array().unwrap().len(), OUTPUTS.len());
    assert!(keys["inputs"][0]["min"].is_number());
}

#[test]
fn the_lessons_manifest_is_sound_and_every_task_has_an_answer() {
    // Each simulator's URL state parses with no correction, each task's input and output exist
    // and the task's run gives a value (src/app/lessons.rs flies every one).
    let m = edla::app::lessons::Manifest::load().unwrap();
    assert!(m.lesson.len() >= 3);
    assert_eq!(m.check(), Vec::<String>::new());
    // A broken manifest is caught: an unknown output, a slider position out of range.
    let mut bad = m.clone();
    bad.lesson[0].task[0].output = "peak_g".into();
    bad.lesson[0].task[1]
        .when
        .insert("flight_path_deg".into(), Setting::Number(-200.0));
    bad.lesson[0].sim[0].query.push_str("&view=sideways");
    let e = bad.check().join("\n");
    assert!(e.contains("\"peak_g\""), "{e}");
    assert!(e.contains("flight_path_deg = -200"), "{e}");
    assert!(e.contains("view"), "{e}");
}

#[test]
fn the_api_document_lists_every_output() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/web/API.md")).unwrap();
    for o in OUTPUTS {
        assert!(
            doc.contains(&format!("`{}`", o.key)),
            "web/API.md lacks {}",
            o.key
        );
    }
}
