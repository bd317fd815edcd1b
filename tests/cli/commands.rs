//! The `edla` binary end to end: summary, JSON and CSV outputs, presets, and one-line errors
//! with a non-zero exit.

use crate::common::cli::edla;

fn tmp(name: &str) -> std::path::PathBuf {
    crate::common::cli::tmp("cli-test", name)
}

#[test]
fn simulate_default_preset_writes_json_and_csv() {
    let (json, csv) = (tmp("fire.json"), tmp("fire.csv"));
    let out = edla(&[
        "simulate",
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
        text.contains("FIRE II")
            && text.contains("heat flux, convective (W/cm²)")
            && text.contains("altitude (km)")
    );

    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["stop_reason"], "altitude-reached");
    for k in [
        "time_s",
        "altitude_m",
        "speed_m_s",
        "flight_path_deg",
        "latitude_deg",
        "longitude_deg",
        "downrange_m",
    ] {
        assert!(v["final"][k].is_f64(), "final.{k}");
    }
    assert!((v["final"]["altitude_m"].as_f64().unwrap() - 10_000.0).abs() < 1e-3);
    for k in ["value_g", "time_s", "altitude_m", "speed_m_s"] {
        assert!(v["peak_deceleration"][k].is_f64(), "peak_deceleration.{k}");
    }
    for k in ["value_w_cm2", "time_s", "altitude_m"] {
        assert!(v["peak_heat_flux"][k].is_f64(), "peak_heat_flux.{k}");
    }
    assert!(v["heat_load_j_cm2"].as_f64().unwrap() > 0.0);
    assert!(v["peak_dynamic_pressure"]["value_pa"].as_f64().unwrap() > 0.0);
    assert!(v["peak_dynamic_pressure"]["time_s"].is_f64());
    // The digest is the library's: the same run twice, bit for bit.
    let again = edla::sim::preset("fire-ii").unwrap().scenario().run();
    assert_eq!(v["digest"], again.digest());

    let csv_text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = csv_text.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("time_s,altitude_km,speed_km_s,flight_path_deg"));
    let cols = header.split(',').count();
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), v["samples"].as_u64().unwrap() as usize);
    assert!(rows.iter().all(|r| r.split(',').count() == cols && r.split(',').all(|x| x.parse::<f64>().is_ok())));
}

