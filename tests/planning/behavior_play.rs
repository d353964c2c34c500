//! Behaviors on a small kinematic field (R-BEH-4/6/7/8): the approach along the arc, the kick
//! without left/right oscillation, the wings' side negotiation over (simulated) team packets,
//! the supporter clearing the shot line.

use crate::behavior_harness;
use crate::common;

use behavior_harness::{behavior_ids, motions_started, reports, set_game, start_behavior, Kinematics, FRAME_S};
use common::{advance, identity, run_paused, TestRobot};
use csbp::actors::behavior::{ApproachBall, Kick, SupportFront, SupportSide};
use csbp::log::EventKind;
use csbp::vocabulary::body::{BodyCommand, StaticMotion};
use csbp::vocabulary::ids::{BehaviorId, IdSet, Level, MotionId, ScenarioId};
use csbp::vocabulary::status::{Detail, Report, Status};
use csbp::world::WorldChange;
use csbp::world::{FieldPosition, GamePhase, Pose, TeammateState};

fn last_report(robot: &TestRobot) -> Option<(ScenarioId, Report)> {
    reports(robot, Level::Behavior).last().copied()
}

#[test]
fn approach_ball_walks_the_arc_from_go_to_ball_to_go_behind_ball_and_ends_behind_the_ball() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        set_game(&robot, GamePhase::Playing);
        // The ball ahead, the opponent goal far to the robot's right-front: misaligned.
        let mut world = Kinematics::new(Pose::new(-1.0, 1.2, 0.0), FieldPosition::new(0.5, 0.2));
        world.step(&robot);
        start_behavior(&robot, Box::new(ApproachBall::new()));
        let done = world.run_until(&robot, 40.0, |r| last_report(r).is_some()).await;
        assert!(done, "the approach ended");
        assert_eq!(last_report(&robot).map(|(_, r)| r), Some(Report::new(Status::Success)));
        let ids = behavior_ids(&robot);
        assert_eq!(ids.first(), Some(&BehaviorId::GoToBall));
        assert!(ids.contains(&BehaviorId::GoBehindBall), "{ids:?}");
        // Behind the ball: ball between robot and goal, robot facing the goal, about 20 cm away.
        let to_goal = behavior_harness::bearing(world.pose.position, FieldPosition::new(3.0, 0.0));
        let to_ball = behavior_harness::bearing(world.pose.position, world.ball);
        assert!((to_ball - to_goal).abs() < 0.25, "ball on the robot-goal line ({to_ball}, {to_goal})");
        assert!((world.pose.heading - to_goal).abs() < 0.3, "facing the goal");
        let distance = world.pose.position.distance(world.ball);
        assert!((0.12..0.35).contains(&distance), "close behind the ball: {distance}");
        assert!(world.closest_to_ball > 0.1, "the ball was not run over on the way");
        // One walk all along: speed changes, no restart.
        let walks = motions_started(&robot).iter().filter(|m| **m == MotionId::Walk).count();
        assert_eq!(walks, 1);
    });
}

#[test]
fn approach_ball_fails_when_the_ball_leaves_the_view() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        set_game(&robot, GamePhase::Playing);
        let mut world = Kinematics::new(Pose::new(0.0, 0.0, 0.0), FieldPosition::new(1.5, 0.0));
        world.step(&robot);
        start_behavior(&robot, Box::new(ApproachBall::new()));
        world.run_until(&robot, 1.0, |_| false).await;
        assert!(last_report(&robot).is_none());
        // Kicked away behind the robot, out of the camera's view.
        world.ball = FieldPosition::new(-2.5, 0.0);
        let done = world.run_until(&robot, 5.0, |r| last_report(r).is_some()).await;
        assert!(done);
        assert_eq!(last_report(&robot).map(|(_, r)| r), Some(Report::with(Status::Failure, Detail::BallLost)));
    });
}

