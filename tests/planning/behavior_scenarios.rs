//! Behavior scenarios (R-BEH-1, R-BEH-3, R-ARCH-6) in scripted situations: FindBall's scans
//! (also on rendered frames through the robot's vision), StandUp's arm test and repetitions,
//! Fallen forwarded from the motion level.

use crate::behavior_harness;
use crate::common;

use behavior_harness::{frame, reports, set_game, start_behavior};
use common::{advance, identity, run_paused, TestRobot};
use csbp::actors::behavior::find_ball::scan_pattern;
use csbp::actors::behavior::{ApproachBall, BehaviorParams, FindBall, StandUp};
use csbp::vocabulary::body::{ArmTestResult, BodyCommand, BodyEvent, LyingPose, StaticMotion};
use csbp::vocabulary::ids::{BehaviorId, Level};
use csbp::vocabulary::robot::Generation;
use csbp::vocabulary::status::{Detail, Report, Status};
use csbp::world::percepts::ImagePoint;
use csbp::world::{BodyPosition, BodySensors, GamePhase, Percepts, Sighting};

fn head_commands(robot: &TestRobot) -> Vec<(f64, f64)> {
    robot
        .body_commands()
        .into_iter()
        .filter_map(|c| match c {
            BodyCommand::Head { pan, tilt } => Some((pan, tilt)),
            _ => None,
        })
        .collect()
}

/// The head servos follow the last head command at once.
fn follow_head(robot: &TestRobot) {
    if let Some(&(pan, tilt)) = head_commands(robot).last() {
        robot.world.perception.sensors(BodySensors { head_pan: pan, head_tilt: tilt, ..BodySensors::default() });
    }
}

fn ball_at(x: f64) -> Percepts {
    Percepts {
        ball: Some(Sighting { image: ImagePoint { x, y: 0.0 }, body: BodyPosition::new(1.5, -x) }),
        ..Percepts::default()
    }
}

fn behavior_reports(robot: &TestRobot) -> Vec<Report> {
    reports(robot, Level::Behavior).into_iter().map(|(_, r)| r).collect()
}

#[test]
fn find_ball_runs_exactly_one_scan_and_fails_for_both_generations() {
    for generation in [Generation::Gen2009, Generation::Gen2008] {
        run_paused(|| async move {
            let mut me = identity(1);
            me.generation = generation;
            let robot = TestRobot::new(me);
            start_behavior(&robot, Box::new(FindBall::new()));
            advance(0.1).await;
            for _ in 0..200 {
                follow_head(&robot);
                frame(&robot, Percepts::default());
                advance(1.0 / 12.0).await;
            }
            let pattern = scan_pattern(generation, &BehaviorParams::default(), 0.0);
            assert_eq!(head_commands(&robot), pattern, "{generation:?}: the scan pattern, once");
            assert_eq!(behavior_reports(&robot), vec![Report::with(Status::Failure, Detail::BallLost)]);
            // It ran from a fixed position: the walk was stopped, never started.
            assert!(robot.body_commands().contains(&BodyCommand::StopWalk));
            assert!(!robot.body_commands().iter().any(|c| matches!(c, BodyCommand::Walk(_))));
        });
    }
}

#[test]
fn find_ball_centres_a_ball_that_appears_during_the_scan_and_succeeds() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        start_behavior(&robot, Box::new(FindBall::new()));
        advance(0.1).await;
        // Two scan steps without the ball ...
        while head_commands(&robot).len() < 2 {
            follow_head(&robot);
            frame(&robot, Percepts::default());
            advance(1.0 / 12.0).await;
        }
        // ... then the ball at the image border, centred over the next frames.
        let mut offset: f64 = 0.8;
        for _ in 0..20 {
            follow_head(&robot);
            frame(&robot, ball_at(offset));
            advance(1.0 / 12.0).await;
            offset *= 0.3;
            if !behavior_reports(&robot).is_empty() {
                break;
            }
        }
        assert_eq!(behavior_reports(&robot), vec![Report::new(Status::Success)]);
        let heads = head_commands(&robot);
        let (pan_before, _) = heads[1];
        let (pan_after, _) = heads[2];
        assert!(pan_after < pan_before, "ball on the right: the head turns right to centre it");
    });
}

