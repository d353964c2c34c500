//! The offensive ↔ defensive variant (R-STR-9, seed §3.2.4) on robot stacks sharing one paused
//! clock, their ids relayed as team packets, with scripted behaviors: robot B switches from
//! striker to the goalkeeper's defence as soon as robot A reaches the ball.

use crate::common;
use crate::role_scripted;

use common::run_paused;
use csbp::actors::strategy::strategy_with;
use csbp::vocabulary::ids::{BehaviorId, RoleId};
use csbp::vocabulary::robot::StrategyChoice;
use csbp::world::GamePhase;
use role_scripted::{succeed, Step, Team};

use RoleId::{Goalkeeper, Striker, Wing};

/// `n` robots; each finds the ball at once and approaches it; robot `first + 1` gets behind the
/// ball after `arrives_s`, the others keep going to it.
fn race(n: u8, first: usize, arrives_s: f64) -> Team {
    let team = Team::of(n);
    for (index, library) in team.libraries.iter().enumerate() {
        library.always("FindBall", &[(0.2, succeed())]);
        if index == first {
            library.then("ApproachBall", &[(arrives_s, Step::Show(BehaviorId::GoBehindBall))]);
        }
    }
    team
}

fn start(team: &Team) {
    team.phase(GamePhase::Set);
    for (index, robot) in team.robots.iter().enumerate() {
        robot.robot.operator().switch_strategy(strategy_with(
            StrategyChoice::OffensiveDefensive,
            false,
            team.library(index),
        ));
    }
}

#[test]
fn b_switches_from_striker_to_defence_when_a_reaches_the_ball() {
    run_paused(|| async {
        // Robot A (1) gets behind the ball 1.5 s into its approach (before the collapse time);
        // B (2) is still on its way.
        let team = race(2, 0, 1.5);
        start(&team);
        team.run(0.5).await;
        team.phase(GamePhase::Playing);
        team.run(1.0).await;
        assert_eq!(team.roles(), [Some(Striker), Some(Striker)], "both start as striker");
        team.run(4.0).await;
        assert_eq!(team.roles(), [Some(Striker), Some(Goalkeeper)]);
        // B defends the goal (the keeper's DefendGoal) and stays there while A plays on.
        team.run(30.0).await;
        assert_eq!(team.role_starts(2), [RoleId::Inactive, Striker, Goalkeeper]);
        assert_eq!(team.role_starts(1), [RoleId::Inactive, Striker]);
        assert!(team.libraries[1].built_kinds().contains(&"DefendGoal"), "{:?}", team.libraries[1].built_kinds());
    });
}

#[test]
fn with_three_the_one_furthest_behind_defends_and_the_defence_comes_out_when_the_striker_falls() {
    run_paused(|| async {
        let team = race(3, 1, 3.0);
        // Robot 3 never sees the ball: it stays furthest behind (looking for it).
        team.libraries[2].always("FindBall", &[(30.0, succeed())]);
        start(&team);
        team.run(0.5).await;
        team.phase(GamePhase::Playing);
        team.run(6.0).await;
        assert_eq!(team.roles(), [Some(Wing), Some(Striker), Some(Goalkeeper)]);
        // The striker falls: the wing takes over, the defender stays in goal.
        team.set_fallen(1, true);
        team.run(2.0).await;
        assert_eq!(team.role(0), Some(Striker));
        assert_eq!(team.role(2), Some(Goalkeeper));
    });
}
