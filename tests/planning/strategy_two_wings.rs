//! Striker + two wings (R-STR-6) on three robot stacks sharing one paused clock, their ids
//! relayed as team packets every 0.2 s, with scripted behaviors.

use crate::common;
use crate::role_scripted;

use common::run_paused;
use csbp::actors::strategy::strategy_with;
use csbp::vocabulary::body::{BodyEvent, LyingPose};
use csbp::vocabulary::ids::{BehaviorId, RoleId};
use csbp::vocabulary::robot::StrategyChoice;
use csbp::world::GamePhase;
use role_scripted::{succeed, Step, Team};

use RoleId::{Striker, Wing};

/// Three robots; each finds the ball at once and approaches it; `first` gets behind the ball
/// after `arrives_s`, the others keep going to it.
fn race(first: usize, arrives_s: f64) -> Team {
    let team = Team::of(3);
    for (index, library) in team.libraries.iter().enumerate() {
        library.always("FindBall", &[(0.2, succeed())]);
        if index == first {
            library.then("ApproachBall", &[(arrives_s, Step::Show(BehaviorId::GoBehindBall))]);
        }
    }
    team
}

fn start(team: &Team, choice: StrategyChoice) {
    team.phase(GamePhase::Set);
    for (index, robot) in team.robots.iter().enumerate() {
        robot.robot.operator().switch_strategy(strategy_with(choice, false, team.library(index)));
    }
}

/// The kick-off: SET for half a second, then PLAYING.
async fn kick_off(team: &Team) {
    team.run(0.4).await;
    team.phase(GamePhase::Playing);
}

#[test]
fn all_start_as_strikers_and_the_first_at_the_ball_keeps_it() {
    run_paused(|| async {
        // Robot 2 gets behind the ball 1.5 s into its approach: before the collapse time.
        let team = race(1, 1.5);
        start(&team, StrategyChoice::StrikerTwoWings);
        team.run(1.0).await;
        assert_eq!(team.roles(), [Some(RoleId::Inactive); 3]);
        team.phase(GamePhase::Playing);
        team.run(1.0).await;
        assert_eq!(team.roles(), [Some(Striker); 3]);
        team.run(4.0).await;
        assert_eq!(team.roles(), [Some(Wing), Some(Striker), Some(Wing)]);
        // R-STR-1: re-evaluated every period and packet, but nobody is switched again.
        team.run(30.0).await;
        for number in 1..=3 {
            let starts = team.role_starts(number);
            assert_eq!(&starts[..2], [RoleId::Inactive, Striker], "robot {number}");
            assert!(starts.len() <= 3, "robot {number}: {starts:?}");
        }
    });
}

#[test]
fn a_race_nobody_wins_collapses_to_the_higher_number_after_the_collapse_time() {
    run_paused(|| async {
        // Everybody goes to the ball (GoToBall) and nobody gets behind it.
        let team = race(3, 0.0);
        let collapse = csbp::actors::params::PlanningParams::default().strategy.striker_collapse_s;
        start(&team, StrategyChoice::StrikerTwoWings);
        kick_off(&team).await;
        team.run(collapse - 0.5).await;
        assert_eq!(team.roles(), [Some(Striker); 3], "still racing");
        team.run(2.0).await;
        assert_eq!(team.roles(), [Some(Wing), Some(Wing), Some(Striker)]);
        team.run(10.0).await;
        assert_eq!(team.role_starts(3), [RoleId::Inactive, Striker]);
    });
}

#[test]
fn a_tie_at_the_ball_goes_to_the_higher_robot_number() {
    run_paused(|| async {
        // Robots 1 and 3 get behind the ball at the same instant, before the collapse time.
        let team = race(0, 1.0);
        team.libraries[2].then("ApproachBall", &[(1.0, Step::Show(BehaviorId::GoBehindBall))]);
        start(&team, StrategyChoice::StrikerTwoWings);
        kick_off(&team).await;
        team.run(10.0).await;
        assert_eq!(team.roles(), [Some(Wing), Some(Wing), Some(Striker)]);
    });
}

