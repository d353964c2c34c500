//! The striker's state machine on a real robot stack (R-ROLE-1, fig. 4.1), with scripted
//! behaviors that end exactly when the test says.

use crate::common;
use crate::role_scripted;

use common::{advance, run_paused};
use csbp::vocabulary::body::{BodyEvent, LyingPose};
use csbp::vocabulary::ids::{BehaviorId, RoleId};
use csbp::vocabulary::status::{Detail, Report, Status};
use role_scripted::{fail, fall, succeed, Assign, Step, Team};

#[test]
fn finds_searches_approaches_kicks_and_starts_over() {
    run_paused(|| async {
        let team = Team::of(1);
        team.libraries[0]
            .then("FindBall", &[(1.0, fail())])
            .then("SearchBall", &[(2.0, succeed())])
            .then("ApproachBall", &[(0.5, Step::Show(BehaviorId::GoBehindBall)), (1.0, succeed())])
            .then("Kick", &[(1.0, succeed())]);
        team.robots[0].robot.operator().switch_strategy(Box::new(Assign(RoleId::Striker, team.library(0))));
        advance(10.0).await;
        // No localisation, no goal in view: it shoots rather than dribble (R-BEH-5).
        assert_eq!(team.libraries[0].built_kinds(), ["FindBall", "SearchBall", "ApproachBall", "Kick", "FindBall"]);
        assert_eq!(
            team.behavior_starts(1),
            [
                BehaviorId::FindBall,
                BehaviorId::SearchBall,
                BehaviorId::GoToBall,
                BehaviorId::Kick,
                BehaviorId::FindBall
            ]
        );
        assert_eq!(team.role_starts(1), [RoleId::Striker]);
    });
}

#[test]
fn ball_too_far_for_the_kick_goes_back_to_the_approach() {
    run_paused(|| async {
        let team = Team::of(1);
        team.libraries[0]
            .then("FindBall", &[(0.5, succeed())])
            .then("ApproachBall", &[(1.0, succeed())])
            .then("Kick", &[(0.5, Step::End(Report::with(Status::Failure, Detail::BallTooFar)))]);
        team.robots[0].robot.operator().switch_strategy(Box::new(Assign(RoleId::Striker, team.library(0))));
        advance(5.0).await;
        assert_eq!(team.libraries[0].built_kinds(), ["FindBall", "ApproachBall", "Kick", "ApproachBall"]);
    });
}

#[test]
fn fallen_from_any_behavior_stands_up_then_finds_the_ball() {
    run_paused(|| async {
        let team = Team::of(1);
        team.libraries[0]
            .then("FindBall", &[(0.5, succeed())])
            .then("ApproachBall", &[(1.0, fall())])
            .then("StandUp", &[(3.0, succeed())]);
        team.robots[0].robot.operator().switch_strategy(Box::new(Assign(RoleId::Striker, team.library(0))));
        advance(3.0).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::StandUp));
        advance(3.0).await;
        assert_eq!(team.libraries[0].built_kinds(), ["FindBall", "ApproachBall", "StandUp", "FindBall"]);
    });
}

#[test]
fn the_fall_event_stops_the_kick_at_once() {
    run_paused(|| async {
        let team = Team::of(1);
        team.libraries[0]
            .then("FindBall", &[(0.2, succeed())])
            .then("ApproachBall", &[(0.2, succeed())])
            .then("Kick", &[])
            .then("StandUp", &[(2.0, succeed())]);
        team.robots[0].robot.operator().switch_strategy(Box::new(Assign(RoleId::Striker, team.library(0))));
        advance(1.0).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::Kick));
        // R-EXT-3: the fall reaches the role straight from the real-time loop.
        team.robots[0].body_event(BodyEvent::Fallen(LyingPose::Prone));
        advance(0.1).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::StandUp));
        advance(3.0).await;
        // One StandUp, then the cycle starts over.
        assert_eq!(team.libraries[0].built_kinds(), ["FindBall", "ApproachBall", "Kick", "StandUp", "FindBall"]);
    });
}

#[test]
fn behaviors_failing_at_once_do_not_spin_the_role_forever() {
    run_paused(|| async {
        let team = Team::of(1);
        // Every behavior fails the instant it starts (a broken camera, no field position):
        // without the loop guard the role would switch forever at one instant of virtual time
        // and this test would never return.
        for kind in ["FindBall", "SearchBall", "ApproachBall", "Kick", "Dribble"] {
            team.libraries[0].always(kind, &[(0.0, fail())]);
        }
        team.robots[0].robot.operator().switch_strategy(Box::new(Assign(RoleId::Striker, team.library(0))));
        advance(5.5).await;
        let built = team.libraries[0].built_kinds();
        let guard = csbp::actors::params::PlanningParams::default().role.loop_guard_ends as usize;
        let stands = built.iter().filter(|k| **k == "Stand").count();
        assert!((4..=7).contains(&stands), "one pause per tick: {stands} in {built:?}");
        assert!(built.len() <= (guard + 1) * (stands + 1), "{} plans: {built:?}", built.len());
    });
}
