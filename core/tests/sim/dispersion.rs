//! A dispersed run is validated like a file (the architecture issue): its values are the
//! nominal ones plus the draws, checked against each key's range in the parameter table, and a
//! value out of range refuses the run, naming the key, where it used to be clamped silently.

use edla_core::dispersion::{Dispersions, MonteCarlo, Parameter, Spread};
use edla_core::preset;

#[test]
fn a_draw_outside_its_keys_range_refuses_the_run_and_is_counted_with_its_key() {
    let sc = preset("fire-ii").unwrap().scenario();
    let lat0 = sc.start.lat_rad.to_degrees();
    // σ = 30° in latitude (the table's limit): a few draws leave [-90°, 90°].
    let d = Dispersions {
        runs: 400,
        seed: 7,
        spreads: vec![(Parameter::Latitude, Spread::Normal(30.0))],
    };
    let mut refused = Vec::new();
    let mut accepted = Vec::new();
    for i in 0..d.runs {
        let draw = d.draw(i);
        let lat = lat0 + draw.of(Parameter::Latitude);
        match sc.dispersed(&draw) {
            Err(e) => {
                assert_eq!(e.key, "start.latitude_deg", "{e}");
                assert!(e.to_string().contains("allowed [-90, 90] deg"), "{e}");
                assert!(lat.abs() > 90.0, "run {i} refused at {lat}°");
                refused.push(i);
            }
            Ok(s) => {
                assert!(lat.abs() <= 90.0, "run {i} flew at {lat}°");
                // Not clamped: the dispersed start is the nominal plus the draw.
                let got = s.start.lat_rad.to_degrees();
                assert!((got - lat).abs() < 1e-9, "{got} vs {lat}");
                accepted.push(i);
            }
        }
    }
    assert!(!refused.is_empty() && !accepted.is_empty(), "{refused:?}");
    // The Monte Carlo's summary counts the refused run by its key; its statistics are the
    // flown runs'; the runs table marks it.
    let mc = MonteCarlo::new(&sc, d);
    let results = vec![mc.run(refused[0]), mc.run(accepted[0])];
    let j = mc.summary_json(&results);
    assert_eq!(j["refused"]["start.latitude_deg"], 1, "{}", j["refused"]);
    assert_eq!(j["flown"], 1);
    assert_eq!(j["runs"], 2);
    let csv = mc.runs_csv(&results);
    let row = csv.lines().nth(1).unwrap();
    assert!(row.ends_with(",refused,start.latitude_deg"), "{row}");
    assert!(mc.trajectory(refused[0]).is_none());
}
