//! Rendering on several threads: a frame's rows are cast, blurred and exposed in bands on
//! scoped threads, and the bytes and labels are the same for any thread count; a rendered match
//! (its frames rendered by helper threads while it goes on) plays the same (same event log hash)
//! on one, two and three render threads; the count is a validated key; a pushed robot keeps
//! receiving frames while it lies.

use csbp::clock::Timestamp;
use csbp::sim::config::SimConfig;
use csbp::sim::perception_mode::PerceptionMode;
use csbp::sim::render::Renderer;
use csbp::simulated_match::play::{play, MatchSetup};
use csbp::vocabulary::robot::Generation;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::common::matches::{quick_sim, team};
use crate::common::render_views::scenes;

#[test]
fn frames_and_labels_are_the_same_on_one_two_and_three_threads() {
    let base = SimConfig::defaults().unwrap();
    for (generation, width, height) in [(Generation::Gen2009, 320, 240), (Generation::Gen2008, 160, 120)] {
        let shots = |threads: u32| {
            let mut sim = base.clone();
            sim.render.threads = threads;
            let renderer = Renderer::with_resolution(generation, &sim, width, height).unwrap();
            let mut noise = ChaCha8Rng::seed_from_u64(5);
            let frames: Vec<_> = scenes(&sim, 12)
                .iter()
                .map(|(scene, view, lighting)| {
                    let rendered = renderer.render(scene, view, lighting, Timestamp::ZERO, &mut noise).unwrap();
                    let alone = renderer.render_frame(scene, view, lighting, Timestamp::ZERO, &mut noise).unwrap();
                    (rendered, alone)
                })
                .collect();
            (frames, noise.gen::<u64>())
        };
        let one = shots(1);
        // The scenes show something: not every frame is the same picture.
        assert_ne!(one.0[0].0.frame.image.bytes(), one.0[1].0.frame.image.bytes());
        for threads in [2, 3] {
            let many = shots(threads);
            assert!(one == many, "{generation:?} {width}x{height}: {threads} threads render other bytes than one");
        }
    }
}

fn rendered_match(threads: u32) -> MatchSetup {
    let mut sim = quick_sim(30.0);
    sim.perception.mode = PerceptionMode::Rendered;
    sim.render.threads = threads;
    MatchSetup {
        home: team("naive", &[1, 2]),
        away: team("wing_supporter", &[1]),
        sim,
        seed: 4,
        faults: Vec::new(),
        limit: Some(std::time::Duration::from_secs(12)),
        log_file: None,
        vision_file: None,
        keep_events: false,
    }
}

#[test]
fn a_rendered_match_plays_the_same_on_one_two_and_three_render_threads() {
    let one = play(&rendered_match(1)).unwrap();
    for threads in [2, 3] {
        let many = play(&rendered_match(threads)).unwrap();
        assert_eq!(one.result.log_hash, many.result.log_hash, "{threads} render threads");
    }
}

#[test]
fn the_render_thread_count_is_a_validated_key() {
    assert!(SimConfig::with_overrides("[render]\nthreads = 2\n").is_ok());
    let error = SimConfig::with_overrides("[render]\nthreads = 0\n").unwrap_err().to_string();
    assert!(error.contains("render.threads"), "{error}");
}

#[test]
fn a_pushed_robot_keeps_receiving_camera_frames_while_it_lies() {
    // Robot 1 of the home team is pushed over at 27 s, in play; robot 2 stays up. Both cameras
    // run the whole match: the lying robot's frames show the floor or the ceiling, but they come.
    let mut setup = rendered_match(2);
    setup.faults = vec![csbp::sim::faults::FaultSpec::parse("push:home:1@27").unwrap()];
    setup.limit = Some(std::time::Duration::from_secs(34));
    let outcome = play(&setup).unwrap();
    let robots = &outcome.result.robots;
    let home = robots.first().map(|r| r.team).unwrap();
    let robot = |number| robots.iter().find(|r| r.team == home && r.number == number).unwrap();
    let (pushed, upright) = (robot(1), robot(2));
    assert!(pushed.down_max_seconds > 1.0, "the pushed robot lay {} s", pushed.down_max_seconds);
    assert!(upright.frames > 100, "{} frames", upright.frames);
    assert!(
        pushed.frames + 1 >= upright.frames,
        "the pushed robot got {} frames, its teammate {} (it lay {:.1} s)",
        pushed.frames,
        upright.frames,
        pushed.down_max_seconds
    );
}
