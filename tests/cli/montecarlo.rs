//! Monte Carlo dispersions: deterministic per seed whatever the thread count, the drawn inputs
//! follow their distributions, a zero spread is the nominal run bit for bit, the footprint
//! ellipse recovers a known covariance, and bad inputs name their key.

use std::sync::atomic::AtomicBool;

use edla::cli::montecarlo::run_parallel;
use edla::sim::dispersion::{
    Dispersions, MonteCarlo, Parameter, Spread, ellipse_probability, ellipse_sigma_for, footprint,
    statistics,
};
use edla::sim::{Scenario, preset};

fn fire(runs: usize) -> MonteCarlo {
    let sc = preset("fire-ii").unwrap().scenario();
    let mut d = Dispersions::default_for(&sc);
    d.runs = runs;
    MonteCarlo::new(&sc, d)
}

#[test]
fn same_seed_same_statistics_on_one_and_two_threads() {
    let mc = fire(64);
    let cancel = AtomicBool::new(false);
    let one = run_parallel(&mc, 1, &cancel, &|| {}).unwrap().unwrap();
    let two = run_parallel(&mc, 2, &cancel, &|| {}).unwrap().unwrap();
    assert_eq!(one, two);
    assert_eq!(mc.summary_json(&one), mc.summary_json(&two));
    // Another seed gives other runs.
    let mut other = mc.clone();
    other.dispersions.seed = 2;
    let three = run_parallel(&other, 2, &cancel, &|| {}).unwrap().unwrap();
    assert_ne!(one[0].draw, three[0].draw);
    // Cancelled before it starts: nothing.
    let stop = AtomicBool::new(true);
    assert!(run_parallel(&mc, 2, &stop, &|| {}).unwrap().is_none());
}

/// 20 000 draws: the sample mean within 4 standard errors of 0, and the sample σ within 4 of its
/// standard errors (σ/√(2N) for a Gaussian; for the uniform, σ = w/√3 with the error
/// σ √(0.8/(4N)) from its kurtosis 1.8).
#[test]
fn drawn_inputs_follow_their_distributions() {
    let n = 20_000;
    let d = Dispersions {
        runs: n,
        seed: 7,
        spreads: vec![
            (Parameter::Speed, Spread::Normal(0.02)),
            (Parameter::FlightPath, Spread::Uniform(0.3)),
            (Parameter::Mass, Spread::Normal(5.0)),
            (Parameter::DensityFactor, Spread::Uniform(0.1)),
        ],
    };
    let draws: Vec<_> = (0..n).map(|i| d.draw(i)).collect();
    for &(p, s) in &d.spreads {
        let v: Vec<f64> = draws.iter().map(|x| x.of(p)).collect();
        let st = statistics(&v).unwrap();
        let (sigma, se_sigma) = match s {
            Spread::Normal(s) => (s, s / (2.0 * n as f64).sqrt()),
            Spread::Uniform(w) => {
                let s = w / 3f64.sqrt();
                (s, s * (0.8 / (4.0 * n as f64)).sqrt())
            }
        };
        let se_mean = sigma / (n as f64).sqrt();
        assert!(
            st.mean.abs() < 4.0 * se_mean,
            "{p:?}: mean {} (se {se_mean})",
            st.mean
        );
        assert!(
            (st.std - sigma).abs() < 4.0 * se_sigma,
            "{p:?}: σ {} vs {sigma}",
            st.std
        );
        if let Spread::Uniform(w) = s {
            assert!(st.min >= -w && st.max <= w, "{p:?}: outside ±{w}");
        }
    }
    // Different inputs of one run are independent: the correlation of two within 4/√N.
    let a: Vec<f64> = draws.iter().map(|x| x.of(Parameter::Speed)).collect();
    let b: Vec<f64> = draws.iter().map(|x| x.of(Parameter::Mass)).collect();
    let (ma, mb) = (
        a.iter().sum::<f64>() / n as f64,
        b.iter().sum::<f64>() / n as f64,
    );
    let cov: f64 = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - ma) * (y - mb))
        .sum::<f64>()
        / n as f64;
    let r = cov / (statistics(&a).unwrap().std * statistics(&b).unwrap().std);
    assert!(r.abs() < 4.0 / (n as f64).sqrt(), "correlation {r}");
}

#[test]
fn a_zero_spread_reproduces_the_nominal_run_bit_for_bit() {
    for id in ["fire-ii", "shuttle", "huygens"] {
        let sc = preset(id).unwrap().scenario();
        let d = Dispersions {
            runs: 3,
            seed: 1,
            spreads: Parameter::ALL
                .iter()
                .map(|&p| (p, Spread::Normal(0.0)))
                .collect(),
        };
        let nominal = sc.run();
        for i in 0..3 {
            let t = sc.dispersed(&d.draw(i)).unwrap().run();
            assert_eq!(t.digest(), nominal.digest(), "{id} run {i}");
        }
    }
}

