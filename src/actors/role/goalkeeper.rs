//! Goalkeeper (R-ROLE-4, R-STR-8, seed §4.4.3): the keeper's own subtree. The robot marked
//! `goal_keeper` keeps this role for the whole game and is never part of role exchanges, so
//! the role follows the game state itself instead of being switched to Inactive or
//! KickOffPosition: it stands when it may not walk, walks to its spot in READY and defends
//! the goal in PLAYING.

use super::machine::{RoleTable, Situation};
use super::params::RoleParams;
use super::plan::BehaviorPlan;
use crate::vocabulary::ids::RoleId;
use crate::vocabulary::status::{Report, Status};
use crate::world::{GamePhase, GameState};

/// What the game state lets the keeper do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KeeperMode {
    /// INITIAL, SET, FINISHED, penalised: stand still.
    Still,
    /// READY: walk to the keeper position.
    Position,
    /// PLAYING: defend the goal.
    Defend,
}

impl KeeperMode {
    pub fn of(game: &GameState) -> KeeperMode {
        match (game.may_walk(), game.phase) {
            (false, _) => KeeperMode::Still,
            (true, GamePhase::Playing) => KeeperMode::Defend,
            (true, _) => KeeperMode::Position,
        }
    }
}

/// The keeper's transitions; `mode` is the game mode its current behavior belongs to.
#[derive(Default)]
pub struct GoalkeeperTable {
    mode: Option<KeeperMode>,
}

impl RoleTable for GoalkeeperTable {
    fn id(&self) -> RoleId {
        RoleId::Goalkeeper
    }

    fn first(&mut self, situation: &Situation, params: &RoleParams) -> BehaviorPlan {
        let mode = KeeperMode::of(&situation.game);
        self.mode = Some(mode);
        match mode {
            KeeperMode::Still => BehaviorPlan::Stand,
            KeeperMode::Position => BehaviorPlan::GoToPosition { target: params.keeper_position, heading: Some(0.0) },
            KeeperMode::Defend => BehaviorPlan::DefendGoal,
        }
    }

    fn next(
        &mut self,
        ended: BehaviorPlan,
        report: Report,
        situation: &Situation,
        params: &RoleParams,
    ) -> BehaviorPlan {
        use BehaviorPlan as P;
        let mode = KeeperMode::of(&situation.game);
        if self.mode != Some(mode) {
            return self.first(situation, params);
        }
        match (mode, ended, report.status) {
            (KeeperMode::Still, _, _) => P::Stand,
            // At its spot (or unable to get there): wait for the kick-off.
            (KeeperMode::Position, _, _) => P::Stand,
            (KeeperMode::Defend, P::DefendGoal, Status::Success) => P::DefendGoal,
            // The ball is out of view: look for it, then back to the goal whether found or not.
            (KeeperMode::Defend, P::DefendGoal, _) => P::FindBall,
            (KeeperMode::Defend, _, _) => P::DefendGoal,
        }
    }

    fn game_changed(&mut self, _: BehaviorPlan, situation: &Situation, params: &RoleParams) -> Option<BehaviorPlan> {
        let mode = KeeperMode::of(&situation.game);
        (self.mode != Some(mode)).then(|| self.first(situation, params))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::role::test_support::{params, situation_in};
    use BehaviorPlan as P;

    #[test]
    fn the_keeper_follows_the_game_inside_its_own_role() {
        let mut table = GoalkeeperTable::default();
        let initial = situation_in(GamePhase::Initial, false);
        let ready = situation_in(GamePhase::Ready, false);
        let playing = situation_in(GamePhase::Playing, false);
        let penalised = situation_in(GamePhase::Playing, true);
        let spot = P::GoToPosition { target: params().keeper_position, heading: Some(0.0) };
        assert_eq!(table.first(&initial, &params()), P::Stand);
        assert_eq!(table.game_changed(P::Stand, &initial, &params()), None);
        assert_eq!(table.game_changed(P::Stand, &ready, &params()), Some(spot));
        // Another packet in READY does not restart the walk.
        assert_eq!(table.game_changed(spot, &ready, &params()), None);
        assert_eq!(table.next(spot, Report::new(Status::Success), &ready, &params()), P::Stand);
        assert_eq!(table.game_changed(P::Stand, &playing, &params()), Some(P::DefendGoal));
        assert_eq!(table.next(P::DefendGoal, Report::new(Status::Success), &playing, &params()), P::DefendGoal);
        assert_eq!(table.next(P::DefendGoal, Report::new(Status::Failure), &playing, &params()), P::FindBall);
        assert_eq!(table.next(P::FindBall, Report::new(Status::Failure), &playing, &params()), P::DefendGoal);
        assert_eq!(table.next(P::FindBall, Report::new(Status::Success), &playing, &params()), P::DefendGoal);
        assert_eq!(table.game_changed(P::DefendGoal, &penalised, &params()), Some(P::Stand));
        assert_eq!(table.game_changed(P::Stand, &playing, &params()), Some(P::DefendGoal));
    }
}
