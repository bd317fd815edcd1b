//! The descent engine's laws as guidance: gravity-turn suicide burn, constant thrust, Apollo's
//! explicit law to a gate then vertical descent ([`crate::descent::DescentEngine::law_command`]),
//! in the vertical plane of the velocity.

use super::{Command, Guidance, Observed, ThrustCommand};
use crate::descent::{DescentEngine, EngineStatus};
use crate::world::World;

impl Guidance for DescentEngine {
    fn command(&self, world: &World, o: &Observed) -> Command {
        let EngineStatus::Burning { phase, .. } = o.cfg.engine else {
            return Command::default();
        };
        let cmd = self.law_command(phase, &world.descent_view(o.kinematics, o.drag_m_s2));
        Command {
            bank_rad: None,
            thrust: Some(ThrustCommand {
                thrust_n: cmd.thrust_n,
                along: cmd.along,
                normal: cmd.normal,
                sideways_fraction: None,
                throttle: cmd.throttle,
                mass_flow_kg_s: self.mass_flow_kg_s(cmd.thrust_n),
            }),
        }
    }
}
