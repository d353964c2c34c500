//! R-EXT-3: the fall as an event. Both paths of `csbp bench reaction` — the fall event straight
//! to the Role level, and the 2009 polling chain through Motion and Behavior statuses — turn
//! every injected fall into exactly one stand-up command on the body port (the speed is the
//! benchmark's business, not a test's).

#[test]
fn every_fall_reaches_the_stand_up_command_on_both_paths() {
    let result = csbp::bench::reaction::measure(30, 7).expect("both paths stand the robot up after every fall");
    assert_eq!(result.event_path.falls, 30);
    assert_eq!(result.polling_chain.falls, 30);
    assert!(result.event_path.p50_us > 0.0 && result.polling_chain.p50_us > 0.0);
}

use crate::common;
use crate::role_scripted;

use common::{advance, identity, run_paused};
use csbp::actors::params::PlanningParams;
use csbp::vocabulary::body::{BodyEvent, LyingPose};
use csbp::vocabulary::ids::{BehaviorId, RoleId};
use role_scripted::{fall, succeed, Assign, Team};

/// A striker in the middle of a kick that never ends by itself (the scripted Kick does not
/// watch the body, so no Fallen status comes up the polling chain unless the script says so).
fn kicking_striker(fall_event: bool, kick_falls_after_s: Option<f64>) -> Team {
    let params = PlanningParams { fall_event, ..PlanningParams::default() };
    let team = Team::with_params(&[identity(1)], params);
    let kick: Vec<(f64, role_scripted::Step)> = kick_falls_after_s.map(|t| (t, fall())).into_iter().collect();
    team.libraries[0]
        .then("FindBall", &[(0.2, succeed())])
        .then("ApproachBall", &[(0.2, succeed())])
        .then("Kick", &kick)
        .then("StandUp", &[(2.0, succeed())]);
    team.robots[0].robot.operator().switch_strategy(Box::new(Assign(RoleId::Striker, team.library(0))));
    team
}

#[test]
fn with_the_fall_event_the_role_starts_stand_up_without_waiting_for_a_fallen_status() {
    run_paused(|| async {
        let team = kicking_striker(true, None);
        advance(1.0).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::Kick));
        team.robots[0].body_event(BodyEvent::Fallen(LyingPose::Supine));
        // No behavior reported Fallen: the event alone switched to StandUp, at once.
        advance(0.01).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::StandUp));
        advance(3.0).await;
        assert_eq!(team.libraries[0].built_kinds(), ["FindBall", "ApproachBall", "Kick", "StandUp", "FindBall"]);
    });
}

#[test]
fn the_old_polling_path_waits_for_the_behaviors_fallen_status() {
    run_paused(|| async {
        // fall_event = false (the 2009 path): the body's fall goes to Motion only; the role
        // stands up when the behavior's Fallen status arrives, here 0.5 s after the fall.
        let team = kicking_striker(false, Some(0.8));
        advance(0.7).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::Kick));
        team.robots[0].body_event(BodyEvent::Fallen(LyingPose::Supine));
        advance(0.2).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::Kick), "no shortcut on the old path");
        advance(0.6).await;
        assert_eq!(team.behavior(0), Some(BehaviorId::StandUp), "the Fallen status started StandUp");
        advance(3.0).await;
        assert_eq!(team.libraries[0].built_kinds(), ["FindBall", "ApproachBall", "Kick", "StandUp", "FindBall"]);
    });
}
