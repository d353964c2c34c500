//! Six bodies walking through the real hardware layer (headless world, no planning): they move
//! by the forward kinematics of their servos, the run is deterministic per seed.

use csbp::clock::Clock;
use csbp::sim::config::SimConfig;
use csbp::sim::headless::Headless;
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