#[test]
fn kick_on_a_ball_near_the_centre_line_keeps_its_foot_and_kicks_once() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        set_game(&robot, GamePhase::Playing);
        // Ball straight ahead on the centre line between the feet, wobbling ±1 cm (noise).
        let mut world = Kinematics::new(Pose::new(0.0, 0.0, 0.0), FieldPosition::new(0.13, 0.0));
        world.step(&robot);
        start_behavior(&robot, Box::new(Kick::new()));
        let done = world.run_until(&robot, 20.0, |r| last_report(r).is_some()).await;
        assert!(done, "no repositioning deadlock");
        assert_eq!(last_report(&robot).map(|(_, r)| r), Some(Report::with(Status::Success, Detail::Kicked)));
        assert_eq!(world.kicks.len(), 1, "exactly one kick: {:?}", world.kicks);
        // Repositioning sideways never changed direction back and forth.
        let sideways: Vec<f64> = robot
            .body_commands()
            .into_iter()
            .filter_map(|c| match c {
                BodyCommand::Walk(w) if w.sideways.abs() > 1e-6 => Some(w.sideways),
                _ => None,
            })
            .collect();
        let reversals = sideways.windows(2).filter(|w| w[0].signum() != w[1].signum()).count();
        assert!(reversals <= 1, "sideways reversals: {sideways:?}");
    });
}

/// Runs a Kick while the measured ball jumps ±1.2 cm across the centre line every frame;
/// returns (report, kicks, sideways direction reversals of the repositioning walk).
async fn kick_with_wobble(params: csbp::actors::params::PlanningParams) -> (Option<Report>, usize, usize) {
    let clock = csbp::clock::Clock::start();
    let robot = TestRobot::with(identity(1), params, csbp::log::EventLog::in_memory(), clock, 1);
    set_game(&robot, GamePhase::Playing);
    let mut world = Kinematics::new(Pose::new(0.0, 0.0, 0.0), FieldPosition::new(0.25, 0.005));
    world.step(&robot);
    start_behavior(&robot, Box::new(Kick::new()));
    let mut wobble = 1.0;
    for _ in 0..(20.0 / FRAME_S) as usize {
        wobble = -wobble;
        world.ball.y = world.pose.position.y + 0.012 * wobble;
        world.step(&robot);
        advance(FRAME_S).await;
        if last_report(&robot).is_some() {
            break;
        }
    }
    let sideways: Vec<f64> = robot
        .body_commands()
        .into_iter()
        .filter_map(|c| match c {
            BodyCommand::Walk(w) if w.sideways.abs() > 1e-3 => Some(w.sideways),
            _ => None,
        })
        .collect();
    let reversals = sideways.windows(2).filter(|w| w[0].signum() != w[1].signum()).count();
    (last_report(&robot).map(|(_, r)| r), world.kicks.len(), reversals)
}

#[test]
fn kick_keeps_its_foot_while_the_ball_wobbles_across_the_centre_line() {
    run_paused(|| async {
        let (report, kicks, reversals) = kick_with_wobble(Default::default()).await;
        assert_eq!(report, Some(Report::with(Status::Success, Detail::Kicked)));
        assert_eq!(kicks, 1);
        assert!(reversals <= 1, "the foot choice oscillated: {reversals} sideways reversals");
    });
    // The thesis' case: without the hysteresis the same situation oscillates between the feet.
    run_paused(|| async {
        let mut params = csbp::actors::params::PlanningParams::default();
        params.behavior.kick.switch_margin = 0.0;
        let (_, _, reversals) = kick_with_wobble(params).await;
        assert!(reversals > 5, "without hysteresis the foot choice flips ({reversals} reversals)");
    });
}

/// The current behavior id of a robot, from its log.
fn current_behavior(robot: &TestRobot) -> Option<BehaviorId> {
    robot.log.events().into_iter().rev().find_map(|e| match (e.level, e.kind) {
        (Some(Level::Behavior), EventKind::Id(Some(ScenarioId::Behavior(id)))) => Some(Some(id)),
        (Some(Level::Behavior), EventKind::Id(None)) => Some(None),
        _ => None,
    })?
}

/// A team packet from `from` as `to` receives it: the running behavior id and pose.
fn deliver(from: &TestRobot, from_world: &Kinematics, to: &TestRobot) {
    let me = from.robot.identity().number;
    to.world.network.teammate(TeammateState {
        robot: me,
        ids: IdSet { behavior: current_behavior(from), ..IdSet::default() },
        pose: Some(from_world.pose),
        ball: Some(from_world.ball),
        ball_age_ms: 0,
        fallen: false,
        sensor_fault: false,
        penalised: false,
        benched: false,
        heard_at: to.clock.now(),
        lost: false,
    });
    to.changed(WorldChange::Teammates);
}