#[test]
fn presets_lists_every_preset_and_each_runs() {
    let out = edla(&["presets"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for p in edla::sim::PRESETS {
        assert!(text.contains(p.id), "{}", p.id);
        let r = edla(&["simulate", "--preset", p.id]);
        assert!(
            r.status.success(),
            "{}: {}",
            p.id,
            String::from_utf8_lossy(&r.stderr)
        );
    }
    assert!(text.contains("(default)"));
}

#[test]
fn bad_inputs_exit_non_zero_with_one_line_naming_the_problem() {
    let bad = tmp("bad.toml");
    std::fs::write(
        &bad,
        include_str!("../../scenarios/fire-ii.toml").replace("mass_kg = 86.5", "mass_kg = -1.0"),
    )
    .unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["simulate", bad.to_str().unwrap()], "vehicle.mass_kg"),
        (vec!["simulate", "/nonexistent/x.toml"], "cannot read"),
        (vec!["simulate", "--preset", "voyager"], "--preset"),
    ];
    for (args, word) in cases {
        let out = edla(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(word), "{err}");
    }
    // clap's own errors (unknown flag) are non-zero too, and never a panic (code 101).
    let out = edla(&["simulate", "--frobnicate"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn atmosphere_table_from_a_file_and_a_mach_table() {
    let dir = tmp("table-case");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("iso.dat"),
        "# h T p rho a\n0 250 1.0e5 1.2 317\n200000 250 1.0e-7 1.2e-12 317\n",
    )
    .unwrap();
    let sc = include_str!("../../scenarios/fire-ii.toml")
        .replace("kind = \"us76\"", "kind = \"table\"\nfile = \"iso.dat\"")
        .replace(
            "drag_coefficient = 1.357",
            "drag_mach_table = [[0.0, 0.8], [5.0, 1.3], [30.0, 1.4]]",
        );
    let path = dir.join("case.toml");
    std::fs::write(&path, sc).unwrap();
    let out = edla(&["simulate", path.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // A missing table file names the key and the file.
    std::fs::remove_file(dir.join("iso.dat")).unwrap();
    let out = edla(&["simulate", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("atmosphere.file") && err.contains("iso.dat"),
        "{err}"
    );
}

/// `edla theory` prints the closed form beside the numbers and writes its JSON; `edla compare`
/// tabulates the particular cases and ballistic against gliding entry.
#[test]
fn theory_and_compare_commands() {
    let json = tmp("theory.json");
    let out = edla(&[
        "theory",
        "--preset",
        "ballistic-flat",
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("Allen & Eggers") && text.contains("peak_deceleration_g"));
    // 7.5 km/s is below the radiative relation's table: it says so rather than printing zeros.
    assert!(text.contains("radiative (Tauber–Sutton): none"), "{text}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["regime"], "ballistic");
    assert!(v["rows"].as_array().unwrap().len() >= 7);

    let cj = tmp("compare.json");
    let out = edla(&[
        "compare",
        "--preset",
        "fire-ii",
        "--models",
        "--json",
        cj.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&cj).unwrap()).unwrap();
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 3);
    assert_eq!(runs[2]["label"], "flat");
    assert!(runs[1]["difference_percent"]["peak_deceleration_g"].is_number());

    let out = edla(&["compare", "--preset", "soyuz", "--glide-vs-ballistic"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("ballistic (L/D = 0)") && text.contains("gliding (L/D = 0.27"));
    // A ballistic vehicle has no L/D of its own to glide at: the error names the flag.
    let out = edla(&["compare", "--preset", "stardust", "--glide-vs-ballistic"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--lift-to-drag"));
}

/// The simulate JSON gains radiative and total heat flux, the total heat load, phases and the
/// start state in both frames; the CSV the radiative flux, term magnitudes and nondimensional
/// columns.
#[test]
fn simulate_json_and_csv_carry_the_entry_theory() {
    let (json, csv) = (tmp("stardust.json"), tmp("stardust.csv"));
    let out = edla(&[
        "simulate",
        "--preset",
        "stardust",
        "--json",
        json.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    for k in ["peak_radiative_heat_flux", "peak_total_heat_flux"] {
        assert!(v[k]["value_w_cm2"].as_f64().unwrap() > 0.0, "{k}");
        assert!(v[k]["altitude_m"].is_number());
    }
    assert!(v["total_heat_load_j_cm2"].as_f64().unwrap() > v["heat_load_j_cm2"].as_f64().unwrap());
    assert!((v["start_inertial"]["speed_m_s"].as_f64().unwrap() - 12_900.0).abs() < 1e-6);
    let phases: Vec<&str> = v["phases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert!(phases.contains(&"deceleration-onset") && phases.contains(&"hypersonic-end"));
    let head = std::fs::read_to_string(&csv).unwrap();
    let head = head.lines().next().unwrap().to_string();
    for c in [
        "radiative_heat_flux_w_cm2",
        "lift_m_s2",
        "drag_m_s2",
        "gravity_m_s2",
        "centrifugal_m_s2",
        "coriolis_m_s2",
        "transport_m_s2",
        "u_energy",
        "density_ballistic",
        "wall_temperature_k",
    ] {
        assert!(head.split(',').any(|h| h == c), "{c}");
    }
}

/// Bad inputs of the new keys and flags: one line naming the key, exit code 2.
#[test]
fn entry_theory_bad_inputs() {
    let cases = [
        ("[start]\nframe = \"galactic\"", "start.frame"),
        (
            "[vehicle]\nbank_schedule_time = [[0.0, nan]]",
            "vehicle.bank_schedule_time[0]",
        ),
        ("[vehicle]\nemissivity = 0.0", "vehicle.emissivity"),
        ("[vehicle]\nemissivity = 1.5", "vehicle.emissivity"),
    ];
    let base = include_str!("../../scenarios/stardust.toml").replace("frame = \"inertial\"\n", "");
    for (patch, key) in cases {
        let (block, line) = patch.split_once('\n').unwrap();
        let text = base.replacen(&format!("{block}\n"), &format!("{block}\n{line}\n"), 1);
        let f = tmp(&format!("bad-{}.toml", key.replace(['.', '[', ']'], "_")));
        std::fs::write(&f, text).unwrap();
        let out = edla(&["simulate", f.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{key}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(key), "{key}: {err}");
    }
    let out = edla(&[
        "render",
        "--preset",
        "fire-ii",
        "--out",
        tmp("x.png").to_str().unwrap(),
        "--plots",
        "altitude-speed,nope",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("nope") && err.contains("terms"), "{err}");
}

/// A file over the scenario limit is refused before it is read: exit code 2, one line.
#[test]
fn a_file_over_1_mib_is_refused_in_one_line() {
    let file = crate::common::cli::tmp("cli-large", "large.toml");
    let text = format!(
        "{}\n{}",
        edla::sim::preset("fire-ii").unwrap().toml,
        "#".repeat(2 << 20)
    );
    std::fs::write(&file, text).unwrap();
    let out = crate::common::cli::edla(&["simulate", file.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("too large for a scenario file: allowed [0, 1048576] bytes"),
        "{stderr}"
    );
}
