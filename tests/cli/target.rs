//! `edla target`: shooting on scenario keys, checked by flying the answer again (a second
//! flight of the edited file, not the search's own numbers), and against a closed form.

use crate::common::cli::edla;

fn tmp(name: &str) -> std::path::PathBuf {
    crate::common::cli::tmp("target-test", name)
}

fn json(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn a_flight_path_angle_is_found_for_a_peak_deceleration_and_flies_it_again() {
    let out = tmp("fire-8g.json");
    let o = edla(&[
        "target",
        "--preset",
        "fire-ii",
        "--vary",
        "start.flight_path_deg",
        "--to",
        "peak_deceleration.value_g=8",
        "--json",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("converged after"), "{text}");
    let d = json(&out);
    assert_eq!(d["converged"], true);
    let gamma = d["solution"]["inputs"]["start.flight_path_deg"]
        .as_f64()
        .unwrap();
    // Shallower than FIRE II's −14.7° (77 g), inside the table's range.
    assert!((-14.7..0.0).contains(&gamma), "{gamma}");
    // Each iteration is reported, the residual falling to within the tolerance (1e-6 × 8 g).
    let its = d["iterations"].as_array().unwrap();
    assert!(its.len() >= 2);
    assert!(its.last().unwrap()["residual"].as_f64().unwrap() <= 1.0);
    // The answer flown again as a file (the preset with the angle written in): 8 g to 1e-6.
    let file = tmp("fire-8g.toml");
    let preset = edla_core::scenario::preset("fire-ii").unwrap().toml;
    let edited = edla_core::scenario::edit::with_values(
        preset,
        &[("start.flight_path_deg".into(), toml::Value::Float(gamma))],
    )
    .unwrap();
    std::fs::write(&file, edited).unwrap();
    let again = tmp("fire-8g-again.json");
    let o = edla(&[
        "simulate",
        file.to_str().unwrap(),
        "--json",
        again.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let g = json(&again)["peak_deceleration"]["value_g"]
        .as_f64()
        .unwrap();
    assert!((g - 8.0).abs() <= 8e-6, "{g}");
    // The solution's summary is that flight's.
    assert_eq!(d["summary"]["digest"], json(&again)["digest"]);
}

#[test]
fn two_ascent_keys_are_found_for_a_circular_200_km_orbit() {
    let out = tmp("falcon9-circular.json");
    let o = edla(&[
        "target",
        "--preset",
        "falcon9",
        "--vary",
        "guidance.pitch_over_flight_path_deg",
        "--vary",
        "guidance.target_altitude_km",
        "--to",
        "orbit.perigee_alt_m=200000",
        "--to",
        "orbit.apogee_alt_m=200000",
        "--tolerance",
        "1e-5",
        "--json",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let d = json(&out);
    let orbit = &d["summary"]["orbit"];
    for k in ["perigee_alt_m", "apogee_alt_m"] {
        let v = orbit[k].as_f64().unwrap();
        // 1e-5 relative of 200 km: 2 m.
        assert!((v - 200_000.0).abs() <= 2.0, "{k} {v}");
    }
}

#[test]
fn a_target_out_of_reach_is_stated_with_the_closest_run() {
    // The steepest entry (−90°, the table's bound) gives FIRE II about 370 g (Allen–Eggers for a
    // vertical entry: V²/(2eH) ≈ 360 g): 1000 g is out of reach.
    let out = tmp("fire-1000g.json");
    let o = edla(&[
        "target",
        "--preset",
        "fire-ii",
        "--vary",
        "start.flight_path_deg",
        "--to",
        "peak_deceleration.value_g=1000",
        "--json",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("target out of reach"), "{err}");
    assert!(
        err.contains("start.flight_path_deg at its bound -90"),
        "{err}"
    );
    let d = json(&out);
    assert_eq!(d["converged"], false);
    assert_eq!(d["stop"], "stalled");
    let closest = d["solution"]["outputs"]["peak_deceleration.value_g"]
        .as_f64()
        .unwrap();
    assert!((300.0..450.0).contains(&closest), "{closest}");
}

#[test]
fn bad_arguments_name_the_flag() {
    for (args, want) in [
        (
            vec![
                "--vary",
                "vehicle.mass",
                "--to",
                "peak_deceleration.value_g=8",
            ],
            "--vary vehicle.mass: not a key of the parameter table",
        ),
        (
            vec!["--vary", "start.flight_path_deg", "--to", "peak_g=8"],
            "--to peak_g=8: the run's summary has no number at peak_g",
        ),
        (
            vec![
                "--vary",
                "start.flight_path_deg",
                "--to",
                "peak_deceleration.value_g",
            ],
            "expected OUTPUT=VALUE",
        ),
        (
            vec![
                "--vary",
                "start.flight_path_deg",
                "--to",
                "peak_deceleration.value_g=nan",
            ],
            "is not a finite number",
        ),
        (
            vec![
                "--vary",
                "start.flight_path_deg",
                "--to",
                "peak_deceleration.value_g=8",
                "--tolerance",
                "2",
            ],
            "--tolerance: 2 is out of range",
        ),
        (
            vec![
                "--vary",
                "start.flight_path_deg",
                "--vary",
                "start.flight_path_deg",
                "--to",
                "peak_deceleration.value_g=8",
            ],
            "given twice",
        ),
    ] {
        let mut full = vec!["target", "--preset", "fire-ii"];
        full.extend(args);
        let o = edla(&full);
        assert_eq!(o.status.code(), Some(2), "{full:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(want), "{full:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
    }
}
