//! Rendering while the match goes on: a running world's cameras queue their shots, render
//! threads (and the world while it waits) render them, and the frames come back in the order of
//! exposure with the bytes rendering on the spot gives, whatever the number of threads; a robot
//! receives a frame at the body cycle after its exposure.

use csbp::clock::{Clock, Timestamp};
use csbp::sim::config::SimConfig;
use csbp::sim::headless::Headless;
use csbp::sim::perception_mode::PerceptionMode;
use csbp::sim::render::WorldCameras;
use csbp::vocabulary::robot::Generation;

fn walking_world(threads: u32) -> Headless {
    let mut config = SimConfig::defaults().unwrap();
    config.render.threads = threads;
    let mut headless = Headless::walking(config, 5, Generation::Gen2009, Clock::start()).unwrap();
    headless.run_for(1.0);
    headless
}

#[test]
fn queued_shots_come_back_in_order_with_the_bytes_of_rendering_on_the_spot() {
    let headless = walking_world(1);
    let world = &headless.world;
    let robots = world.robots.len();
    // On the spot: every robot's frame, then every robot's next one (fresh noise).
    let mut on_the_spot = WorldCameras::new(world).unwrap();
    let expected: Vec<Vec<u8>> = (0..2 * robots)
        .map(|shot| on_the_spot.render(world, shot % robots).unwrap().unwrap().frame.image.bytes().to_vec())
        .collect();
    assert_ne!(expected[0], expected[robots], "a camera's second frame draws new noise");
    for threads in [1u32, 2, 3] {
        let mut world = walking_world(threads).world;
        let mut cameras = WorldCameras::new(&world).unwrap();
        // Both rounds are queued before the first comes back: a robot's next shot must not
        // wait for its last frame to be rendered.
        let first_cycle = cameras.cycle_start();
        (0..robots).for_each(|index| assert!(cameras.expose(&world, index, None)));
        let second_cycle = cameras.cycle_start();
        (0..robots).for_each(|index| assert!(cameras.expose(&world, index, None)));
        assert!(!cameras.expose(&world, robots, None), "no robot {robots}");
        let first = cameras.developed_before(second_cycle);
        assert_eq!(first.len(), robots, "{threads} threads: the first cycle's frames only");
        assert!(cameras.developed_before(first_cycle).is_empty(), "nothing is taken back twice");
        world.ticks += 1;
        let second = cameras.developed_before(cameras.cycle_start());
        let got: Vec<(usize, Vec<u8>)> = first
            .into_iter()
            .chain(second)
            .map(|exposed| (exposed.robot, exposed.frame.unwrap().image.bytes().to_vec()))
            .collect();
        assert_eq!(got.len(), 2 * robots);
        for (shot, ((robot, bytes), expected)) in got.iter().zip(&expected).enumerate() {
            assert_eq!(*robot, shot % robots, "{threads} threads: shot {shot} came back out of order");
            assert!(bytes == expected, "{threads} threads: shot {shot} (robot {robot}) has other bytes");
        }
    }
}

#[test]
fn a_robot_receives_each_frame_at_the_body_cycle_after_its_exposure() {
    let mut config = SimConfig::defaults().unwrap();
    config.perception.mode = PerceptionMode::Rendered;
    let mut headless = Headless::walking(config, 5, Generation::Gen2009, Clock::start()).unwrap();
    for recorder in &headless.recorders {
        recorder.0.borrow_mut().counts_only = false;
    }
    let cycle = headless.world.tick_ms();
    let mut delivered = 0;
    for _ in 0..60 {
        let now = headless.world.now_ms();
        let before: Vec<usize> = headless.recorders.iter().map(|r| r.0.borrow().images.len()).collect();
        headless.world.run_ticks(1);
        for (recorder, before) in headless.recorders.iter().zip(before) {
            for image in recorder.0.borrow().images.iter().skip(before) {
                assert_eq!(image.frame.exposure, Timestamp::from_millis(now - cycle), "delivered at {now} ms");
                delivered += 1;
            }
        }
    }
    // Six robots at 12 fps for 1.2 s, less the frames still on their way.
    assert!(delivered >= 6 * 13, "{delivered} frames delivered");
}
