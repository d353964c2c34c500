//! Rendering while the match goes on: a running world's cameras queue their shots, render
//! threads (and the world while it waits) render them, and the frames come back in the order of
//! exposure with the bytes rendering on the spot gives, whatever the number of threads; a robot
//! receives a frame the configured number of body cycles after its exposure.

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

/// The frame times of what each robot received in `ticks` body cycles, with the body cycle
/// each arrived at: rendered images in mode `rendered`, percepts in mode `model`.
fn deliveries(mode: PerceptionMode, delivery_cycles: u32, ticks: u64) -> Vec<(u64, Timestamp)> {
    let mut config = SimConfig::defaults().unwrap();
    config.perception.mode = mode;
    config.perception.delivery_cycles = delivery_cycles;
    let mut headless = Headless::walking(config, 5, Generation::Gen2009, Clock::start()).unwrap();
    for recorder in &headless.recorders {
        recorder.0.borrow_mut().counts_only = false;
    }
    let mut delivered = Vec::new();
    for _ in 0..ticks {
        let now = headless.world.now_ms();
        let before: Vec<(usize, usize)> =
            headless.recorders.iter().map(|r| (r.0.borrow().images.len(), r.0.borrow().frames.len())).collect();
        headless.world.run_ticks(1);
        for (recorder, (images, frames)) in headless.recorders.iter().zip(before) {
            let recorder = recorder.0.borrow();
            delivered.extend(recorder.images.iter().skip(images).map(|image| (now, image.frame.exposure)));
            delivered.extend(recorder.frames.iter().skip(frames).map(|percepts| (now, percepts.frame_time)));
        }
    }
    delivered
}

#[test]
fn a_robot_receives_each_frame_the_configured_body_cycles_after_its_exposure() {
    let cycle = 1000 / u64::from(SimConfig::defaults().unwrap().physics.body_cycle_hz);
    for mode in [PerceptionMode::Rendered, PerceptionMode::Model] {
        for delivery_cycles in [1u32, 2, 3] {
            let delivered = deliveries(mode, delivery_cycles, 60);
            for &(at, exposed) in &delivered {
                let expected = Timestamp::from_millis(at - u64::from(delivery_cycles) * cycle);
                assert_eq!(exposed, expected, "{mode:?}, {delivery_cycles} cycles: delivered at {at} ms");
            }
            // Six robots at 12 fps for 1.2 s, less the frames still on their way.
            let count = delivered.len();
            assert!(count >= 6 * 12, "{mode:?}, {delivery_cycles} cycles: {count} frames delivered");
        }
    }
}

#[test]
fn the_delivery_delay_is_a_validated_key() {
    assert!(SimConfig::with_overrides("[perception]\ndelivery_cycles = 3\n").is_ok());
    for bad in ["0", "11"] {
        let error = SimConfig::with_overrides(&format!("[perception]\ndelivery_cycles = {bad}\n")).unwrap_err();
        assert!(error.to_string().contains("perception.delivery_cycles"), "{error}");
    }
}
