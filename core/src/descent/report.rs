//! What a descent did: touchdown, each parachute's timeline and opening load, the engine's burn
//! with its propellant and Δv, the gate of a guided descent.

use super::EngineStatus;
use crate::dense_output::GAUSS3;
use crate::math::DetMath;
use crate::trajectory::{EventKind, Sample, Trajectory};
use crate::units::G0_M_S2;

/// The landing: the state at the ground (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Touchdown {
    /// Time since start (s).
    pub t_s: f64,
    /// Planet-relative speed (m/s).
    pub speed_m_s: f64,
    /// Descent rate (m/s, positive downwards).
    pub vertical_speed_m_s: f64,
    /// Horizontal speed (m/s).
    pub horizontal_speed_m_s: f64,
    /// Latitude (rad).
    pub lat_rad: f64,
    /// Longitude (rad).
    pub lon_rad: f64,
    /// Surface distance from the start point (m).
    pub downrange_m: f64,
}

/// The flight state at an event of the sequence.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moment {
    /// Time (s).
    pub t_s: f64,
    /// Altitude (m).
    pub alt_m: f64,
    /// Speed (m/s).
    pub speed_m_s: f64,
    /// Mach number.
    pub mach: f64,
    /// Dynamic pressure (Pa).
    pub dynamic_pressure_pa: f64,
}

impl Moment {
    fn of(s: &Sample) -> Self {
        Self {
            t_s: s.t_s,
            alt_m: s.alt_m,
            speed_m_s: s.speed_m_s,
            mach: s.mach,
            dynamic_pressure_pa: s.dynamic_pressure_pa,
        }
    }
}

/// One parachute's timeline.
#[derive(Debug, Clone, PartialEq)]
pub struct ChuteReport {
    /// Name.
    pub name: String,
    /// The trigger as written (`deploy_mach = 1.6`, …).
    pub trigger: String,
    /// The deploy, if its trigger fired.
    pub deploy: Option<Moment>,
    /// Full inflation time (s).
    pub inflated_s: Option<f64>,
    /// Jettison time (s).
    pub jettison_s: Option<f64>,
    /// Cut-away time (s).
    pub released_s: Option<f64>,
    /// Largest sensed load from deploy to full inflation (g): the opening load.
    pub opening_load_g: Option<f64>,
}

/// The descent engine's burn.
#[derive(Debug, Clone, PartialEq)]
pub struct EngineReport {
    /// Guidance mode.
    pub guidance: &'static str,
    /// Ignition, if it lit.
    pub ignition: Option<Moment>,
    /// End of the burn (s): burnout or the end of the run.
    pub cutoff_s: Option<f64>,
    /// Burn duration (s).
    pub burn_time_s: f64,
    /// Whether the propellant ran out.
    pub burnt_out: bool,
    /// Propellant burnt (kg).
    pub propellant_used_kg: f64,
    /// Propellant left (kg).
    pub propellant_left_kg: f64,
    /// Δv spent: ∫ T/m dt over the burn (m/s), by quadrature on the continuous output.
    pub delta_v_m_s: f64,
    /// Δv of Tsiolkovsky's equation for the mass burnt, Isp g0 ln(m_before / m_after) (m/s).
    pub tsiolkovsky_delta_v_m_s: f64,
}

/// The guided descent's gate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GateReport {
    /// Time (s).
    pub t_s: f64,
    /// Altitude (m).
    pub alt_m: f64,
    /// Descent rate (m/s, positive downwards).
    pub vertical_speed_m_s: f64,
    /// Horizontal speed (m/s).
    pub horizontal_speed_m_s: f64,
    /// Surface distance from the start (m).
    pub downrange_m: f64,
}

/// Everything the descent did.
#[derive(Debug, Clone, PartialEq)]
pub struct DescentReport {
    /// The landing, when the run ended with a touchdown.
    pub touchdown: Option<Touchdown>,
    /// Each parachute in order.
    pub parachutes: Vec<ChuteReport>,
    /// The engine's burn.
    pub engine: Option<EngineReport>,
    /// The gate of the Apollo law, if reached.
    pub gate: Option<GateReport>,
}

impl Trajectory {
    /// The touchdown, if the run ended with one.
    pub fn touchdown(&self) -> Option<Touchdown> {
        if self.stop_reason != crate::StopReason::Touchdown {
            return None;
        }
        let f = self.samples.last()?;
        Some(Touchdown {
            t_s: f.t_s,
            speed_m_s: f.speed_m_s,
            vertical_speed_m_s: -f.vertical_speed_m_s(),
            horizontal_speed_m_s: f.horizontal_speed_m_s(),
            lat_rad: f.lat_rad,
            lon_rad: f.lon_rad,
            downrange_m: f.downrange_m,
        })
    }

