//! The game state gates play, the baselines, and switching strategy at run time.

use crate::common;
use crate::role_scripted;

use common::run_paused;
use csbp::actors::strategy::strategy_with;
use csbp::vocabulary::ids::{RoleId, StrategyId};
use csbp::vocabulary::robot::StrategyChoice;
use csbp::world::GamePhase;
use role_scripted::Team;

#[test]
fn nothing_moves_before_ready_kick_off_position_in_ready_roles_only_in_playing() {
    run_paused(|| async {
        let team = Team::of(1);
        team.robots[0].robot.operator().switch_strategy(strategy_with(
            StrategyChoice::StrikerTwoWings,
            false,
            team.library(0),
        ));
        let mut seen = Vec::new();
        for phase in [GamePhase::Initial, GamePhase::Ready, GamePhase::Set, GamePhase::Playing, GamePhase::Finished] {
            team.phase(phase);
            team.run(1.0).await;
            seen.push(team.role(0));
        }
        team.phase(GamePhase::Playing);
        team.run(1.0).await;
        team.penalise(0, true);
        team.run(1.0).await;
        seen.push(team.role(0));
        use RoleId::*;
        assert_eq!(
            seen,
            [Some(Inactive), Some(KickOffPosition), Some(Inactive), Some(Striker), Some(Inactive), Some(Inactive)]
        );
        // Standing still means the Stand behavior: no walking before READY.
        assert_eq!(team.behavior_starts(1)[0], csbp::vocabulary::ids::BehaviorId::Stand);
    });
}

#[test]
fn the_baselines_chase_or_defend_without_looking_at_teammates() {
    run_paused(|| async {
        let team = Team::of(2);
        team.phase(GamePhase::Playing);
        team.robots[0].robot.operator().switch_strategy(strategy_with(StrategyChoice::Naive, true, team.library(0)));
        team.robots[1].robot.operator().switch_strategy(strategy_with(StrategyChoice::Static, false, team.library(1)));
        team.run(2.0).await;
        assert_eq!(team.roles(), [Some(RoleId::Chaser), Some(RoleId::Defender)]);
        assert_eq!(team.ids[0].borrow().strategy, Some(StrategyId::Naive));
        assert_eq!(team.ids[1].borrow().strategy, Some(StrategyId::Static));
    });
}

#[test]
fn switching_strategy_is_one_call_and_keeps_a_role_both_trees_have() {
    run_paused(|| async {
        let team = Team::of(1);
        team.phase(GamePhase::Playing);
        let operator = team.robots[0].robot.operator();
        operator.switch_strategy(strategy_with(StrategyChoice::StrikerTwoWings, false, team.library(0)));
        team.run(2.0).await;
        assert_eq!(team.role(0), Some(RoleId::Striker));
        operator.switch_strategy(strategy_with(StrategyChoice::StrikerWingSupporter, false, team.library(0)));
        team.run(2.0).await;
        assert_eq!(team.ids[0].borrow().strategy, Some(StrategyId::StrikerWingSupporter { goalkeeper: false }));
        assert_eq!(team.role_starts(1), [RoleId::Striker], "the striker kept running");
        operator.switch_strategy(strategy_with(StrategyChoice::Naive, false, team.library(0)));
        team.run(2.0).await;
        assert_eq!(team.role(0), Some(RoleId::Chaser));
    });
}
