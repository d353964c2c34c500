//! The branches for robots without localisation, on a small kinematic field:
//! * R-ROLE-3: the supporter goes straight to the ball — with a pose by GoToPosition to the
//!   ball's field position, on a 2008 robot (no pose) by SupportFront's body-frame walk — and
//!   never shows a near-ball id on the way (the strategy would take it for the striker);
//! * R-BEH-2: the 2008 SearchBall walks towards the own goal by goal sightings alone, finds the
//!   ball there, and without any goal in view gives up as disoriented.

use crate::behavior_harness;
use crate::common;
use crate::role_scripted;

use behavior_harness::{behavior_ids, reports, set_game, start_behavior, Kinematics};
use common::{identity, run_paused, TestRobot};
use csbp::actors::behavior::SearchBall;
use csbp::actors::role::StandardBehaviors;
use csbp::vocabulary::ids::{BehaviorId, Level, RoleId};
use csbp::vocabulary::robot::Generation;
use csbp::vocabulary::status::{Detail, Report, Status};
use csbp::world::{FieldPosition, GamePhase, Pose};
use role_scripted::Assign;

/// The 2008 robots' camera: 80° wide.
const LENS_2008: f64 = 80.0 * std::f64::consts::PI / 180.0;

fn robot_of(generation: Generation) -> TestRobot {
    let mut me = identity(2);
    me.generation = generation;
    let robot = TestRobot::new(me);
    set_game(&robot, GamePhase::Playing);
    robot
}

/// Distance of `point` from the line through `from` and `to`.
fn off_line(point: FieldPosition, from: FieldPosition, to: FieldPosition) -> f64 {
    let (dx, dy) = (to.x - from.x, to.y - from.y);
    ((point.x - from.x) * dy - (point.y - from.y) * dx).abs() / dx.hypot(dy)
}

/// Runs the supporter role from `start` with the ball at `ball`; returns the ids it showed and
/// how far its path left the straight line to the ball before it was near the ball.
async fn supporter_walk(generation: Generation, localised: bool) -> (Vec<BehaviorId>, f64, Kinematics) {
    let robot = robot_of(generation);
    // Beside the ball, towards the opponent goal, turned towards it.
    let start = FieldPosition::new(1.2, -1.6);
    let ball = FieldPosition::new(0.0, 0.0);
    let mut world = Kinematics::new(Pose::new(start.x, start.y, 2.0), ball);
    world.localised = localised;
    world.goals = true;
    if generation == Generation::Gen2008 {
        world.fov = LENS_2008;
    }
    world.step(&robot);
    robot.robot.operator().switch_strategy(Box::new(Assign(RoleId::Supporter, StandardBehaviors::library())));
    let mut widest: f64 = 0.0;
    for _ in 0..(20.0 / behavior_harness::FRAME_S) as usize {
        world.step(&robot);
        common::advance(behavior_harness::FRAME_S).await;
        if world.pose.position.distance(ball) > 0.8 {
            widest = widest.max(off_line(world.pose.position, start, ball));
        }
    }
    (behavior_ids(&robot), widest, world)
}

#[test]
fn the_supporter_goes_straight_to_the_ball_without_near_ball_ids_with_and_without_localisation() {
    for (generation, localised) in [(Generation::Gen2009, true), (Generation::Gen2008, false)] {
        run_paused(|| async move {
            let (ids, widest, world) = supporter_walk(generation, localised).await;
            let near_ball = [BehaviorId::GoToBall, BehaviorId::GoBehindBall, BehaviorId::Kick, BehaviorId::Dribble];
            assert!(!ids.iter().any(|id| near_ball.contains(id)), "{generation:?}: no near-ball id: {ids:?}");
            let expected: &[BehaviorId] = if localised {
                &[BehaviorId::FindBall, BehaviorId::GoToPosition, BehaviorId::SupportFront]
            } else {
                // No field position to walk to: SupportFront walks there in the body frame.
                &[BehaviorId::FindBall, BehaviorId::SupportFront]
            };
            assert!(ids.starts_with(expected), "{generation:?}: {ids:?}");
            assert!(widest < 0.25, "{generation:?}: straight towards the ball, {widest:.2} m off the line at most");
            // In front of the ball on the ball–goal line, facing the own goal.
            let position = world.pose.position;
            assert!(position.x > 0.2 && position.y.abs() < 0.2, "{generation:?}: in front of the ball: {position:?}");
            assert!(world.pose.heading.abs() > 2.6, "{generation:?}: facing the own goal: {}", world.pose.heading);
        });
    }
}

#[test]
fn the_2008_search_walks_towards_the_own_goal_by_goal_sightings_and_finds_the_ball_there() {
    run_paused(|| async {
        let robot = robot_of(Generation::Gen2008);
        // In the opponent half facing the opponent goal; the ball nowhere in reach yet.
        let mut world = Kinematics::new(Pose::new(1.5, 0.2, 0.0), FieldPosition::new(-10.0, 0.0));
        world.localised = false;
        world.goals = true;
        world.fov = LENS_2008;
        world.step(&robot);
        start_behavior(&robot, Box::new(SearchBall::new()));
        let mut track = Vec::new();
        for _ in 0..(20.0 / behavior_harness::FRAME_S) as usize {
            world.step(&robot);
            common::advance(behavior_harness::FRAME_S).await;
            track.push(world.pose);
        }
        eprintln!("{:?}", track.iter().step_by(12).collect::<Vec<_>>());
        assert!(reports(&robot, Level::Behavior).is_empty(), "still searching");
        // It went to its own goal, by the goals it saw (it has no pose), and stopped before it.
        let own_goal = FieldPosition::new(-3.0, 0.0);
        let stop = csbp::actors::params::PlanningParams::default().behavior.search_ball.own_goal_stop_distance;
        let distance = world.pose.position.distance(own_goal);
        assert!((distance - stop).abs() < 0.4, "{stop} m before the own goal: {distance:.2} m, {:?}", world.pose);
        // The ball rolls in before it: found.
        world.ball = FieldPosition::new(-1.0, 0.4);
        let done = world.run_until(&robot, 20.0, |r| !reports(r, Level::Behavior).is_empty()).await;
        assert!(done, "the search ended");
        let report = reports(&robot, Level::Behavior).last().map(|(_, r)| *r);
        assert_eq!(report, Some(Report::new(Status::Success)), "the ball was found");
    });
}

#[test]
fn the_2008_search_without_any_goal_in_view_is_disoriented() {
    run_paused(|| async {
        let robot = robot_of(Generation::Gen2008);
        let mut world = Kinematics::new(Pose::new(0.0, 0.0, 0.0), FieldPosition::new(-5.0, 5.0));
        world.localised = false;
        world.goals = false;
        world.fov = LENS_2008;
        world.step(&robot);
        start_behavior(&robot, Box::new(SearchBall::new()));
        let done = world.run_until(&robot, 30.0, |r| !reports(r, Level::Behavior).is_empty()).await;
        assert!(done, "the search ended");
        let report = reports(&robot, Level::Behavior).last().map(|(_, r)| *r);
        assert_eq!(report, Some(Report::with(Status::Failure, Detail::Disoriented)));
        // It turned on the spot looking for a goal, it did not wander off.
        assert!(world.pose.position.distance(FieldPosition::new(0.0, 0.0)) < 0.1, "{:?}", world.pose);
    });
}