    fn event_time(&self, kind: EventKind, index: Option<usize>) -> Option<f64> {
        self.events
            .iter()
            .find(|e| e.kind == kind && e.index == index)
            .map(|e| e.t_s)
    }

    /// The largest sensed load (g) over [a, b]: the stored samples there and 32 points of the
    /// continuous output.
    fn peak_load_g(&self, a: f64, b: f64) -> f64 {
        let stored = self
            .samples
            .iter()
            .filter(|s| s.t_s >= a && s.t_s <= b)
            .map(|s| s.deceleration_g);
        let dense = (0..=32).filter_map(|k| {
            self.sample_at(a + (b - a) * f64::from(k) / 32.0)
                .map(|s| s.deceleration_g)
        });
        stored.chain(dense).fold(0.0, f64::max)
    }

    /// The descent's timeline, burn and landing.
    pub fn descent_report(&self) -> DescentReport {
        let sys = &self.world.descent;
        let parachutes = sys
            .parachutes
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let deploy_s = self.event_time(EventKind::ParachuteDeploy, Some(i));
                let inflated_s = self.event_time(EventKind::ParachuteInflated, Some(i));
                let released_s = self
                    .event_time(EventKind::ParachuteRelease, Some(i))
                    .or_else(|| {
                        // Cut away when the next one deployed.
                        deploy_s.and(self.event_time(EventKind::ParachuteDeploy, Some(i + 1)))
                    });
                let trigger = match p.trigger {
                    super::DeployTrigger::Mach(m) => format!("deploy_mach = {m}"),
                    super::DeployTrigger::DynamicPressure(q) => {
                        format!("deploy_dynamic_pressure_pa = {q}")
                    }
                    super::DeployTrigger::Altitude(h) => {
                        format!("deploy_altitude_km = {}", crate::units::m_to_km(h))
                    }
                    super::DeployTrigger::Time(t) => format!("deploy_time_s = {t}"),
                    super::DeployTrigger::AfterPrevious(t) => {
                        format!("deploy_after_previous_s = {t}")
                    }
                };
                ChuteReport {
                    name: p.name.clone(),
                    trigger,
                    deploy: deploy_s
                        .and_then(|t| self.sample_at(t))
                        .map(|s| Moment::of(&s)),
                    inflated_s,
                    jettison_s: self.event_time(EventKind::Jettison, Some(i)),
                    released_s,
                    // From the deploy to full inflation, or to the cut-away if that comes first.
                    opening_load_g: deploy_s.map(|a| {
                        let end = self.samples.last().map_or(a, |s| s.t_s);
                        let b = inflated_s
                            .unwrap_or(end)
                            .min(released_s.unwrap_or(end))
                            .min(end);
                        self.peak_load_g(a, b)
                    }),
                }
            })
            .collect();
        let engine = sys.engine.as_ref().map(|e| {
            let ignition_s = self.event_time(EventKind::EngineIgnition, None);
            let burnout_s = self.event_time(EventKind::EngineBurnout, None);
            let end_s = self.samples.last().map_or(0.0, |s| s.t_s);
            let shutdown_s = burnout_s.or(self.event_time(EventKind::EngineCutoff, None));
            let cutoff_s = ignition_s.map(|_| shutdown_s.unwrap_or(end_s));
            let left = self.samples.last().map_or(0.0, |s| s.propellant_kg);
            let (dv, tsiolkovsky) = self.burn_delta_v(e.isp_s);
            EngineReport {
                guidance: e.guidance.id(),
                ignition: ignition_s
                    .and_then(|t| self.sample_at(t))
                    .map(|s| Moment::of(&s)),
                cutoff_s,
                burn_time_s: match (ignition_s, cutoff_s) {
                    (Some(a), Some(b)) => b - a,
                    _ => 0.0,
                },
                burnt_out: burnout_s.is_some(),
                propellant_used_kg: e.propellant_kg - left,
                propellant_left_kg: left,
                delta_v_m_s: dv,
                tsiolkovsky_delta_v_m_s: tsiolkovsky,
            }
        });
        let gate = self
            .event_time(EventKind::Gate, None)
            .and_then(|t| self.sample_at(t))
            .map(|s| GateReport {
                t_s: s.t_s,
                alt_m: s.alt_m,
                vertical_speed_m_s: -s.vertical_speed_m_s(),
                horizontal_speed_m_s: s.horizontal_speed_m_s(),
                downrange_m: s.downrange_m,
            });
        DescentReport {
            touchdown: self.touchdown(),
            parachutes,
            engine,
            gate,
        }
    }

    /// (∫ T/m dt, Σ Isp g0 ln(m0/m1)) over the steps in which the descent engine burnt (m/s).
    fn burn_delta_v(&self, isp_s: f64) -> (f64, f64) {
        let mut dv = 0.0;
        let mut tsiolkovsky = 0.0;
        for (i, seg) in self.segments.iter().enumerate() {
            if !matches!(seg.config.engine, EngineStatus::Burning { .. }) {
                continue;
            }
            let Some(b) = self.samples.get(i + 1) else {
                continue;
            };
            let t0 = seg.step.t0_s;
            let (mid, half) = (0.5 * (t0 + b.t_s), 0.5 * (b.t_s - t0));
            dv += half
                * GAUSS3
                    .iter()
                    .map(|&(x, w)| {
                        let t = mid + half * x;
                        let o =
                            self.world
                                .observe_in(seg.formulation, &seg.config, t, &seg.step.at(t));
                        w * o.conditions.thrust_m_s2
                    })
                    .sum::<f64>();
            // The step's own start mass: a jettison just before it is not propellant.
            tsiolkovsky += isp_s * G0_M_S2 * (seg.step.y0[6] / b.mass_kg).dln();
        }
        (dv, tsiolkovsky)
    }
}

