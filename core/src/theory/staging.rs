//! Optimal staging (lecture notes 3.5): the stage mass ratios that carry a payload to a given
//! ideal Δv with the least lift-off mass, by a Lagrange multiplier.
//!
//! Curtis, *Orbital Mechanics for Engineering Students*, ch. 11 ("optimal staging"): with
//! exhaust speeds c_i and structural ratios ε_i = m_s / (m_s + m_p), the optimal mass ratios are
//! n_i = (c_i η − 1) / (c_i ε_i η), where the multiplier η solves
//! Σ c_i ln[(c_i η − 1) / (c_i ε_i η)] = Δv; the step masses follow from the top:
//! m_i = (n_i − 1) / (1 − n_i ε_i) × (payload + the steps above).

use crate::math::DetMath;
use crate::units::G0_M_S2;

/// One stage of the problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StageSpec {
    /// Effective exhaust speed c = Isp g0 (m/s).
    pub exhaust_speed_m_s: f64,
    /// Structural ratio ε = m_s / (m_s + m_p), in (0, 1).
    pub structural_ratio: f64,
}

impl StageSpec {
    /// A stage of specific impulse `isp_s` (s) and structural ratio `structural_ratio`.
    pub fn from_isp(isp_s: f64, structural_ratio: f64) -> Self {
        Self {
            exhaust_speed_m_s: isp_s * G0_M_S2,
            structural_ratio,
        }
    }

    /// The most Δv the stage can give, with no payload at all: c ln(1/ε) (m/s).
    pub fn max_delta_v_m_s(&self) -> f64 {
        self.exhaust_speed_m_s * (1.0 / self.structural_ratio).dln()
    }
}

/// One stage of a solution (bottom stage first).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StagePlan {
    /// Mass ratio n = m0 / mf of the stage's burn.
    pub mass_ratio: f64,
    /// Step mass: structure and propellant (kg).
    pub mass_kg: f64,
    /// Propellant (kg).
    pub propellant_kg: f64,
    /// Structure (kg).
    pub structural_kg: f64,
    /// Its Δv, c ln n (m/s).
    pub delta_v_m_s: f64,
}

/// A staging solution.
#[derive(Debug, Clone, PartialEq)]
pub struct Staging {
    /// The Lagrange multiplier η (s/m); `None` for a solution not found by it.
    pub lagrange_multiplier_s_m: Option<f64>,
    /// The stages, bottom first.
    pub stages: Vec<StagePlan>,
    /// Lift-off mass: payload plus every step (kg).
    pub liftoff_mass_kg: f64,
    /// Payload over lift-off mass.
    pub payload_fraction: f64,
}

/// Why a staging problem has no solution.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StagingError {
    /// Even with no payload the stages cannot give the Δv.
    #[error(
        "the stages can give at most Σ c ln(1/ε) = {max_m_s:.0} m/s even with no payload: {dv_m_s:.0} m/s is out of reach"
    )]
    OutOfReach {
        /// Requested Δv (m/s).
        dv_m_s: f64,
        /// The most the stages can give (m/s).
        max_m_s: f64,
    },
    /// The Δv is so small that the optimum leaves a stage without propellant.
    #[error(
        "{dv_m_s:.0} m/s is small enough that the optimum gives stage {stage} no propellant (mass ratio 1): drop it"
    )]
    StageNotNeeded {
        /// Requested Δv (m/s).
        dv_m_s: f64,
        /// The stage (1 = bottom).
        stage: usize,
    },
}

/// Step masses from the top down for mass ratios `n` (bottom first); `None` if a mass ratio is
/// not in [1, 1/ε).
fn plan(stages: &[StageSpec], n: &[f64], payload_kg: f64) -> Option<Staging> {
    let mut above = payload_kg;
    let mut plans = vec![
        StagePlan {
            mass_ratio: 0.0,
            mass_kg: 0.0,
            propellant_kg: 0.0,
            structural_kg: 0.0,
            delta_v_m_s: 0.0,
        };
        stages.len()
    ];
    for i in (0..stages.len()).rev() {
        let (s, ni) = (stages[i], n[i]);
        let denom = 1.0 - ni * s.structural_ratio;
        if !(ni >= 1.0 && denom > 0.0) {
            return None;
        }
        let m = (ni - 1.0) / denom * above;
        plans[i] = StagePlan {
            mass_ratio: ni,
            mass_kg: m,
            propellant_kg: (1.0 - s.structural_ratio) * m,
            structural_kg: s.structural_ratio * m,
            delta_v_m_s: s.exhaust_speed_m_s * ni.dln(),
        };
        above += m;
    }
    Some(Staging {
        lagrange_multiplier_s_m: None,
        stages: plans,
        liftoff_mass_kg: above,
        payload_fraction: payload_kg / above,
    })
}

