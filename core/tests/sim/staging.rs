//! Optimal staging against a published worked example and a brute-force search over mass
//! splits; the identical-stage closed form against the Lagrange solution.

use edla_core::theory::staging::{
    StageSpec, StagingError, equal_split, liftoff_mass_for_split, optimal,
};

/// Curtis's stages (his g0 = 9.81 m/s²): Isp 400, 350, 300 s; ε 0.10, 0.15, 0.20.
fn curtis_stages() -> [StageSpec; 3] {
    [(400.0, 0.10), (350.0, 0.15), (300.0, 0.20)].map(|(isp, eps)| StageSpec {
        exhaust_speed_m_s: isp * 9.81,
        structural_ratio: eps,
    })
}

fn close(what: &str, got: f64, want: f64, rel: f64) {
    assert!(
        (got - want).abs() <= rel * want.abs(),
        "{what}: {got} against {want} (±{rel})"
    );
}

/// Curtis, *Orbital Mechanics for Engineering Students*, ch. 11, the three-stage optimal
/// staging example: a 5000 kg payload to 10 km/s. Published (to 4 digits): η = 0.4668 s/km;
/// n = 4.541, 2.507, 1.361; step masses 165 700, 18 070, 2477 kg; lift-off 191 200 kg. The
/// tolerances are the printed rounding (half a unit of the 4th digit).
#[test]
fn curtis_three_stage_example() {
    let r = optimal(10_000.0, &curtis_stages(), 5000.0).unwrap();
    close(
        "η (s/km)",
        r.lagrange_multiplier_s_m.unwrap() * 1e3,
        0.4668,
        1.1e-4,
    );
    for (p, want) in r.stages.iter().zip([4.541, 2.507, 1.361]) {
        // Printed to 3 decimals: ±0.0005.
        close("mass ratio", p.mass_ratio, want, 0.0005 / want);
    }
    for (p, want) in r.stages.iter().zip([165_700.0, 18_070.0, 2477.0]) {
        close("step mass (kg)", p.mass_kg, want, 3.1e-4);
    }
    close("lift-off mass (kg)", r.liftoff_mass_kg, 191_200.0, 2.7e-4);
    // The stages' Δv add up to the requirement; each step is structure plus propellant.
    let dv: f64 = r.stages.iter().map(|p| p.delta_v_m_s).sum();
    close("Σ Δv", dv, 10_000.0, 1e-12);
    for (p, s) in r.stages.iter().zip(curtis_stages()) {
        close("ε", p.structural_kg / p.mass_kg, s.structural_ratio, 1e-12);
    }
}

/// No split of the Δv on a 20 m/s grid beats the Lagrange optimum, and the best of the grid is
/// within 0.1 % of it (the grid's spacing costs that much at most here).
#[test]
fn no_split_beats_the_optimum() {
    let stages = curtis_stages();
    let best = optimal(10_000.0, &stages, 5000.0).unwrap().liftoff_mass_kg;
    let mut grid_min = f64::INFINITY;
    for a in (0..=500).map(|k| f64::from(k) * 20.0) {
        for b in (0..=500).map(|k| f64::from(k) * 20.0) {
            let c = 10_000.0 - a - b;
            if c < 0.0 {
                continue;
            }
            if let Some(m) = liftoff_mass_for_split(&stages, &[a, b, c], 5000.0) {
                assert!(m >= best * (1.0 - 1e-12), "split {a}/{b}/{c}: {m} < {best}");
                grid_min = grid_min.min(m);
            }
        }
    }
    close("best split on the grid", grid_min, best, 1e-3);
}

/// Identical stages: the optimum splits the Δv equally, n = exp(Δv/(N c)) (the restricted
/// case's closed form), to 1e-9.
#[test]
fn identical_stages_split_equally() {
    let s = [StageSpec::from_isp(320.0, 0.12); 3];
    let opt = optimal(9000.0, &s, 2000.0).unwrap();
    let eq = equal_split(9000.0, &s, 2000.0).unwrap();
    for (a, b) in opt.stages.iter().zip(&eq.stages) {
        close("mass ratio", a.mass_ratio, b.mass_ratio, 1e-9);
    }
    close("lift-off", opt.liftoff_mass_kg, eq.liftoff_mass_kg, 1e-9);
}

#[test]
fn out_of_reach_and_unneeded_stages_are_stated() {
    let s = curtis_stages();
    let max: f64 = s.iter().map(StageSpec::max_delta_v_m_s).sum();
    assert!(matches!(
        optimal(max + 1.0, &s, 5000.0),
        Err(StagingError::OutOfReach { .. })
    ));
    assert!(matches!(
        optimal(100.0, &s, 5000.0),
        Err(StagingError::StageNotNeeded { .. })
    ));
}

/// The lesson 3.5 closed form for N identical stages: the payload fraction
/// m_pl/m_0 = ((e^(−Δv/(N c)) − ε)/(1 − ε))^N equals the Lagrange solution's, to 1e-9 (both exact).
#[test]
fn identical_stages_payload_fraction_has_the_lessons_closed_form() {
    for (n, isp, eps, dv) in [
        (2, 266.5, 0.3, 3000.0),
        (3, 320.0, 0.12, 9000.0),
        (4, 300.0, 0.1, 9500.0),
    ] {
        let s = vec![StageSpec::from_isp(isp, eps); n];
        let opt = optimal(dv, &s, 1000.0).unwrap();
        let c = s[0].exhaust_speed_m_s;
        let closed = (((-dv / (n as f64 * c)).exp() - eps) / (1.0 - eps)).powi(n as i32);
        close("payload fraction", opt.payload_fraction, closed, 1e-9);
    }
}