/// FindBall from pixels: every frame is rendered with the head where FindBall turned it and
/// read by the robot's own vision (its shipped colour table); the ball lies where the scan's
/// first head position does not see it. The 2009 robot finds it with its one-row scan, the
/// 2008 robot with its square wave over two tilts.
#[test]
fn find_ball_s_scans_find_a_ball_in_rendered_frames_through_the_robot_s_vision() {
    use csbp::bench::rendered_scenes::ball_scene;
    use csbp::hw::camera::HeadJoints;
    use csbp::sim::config::SimConfig;
    use csbp::sim::render::{CameraMotion, Lighting, Renderer};
    use csbp::vision::{table_file, Vision, VisionConfig};
    use rand::SeedableRng;
    // The ball in the body frame: 1 m away, 0.9 rad (2009) or 0.6 rad (2008) to the left.
    for (generation, bearing) in [(Generation::Gen2009, 0.9f64), (Generation::Gen2008, 0.6)] {
        run_paused(move || async move {
            let sim = SimConfig::defaults().unwrap();
            let renderer = Renderer::for_profile(generation, &sim).unwrap();
            let config = VisionConfig::shipped().unwrap();
            let table = table_file::load(&config.colour_table_file(generation, 1)).unwrap();
            let vision = Vision::new(config, table, *renderer.lens(), renderer.mount());
            let ball = (bearing.cos(), bearing.sin());
            let mut noise = rand_chacha::ChaCha8Rng::seed_from_u64(5);
            let mut me = identity(1);
            me.generation = generation;
            let robot = TestRobot::new(me);
            start_behavior(&robot, Box::new(FindBall::new()));
            advance(0.1).await;
            let mut seen_at = None;
            for step in 0..200 {
                follow_head(&robot);
                let (pan, tilt) = head_commands(&robot).last().copied().unwrap_or((0.0, 0.0));
                let head = HeadJoints { pan, tilt };
                let scene = ball_scene(
                    &renderer,
                    Some(ball),
                    &[],
                    head,
                    &Lighting::NEUTRAL,
                    CameraMotion::default(),
                    &mut noise,
                )
                .unwrap();
                let (percepts, _) = vision.see(&scene.rendered.frame).unwrap();
                if let Some(sighting) = percepts.ball.filter(|_| seen_at.is_none()) {
                    seen_at = Some((step, head_commands(&robot).len(), sighting.body));
                }
                frame(&robot, percepts);
                advance(1.0 / 12.0).await;
                if !behavior_reports(&robot).is_empty() {
                    break;
                }
            }
            assert_eq!(behavior_reports(&robot), vec![Report::new(Status::Success)], "{generation:?}");
            let (step, scan_steps, found) = seen_at.expect("the vision saw the ball");
            // Not in view at the scan's first head position: the scan had to turn the head.
            assert!(step > 0 && scan_steps > 1, "{generation:?}: seen at frame {step}, scan step {scan_steps}");
            let error = (found.x - ball.0).hypot(found.y - ball.1);
            assert!(error < 0.15, "{generation:?}: the ball seen at {found:?}, truly at {ball:?}");
        });
    }
}

/// A scripted body for StandUp: answers the idle motion, the arm test (with the given results
/// one after another) and the stand-up motions (standing only after the right one).
async fn stand_up_with(
    robot: &TestRobot,
    arm_results: &[ArmTestResult],
    right_motion: StaticMotion,
    fail_first_stand_up: bool,
) {
    let mut seen = 0;
    let mut tests = 0;
    let mut stand_ups = 0;
    for _ in 0..400 {
        let commands = robot.body_commands();
        for command in &commands[seen..] {
            if let BodyCommand::PlayStatic(motion) = *command {
                match motion {
                    StaticMotion::RaiseArms => {
                        let result = arm_results[tests.min(arm_results.len() - 1)];
                        tests += 1;
                        robot.body_event(BodyEvent::ArmsTested(result));
                        robot.body_event(BodyEvent::MotionFinished(motion));
                    }
                    StaticMotion::StandUpFromProne | StaticMotion::StandUpFromSupine => {
                        stand_ups += 1;
                        robot.body_event(BodyEvent::MotionFinished(motion));
                        if motion == right_motion && !(fail_first_stand_up && stand_ups == 1) {
                            robot.body_event(BodyEvent::Standing);
                        } else {
                            robot.body_event(BodyEvent::Fallen(LyingPose::Prone));
                        }
                    }
                    other => robot.body_event(BodyEvent::MotionFinished(other)),
                }
            }
        }
        seen = commands.len();
        advance(0.1).await;
        if !behavior_reports(robot).is_empty() {
            return;
        }
    }
}