#[test]
fn a_fallen_striker_is_replaced_within_two_seconds_and_keeps_its_role_while_standing_up() {
    run_paused(|| async {
        let team = race(1, 2.0);
        team.libraries[1].then("StandUp", &[(8.0, succeed())]);
        start(&team, StrategyChoice::StrikerTwoWings);
        kick_off(&team).await;
        team.run(10.0).await;
        assert_eq!(team.roles(), [Some(Wing), Some(Striker), Some(Wing)]);
        team.set_fallen(1, true);
        team.robots[1].body_event(BodyEvent::Fallen(LyingPose::Prone));
        let replaced = team
            .run_until(5.0, |t| [0, 2].iter().any(|&i| t.role(i) == Some(Striker)))
            .await
            .expect("a wing takes over");
        assert!(replaced <= 2.0, "replaced after {replaced} s");
        team.set_fallen(1, false);
        team.run(5.0).await;
        // R-STR-4: while standing up robot 2 got no new role, whatever the others did.
        assert_eq!(team.behavior(1), Some(BehaviorId::StandUp));
        assert_eq!(team.role(1), Some(Striker));
        assert_eq!(team.role_starts(2), [RoleId::Inactive, Striker]);
        // Only one wing took over (the successor), and once up robot 2 gives way to it.
        assert_eq!(team.roles().iter().filter(|r| **r == Some(Striker)).count(), 2, "{:?}", team.roles());
        team.run(4.0).await;
        assert_eq!(team.role(1), Some(Wing));
        assert_eq!(team.roles().iter().filter(|r| **r == Some(Striker)).count(), 1, "{:?}", team.roles());
    });
}

#[test]
fn nobody_near_the_ball_for_the_race_timeout_makes_one_wing_race_again() {
    run_paused(|| async {
        let team = race(3, 0.0); // no robot scripted to arrive: robot 2 below
                                 // Robot 2 pushes the ball away (its approach drops back to "go to ball") after 6 s.
        team.libraries[1].then(
            "ApproachBall",
            &[(0.0, Step::Show(BehaviorId::GoBehindBall)), (6.0, Step::Show(BehaviorId::GoToBall))],
        );
        let timeout = csbp::actors::params::PlanningParams::default().strategy.race_timeout_s;
        start(&team, StrategyChoice::StrikerTwoWings);
        kick_off(&team).await;
        team.run(7.0).await;
        assert_eq!(team.roles(), [Some(Wing), Some(Striker), Some(Wing)]);
        team.run(timeout - 2.0).await;
        assert_eq!(team.roles(), [Some(Wing), Some(Striker), Some(Wing)], "not yet");
        let strikers = |t: &Team| t.roles().iter().filter(|r| **r == Some(Striker)).count();
        team.run_until(4.0, |t| strikers(t) == 2).await.expect("race again");
        // One wing races the striker, not both.
        assert_eq!(team.role(1), Some(Striker));
        let racers = [0, 2].iter().filter(|&&i| team.role(i) == Some(Striker)).count();
        assert_eq!(racers, 1, "{:?}", team.roles());
        // Nobody reaches the ball: after the collapse time one striker is left, and the race
        // is not run again at once.
        team.run_until(4.0, |t| strikers(t) == 1).await.expect("the race collapses");
        team.run(timeout - 4.0).await;
        assert_eq!(strikers(&team), 1, "{:?}", team.roles());
    });
}

#[test]
fn a_robot_returning_from_a_penalty_joins_as_wing() {
    run_paused(|| async {
        let team = race(1, 2.0);
        start(&team, StrategyChoice::StrikerTwoWings);
        kick_off(&team).await;
        team.run(8.0).await;
        assert_eq!(team.roles(), [Some(Wing), Some(Striker), Some(Wing)]);
        team.penalise(2, true);
        team.run(1.0).await;
        assert_eq!(team.role(2), Some(RoleId::Inactive));
        team.run(10.0).await;
        team.penalise(2, false);
        team.run(1.0).await;
        assert_eq!(team.roles(), [Some(Wing), Some(Striker), Some(Wing)]);
        assert_eq!(team.role_starts(3), [RoleId::Inactive, Striker, Wing, RoleId::Inactive, Wing]);
    });
}
