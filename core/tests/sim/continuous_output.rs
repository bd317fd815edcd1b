//! The globe's cheap position read-out against the full sample: both read the same continuous
//! output, one without the flight conditions, so they must agree to rounding at any time, in
//! every formulation the presets fly (spherical, flat, the held lift-off path, the terminal
//! descent and the Cartesian fall-back of a vertical flight).

use edla_core::PRESETS;
use edla_core::trajectory::Position;

#[test]
fn positions_read_alone_match_the_full_samples() {
    for p in PRESETS.iter() {
        let sc = p.scenario();
        let mut runs = vec![(p.id.to_string(), sc.run())];
        runs.extend(sc.model_variants());
        for (label, t) in &runs {
            let (start, end) = (t.samples[0].t_s, t.summary.final_sample.t_s);
            for k in 0..=97 {
                let at = (start + (end - start) * k as f64 / 97.0).min(end);
                let s = t.sample_at(at).expect("inside the run");
                let q = t.position_at(at).expect("inside the run");
                let r = Position::of(&s);
                // The same state vector through the same conversion: only rounding may differ.
                assert!(
                    (q.lat_rad - r.lat_rad).abs() < 1e-12
                        && (q.lon_rad - r.lon_rad).abs() < 1e-12
                        && (q.alt_m - r.alt_m).abs() < 1e-6,
                    "{} / {label} at t = {at} s: {q:?} vs {r:?}",
                    p.id
                );
            }
            assert_eq!(t.position_at(end + 1.0), None, "{label}: after the end");
            let even = t.resample_positions(50);
            assert_eq!(even.len(), 50, "{label}");
            assert_eq!(
                even[49],
                Position::of(&t.summary.final_sample),
                "{label}: the end exactly"
            );
        }
    }
}