fn stand_up_motions(robot: &TestRobot) -> Vec<StaticMotion> {
    robot
        .body_commands()
        .into_iter()
        .filter_map(|c| match c {
            BodyCommand::PlayStatic(m @ (StaticMotion::StandUpFromProne | StaticMotion::StandUpFromSupine)) => Some(m),
            _ => None,
        })
        .collect()
}

fn lying(robot: &TestRobot) {
    robot.world.perception.sensors(BodySensors { fallen: true, ..BodySensors::default() });
}

#[test]
fn stand_up_plays_the_prone_motion_when_both_arms_are_blocked() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        lying(&robot);
        start_behavior(&robot, Box::new(StandUp::new()));
        let blocked = ArmTestResult { left_reached: false, right_reached: false };
        stand_up_with(&robot, &[blocked], StaticMotion::StandUpFromProne, false).await;
        assert_eq!(stand_up_motions(&robot), vec![StaticMotion::StandUpFromProne]);
        assert_eq!(behavior_reports(&robot), vec![Report::new(Status::Success)]);
        // The idle position came first, the arm test at minimal shoulder stiffness.
        let commands = robot.body_commands();
        assert_eq!(commands[0], BodyCommand::PlayStatic(StaticMotion::Idle));
        assert!(matches!(commands[1], BodyCommand::ShoulderStiffness(s) if s < 0.5));
    });
}

#[test]
fn stand_up_repeats_an_inconclusive_arm_test_then_plays_the_supine_motion() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        lying(&robot);
        start_behavior(&robot, Box::new(StandUp::new()));
        let one = ArmTestResult { left_reached: true, right_reached: false };
        let both = ArmTestResult { left_reached: true, right_reached: true };
        stand_up_with(&robot, &[one, one, both], StaticMotion::StandUpFromSupine, false).await;
        let raises =
            robot.body_commands().iter().filter(|c| **c == BodyCommand::PlayStatic(StaticMotion::RaiseArms)).count();
        assert_eq!(raises, 3, "the test repeats until both arms agree");
        assert_eq!(stand_up_motions(&robot), vec![StaticMotion::StandUpFromSupine]);
        assert_eq!(behavior_reports(&robot), vec![Report::new(Status::Success)]);
    });
}

#[test]
fn stand_up_repeats_a_failed_stand_up_and_ends_only_with_success() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        lying(&robot);
        start_behavior(&robot, Box::new(StandUp::new()));
        let blocked = ArmTestResult { left_reached: false, right_reached: false };
        stand_up_with(&robot, &[blocked], StaticMotion::StandUpFromProne, true).await;
        assert_eq!(stand_up_motions(&robot), vec![StaticMotion::StandUpFromProne, StaticMotion::StandUpFromProne]);
        assert_eq!(behavior_reports(&robot), vec![Report::new(Status::Success)], "no Fallen, no Failure, ever");
    });
}

#[test]
fn a_fall_during_approach_ends_the_behavior_with_fallen() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        set_game(&robot, GamePhase::Playing);
        frame(&robot, ball_at(0.1));
        start_behavior(&robot, Box::new(ApproachBall::new()));
        for _ in 0..6 {
            frame(&robot, ball_at(0.1));
            advance(1.0 / 12.0).await;
        }
        assert!(robot.body_commands().iter().any(|c| matches!(c, BodyCommand::Walk(_))), "walking to the ball");
        robot.body_event(BodyEvent::Fallen(LyingPose::Supine));
        advance(0.2).await;
        assert_eq!(
            reports(&robot, Level::Behavior),
            vec![(BehaviorId::GoToBall.into(), Report::new(Status::Fallen))],
            "the behavior forwards the motion level's Fallen"
        );
    });
}