/// The lift-off mass (kg) when stage i gives `split_m_s[i]` of the Δv; `None` if a stage cannot.
pub fn liftoff_mass_for_split(
    stages: &[StageSpec],
    split_m_s: &[f64],
    payload_kg: f64,
) -> Option<f64> {
    let n: Vec<f64> = stages
        .iter()
        .zip(split_m_s)
        .map(|(s, dv)| (dv / s.exhaust_speed_m_s).dexp())
        .collect();
    plan(stages, &n, payload_kg).map(|p| p.liftoff_mass_kg)
}

/// The optimal staging for an ideal `dv_m_s` and a payload of `payload_kg`.
pub fn optimal(
    dv_m_s: f64,
    stages: &[StageSpec],
    payload_kg: f64,
) -> Result<Staging, StagingError> {
    let max_m_s: f64 = stages.iter().map(StageSpec::max_delta_v_m_s).sum();
    if dv_m_s >= max_m_s {
        return Err(StagingError::OutOfReach { dv_m_s, max_m_s });
    }
    let ratios = |eta: f64| -> Vec<f64> {
        stages
            .iter()
            .map(|s| {
                let c = s.exhaust_speed_m_s;
                (c * eta - 1.0) / (c * s.structural_ratio * eta)
            })
            .collect()
    };
    let gap = |eta: f64| -> f64 {
        stages
            .iter()
            .zip(ratios(eta))
            .map(|(s, n)| s.exhaust_speed_m_s * n.dln())
            .sum::<f64>()
            - dv_m_s
    };
    // Every n_i > 1 needs η > 1 / (c_i (1 − ε_i)); Δv(η) grows with η towards Σ c ln(1/ε).
    let (k, eta_min) = stages
        .iter()
        .map(|s| 1.0 / (s.exhaust_speed_m_s * (1.0 - s.structural_ratio)))
        .enumerate()
        .fold(
            (0, 0.0),
            |(bk, bv), (i, v)| if v > bv { (i, v) } else { (bk, bv) },
        );
    if gap(eta_min) >= 0.0 {
        return Err(StagingError::StageNotNeeded {
            dv_m_s,
            stage: k + 1,
        });
    }
    let mut hi = 2.0 * eta_min;
    while gap(hi) < 0.0 {
        hi *= 2.0;
    }
    let mut lo = eta_min;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if gap(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-15 * hi {
            break;
        }
    }
    let eta = 0.5 * (lo + hi);
    let mut s = plan(stages, &ratios(eta), payload_kg).ok_or(StagingError::StageNotNeeded {
        dv_m_s,
        stage: k + 1,
    })?;
    s.lagrange_multiplier_s_m = Some(eta);
    Ok(s)
}

/// Each stage giving an equal share Δv/N: for identical stages the optimum, in closed form
/// n = exp(Δv / (N c)); for others a comparison.
pub fn equal_split(dv_m_s: f64, stages: &[StageSpec], payload_kg: f64) -> Option<Staging> {
    let share = dv_m_s / stages.len() as f64;
    let n: Vec<f64> = stages
        .iter()
        .map(|s| (share / s.exhaust_speed_m_s).dexp())
        .collect();
    plan(stages, &n, payload_kg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_stage_is_the_rocket_equation() {
        // One stage: n = exp(Δv/c), m = (n − 1)/(1 − n ε) × payload.
        let s = [StageSpec::from_isp(300.0, 0.1)];
        let r = optimal(3000.0, &s, 1000.0).unwrap();
        let n = (3000.0 / (300.0 * G0_M_S2)).dexp();
        assert!((r.stages[0].mass_ratio - n).abs() < 1e-9 * n);
        let m = (n - 1.0) / (1.0 - 0.1 * n) * 1000.0;
        assert!((r.stages[0].mass_kg - m).abs() < 1e-6 * m);
    }
}
