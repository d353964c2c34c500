//! KickOffPosition (READY): walk to the kick-off position for this robot number and kick-off
//! side (configured tables, `role.kick_off_ours` / `role.kick_off_theirs`; the keeper's own
//! position for a robot marked `goal_keeper`), facing the opponent goal, then stand.

use super::machine::{RoleTable, Situation};
use super::params::{by_robot_number, RoleParams};
use super::plan::BehaviorPlan;
use crate::vocabulary::ids::RoleId;
use crate::vocabulary::status::Report;
use crate::world::FieldPosition;

/// The kick-off position of `situation.me` for the kick-off side the game state announces
/// (no side known — drop ball — counts as theirs: stay outside the centre circle).
pub fn kick_off_target(situation: &Situation, params: &RoleParams) -> FieldPosition {
    if situation.me.goal_keeper {
        return params.keeper_position;
    }
    let table = match situation.game.our_kick_off {
        Some(true) => &params.kick_off_ours,
        Some(false) | None => &params.kick_off_theirs,
    };
    by_robot_number(table, situation.me.number)
}

/// Walk there, then stand; a new kick-off side re-targets the walk.
#[derive(Default)]
pub struct KickOffPositionTable {
    target: Option<FieldPosition>,
}

impl KickOffPositionTable {
    fn walk(&mut self, situation: &Situation, params: &RoleParams) -> BehaviorPlan {
        let target = kick_off_target(situation, params);
        self.target = Some(target);
        BehaviorPlan::GoToPosition { target, heading: Some(0.0) }
    }
}

impl RoleTable for KickOffPositionTable {
    fn id(&self) -> RoleId {
        RoleId::KickOffPosition
    }

    fn first(&mut self, situation: &Situation, params: &RoleParams) -> BehaviorPlan {
        self.walk(situation, params)
    }

    fn next(&mut self, _: BehaviorPlan, _: Report, _: &Situation, _: &RoleParams) -> BehaviorPlan {
        // Arrived, or cannot get there (no localisation): wait for SET.
        BehaviorPlan::Stand
    }

    fn game_changed(&mut self, _: BehaviorPlan, situation: &Situation, params: &RoleParams) -> Option<BehaviorPlan> {
        (self.target != Some(kick_off_target(situation, params))).then(|| self.walk(situation, params))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::role::test_support::{params, situation_in};
    use crate::vocabulary::status::Status;
    use crate::world::GamePhase;

    #[test]
    fn walks_to_the_table_position_of_its_number_and_side_then_stands() {
        let mut table = KickOffPositionTable::default();
        let mut ours = situation_in(GamePhase::Ready, false);
        ours.game.our_kick_off = Some(true);
        ours.me.number = 2;
        let mut theirs = ours;
        theirs.game.our_kick_off = Some(false);
        let p = params();
        let walk_ours = BehaviorPlan::GoToPosition { target: p.kick_off_ours[1], heading: Some(0.0) };
        let walk_theirs = BehaviorPlan::GoToPosition { target: p.kick_off_theirs[1], heading: Some(0.0) };
        assert_eq!(table.first(&ours, &p), walk_ours);
        assert_eq!(table.game_changed(walk_ours, &ours, &p), None);
        assert_eq!(table.next(walk_ours, Report::new(Status::Success), &ours, &p), BehaviorPlan::Stand);
        assert_eq!(table.game_changed(BehaviorPlan::Stand, &theirs, &p), Some(walk_theirs));
    }

    #[test]
    fn the_keeper_goes_to_the_keeper_position() {
        let mut keeper = situation_in(GamePhase::Ready, false);
        keeper.me.goal_keeper = true;
        assert_eq!(kick_off_target(&keeper, &params()), params().keeper_position);
    }
}
