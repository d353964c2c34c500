//! R-BEH-5: Dribble's two sub-scenarios. A robot directly in front of the dribbler switches it
//! to ortho-dribbling (the ball pushed sideways, away from the robot; OrthoDribble on the id
//! path); once the way ahead is clear it dribbles frontally again. The 2008 robots cannot
//! ortho-dribble: they keep r = 0 and push on into the robot.

use crate::behavior_harness;
use crate::common;

use behavior_harness::{behavior_ids, motions_started, set_game, start_behavior, Kinematics, FRAME_S};
use common::{advance, identity, run_paused, TestRobot};
use csbp::actors::behavior::Dribble;
use csbp::actors::params::PlanningParams;
use csbp::vocabulary::body::{BodyCommand, Side};
use csbp::vocabulary::ids::{BehaviorId, MotionId};
use csbp::vocabulary::robot::Generation;
use csbp::world::{BodyPosition, FieldPosition, GamePhase, Pose};

/// Dribbles from (−1.5, 0) towards the opponent goal for `seconds`, the ball at the feet, with a
/// robot standing at `obstacle`. Returns the robot and its kinematic world.
async fn dribble_into(generation: Generation, obstacle: FieldPosition, seconds: f64) -> (TestRobot, Kinematics) {
    let mut me = identity(1);
    me.generation = generation;
    let robot = TestRobot::new(me);
    set_game(&robot, GamePhase::Playing);
    let params = PlanningParams::default();
    let at_feet = params.behavior.kick.fallback_foot_x + params.behavior.dribble.ball_ahead_of_feet;
    let mut world = Kinematics::new(Pose::new(-1.5, 0.0, 0.0), FieldPosition::new(-1.5 + at_feet, 0.0));
    world.others = vec![obstacle];
    world.step(&robot);
    start_behavior(&robot, Box::new(Dribble::new(0.0)));
    for _ in 0..(seconds / FRAME_S) as usize {
        world.ball = world.pose.to_field(BodyPosition::new(at_feet, 0.0));
        world.step(&robot);
        advance(FRAME_S).await;
    }
    (robot, world)
}

#[test]
fn a_robot_directly_ahead_switches_to_ortho_dribble_away_from_it_and_back_to_frontal_once_clear() {
    run_paused(|| async {
        // The robot in the way stands a little left of the dribbling line.
        let obstacle = FieldPosition::new(-0.9, 0.05);
        let (robot, world) = dribble_into(Generation::Gen2009, obstacle, 10.0).await;
        let ids = behavior_ids(&robot);
        assert_eq!(
            ids,
            [BehaviorId::Dribble, BehaviorId::OrthoDribble, BehaviorId::Dribble],
            "frontal, ortho while the robot is ahead, frontal again"
        );
        let motions = motions_started(&robot);
        let ortho = motions.iter().position(|m| *m == MotionId::OrthoDribble(Side::Right));
        assert!(ortho.is_some(), "the ball is pushed to the right, away from the robot on the left: {motions:?}");
        assert!(
            motions[ortho.unwrap_or(0)..].contains(&MotionId::Walk),
            "the frontal dribble walks again after the ortho-dribble: {motions:?}"
        );
        // It went round the robot: right of it, then on past it towards the goal.
        assert!(world.pose.position.x > obstacle.x + 0.3, "dribbled on past the robot: {:?}", world.pose);
        assert!(world.pose.position.y < obstacle.y - 0.2, "passed it on the right: {:?}", world.pose);
    });
}

#[test]
fn a_2008_robot_keeps_pushing_straight_into_a_robot_ahead_without_ortho_dribble() {
    run_paused(|| async {
        let obstacle = FieldPosition::new(-0.9, 0.05);
        let (robot, _) = dribble_into(Generation::Gen2008, obstacle, 4.0).await;
        assert_eq!(behavior_ids(&robot), [BehaviorId::Dribble], "no ortho-dribble on a 2008 robot");
        assert!(!motions_started(&robot).iter().any(|m| matches!(m, MotionId::OrthoDribble(_))));
        // With the robot ahead: r = 0 and still forward (push until the ball rolls free).
        let pushes: Vec<_> = robot
            .body_commands()
            .into_iter()
            .filter_map(|c| match c {
                BodyCommand::Walk(w) => Some(w),
                _ => None,
            })
            .collect();
        let last = pushes.last().copied().unwrap_or_default();
        assert!(last.forward > 0.05, "pushing forward: {last:?}");
        assert!(last.rotation.abs() < 1e-9, "no turning while pushing: {last:?}");
    });
}
