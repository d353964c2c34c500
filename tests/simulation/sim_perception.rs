//! The camera model: the ball only inside the field of view and the range and not behind a
//! robot; the 2008 and 2009 profiles differ as specified (rate, lens, localisation).

use csbp::clock::Timestamp;
use csbp::sim::config::SimConfig;
use csbp::sim::field::{AbsolutePose, AbsolutePosition, Field};
use csbp::sim::perception::{Camera, HeadAngles, Scene, Viewer};
use csbp::vocabulary::robot::Generation;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn config() -> SimConfig {
    let sure = "[perception.gen2009]\ngoal_detection_probability = 1.0\npole_detection_probability = 1.0\nrobot_detection_probability = 1.0\n\
                [perception.gen2008]\ngoal_detection_probability = 1.0\npole_detection_probability = 1.0\nrobot_detection_probability = 1.0\n";
    SimConfig::with_overrides(sure).unwrap_or_else(|e| panic!("{e}"))
}

/// Does a robot at the origin facing +x, head straight (slightly down), see the ball?
fn sees(generation: Generation, ball: (f64, f64), robots: &[(AbsolutePosition, f64)]) -> bool {
    let config = config();
    let field = Field::new(&config.field);
    let camera = Camera::new(config.perception.camera(generation));
    let viewer =
        Viewer { pose: AbsolutePose::new(0.0, 0.0, 0.0), head: HeadAngles { pan: 0.0, tilt: 0.2 }, feet: None };
    let scene = Scene { field: &field, ball: Some(AbsolutePosition::new(ball.0, ball.1)), ball_radius: 0.04, robots };
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    camera.frame(Timestamp::ZERO, &viewer, &scene, &mut rng).ball.is_some()
}

#[test]
fn the_ball_is_seen_only_inside_fov_and_range() {
    assert!(sees(Generation::Gen2009, (1.0, 0.0), &[]));
    assert!(sees(Generation::Gen2008, (1.0, 0.0), &[]));
    // 60° to the left: inside the 2009 fisheye, outside the 2008 80° lens.
    let side = (1.0 * 60f64.to_radians().cos(), 1.0 * 60f64.to_radians().sin());
    assert!(sees(Generation::Gen2009, side, &[]));
    assert!(!sees(Generation::Gen2008, side, &[]));
    // Behind the robot: nobody sees it.
    assert!(!sees(Generation::Gen2009, (-1.0, 0.0), &[]));
    // Beyond the range (4 m for 2009).
    assert!(!sees(Generation::Gen2009, (4.5, 0.0), &[]));
}

#[test]
fn a_robot_in_between_hides_the_ball() {
    let blocker = [(AbsolutePosition::new(1.0, 0.0), 0.11)];
    assert!(!sees(Generation::Gen2009, (2.0, 0.0), &blocker));
    // Beside the line of sight it does not.
    let aside = [(AbsolutePosition::new(1.0, 0.5), 0.11)];
    assert!(sees(Generation::Gen2009, (2.0, 0.0), &aside));
}

#[test]
fn measured_positions_are_noisier_far_away() {
    let config = config();
    let field = Field::new(&config.field);
    let camera = Camera::new(config.perception.camera(Generation::Gen2009));
    let viewer =
        Viewer { pose: AbsolutePose::new(0.0, 0.0, 0.0), head: HeadAngles { pan: 0.0, tilt: 0.2 }, feet: None };
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let mut spread = |x: f64| {
        let scene = Scene { field: &field, ball: Some(AbsolutePosition::new(x, 0.0)), ball_radius: 0.04, robots: &[] };
        let errors: Vec<f64> = (0..400)
            .filter_map(|_| camera.frame(Timestamp::ZERO, &viewer, &scene, &mut rng).ball)
            .map(|s| (s.body.x - x).hypot(s.body.y))
            .collect();
        errors.iter().sum::<f64>() / errors.len() as f64
    };
    let (near, far) = (spread(0.5), spread(3.0));
    assert!(far > 2.0 * near, "near {near}, far {far}");
}

