//! Wing, supporter, goalkeeper, kick-off position and inactive on a real robot stack, with
//! scripted behaviors (R-ROLE-2/3/4).

use crate::common;
use crate::role_scripted;

use common::{advance, run_paused};
use csbp::actors::role::BehaviorPlan;
use csbp::vocabulary::ids::{BehaviorId, RoleId};
use csbp::world::{GamePhase, GameState};
use role_scripted::{fail, succeed, Assign, Team};

#[test]
fn the_wing_finds_the_ball_and_supports_from_the_side_until_the_ball_is_lost() {
    run_paused(|| async {
        let team = Team::of(1);
        team.libraries[0]
            .then("FindBall", &[(0.5, fail())])
            .then("SearchBall", &[(1.0, succeed())])
            .then("SupportSide", &[(2.0, fail())]);
        team.robots[0].robot.operator().switch_strategy(Box::new(Assign(RoleId::Wing, team.library(0))));
        advance(5.0).await;
        assert_eq!(team.libraries[0].built_kinds(), ["FindBall", "SearchBall", "SupportSide", "FindBall"]);
    });
}

#[test]
fn the_supporter_stays_in_front_until_it_loses_the_ball() {
    run_paused(|| async {
        let team = Team::of(1);
        team.libraries[0]
            .then("FindBall", &[(0.5, succeed())])
            .then("SupportFront", &[(1.0, succeed())])
            .then("SupportFront", &[(1.0, fail())]);
        team.robots[0].robot.operator().switch_strategy(Box::new(Assign(RoleId::Supporter, team.library(0))));
        advance(5.0).await;
        // No localisation: no field position to walk to, SupportFront positions itself.
        assert_eq!(team.libraries[0].built_kinds(), ["FindBall", "SupportFront", "SupportFront", "FindBall"]);
    });
}

#[test]
fn the_goalkeeper_follows_the_game_without_leaving_its_role() {
    run_paused(|| async {
        let team = Team::of(1);
        team.libraries[0].then("GoToPosition", &[(2.0, succeed())]).then("DefendGoal", &[(1.0, fail())]);
        team.robots[0].robot.operator().switch_strategy(Box::new(Assign(RoleId::Goalkeeper, team.library(0))));
        advance(0.5).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::Stand));
        team.phase(GamePhase::Ready);
        advance(3.0).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::Stand), "at its spot, waiting");
        team.phase(GamePhase::Set);
        team.phase(GamePhase::Playing);
        advance(2.0).await;
        team.game(0, GameState { phase: GamePhase::Playing, penalised: true, ..GameState::default() });
        advance(0.5).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::Stand));
        let keeper = csbp::actors::params::PlanningParams::default().role.keeper_position;
        assert_eq!(
            team.libraries[0].built(),
            [
                BehaviorPlan::Stand,
                BehaviorPlan::GoToPosition { target: keeper, heading: Some(0.0) },
                BehaviorPlan::Stand,
                BehaviorPlan::DefendGoal,
                BehaviorPlan::FindBall,
                BehaviorPlan::Stand,
            ]
        );
        assert_eq!(team.role_starts(1), [RoleId::Goalkeeper]);
    });
}

#[test]
fn a_role_switch_does_not_interrupt_stand_up() {
    run_paused(|| async {
        let team = Team::of(1);
        team.libraries[0].then("StandUp", &[(4.0, succeed())]);
        team.robots[0].robot.operator().switch_strategy(Box::new(Assign(RoleId::Striker, team.library(0))));
        advance(0.5).await;
        team.robots[0].body_event(csbp::vocabulary::body::BodyEvent::Fallen(csbp::vocabulary::body::LyingPose::Supine));
        advance(1.0).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::StandUp));
        // The game stops (SET): Inactive takes over the running StandUp instead of restarting it.
        team.robots[0].robot.operator().switch_strategy(Box::new(Assign(RoleId::Inactive, team.library(0))));
        advance(1.0).await;
        assert_eq!(team.role(0), Some(RoleId::Inactive));
        assert_eq!(team.behavior(0), Some(BehaviorId::StandUp));
        advance(3.0).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::Stand));
        assert_eq!(team.behavior_starts(1), [BehaviorId::FindBall, BehaviorId::StandUp, BehaviorId::Stand]);
    });
}

#[test]
fn kick_off_position_walks_to_its_table_entry_and_retargets_on_a_new_kick_off_side() {
    run_paused(|| async {
        let team = Team::of(2);
        let params = csbp::actors::params::PlanningParams::default().role;
        team.game(1, GameState { phase: GamePhase::Ready, our_kick_off: Some(true), ..GameState::default() });
        team.libraries[1].then("GoToPosition", &[(1.0, succeed())]);
        team.robots[1].robot.operator().switch_strategy(Box::new(Assign(RoleId::KickOffPosition, team.library(1))));
        advance(2.0).await;
        team.game(1, GameState { phase: GamePhase::Ready, our_kick_off: Some(false), ..GameState::default() });
        advance(0.5).await;
        assert_eq!(
            team.libraries[1].built(),
            [
                BehaviorPlan::GoToPosition { target: params.kick_off_ours[1], heading: Some(0.0) },
                BehaviorPlan::Stand,
                BehaviorPlan::GoToPosition { target: params.kick_off_theirs[1], heading: Some(0.0) },
            ]
        );
    });
}
