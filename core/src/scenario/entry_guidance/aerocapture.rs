//! The aerocapture's `[guidance]`: its target orbit checked against the flight it starts, and
//! the world its predictor flies.

use std::sync::Arc;

use super::{DEFAULT_PLANE_DEADBAND_DEG, si};
use crate::aerocapture::{ApoapsisControl, plane_normal};
use crate::guidance::entry::Predictor;
use crate::params as P;
use crate::scenario::checks::required;
use crate::scenario::{Scenario, ScenarioError, ScenarioFile};
use crate::vehicle::Bank;
use crate::world::{PlanetModel, World};

/// The aerocapture's corrector from 0.05 g of drag too (this file's choice, as Apollo's
/// discrete): the start bank held above.
const AEROCAPTURE_CONTROL_START_G: f64 = 0.05;

impl ScenarioFile {
    /// The aerocapture law for `sc`: its target orbit, the entry interface and plane.
    pub(super) fn apoapsis_control(
        &self,
        sc: &Scenario,
        predictor: Predictor,
    ) -> Result<ApoapsisControl, ScenarioError> {
        let g = self.guidance.as_ref().expect("has_entry_guidance");
        if sc.world.model == PlanetModel::Flat {
            return Err(ScenarioError::new(
                "guidance.kind",
                "guidance.aerocapture_on_flat_model",
                &[],
            ));
        }
        if sc.start.flight_path_rad >= 0.0 {
            return Err(ScenarioError::new(
                "start.flight_path_deg",
                "guidance.aerocapture_not_descending",
                &[],
            ));
        }
        if !sc.stop.skip_out {
            return Err(ScenarioError::new(
                "stop.skip_out",
                "guidance.aerocapture_without_skip_out",
                &[],
            ));
        }
        let apo = required(
            P::GUIDANCE_TARGET_APOAPSIS.key,
            g.target_apoapsis_km,
            "guidance.missing_target_apoapsis",
        )?;
        let peri = required(
            P::GUIDANCE_TARGET_PERIAPSIS.key,
            g.target_periapsis_km,
            "guidance.missing_target_periapsis",
        )?;
        let target_apoapsis_m = si(&P::GUIDANCE_TARGET_APOAPSIS, Some(apo), apo)?;
        let target_periapsis_m = si(&P::GUIDANCE_TARGET_PERIAPSIS, Some(peri), peri)?;
        if target_periapsis_m > target_apoapsis_m {
            return Err(ScenarioError::new(
                P::GUIDANCE_TARGET_PERIAPSIS.key,
                "guidance.periapsis_above_apoapsis",
                &[("peri", &peri), ("apo", &apo)],
            ));
        }
        Ok(ApoapsisControl {
            target_apoapsis_m,
            target_periapsis_m,
            interface_radius_m: sc.start.r_m,
            plane_deadband_rad: si(
                &P::GUIDANCE_PLANE_DEADBAND,
                g.plane_deadband_deg,
                DEFAULT_PLANE_DEADBAND_DEG,
            )?,
            entry_plane_normal: plane_normal(&sc.start),
            control_start_m_s2: si(
                &P::GUIDANCE_RANGE_CONTROL_START,
                g.range_control_start_g,
                AEROCAPTURE_CONTROL_START_G,
            )?,
            predictor,
            model: predictor_model(sc),
        })
    }
}

/// The world a numerical law's predictor flies: `sc`'s nominal world without guidance, target
/// or descent system, its bank the guided one (so the predictor's bank is the configuration's).
pub(super) fn predictor_model(sc: &Scenario) -> Arc<World> {
    let mut w = sc.world.clone();
    w.entry_guidance = None;
    w.target = None;
    w.descent = Default::default();
    w.vehicle.drag_area_under_canopy_m2 = None;
    w.vehicle.bank = Bank::Guided { start_rad: 0.0 };
    Arc::new(w)
}