#[test]
fn profiles_differ_in_rate_lens_and_localisation() {
    let mut config = config();
    // The pose model: 2009 frames carry the modelled pose (with the filter, the default, no
    // frame carries one: the robot localises itself).
    config.localisation.pose = csbp::sim::config::PoseSource::Model;
    let (c9, c8) = (config.perception.camera(Generation::Gen2009), config.perception.camera(Generation::Gen2008));
    assert_eq!((c9.fps, c8.fps), (12.0, 8.0));
    assert!(c9.fov_horizontal > 2.9 && (c8.fov_horizontal - 80f64.to_radians()).abs() < 0.01);
    // In a world: 2009 frames carry a localisation, 2008 frames none; 12 vs 8 frames a second.
    // With the filter, 2009 frames carry none either.
    let mut filtered = config.clone();
    filtered.localisation.pose = csbp::sim::config::PoseSource::Filter;
    let mut h = csbp::sim::headless::Headless::walking(filtered, 4, Generation::Gen2009, csbp::clock::Clock::start())
        .unwrap_or_else(|e| panic!("{e}"));
    for r in &h.recorders {
        r.0.borrow_mut().counts_only = false;
    }
    h.run_for(2.0);
    assert!(h.recorders[0].0.borrow().frames.iter().all(|f| f.localisation.is_none()));
    for (generation, fps, localised) in [(Generation::Gen2009, 12, true), (Generation::Gen2008, 8, false)] {
        let mut h = csbp::sim::headless::Headless::walking(config.clone(), 4, generation, csbp::clock::Clock::start())
            .unwrap_or_else(|e| panic!("{e}"));
        for r in &h.recorders {
            r.0.borrow_mut().counts_only = false;
        }
        h.run_for(10.0);
        let recorder = h.recorders[0].0.borrow();
        assert!((recorder.frame_count as i64 - 10 * fps).abs() <= 1, "{generation:?}: {} frames", recorder.frame_count);
        assert!(recorder.frames.iter().all(|f| f.localisation.is_some() == localised));
    }
}

#[test]
fn false_poles_and_robots_come_at_their_rate_in_view_and_range_and_leave_the_rest_alone() {
    // No pole is ever found and no robot is on the field: every pole or robot sighting is false.
    let overrides = "[perception.gen2009]\npole_detection_probability = 0.0\n\
                     pole_false_positive_rate = 0.1\npole_false_range = 3.0\n\
                     robot_false_positive_rate = 0.05\nrobot_false_range = 1.4\n";
    let with_false = SimConfig::with_overrides(overrides).unwrap_or_else(|e| panic!("{e}"));
    let without = SimConfig::with_overrides(
        "[perception.gen2009]\npole_detection_probability = 0.0\npole_false_positive_rate = 0.0\nrobot_false_positive_rate = 0.0\n",
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let field = Field::new(&with_false.field);
    let (camera, plain) = (
        Camera::seeded(with_false.perception.camera(Generation::Gen2009), 5),
        Camera::seeded(without.perception.camera(Generation::Gen2009), 5),
    );
    let viewer =
        Viewer { pose: AbsolutePose::new(0.0, 0.0, 0.3), head: HeadAngles { pan: 0.4, tilt: 0.3 }, feet: None };
    let scene = Scene { field: &field, ball: Some(AbsolutePosition::new(1.0, 0.5)), ball_radius: 0.04, robots: &[] };
    let (mut rng, mut plain_rng) = (ChaCha8Rng::seed_from_u64(3), ChaCha8Rng::seed_from_u64(3));
    let frames = 4000;
    let (mut poles, mut robots) = (Vec::new(), Vec::new());
    for _ in 0..frames {
        let seen = camera.frame(Timestamp::ZERO, &viewer, &scene, &mut rng);
        let plain_seen = plain.frame(Timestamp::ZERO, &viewer, &scene, &mut plain_rng);
        // The false sightings draw from their own streams: everything else is as without them.
        assert_eq!(seen.ball, plain_seen.ball);
        assert_eq!(seen.goals, plain_seen.goals);
        assert!(plain_seen.poles.is_empty() && plain_seen.robots.is_empty());
        for sighting in seen.poles.iter().map(|p| &p.sighting).chain(seen.robots.iter().map(|r| &r.sighting)) {
            // In the image, in front of the head (the fisheye's half opening angle is 1.53 rad).
            assert!(sighting.image.x.abs() <= 1.0 && sighting.image.y.abs() <= 1.0);
            let bearing = sighting.body.y.atan2(sighting.body.x);
            assert!((bearing - 0.4).abs() <= 1.53, "bearing {bearing}");
        }
        poles.extend(seen.poles.iter().map(|p| p.sighting.body.x.hypot(p.sighting.body.y)));
        robots.extend(seen.robots.iter().map(|r| r.sighting.body.x.hypot(r.sighting.body.y)));
    }
    let rate = |n: usize| n as f64 / frames as f64;
    assert!((0.085..=0.105).contains(&rate(poles.len())), "false poles in {} frames of {frames}", poles.len());
    assert!((0.04..=0.06).contains(&rate(robots.len())), "false robots in {} frames of {frames}", robots.len());
    let mean = |d: &[f64]| d.iter().sum::<f64>() / d.len() as f64;
    assert!(poles.iter().all(|d| (0.2..=3.0).contains(d)) && (mean(&poles) - 1.6).abs() < 0.15);
    assert!(robots.iter().all(|d| (0.2..=1.4).contains(d)) && (mean(&robots) - 0.8).abs() < 0.1);
}
