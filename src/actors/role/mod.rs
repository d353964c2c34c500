//! The Role level's scenarios (R-ROLE-*, seed §3.2.3, §4.1–4.3): state machines over
//! behaviors, driven by behavior status, repeating until the strategy switches them.
//!
//! Each role is a decision table ([`machine::RoleTable`], a pure function, unit-tested in its
//! file) run by the shared [`machine::RoleMachine`]:
//!
//! | role | table | seed |
//! |---|---|---|
//! | Striker | [`striker::StrikerTable`] | fig. 4.1 |
//! | Wing | [`wing::WingTable`] | fig. 4.14 |
//! | Supporter | [`supporter::SupporterTable`] | fig. 4.18 |
//! | Goalkeeper | [`goalkeeper::GoalkeeperTable`] | §4.4.3 |
//! | Inactive | [`inactive::inactive`] | game not running |
//! | KickOffPosition | [`kick_off_position::KickOffPositionTable`] | READY |
//! | Benched | [`benched::benched`] | R-EXT-2 |
//! | Chaser, Defender | [`chaser::ChaserTable`], [`defender::DefenderTable`] | baselines |

pub mod benched;
pub mod chaser;
pub mod defender;
pub mod goalkeeper;
pub mod inactive;
pub mod kick_off_position;
pub mod machine;
pub mod params;
pub mod plan;
pub mod standard;
pub mod striker;
pub mod supporter;
pub mod wing;

pub use machine::{RoleMachine, RoleTable, Situation};
pub use params::RoleParams;
pub use plan::{BehaviorLibrary, BehaviorPlan, Library};
pub use standard::StandardBehaviors;

use crate::actors::levels::Role;
use crate::actors::paths::identification::RoleId;
use crate::actors::scenario::Scenario;

/// The role scenario for `id`, building its behaviors with `library`.
pub fn role_for(id: RoleId, library: &Library) -> Box<dyn Scenario<Role>> {
    let library = library.clone();
    match id {
        RoleId::Inactive => Box::new(RoleMachine::new(inactive::inactive(), library)),
        RoleId::KickOffPosition => {
            Box::new(RoleMachine::new(kick_off_position::KickOffPositionTable::default(), library))
        }
        RoleId::Striker => Box::new(RoleMachine::new(striker::StrikerTable, library)),
        RoleId::Wing => Box::new(RoleMachine::new(wing::WingTable, library)),
        RoleId::Supporter => Box::new(RoleMachine::new(supporter::SupporterTable, library)),
        RoleId::Goalkeeper => Box::new(RoleMachine::new(goalkeeper::GoalkeeperTable::default(), library)),
        RoleId::Benched => Box::new(RoleMachine::new(benched::benched(), library)),
        RoleId::Chaser => Box::new(RoleMachine::new(chaser::ChaserTable, library)),
        RoleId::Defender => Box::new(RoleMachine::new(defender::DefenderTable, library)),
    }
}

#[cfg(test)]
pub(crate) mod test_support {
    use super::{RoleParams, Situation};
    use crate::actors::params::PlanningParams;
    use crate::config::{Generation, RobotIdentity};
    use crate::world::{GamePhase, GameState};

    pub fn params() -> RoleParams {
        PlanningParams::default().role
    }

    /// Robot 1 playing, with this distance to the opponent goal.
    pub fn situation(goal_distance_m: Option<f64>) -> Situation {
        let mut situation = situation_in(GamePhase::Playing, false);
        situation.goal_distance_m = goal_distance_m;
        situation
    }

    pub fn situation_in(phase: GamePhase, penalised: bool) -> Situation {
        Situation {
            me: RobotIdentity { number: 1, team_number: 1, generation: Generation::Gen2009, goal_keeper: false },
            game: GameState { phase, penalised, ..GameState::default() },
            own_pose: None,
            goal_distance_m: None,
            ball: None,
        }
    }
}
