//! R-BEH-10: the motor schema in the behaviors that walk near the ball — Kick's repositioning,
//! frontal Dribble and SupportFront. A robot standing between the walker and its target bends
//! the path: the walker passes it further away than the same behavior with the schema's
//! obstacle weight at zero, which walks the straight line past it.

use crate::behavior_harness;
use crate::common;

use behavior_harness::{reports, set_game, start_behavior, Kinematics, FRAME_S};
use common::{advance, identity, TestRobot};
use csbp::actors::behavior::{Dribble, Kick, SupportFront};
use csbp::actors::levels::Behavior;
use csbp::actors::params::PlanningParams;
use csbp::actors::scenario::Scenario;
use csbp::vocabulary::ids::Level;
use csbp::world::{BodyPosition, FieldPosition, GamePhase, Pose};

/// One situation: where the robot starts, the ball, the robot in the way, and whether the ball
/// stays at the walker's feet (a dribbled ball).
struct Situation {
    start: Pose,
    ball: FieldPosition,
    obstacle: FieldPosition,
    dribbled: bool,
    seconds: f64,
    /// How close the straight path passes the obstacle, at most.
    straight_below: f64,
}

/// Runs `behavior` in `situation` and returns the closest the walker came to the obstacle.
async fn closest_pass(behavior: Box<dyn Scenario<Behavior>>, situation: &Situation, schema_on: bool) -> f64 {
    let mut params = PlanningParams::default();
    if !schema_on {
        params.behavior.motor_schema.obstacle_weight = 0.0;
    }
    let clock = csbp::clock::Clock::start();
    let robot = TestRobot::with(identity(2), params.clone(), csbp::log::EventLog::in_memory(), clock, 1);
    set_game(&robot, GamePhase::Playing);
    let mut world = Kinematics::new(situation.start, situation.ball);
    world.others = vec![situation.obstacle];
    // The dribbled ball lies where the feet push it: centred before the feet.
    let at_feet = params.behavior.kick.fallback_foot_x + params.behavior.dribble.ball_ahead_of_feet;
    world.step(&robot);
    start_behavior(&robot, behavior);
    let mut closest = f64::INFINITY;
    for _ in 0..(situation.seconds / FRAME_S) as usize {
        if situation.dribbled {
            world.ball = world.pose.to_field(BodyPosition::new(at_feet, 0.0));
        }
        world.step(&robot);
        advance(FRAME_S).await;
        closest = closest.min(world.pose.position.distance(situation.obstacle));
        if !reports(&robot, Level::Behavior).is_empty() {
            break;
        }
    }
    closest
}

async fn assert_bends(name: &str, make: fn() -> Box<dyn Scenario<Behavior>>, situation: Situation) {
    let straight = closest_pass(make(), &situation, false).await;
    let bent = closest_pass(make(), &situation, true).await;
    assert!(
        straight < situation.straight_below,
        "{name}: without the schema the path runs past the obstacle ({straight:.3} m)"
    );
    assert!(bent > straight + 0.08, "{name}: the schema keeps it away: {bent:.3} m vs {straight:.3} m straight");
}

#[test]
fn a_robot_in_the_way_bends_the_kick_repositioning_the_dribble_and_the_support_front_walk() {
    common::run_paused(|| async {
        // Kick: the ball 0.5 m ahead, a robot half-way, a little to the left of the line.
        assert_bends(
            "Kick",
            || Box::new(Kick::new()),
            Situation {
                start: Pose::new(0.0, 0.0, 0.0),
                ball: FieldPosition::new(0.5, 0.0),
                obstacle: FieldPosition::new(0.3, 0.06),
                dribbled: false,
                seconds: 8.0,
                straight_below: 0.1,
            },
        )
        .await;
        // Dribble: towards the goal along the centre line; a robot beside the path, not
        // directly ahead (that one would start the ortho-dribble).
        assert_bends(
            "Dribble",
            || Box::new(Dribble::new(0.0)),
            Situation {
                start: Pose::new(-1.5, 0.0, 0.0),
                ball: FieldPosition::new(-1.4, 0.0),
                obstacle: FieldPosition::new(-0.6, 0.25),
                dribbled: true,
                seconds: 8.0,
                straight_below: 0.27,
            },
        )
        .await;
        // SupportFront: from the side to the front of the ball; a robot on the straight line.
        assert_bends(
            "SupportFront",
            || Box::new(SupportFront::new()),
            Situation {
                start: Pose::new(-0.5, -1.0, 0.0),
                ball: FieldPosition::new(0.5, 0.0),
                obstacle: FieldPosition::new(0.25, -0.5),
                dribbled: false,
                seconds: 10.0,
                straight_below: 0.1,
            },
        )
        .await;
    });
}
