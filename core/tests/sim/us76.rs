//! US Standard Atmosphere 1976 against the standard's own figures (NOAA-S/T 76-1562): the layer
//! bases (computed from the standard's layer definition by pyatmos 1.2.7, cross-checked with
//! fluids 1.3.1) and the published table values at 86, 100, 120 and 150 km; see
//! `data/atmospheres/us76-reference.dat` and `data/README.md`.

use edla_core::atmosphere::us76;

#[test]
fn matches_the_standard_at_layer_bases_and_above_86_km() {
    let text = include_str!("../../../data/atmospheres/us76-reference.dat");
    let mut rows = 0;
    for line in text
        .lines()
        .filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty())
    {
        let f: Vec<&str> = line.split_whitespace().collect();
        let v: Vec<f64> = f[..4].iter().map(|x| x.parse().unwrap()).collect();
        let (z, t, p, rho) = (v[0], v[1], v[2], v[3]);
        // Issue bar: 0.1 % up to 86 km (the layer model), 0.5 % above (the upper model's table).
        let tol = if z <= 86_000.0 { 1e-3 } else { 5e-3 };
        let a = us76(z);
        for (name, got, want) in [
            ("T", a.temperature_k, t),
            ("p", a.pressure_pa, p),
            ("rho", a.density_kg_m3, rho),
        ] {
            let e = (got - want).abs() / want;
            assert!(
                e < tol,
                "{name} at {z} m: {got} vs {want} (rel {e:e}, source {})",
                f[4]
            );
        }
        rows += 1;
    }
    assert_eq!(rows, 11);
}

#[test]
fn layer_model_is_exact_to_the_published_digits_below_86_km() {
    // Sea level: 101325 Pa, 1.2250 kg/m³, 288.15 K, 340.29 m/s (standard's Table I).
    let a = us76(0.0);
    assert!((a.pressure_pa - 101_325.0).abs() < 1e-9);
    assert!((a.density_kg_m3 - 1.2250).abs() < 5e-5);
    assert!((a.speed_of_sound_m_s - 340.29).abs() < 0.005);
}

#[test]
fn continuous_across_the_86_km_junction() {
    // The upper table is levelled to the layer model at 86 km: across the junction the
    // density and pressure are continuous. 1 mm apart they differ by the profile's own change
    // over 1 mm (the scale height is ~6 km: 1.8e-7), not by the sources' 5e-5 mismatch.
    let below = us76(86_000.0);
    let above = us76(86_000.001);
    assert!((below.density_kg_m3 - above.density_kg_m3).abs() / below.density_kg_m3 < 1e-6);
    assert!((below.pressure_pa - above.pressure_pa).abs() / below.pressure_pa < 1e-6);
}

#[test]
fn density_decreases_monotonically_to_1000_km() {
    let mut prev = f64::INFINITY;
    for k in 0..=1000 {
        let rho = us76(k as f64 * 1000.0).density_kg_m3;
        assert!(rho < prev && rho > 0.0, "at {k} km");
        prev = rho;
    }
}

/// The largest relative difference of density, pressure, speed of sound and temperature between
/// `us76` and `reference` over the altitudes `alts_m`.
fn worst_relative_difference(
    alts_m: impl Iterator<Item = f64>,
    reference: impl Fn(f64) -> edla_core::atmosphere::AirState,
) -> f64 {
    alts_m
        .flat_map(|z| {
            let (g, f) = (us76(z), reference(z));
            [
                g.density_kg_m3 / f.density_kg_m3,
                g.pressure_pa / f.pressure_pa,
                g.speed_of_sound_m_s / f.speed_of_sound_m_s,
                g.temperature_k / f.temperature_k,
            ]
        })
        .map(|ratio| (ratio - 1.0).abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_layer_table_matches_the_formulas_to_about_1e_8() {
    // The cubic Hermite table's error is ~(Δh/H)⁴/384 with Δh = 250 m and the scale height
    // H = R*T/(g₀M₀) ≥ 5.46 km (T ≥ 186.9 K): 1.1e-8.
    // Every metre from the ground to 86 km, and each side of every layer base.
    let mut alts: Vec<f64> = (0..=86_000).map(f64::from).collect();
    for &k in edla_core::atmosphere::us76_kink_altitudes_m() {
        alts.extend([k - 1e-6, k, k + 1e-6]);
    }
    let worst = worst_relative_difference(
        alts.into_iter().filter(|&z| z <= 86_000.0),
        edla_core::atmosphere::us76_layer_formulas,
    );
    assert!(worst < 1.5e-8, "worst relative difference {worst:e}");
}

#[test]
fn the_upper_grid_matches_the_upper_spline_to_2e_7() {
    // Every 10 m above 86 km (where the layer model ends) to 150 km (where the grid hands over
    // to the table itself). The Hermite error follows the fourth derivative of the density,
    // which the spline through the table's six-digit rows makes ragged: 1.4e-7 at 100 km, below
    // the rows' own 1e-6 rounding.
    let worst = worst_relative_difference(
        (1..=6400).map(|k| 86_000.0 + 10.0 * f64::from(k)),
        edla_core::atmosphere::us76_upper_spline,
    );
    assert!(worst < 2e-7, "worst relative difference {worst:e}");
}