#[test]
fn two_wings_neutral_at_the_same_instant_end_on_opposite_sides_and_never_conflict() {
    run_paused(|| async {
        let clock = csbp::clock::Clock::start();
        let make =
            |n| TestRobot::with(identity(n), Default::default(), csbp::log::EventLog::in_memory(), clock, n as u64);
        let (low, high) = (make(2), make(3));
        // Both left of the ball: both wish the left side.
        let ball = FieldPosition::new(0.0, 0.0);
        let mut low_world = Kinematics::new(Pose::new(-1.0, 0.5, 0.0), ball);
        let mut high_world = Kinematics::new(Pose::new(-1.3, 0.7, 0.0), ball);
        for (robot, world) in [(&low, &mut low_world), (&high, &mut high_world)] {
            set_game(robot, GamePhase::Playing);
            world.step(robot);
        }
        start_behavior(&low, Box::new(SupportSide::new()));
        start_behavior(&high, Box::new(SupportSide::new()));
        let mut pairs = Vec::new();
        for _ in 0..(6.0 / FRAME_S) as usize {
            low_world.step(&low);
            high_world.step(&high);
            advance(FRAME_S).await;
            // The team packets: one frame of latency.
            deliver(&low, &low_world, &high);
            deliver(&high, &high_world, &low);
            pairs.push((current_behavior(&low), current_behavior(&high)));
        }
        for pair in &pairs {
            assert!(
                !matches!(
                    pair,
                    (Some(BehaviorId::SupportLeft), Some(BehaviorId::SupportLeft))
                        | (Some(BehaviorId::SupportRight), Some(BehaviorId::SupportRight))
                ),
                "conflicting sides: {pair:?}"
            );
        }
        // The higher robot id decided first and got its wish; the other took the free side.
        assert_eq!(pairs.last(), Some(&(Some(BehaviorId::SupportRight), Some(BehaviorId::SupportLeft))));
        assert!(pairs
            .first()
            .is_some_and(|p| p.0 == Some(BehaviorId::SupportLr) && p.1 == Some(BehaviorId::SupportLr)));
        // They went to their sides of the ball.
        assert!(low_world.pose.position.y < -0.3 && high_world.pose.position.y > 0.3);
    });
}

#[test]
fn a_wing_without_localisation_walks_to_its_body_frame_point_beside_the_ball() {
    run_paused(|| async {
        let mut me = identity(2);
        me.generation = csbp::vocabulary::robot::Generation::Gen2008;
        let wing = TestRobot::new(me);
        set_game(&wing, GamePhase::Playing);
        // Facing +x, the ball 1 m ahead and 0.5 m to the right; no pose in the frames.
        let ball = FieldPosition::new(0.0, 0.0);
        let mut world = Kinematics::new(Pose::new(-1.0, 0.5, 0.0), ball);
        world.localised = false;
        world.step(&wing);
        start_behavior(&wing, Box::new(SupportSide::new()));
        world.run_until(&wing, 15.0, |_| false).await;
        // The nearer side is the left of the ball (ahead = 0, side = 0.9 in the defaults): the
        // wing walked there and stands beside the ball, still facing the attack direction.
        let side = csbp::actors::params::PlanningParams::default().behavior.support_side.side;
        let position = world.pose.position;
        assert!(position.distance(FieldPosition::new(0.0, side)) < 0.3, "the wing stands at {position:?}");
        assert!(world.pose.heading.abs() < 0.1, "heading {}", world.pose.heading);
        assert_eq!(current_behavior(&wing), Some(BehaviorId::SupportLeft));
    });
}

