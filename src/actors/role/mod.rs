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
use crate::actors::playability::JudgeHandle;
use crate::actors::scenario::Scenario;
use crate::vocabulary::ids::RoleId;

/// The role scenario for `id`, building its behaviors with `library`.
pub fn role_for(id: RoleId, library: &Library) -> Box<dyn Scenario<Role>> {
    role_judged(id, library, None)
}

/// The role scenario for `id` whose machine feeds `judge` (R-EXT-2, shared by all the roles of
/// one robot's strategy).
pub fn role_judged(id: RoleId, library: &Library, judge: Option<JudgeHandle>) -> Box<dyn Scenario<Role>> {
    fn machine<T: RoleTable>(table: T, library: &Library, judge: Option<JudgeHandle>) -> Box<dyn Scenario<Role>> {
        Box::new(RoleMachine::new(table, library.clone()).with_judge(judge))
    }
    match id {
        RoleId::Inactive => machine(inactive::inactive(), library, judge),
        RoleId::KickOffPosition => machine(kick_off_position::KickOffPositionTable::default(), library, judge),
        RoleId::Striker => machine(striker::StrikerTable, library, judge),
        RoleId::Wing => machine(wing::WingTable, library, judge),
        RoleId::Supporter => machine(supporter::SupporterTable, library, judge),
        RoleId::Goalkeeper => machine(goalkeeper::GoalkeeperTable::default(), library, judge),
        RoleId::Benched => machine(benched::benched(), library, judge),
        RoleId::Chaser => machine(chaser::ChaserTable, library, judge),
        RoleId::Defender => machine(defender::DefenderTable, library, judge),
    }
}

#[cfg(test)]
pub(crate) mod test_support {
    use super::{RoleParams, Situation};
    use crate::actors::params::PlanningParams;
    use crate::vocabulary::robot::{Generation, RobotIdentity};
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
