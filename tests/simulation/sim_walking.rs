//! Six bodies walking through the real hardware layer (headless world, no planning): they move
//! by the forward kinematics of their servos, the run is deterministic per seed, and a body
//! walking into a goal post or a goal's net stops at it.

use csbp::clock::Clock;
use csbp::sim::config::SimConfig;
use csbp::sim::field::{AbsolutePose, AbsolutePosition};
use csbp::sim::headless::Headless;
use csbp::vocabulary::body::{BodyCommand, BodyPort, WalkRequest};
use csbp::vocabulary::robot::Generation;

fn world(seed: u64) -> Headless {
    let config = SimConfig::defaults().unwrap_or_else(|e| panic!("{e}"));
    Headless::walking(config, seed, Generation::Gen2009, Clock::start()).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn six_bodies_walk_by_their_servos_for_sixty_seconds() {
    let mut h = world(1);
    let start: Vec<_> = h.world.robots.iter().map(|r| r.body.pose.position).collect();
    h.run_for(60.0);
    let result = h.world.result();
    for (robot, from) in h.world.robots.iter().zip(&start) {
        let moved = robot.body.pose.position.distance(*from);
        assert!(
            robot.body.distance_walked > 1.0,
            "robot {} walked only {} m",
            robot.identity.number,
            robot.body.distance_walked
        );
        assert!(
            moved > 0.05 || robot.body.distance_walked > 2.0,
            "robot {} did not get anywhere",
            robot.identity.number
        );
    }
    assert!(result.network.delivered > 1000, "packets delivered: {:?}", result.network);
    assert!(h.recorders.iter().all(|r| r.0.borrow().frame_count >= 700), "12 fps for 60 s");
    println!("{result:#?}");
}

#[test]
fn same_seed_same_hash_other_seed_other_hash() {
    let run = |seed| {
        let mut h = world(seed);
        h.run_for(10.0);
        h.world.result().log_hash
    };
    let a = run(7);
    assert_eq!(a, run(7));
    assert_ne!(a, run(8));
}

/// Puts robot 0 at `pose`, walking straight ahead, and runs `seconds`, calling `each` with its
/// position after every tick.
fn walk_into(pose: AbsolutePose, seconds: f64, mut each: impl FnMut(AbsolutePosition)) -> Headless {
    let mut h = world(3);
    h.world.robots[0].body.pose = pose;
    h.ports[0].command(BodyCommand::Walk(WalkRequest { forward: 1.0, sideways: 0.0, rotation: 0.0, inertia: 0.0 }));
    for _ in 0..(seconds * 1000.0 / h.world.tick_ms() as f64) as u64 {
        h.run_for(h.world.tick_ms() as f64 / 1000.0);
        each(h.world.robots[0].body.pose.position);
    }
    h
}

#[test]
fn a_robot_walking_into_a_goal_post_stops_at_it_and_one_in_the_goal_stops_at_the_net() {
    let config = SimConfig::defaults().unwrap();
    let (robot, post) = (config.physics.robot_radius, config.field.post_radius);
    let h = world(3);
    let goal = h.world.field.goals[0];
    let left_post = goal.left_post;
    // Straight at the left post of the goal at +x, from 0.6 m in front of it.
    let start = AbsolutePose::new(left_post.x - 0.6, left_post.y, 0.0);
    let mut closest = f64::MAX;
    // (Pressing on a round post, it may glance off to one side and walk on.)
    walk_into(start, 15.0, |at| closest = closest.min(at.distance(left_post)));
    assert!(closest >= robot + post - 1e-6, "the footprint entered the post: {closest:.3} m from its centre");
    assert!(closest < robot + post + 0.01, "it walked up to the post: {closest:.3} m from its centre");

    // From the goal mouth's centre straight at the back net.
    let start = AbsolutePose::new(goal.centre.x - 0.05, goal.centre.y, 0.0);
    let mut deepest = f64::MIN;
    walk_into(start, 15.0, |at| deepest = deepest.max(at.x));
    assert!(deepest <= goal.back_x - robot + 1e-6, "through the net: x {deepest:.3}, the net at {:.3}", goal.back_x);
    assert!(deepest > goal.back_x - robot - 0.05, "it walked up to the net: x {deepest:.3}");
}