#[test]
fn the_supporter_leaves_the_shot_line_when_the_strikers_kick_id_appears() {
    run_paused(|| async {
        let supporter = TestRobot::new(identity(2));
        set_game(&supporter, GamePhase::Playing);
        // Ball at the centre; the supporter already in front of it, facing the own goal.
        let ball = FieldPosition::new(0.0, 0.0);
        let mut world = Kinematics::new(Pose::new(0.45, 0.05, std::f64::consts::PI), ball);
        world.step(&supporter);
        start_behavior(&supporter, Box::new(SupportFront::new()));
        let striker_ids = |kick: bool| IdSet {
            behavior: Some(if kick { BehaviorId::Kick } else { BehaviorId::Dribble }),
            ..IdSet::default()
        };
        let packet = |ids: IdSet, at| TeammateState {
            robot: 1,
            ids,
            pose: Some(Pose::new(-0.25, 0.0, 0.0)),
            ball: Some(ball),
            ball_age_ms: 0,
            fallen: false,
            sensor_fault: false,
            penalised: false,
            benched: false,
            heard_at: at,
            lost: false,
        };
        for _ in 0..24 {
            supporter.world.network.teammate(packet(striker_ids(false), supporter.clock.now()));
            supporter.changed(WorldChange::Teammates);
            world.step(&supporter);
            advance(FRAME_S).await;
        }
        let off_line = |w: &Kinematics| w.pose.position.y.abs();
        assert!(off_line(&world) < 0.15, "shielding on the ball-goal line: y = {}", world.pose.position.y);
        // The striker starts its Kick: within two seconds the supporter is off the line.
        for _ in 0..24 {
            supporter.world.network.teammate(packet(striker_ids(true), supporter.clock.now()));
            supporter.changed(WorldChange::Teammates);
            world.step(&supporter);
            advance(FRAME_S).await;
        }
        // Off by more than robot radius (0.11 m) + ball radius (0.04 m): the shot passes.
        assert!(off_line(&world) > 0.25, "cleared the shot line: y = {}", world.pose.position.y);
        assert!(last_report(&supporter).is_none(), "still supporting");
    });
}

#[test]
fn go_to_position_arrives_with_its_heading_and_fails_without_localisation() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        set_game(&robot, GamePhase::Playing);
        let mut world = Kinematics::new(Pose::new(-2.0, 1.0, 0.0), FieldPosition::new(2.5, -1.5));
        world.step(&robot);
        let target = FieldPosition::new(0.5, -0.5);
        start_behavior(&robot, Box::new(csbp::actors::behavior::GoToPosition::new(target, Some(std::f64::consts::PI))));
        let done = world.run_until(&robot, 40.0, |r| last_report(r).is_some()).await;
        assert!(done);
        assert_eq!(last_report(&robot).map(|(_, r)| r), Some(Report::with(Status::Success, Detail::TargetReached)));
        assert!(world.pose.position.distance(target) <= 0.12, "{:?}", world.pose);
        let heading_error = csbp::world::geometry::normalize_angle(world.pose.heading - std::f64::consts::PI);
        assert!(heading_error.abs() <= 0.25, "{:?}", world.pose);
        assert_eq!(robot.body_commands().last(), Some(&BodyCommand::StopWalk), "it stands at the target");

        // Without a pose it waits, then gives up as disoriented.
        start_behavior(&robot, Box::new(csbp::actors::behavior::GoToPosition::new(FieldPosition::new(0.0, 0.0), None)));
        for _ in 0..60 {
            behavior_harness::frame(&robot, csbp::world::Percepts::default());
            advance(FRAME_S).await;
        }
        assert_eq!(last_report(&robot).map(|(_, r)| r), Some(Report::with(Status::Failure, Detail::Disoriented)));
    });
}

#[test]
fn the_keeper_stands_between_ball_and_goal_and_dives_for_a_fast_shot_beside_it() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        set_game(&robot, GamePhase::Playing);
        let mut world = Kinematics::new(Pose::new(-2.9, 0.0, 0.0), FieldPosition::new(-1.0, 1.0));
        world.step(&robot);
        start_behavior(&robot, Box::new(csbp::actors::behavior::DefendGoal::new()));
        world.run_until(&robot, 15.0, |_| false).await;
        assert!(last_report(&robot).is_none(), "defending");
        // On its line, shifted towards the ball's side.
        assert!((world.pose.position.x + 2.75).abs() < 0.15 && world.pose.position.y > 0.2, "{:?}", world.pose);
        // A fast shot passing beside the keeper: it dives, and then lies (Fallen).
        let keeper = world.pose.position;
        let start = FieldPosition::new(keeper.x + 1.1, keeper.y - 0.5);
        for i in 0..24 {
            let t = i as f64 * FRAME_S;
            world.ball = FieldPosition::new(start.x - 2.0 * t, start.y);
            world.step(&robot);
            advance(FRAME_S).await;
            if last_report(&robot).is_some() {
                break;
            }
        }
        assert!(robot.body_commands().contains(&BodyCommand::PlayStatic(StaticMotion::GoalkeeperDive)));
        assert_eq!(last_report(&robot).map(|(_, r)| r), Some(Report::new(Status::Fallen)));
    });
}
