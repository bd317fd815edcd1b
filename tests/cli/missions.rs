//! The `edla` binary beyond the entry: a descent to the ground, the staging optimum, an ascent
//! to orbit and the Monte Carlo, with their JSON, CSV and one-line errors.

use crate::common::cli::edla;

fn tmp(name: &str) -> std::path::PathBuf {
    crate::common::cli::tmp("cli-missions-test", name)
}

/// A descent to the ground through the binary: the touchdown and descent blocks of the JSON,
/// the descent columns of the CSV, the parachute table of the summary; a bad parachute is a
/// one-line error with exit 2.
#[test]
fn simulate_a_descent_writes_touchdown_and_the_descent_report() {
    let (json, csv) = (tmp("huygens.json"), tmp("huygens.csv"));
    let out = edla(&[
        "simulate",
        "--preset",
        "huygens",
        "--json",
        json.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("touchdown at") && text.contains("stabiliser"),
        "{text}"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["stop_reason"], "touchdown");
    for k in [
        "time_s",
        "speed_m_s",
        "vertical_speed_m_s",
        "horizontal_speed_m_s",
        "latitude_deg",
        "longitude_deg",
        "downrange_m",
    ] {
        assert!(v["touchdown"][k].is_f64(), "touchdown.{k}");
    }
    let chutes = v["descent"]["parachutes"].as_array().unwrap();
    assert_eq!(chutes.len(), 3);
    assert!(chutes.iter().all(|c| c["deployed"] == true));
    assert!(chutes[1]["deploy"]["mach"].is_f64() && chutes[1]["opening_load_g"].is_f64());
    let header = std::fs::read_to_string(&csv).unwrap();
    let header = header.lines().next().unwrap();
    for col in [
        "vertical_speed_m_s",
        "thrust_n",
        "throttle",
        "propellant_kg",
        "drag_area_m2",
    ] {
        assert!(header.split(',').any(|c| c == col), "CSV column {col}");
    }

    let lm = tmp("lm.json");
    let out = edla(&[
        "simulate",
        "--preset",
        "apollo-lm",
        "--json",
        lm.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&lm).unwrap()).unwrap();
    let e = &v["descent"]["engine"];
    assert_eq!(e["guidance"], "apollo");
    assert!(e["propellant_used_kg"].as_f64().unwrap() > 0.0);
    assert!(v["descent"]["gate"]["altitude_m"].is_f64());

    let bad = tmp("bad-chute.toml");
    std::fs::write(
        &bad,
        "[start]\naltitude_km = 100\nspeed_km_s = 7\nflight_path_deg = -5\n[vehicle]\nmass_kg = 100\ndiameter_m = 1\ndrag_coefficient = 1\n[[parachutes]]\ndiameter_m = 3\ndrag_coefficient = 0.5\ndeploy_mach = 1.5\ndeploy_time_s = 100\n",
    )
    .unwrap();
    let out = edla(&["simulate", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("parachutes[0].deploy_time_s: a parachute has exactly one deploy trigger"),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "{err}");
}

/// `edla staging`: the optimal staging's JSON keys and values (the library's solution), and
/// one-line errors for mismatched lists and an unreachable Δv.
#[test]
fn staging_writes_the_optimal_split() {
    let json = tmp("staging.json");
    let out = edla(&[
        "staging",
        "--dv-km-s",
        "10",
        "--isp-s",
        "400,350,300",
        "--structural",
        "0.1,0.15,0.2",
        "--payload-kg",
        "5000",
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("η = ") && text.contains("equal Δv split"),
        "{text}"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    use edla::sim::theory::staging::{StageSpec, optimal};
    let want = optimal(
        10_000.0,
        &[(400.0, 0.1), (350.0, 0.15), (300.0, 0.2)].map(|(i, e)| StageSpec::from_isp(i, e)),
        5000.0,
    )
    .unwrap();
    // serde_json's default float parsing may be off by an ulp: 1e-14 relative.
    let eta = want.lagrange_multiplier_s_m.unwrap() * 1000.0;
    assert!((v["lagrange_multiplier"].as_f64().unwrap() - eta).abs() < 1e-14 * eta);
    let m0 = want.liftoff_mass_kg;
    assert!((v["liftoff_mass_kg"].as_f64().unwrap() - m0).abs() < 1e-14 * m0);
    assert!(v["payload_fraction"].is_f64());
    let stages = v["stages"].as_array().unwrap();
    assert_eq!(stages.len(), 3);
    for k in ["mass_ratio", "mass_kg", "propellant_kg", "structural_kg"] {
        assert!(stages.iter().all(|s| s[k].is_f64()), "stages[].{k}");
    }
    for (args, want) in [
        (
            vec!["--isp-s", "400,350", "--structural", "0.1"],
            "--isp-s and --structural: give one value per stage",
        ),
        (
            vec!["--isp-s", "300", "--structural", "0.1", "--dv-km-s", "30"],
            "the stages can give at most",
        ),
        (
            vec!["--isp-s", "300", "--structural", "1.2"],
            "--structural (stage 1): 1.2 is out of range: allowed [0.001, 1)",
        ),
    ] {
        let mut all = vec!["staging", "--payload-kg", "100"];
        if !args.contains(&"--dv-km-s") {
            all.extend(["--dv-km-s", "5"]);
        }
        all.extend(args);
        let out = edla(&all);
        assert_eq!(out.status.code(), Some(2), "{all:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(
            err.contains(want) && err.trim().lines().count() == 1,
            "{err}"
        );
    }
}

/// An ascent's JSON: each burnout with its keys, the highest point, max-Q, the orbit reached and
/// the Δv budget, consistent with the library's run; the CSV has the pitch and inertial speed;
/// the summary prints the budget table.
#[test]
fn simulate_an_ascent_writes_burnouts_orbit_and_budget() {
    let (json, csv) = (tmp("saturn.json"), tmp("saturn.csv"));
    let out = edla(&[
        "simulate",
        "--preset",
        "saturn-v",
        "--json",
        json.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("Δv budget") && text.contains("S-IVB") && text.contains("orbit:"));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["stop_reason"], "orbit-insertion");
    let b = v["burnouts"].as_array().unwrap();
    assert_eq!(b.len(), 3);
    for (i, x) in b.iter().enumerate() {
        assert_eq!(x["stage"], i + 1);
        for k in [
            "time_s",
            "altitude_m",
            "speed_m_s",
            "inertial_speed_m_s",
            "flight_path_deg",
            "mass_kg",
            "downrange_m",
        ] {
            assert!(x[k].is_f64(), "burnouts[{i}].{k}");
        }
    }
    let lib = edla::sim::preset("saturn-v").unwrap().scenario().run();
    let o = lib.final_orbit().unwrap();
    // serde_json may round the last bit: 1e-12 relative.
    let close = |a: &serde_json::Value, b: f64| (a.as_f64().unwrap() - b).abs() <= 1e-12 * b.abs();
    assert!(close(&v["orbit"]["perigee_alt_m"], o.perigee_alt_m));
    assert!(close(&v["orbit"]["apogee_alt_m"], o.apogee_alt_m));
    for k in ["inclination_deg", "eccentricity", "period_s"] {
        assert!(v["orbit"][k].is_f64(), "orbit.{k}");
    }
    assert!(close(&v["max_altitude_m"], lib.max_altitude_m()));
    assert!(v["max_dynamic_pressure"]["value_pa"].as_f64().unwrap() > 10e3);
    let d = &v["delta_v_budget"];
    for k in [
        "ideal_m_s",
        "gravity_loss_m_s",
        "drag_loss_m_s",
        "steering_loss_m_s",
        "achieved_m_s",
    ] {
        assert!(d[k].as_f64().unwrap() > 0.0, "delta_v_budget.{k}");
    }
    let csv_text = std::fs::read_to_string(&csv).unwrap();
    let header = csv_text.lines().next().unwrap();
    assert!(header.contains("pitch_deg") && header.contains("inertial_speed_m_s"));
    // A sounding rocket: no orbit, its apogee.
    let json2 = tmp("sounding.json");
    let out = edla(&[
        "simulate",
        "--preset",
        "sounding",
        "--json",
        json2.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json2).unwrap()).unwrap();
    assert_eq!(v["stop_reason"], "apogee");
    assert!(v["orbit"].is_null() && !v["orbit_reached"].as_bool().unwrap());
}

/// `edla montecarlo` writes the summary (runs, seed, statistics per outcome with mean, std and
/// percentiles, the footprint) and the per-run table; bad flags are one-line errors.
#[test]
fn montecarlo_writes_summary_and_runs() {
    let dir = tmp("mc");
    let out = edla(&[
        "montecarlo",
        "--preset",
        "fire-ii",
        "--runs",
        "40",
        "--seed",
        "5",
        "--threads",
        "2",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(v["runs"], 40);
    assert_eq!(v["seed"], 5);
    for k in [
        "peak_deceleration_g",
        "peak_heat_flux_w_cm2",
        "heat_load_j_cm2",
        "downrange_km",
    ] {
        for s in ["mean", "std", "p01", "p50", "p99", "min", "max"] {
            assert!(v["statistics"][k][s].is_f64(), "statistics.{k}.{s}");
        }
    }
    for k in [
        "center_latitude_deg",
        "center_longitude_deg",
        "semi_major_km",
        "semi_minor_km",
        "orientation_deg",
        "sigma",
    ] {
        assert!(v["footprint"][k].is_f64(), "footprint.{k}");
    }
    let csv = std::fs::read_to_string(dir.join("runs.csv")).unwrap();
    assert_eq!(csv.lines().count(), 41);
    assert!(csv.lines().next().unwrap().starts_with("run,d_speed_km_s"));
    for (args, flag) in [
        (
            vec!["montecarlo", "--runs", "0", "--out", "/tmp/x"],
            "--runs",
        ),
        (
            vec!["montecarlo", "--threads", "0", "--out", "/tmp/x"],
            "--threads",
        ),
    ] {
        let out = edla(&args);
        assert!(!out.status.success());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(flag) && err.trim().lines().count() == 1,
            "{err}"
        );
    }
}
