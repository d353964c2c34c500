//! Motion-level scenarios (R-MOT-*) against a recording body: start/stop semantics of the
//! walk, static motions, the stand-up arm test.

use crate::behavior_harness;
use crate::common;

use behavior_harness::{reports, start_motion};
use common::{advance, identity, run_paused, TestRobot};
use csbp::actors::motion::{ArmTest, PlayStatic, Stand, Walk};
use csbp::log::EventKind;
use csbp::vocabulary::body::{ArmTestResult as Arms, BodyCommand, BodyEvent, LyingPose, StaticMotion, WalkRequest};
use csbp::vocabulary::ids::{Level, MotionId, ScenarioId};
use csbp::vocabulary::status::{Detail, Report, Status};

fn walk(forward: f64) -> WalkRequest {
    WalkRequest { forward, sideways: 0.0, rotation: 0.1, inertia: 0.2 }
}

fn walk_starts(robot: &TestRobot) -> usize {
    robot.log.events().iter().filter(|e| e.kind == EventKind::Started(ScenarioId::Motion(MotionId::Walk))).count()
}

#[test]
fn a_walk_switched_to_while_walking_changes_speed_and_never_restarts() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        start_motion(&robot, Box::new(Walk::new(walk(0.1))));
        advance(0.5).await;
        start_motion(&robot, Box::new(Walk::new(walk(0.2))));
        advance(0.5).await;
        // The same request again: nothing to send.
        start_motion(&robot, Box::new(Walk::new(walk(0.2))));
        advance(0.5).await;
        start_motion(&robot, Box::new(Walk::new(walk(-0.1))));
        advance(0.5).await;
        assert_eq!(
            robot.body_commands(),
            vec![BodyCommand::Walk(walk(0.1)), BodyCommand::Walk(walk(0.2)), BodyCommand::Walk(walk(-0.1))]
        );
        assert_eq!(walk_starts(&robot), 1, "the walk was started once and never restarted");
        assert!(reports(&robot, Level::Motion).is_empty(), "the walk is still running");
    });
}

#[test]
fn a_fall_ends_the_walk_with_fallen() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        start_motion(&robot, Box::new(Walk::new(walk(0.2))));
        advance(0.3).await;
        robot.body_event(BodyEvent::Fallen(LyingPose::Prone));
        advance(0.3).await;
        assert_eq!(reports(&robot, Level::Motion), vec![(MotionId::Walk.into(), Report::new(Status::Fallen))]);
    });
}

#[test]
fn stand_stops_the_walk_and_succeeds_when_it_has_settled() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        start_motion(&robot, Box::new(Walk::new(walk(0.2))));
        advance(0.3).await;
        start_motion(&robot, Box::new(Stand::new()));
        advance(0.3).await;
        assert_eq!(robot.body_commands().last(), Some(&BodyCommand::StopWalk));
        assert!(reports(&robot, Level::Motion).is_empty(), "still settling");
        robot.body_event(BodyEvent::WalkStopped);
        advance(0.1).await;
        assert_eq!(reports(&robot, Level::Motion), vec![(MotionId::Stand.into(), Report::new(Status::Success))]);
    });
}

#[test]
fn a_static_motion_succeeds_on_its_own_finish_only_and_fails_when_the_body_never_answers() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        start_motion(&robot, Box::new(PlayStatic::new(StaticMotion::KickLeft)));
        advance(0.2).await;
        robot.body_event(BodyEvent::MotionFinished(StaticMotion::Idle));
        advance(0.2).await;
        assert!(reports(&robot, Level::Motion).is_empty(), "another motion's finish does not end it");
        robot.body_event(BodyEvent::MotionFinished(StaticMotion::KickLeft));
        advance(0.2).await;
        let kick = MotionId::PlayStatic(StaticMotion::KickLeft);
        assert_eq!(reports(&robot, Level::Motion), vec![(kick.into(), Report::new(Status::Success))]);

        start_motion(&robot, Box::new(PlayStatic::new(StaticMotion::Idle)));
        advance(30.0).await;
        let idle = MotionId::PlayStatic(StaticMotion::Idle);
        assert_eq!(reports(&robot, Level::Motion).last(), Some(&(idle.into(), Report::new(Status::Failure))));
    });
}

#[test]
fn the_arm_test_reports_the_lying_pose_and_restores_the_shoulders() {
    let cases = [
        (Arms { left_reached: true, right_reached: true }, Report::with(Status::Success, Detail::TargetReached)),
        (Arms { left_reached: false, right_reached: false }, Report::with(Status::Success, Detail::ObstacleAhead)),
        (Arms { left_reached: true, right_reached: false }, Report::new(Status::Failure)),
    ];
    for (arms, expected) in cases {
        run_paused(|| async {
            let robot = TestRobot::new(identity(1));
            start_motion(&robot, Box::new(ArmTest::new()));
            advance(0.2).await;
            let commands = robot.body_commands();
            assert!(matches!(commands[0], BodyCommand::ShoulderStiffness(s) if s < 0.5), "minimal stiffness first");
            assert_eq!(commands[1], BodyCommand::PlayStatic(StaticMotion::RaiseArms));
            robot.body_event(BodyEvent::ArmsTested(arms));
            robot.body_event(BodyEvent::MotionFinished(StaticMotion::RaiseArms));
            advance(0.2).await;
            let raise = MotionId::PlayStatic(StaticMotion::RaiseArms);
            assert_eq!(reports(&robot, Level::Motion), vec![(raise.into(), expected)]);
            assert_eq!(robot.body_commands().last(), Some(&BodyCommand::ShoulderStiffness(1.0)));
        });
    }
}