impl Trajectory {
    /// The name of the parachute an event concerns, if any.
    pub fn event_item(&self, e: &crate::trajectory::Event) -> Option<&str> {
        let i = e.index?;
        if e.kind.is_ascent() {
            return self
                .world
                .ascent
                .as_ref()
                .and_then(|a| a.stages.get(i))
                .map(|s| s.name.as_str());
        }
        self.world
            .descent
            .parachutes
            .get(i)
            .map(|p| p.name.as_str())
    }

    /// The touchdown as the JSON of `edla simulate --json` (edge units in key names).
    pub fn touchdown_json(&self) -> serde_json::Value {
        use crate::units::rad_to_deg;
        self.touchdown().map_or(serde_json::Value::Null, |t| {
            serde_json::json!({
                "time_s": t.t_s,
                "speed_m_s": t.speed_m_s,
                "vertical_speed_m_s": t.vertical_speed_m_s,
                "horizontal_speed_m_s": t.horizontal_speed_m_s,
                "latitude_deg": rad_to_deg(t.lat_rad),
                "longitude_deg": rad_to_deg(t.lon_rad),
                "downrange_m": t.downrange_m,
            })
        })
    }

    /// The descent report as JSON (null without a descent system).
    pub fn descent_json(&self) -> serde_json::Value {
        if self.world.descent.is_empty() {
            return serde_json::Value::Null;
        }
        let r = self.descent_report();
        let moment = |m: &Option<Moment>| {
            m.map(|m| {
                serde_json::json!({
                    "time_s": m.t_s,
                    "altitude_m": m.alt_m,
                    "speed_m_s": m.speed_m_s,
                    "mach": m.mach,
                    "dynamic_pressure_pa": m.dynamic_pressure_pa,
                })
            })
        };
        serde_json::json!({
            "parachutes": r.parachutes.iter().map(|c| serde_json::json!({
                "name": c.name,
                "trigger": c.trigger,
                "deployed": c.deploy.is_some(),
                "deploy": moment(&c.deploy),
                "inflated_time_s": c.inflated_s,
                "jettison_time_s": c.jettison_s,
                "released_time_s": c.released_s,
                "opening_load_g": c.opening_load_g,
            })).collect::<Vec<_>>(),
            "engine": r.engine.as_ref().map(|e| serde_json::json!({
                "guidance": e.guidance,
                "ignited": e.ignition.is_some(),
                "ignition": moment(&e.ignition),
                "cutoff_time_s": e.cutoff_s,
                "burn_time_s": e.burn_time_s,
                "burnt_out": e.burnt_out,
                "propellant_used_kg": e.propellant_used_kg,
                "propellant_left_kg": e.propellant_left_kg,
                "delta_v_m_s": e.delta_v_m_s,
                "tsiolkovsky_delta_v_m_s": e.tsiolkovsky_delta_v_m_s,
            })),
            "gate": r.gate.map(|g| serde_json::json!({
                "time_s": g.t_s,
                "altitude_m": g.alt_m,
                "vertical_speed_m_s": g.vertical_speed_m_s,
                "horizontal_speed_m_s": g.horizontal_speed_m_s,
                "downrange_m": g.downrange_m,
            })),
        })
    }
}
