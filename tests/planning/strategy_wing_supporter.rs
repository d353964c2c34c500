//! Striker + wing + supporter (R-STR-7) and the goalkeeper subtree (R-STR-8) on robot stacks
//! sharing one paused clock, with scripted behaviors.

use crate::common;
use crate::role_scripted;

use common::{identity, run_paused};
use csbp::actors::strategy::strategy_with;
use csbp::vocabulary::body::{BodyEvent, LyingPose};
use csbp::vocabulary::ids::{BehaviorId, RoleId, StrategyId};
use csbp::vocabulary::robot::{RobotIdentity, StrategyChoice};
use csbp::world::{GamePhase, GameState};
use role_scripted::{succeed, Step, Team};

use RoleId::{Striker, Supporter, Wing};

fn start(team: &Team, choice: StrategyChoice, goalkeeper_subtree: bool) {
    team.phase(GamePhase::Set);
    for (index, robot) in team.robots.iter().enumerate() {
        robot.robot.operator().switch_strategy(strategy_with(choice, goalkeeper_subtree, team.library(index)));
    }
}

#[test]
fn roles_go_out_once_each_in_order_of_arrival() {
    run_paused(|| async {
        let team = Team::of(3);
        for library in &team.libraries {
            library.always("FindBall", &[(0.2, succeed())]);
        }
        // Robot 3 arrives first; robot 1 is walking to the ball, robot 2 still searching it.
        team.libraries[2].then("ApproachBall", &[(2.0, Step::Show(BehaviorId::GoBehindBall))]);
        team.libraries[1].then("FindBall", &[(0.2, role_scripted::fail())]);
        start(&team, StrategyChoice::StrikerWingSupporter, false);
        team.run(0.4).await;
        team.phase(GamePhase::Playing);
        team.run(10.0).await;
        assert_eq!(team.roles(), [Some(Wing), Some(Supporter), Some(Striker)]);
        // The strategy id names the tree and the keeper flag.
        assert_eq!(team.ids[0].borrow().strategy, Some(StrategyId::StrikerWingSupporter { goalkeeper: false }));
    });
}

#[test]
fn when_the_striker_falls_the_best_placed_takes_over_and_one_striker_remains() {
    run_paused(|| async {
        let team = Team::of(3);
        for library in &team.libraries {
            library.always("FindBall", &[(0.2, succeed())]);
        }
        team.libraries[1].then("ApproachBall", &[(2.0, Step::Show(BehaviorId::Dribble))]);
        team.libraries[1].then("StandUp", &[(6.0, succeed())]);
        start(&team, StrategyChoice::StrikerWingSupporter, false);
        team.run(0.4).await;
        team.phase(GamePhase::Playing);
        team.run(8.0).await;
        assert_eq!(team.roles(), [Some(Supporter), Some(Striker), Some(Wing)]);
        team.robots[1].body_event(BodyEvent::Fallen(LyingPose::Side));
        let took_over = team
            .run_until(5.0, |t| t.role(0) == Some(Striker) || t.role(2) == Some(Striker))
            .await
            .expect("one takes over");
        assert!(took_over <= 2.0, "after {took_over} s");
        // R-STR-4: the fallen striker keeps its role; only one of the others took over.
        team.run(3.0).await;
        assert_eq!(team.role(1), Some(Striker));
        let stand_ins = [0, 2].iter().filter(|&&i| team.role(i) == Some(Striker)).count();
        assert_eq!(stand_ins, 1, "{:?}", team.roles());
        // Up again (its StandUp took 6 s), the team ends with one striker and both lesser roles.
        team.run(8.0).await;
        let mut roles = team.roles();
        roles.sort();
        assert_eq!(roles, [Some(Striker), Some(Wing), Some(Supporter)], "{:?}", team.roles());
    });
}

#[test]
fn the_keeper_never_leaves_its_role_and_the_field_players_play_the_unchanged_tree() {
    run_paused(|| async {
        let keeper = RobotIdentity { goal_keeper: true, ..identity(1) };
        let team = Team::new(&[keeper, identity(2), identity(3)]);
        for library in &team.libraries {
            library.always("FindBall", &[(0.2, succeed())]);
            library.always(
                "DefendGoal",
                &[(1.0, Step::End(csbp::vocabulary::status::Report::new(csbp::vocabulary::status::Status::Failure)))],
            );
        }
        team.libraries[1].then("ApproachBall", &[(2.0, Step::Show(BehaviorId::Kick))]);
        team.phase(GamePhase::Initial);
        for (index, robot) in team.robots.iter().enumerate() {
            let tree = strategy_with(StrategyChoice::StrikerTwoWings, true, team.library(index));
            robot.robot.operator().switch_strategy(tree);
        }
        team.run(1.0).await;
        assert_eq!(team.roles(), [Some(RoleId::Goalkeeper), Some(RoleId::Inactive), Some(RoleId::Inactive)]);
        team.phase(GamePhase::Ready);
        team.run(2.0).await;
        team.phase(GamePhase::Set);
        team.run(1.0).await;
        team.phase(GamePhase::Playing);
        team.run(10.0).await;
        assert_eq!(team.roles(), [Some(RoleId::Goalkeeper), Some(Striker), Some(Wing)]);
        // Penalised and back, the striker falling: the keeper stays keeper throughout.
        team.game(0, GameState { phase: GamePhase::Playing, penalised: true, ..GameState::default() });
        team.run(3.0).await;
        team.game(0, GameState { phase: GamePhase::Playing, penalised: false, ..GameState::default() });
        team.robots[1].body_event(BodyEvent::Fallen(LyingPose::Prone));
        team.run(5.0).await;
        assert_eq!(team.role(2), Some(Striker), "the field wing replaced the striker, not the keeper");
        assert_eq!(team.role_starts(1), [RoleId::Goalkeeper]);
        assert_eq!(team.ids[0].borrow().strategy, Some(StrategyId::StrikerTwoWings { goalkeeper: true }));
    });
}