/// A synthetic Gaussian cloud of 40 000 points with σ 10 km along 30° from North and 3 km
/// across, around 10° N 20° E: the 3σ ellipse has semi-axes 30 and 9 km (sampling error
/// ~0.5 %: 2 % allowed, and the azimuthal projection's distortion at 30 km is 1e-5), and its
/// major axis lies at 30° (within 1°).
#[test]
fn the_footprint_ellipse_recovers_a_known_covariance() {
    use rand::SeedableRng;
    let r_km = 6378.137;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let mut normal = move || {
        use rand::RngExt;
        let u1: f64 = 1.0 - rng.random::<f64>();
        let u2: f64 = rng.random::<f64>();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    };
    let (lat0, lon0) = (10f64.to_radians(), 20f64.to_radians());
    let az = 30f64.to_radians();
    let pts: Vec<(f64, f64)> = (0..40_000)
        .map(|_| {
            let (a, b) = (10.0 * normal(), 3.0 * normal());
            // Along the major axis (azimuth az) and across it, in (east, north) km.
            let e = a * az.sin() + b * az.cos();
            let n = a * az.cos() - b * az.sin();
            (
                (lat0 + n / r_km).to_degrees(),
                (lon0 + e / (r_km * lat0.cos())).to_degrees(),
            )
        })
        .collect();
    let f = footprint(&pts, r_km, 3.0).unwrap();
    assert!((f.semi_major_km - 30.0).abs() < 0.6, "{f:?}");
    assert!((f.semi_minor_km - 9.0).abs() < 0.18, "{f:?}");
    assert!((f.orientation_deg - 30.0).abs() < 1.0, "{f:?}");
    assert!(
        (f.center_latitude_deg - 10.0).abs() < 0.01 && (f.center_longitude_deg - 20.0).abs() < 0.01
    );
    // The 3σ ellipse of a 2-D Gaussian holds 1 − e^(−9/2) = 98.89 % of it, not 99.7 %: count the
    // cloud's points inside (binomial error √(p(1 − p)/N) = 5e-4; 4 of them allowed).
    assert!((f.probability - (1.0 - (-4.5f64).exp())).abs() < 1e-15);
    let (sa, ca) = f.orientation_deg.to_radians().sin_cos();
    let inside = edla::sim::dispersion::tangent_plane_km(
        &pts,
        (f.center_latitude_deg, f.center_longitude_deg),
        r_km,
    )
    .iter()
    .filter(|(e, n)| {
        let (along, across) = (e * sa + n * ca, e * ca - n * sa);
        (along / f.semi_major_km).powi(2) + (across / f.semi_minor_km).powi(2) <= 1.0
    })
    .count() as f64
        / pts.len() as f64;
    assert!((inside - 0.98889).abs() < 4.0 * 5.2e-4, "{inside}");
    // A probability asked for: 0.9973 (a 1-D 3σ interval's) is the 3.44σ ellipse, 0.997 3.41σ.
    assert!((ellipse_sigma_for(0.9973) - 3.4393).abs() < 1e-4);
    assert!((ellipse_sigma_for(0.997) - 3.4086).abs() < 1e-4);
    assert!((ellipse_probability(ellipse_sigma_for(0.95)) - 0.95).abs() < 1e-12);
}

/// The footprint is built from the runs that landed or reached the stop: Apollo's skip preset
/// stops at its skip-out, which ends nowhere a footprint means, so no footprint, and every run
/// counted apart by its stop.
#[test]
fn skip_outs_are_left_out_of_the_footprint_and_counted() {
    let sc = preset("apollo-skip").unwrap().scenario();
    let mut d = Dispersions::default_for(&sc);
    d.runs = 4;
    let mc = MonteCarlo::new(&sc, d);
    let runs = mc.runs(0..4);
    assert!(
        runs.iter()
            .all(|r| r.flown().unwrap().stop_reason == "skip-out")
    );
    let j = mc.summary_json(&runs);
    assert!(j["footprint"].is_null(), "{}", j["footprint"]);
    assert_eq!(j["footprint_excluded"]["skip-out"], 4);
    // FIRE II's runs reach their stop altitude: all in its footprint, none excluded.
    let sc = preset("fire-ii").unwrap().scenario();
    let mut d = Dispersions::default_for(&sc);
    d.runs = 4;
    let mc = MonteCarlo::new(&sc, d);
    let runs = mc.runs(0..4);
    let j = mc.summary_json(&runs);
    assert_eq!(j["footprint"]["runs"], 4);
    assert_eq!(j["footprint_excluded"], serde_json::json!({}));
}

#[test]
fn bad_dispersions_name_their_key() {
    let base = preset("fire-ii").unwrap().toml;
    let cases = [
        (
            "[dispersions]\nruns = 10\nspeed_km_s = { normal = -0.1 }",
            "dispersions.speed_km_s.normal",
        ),
        ("[dispersions]\nruns = 0", "dispersions.runs"),
        ("[dispersions]\nruns = 5000000", "dispersions.runs"),
        ("[dispersions]\nwind_m_s = { normal = 1.0 }", "dispersions"),
        (
            "[dispersions]\nmass_kg = { lognormal = 1.0 }",
            "dispersions.mass_kg",
        ),
        (
            "[dispersions]\nmass_kg = { normal = 1.0, uniform = 2.0 }",
            "dispersions.mass_kg",
        ),
        ("[dispersions]\nbank_deg = { }", "dispersions.bank_deg"),
    ];
    for (block, key) in cases {
        let text = format!("{base}\n{block}\n");
        let e = Scenario::from_toml(&text, None).expect_err(block);
        assert!(e.key.starts_with(key), "{block}: {e}");
        assert!(!e.to_string().contains('\n'), "{e}");
        if block.contains("wind") {
            assert!(
                e.to_string().contains("speed_km_s"),
                "names the allowed keys: {e}"
            );
        }
        if block.contains("lognormal") {
            assert!(
                e.to_string().contains("normal") && e.to_string().contains("uniform"),
                "{e}"
            );
        }
    }
    // A valid block is read.
    let ok = format!(
        "{base}\n[dispersions]\nruns = 20\nseed = 9\nflight_path_deg = {{ uniform = 0.2 }}\n"
    );
    let sc = Scenario::from_toml(&ok, None).unwrap();
    let d = sc.dispersions.unwrap();
    assert_eq!((d.runs, d.seed), (20, 9));
    assert_eq!(
        d.spreads,
        vec![(Parameter::FlightPath, Spread::Uniform(0.2))]
    );
}
