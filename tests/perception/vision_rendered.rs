//! The vision on frames of the simulated camera with known truth, through the shipped colour
//! table of robot 1 (calibrated on other rendered scenes): the ball at 0.3, 1, 2 and 4 m, at
//! the fisheye's border, half hidden behind a robot, under motion blur and under a lighting
//! change; goals, their posts and the two poles seen from known places; the line crossings (L, T,
//! X) of five views where the map has them, and none where it has none over 80 seeded views.
//!
//! Error bounds (2009 fisheye): ball distance within 6 % up to 2 m and 15 % at 4 m (at 640×480;
//! 320×240 up to 2 m), bearing within 0.03 rad; goals within 0.3 m and 0.05 rad; poles within
//! 0.3 m and 0.04 rad.

use csbp::bench::rendered_scenes::{ball_scene, TruthScene};
use csbp::hw::camera::HeadJoints;
use csbp::sim::config::SimConfig;
use csbp::sim::field::{AbsolutePose, Field};
use csbp::sim::render::{CameraMotion, CameraView, Lighting, RenderScene, Renderer};
use csbp::vision::{table_file, Detections, Vision, VisionConfig};
use csbp::vocabulary::robot::Generation;
use csbp::world::percepts::GoalColour;
use csbp::world::{BodyPosition, Percepts};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn setup(width: u32, height: u32) -> (Renderer, Vision) {
    let sim = SimConfig::defaults().unwrap();
    let renderer = Renderer::with_resolution(Generation::Gen2009, &sim, width, height).unwrap();
    let config = VisionConfig::shipped().unwrap();
    let table = table_file::load(&config.colour_table_file(Generation::Gen2009, 1)).unwrap();
    let vision = Vision::new(config, table, *renderer.lens(), renderer.mount());
    (renderer, vision)
}

fn errors(found: BodyPosition, x: f64, y: f64) -> (f64, f64) {
    let distance = (found.x.hypot(found.y) - x.hypot(y)).abs();
    let bearing = csbp::world::geometry::normalize_angle(found.y.atan2(found.x) - y.atan2(x)).abs();
    (distance, bearing)
}

fn see(vision: &Vision, scene: &TruthScene) -> (Percepts, Detections) {
    vision.see(&scene.rendered.frame).unwrap()
}

const LOOK: HeadJoints = HeadJoints { pan: 0.0, tilt: 0.4 };

fn ball(
    renderer: &Renderer,
    at: (f64, f64),
    robots: &[(f64, f64)],
    head: HeadJoints,
    lighting: Lighting,
    motion: CameraMotion,
    seed: u64,
) -> TruthScene {
    ball_scene(renderer, Some(at), robots, head, &lighting, motion, &mut ChaCha8Rng::seed_from_u64(seed)).unwrap()
}

#[test]
fn the_rendered_ball_is_found_from_0_3_to_4_metres_within_the_stated_bounds() {
    for (width, height) in [(640, 480), (320, 240)] {
        let (renderer, vision) = setup(width, height);
        for (distance, bound) in [(0.3, 0.06), (1.0, 0.06), (2.0, 0.06), (4.0, 0.15)] {
            if width == 320 && distance >= 4.0 {
                continue; // two pixels across: not promised at 320×240
            }
            for (seed, side) in [(1, 0.05), (2, -0.15)] {
                let at = (distance, distance * side);
                let scene = ball(&renderer, at, &[], LOOK, Lighting::NEUTRAL, CameraMotion::default(), seed);
                let (percepts, detections) = see(&vision, &scene);
                let found = percepts.ball.unwrap_or_else(|| panic!("{width}: no ball at {at:?}: {detections:?}"));
                let (d, b) = errors(found.body, at.0, at.1);
                assert!(d < bound * distance, "{width}: ball at {at:?} found at {:?}: {d:.3} m off", found.body);
                assert!(b < 0.03, "{width}: ball at {at:?}: bearing {b:.3} rad off");
            }
        }
    }
}

#[test]
fn the_rendered_ball_at_the_fisheye_border_and_half_hidden_behind_a_robot() {
    let (renderer, vision) = setup(640, 480);
    let bearing = 80f64.to_radians();
    let at = (1.0 * bearing.cos(), 1.0 * bearing.sin());
    let scene = ball(&renderer, at, &[], LOOK, Lighting::NEUTRAL, CameraMotion::default(), 3);
    let (percepts, detections) = see(&vision, &scene);
    let found = percepts.ball.unwrap_or_else(|| panic!("no ball at the border: {detections:?}"));
    assert!(found.image.x < -0.7, "{:?}", found.image);
    let (d, b) = errors(found.body, at.0, at.1);
    assert!(d < 0.1 && b < 0.05, "border: {:?}: {d:.3} m, {b:.3} rad", found.body);

    // A robot 0.6 m ahead hides about half of the ball 1.2 m ahead.
    let at = (1.2, -0.12);
    let scene = ball(&renderer, at, &[(0.6, 0.05)], LOOK, Lighting::NEUTRAL, CameraMotion::default(), 4);
    let hidden = scene.rendered.labels.count(csbp::sim::render::SceneObject::Ball);
    let alone = ball(&renderer, at, &[], LOOK, Lighting::NEUTRAL, CameraMotion::default(), 4);
    let whole = alone.rendered.labels.count(csbp::sim::render::SceneObject::Ball);
    assert!(hidden * 10 < whole * 8 && hidden * 10 > whole * 2, "{hidden} of {whole} pixels");
    let (percepts, detections) = see(&vision, &scene);
    let found = percepts.ball.unwrap_or_else(|| panic!("no half-hidden ball: {detections:?}"));
    let (d, b) = errors(found.body, at.0, at.1);
    assert!(d < 0.12 && b < 0.04, "hidden: {:?}: {d:.3} m, {b:.3} rad", found.body);
    assert_eq!(percepts.robots.len(), 1, "{:?}", detections.robots);
    let robot = percepts.robots[0].sighting.body;
    let (d, b) = errors(robot, 0.6, 0.05);
    assert!(d < 0.12 && b < 0.06, "robot: {robot:?}");
}

#[test]
fn the_rendered_ball_under_motion_blur_and_a_lighting_change() {
    let (renderer, vision) = setup(320, 240);
    let at = (1.0, 0.2);
    // The head panning at 2 rad/s during the 20 ms exposure: 0.04 rad of blur.
    let blurred =
        ball(&renderer, at, &[], LOOK, Lighting::NEUTRAL, CameraMotion { pan_rate: 2.0, ..CameraMotion::default() }, 5);
    let sharp = ball(&renderer, at, &[], LOOK, Lighting::NEUTRAL, CameraMotion::default(), 5);
    assert_ne!(blurred.rendered.frame.image, sharp.rendered.frame.image);
    let (percepts, detections) = see(&vision, &blurred);
    let found = percepts.ball.unwrap_or_else(|| panic!("no blurred ball: {detections:?}"));
    let (d, b) = errors(found.body, at.0, at.1);
    assert!(d < 0.1 && b < 0.05, "blur: {:?}: {d:.3} m, {b:.3} rad", found.body);
    for lighting in
        [Lighting { gain: 0.8, u_shift: 8.0, v_shift: -8.0 }, Lighting { gain: 1.2, u_shift: -8.0, v_shift: 8.0 }]
    {
        let scene = ball(&renderer, at, &[], LOOK, lighting, CameraMotion::default(), 6);
        let (percepts, detections) = see(&vision, &scene);
        let found = percepts.ball.unwrap_or_else(|| panic!("{lighting:?}: no ball: {detections:?}"));
        let (d, b) = errors(found.body, at.0, at.1);
        assert!(d < 0.06 && b < 0.03, "{lighting:?}: {:?}: {d:.3} m, {b:.3} rad", found.body);
    }
}

/// What a robot at `body` sees of the field with no ball and no other robot.
fn field_view(renderer: &Renderer, vision: &Vision, body: AbsolutePose, head: HeadJoints) -> (Percepts, Detections) {
    let view = CameraView { body, head, ..CameraView::default() };
    let scene = RenderScene::default();
    let frame = renderer
        .render(&scene, &view, &Lighting::NEUTRAL, csbp::clock::Timestamp::ZERO, &mut ChaCha8Rng::seed_from_u64(9))
        .unwrap();
    vision.see(&frame.frame).unwrap()
}

#[test]
fn rendered_goals_their_posts_and_the_two_poles() {
    let (renderer, vision) = setup(640, 480);
    let field = Field::new(&SimConfig::defaults().unwrap().field);
    // 2.5 m in front of the yellow goal, looking at it.
    let body = AbsolutePose::new(0.5, 0.3, 0.0);
    let (percepts, detections) = field_view(&renderer, &vision, body, HeadJoints { pan: 0.0, tilt: 0.2 });
    let yellow = field.goals.iter().find(|g| g.colour == GoalColour::Yellow).unwrap();
    let truth = body.absolute_to_body(yellow.centre);
    let goal = percepts
        .goals
        .iter()
        .find(|g| g.colour == GoalColour::Yellow)
        .unwrap_or_else(|| panic!("no yellow goal: {detections:?}"));
    let (d, b) = errors(goal.sighting.body, truth.0, truth.1);
    assert!(d < 0.3 && b < 0.05, "goal {:?} vs {truth:?}: {d:.3} m, {b:.3} rad", goal.sighting.body);
    let left = body.absolute_to_body(yellow.left_post);
    let right = body.absolute_to_body(yellow.right_post);
    let detected = detections.goals.iter().find(|g| g.colour == GoalColour::Yellow).unwrap();
    for (post, truth) in [(detected.left.body, left), (detected.right.body, right)] {
        let (d, b) = errors(post, truth.0, truth.1);
        assert!(d < 0.3 && b < 0.05, "post {post:?} vs {truth:?}");
    }

    // On the half-way line's extension, both poles in view to the left and right.
    let body = AbsolutePose::new(-0.8, 0.0, 0.0);
    for (pan, colour) in [(1.1, GoalColour::Yellow), (-1.1, GoalColour::Blue)] {
        let (percepts, detections) = field_view(&renderer, &vision, body, HeadJoints { pan, tilt: 0.2 });
        let truth = body.absolute_to_body(field.poles.iter().find(|p| p.0 == colour).unwrap().1);
        let pole = percepts
            .poles
            .iter()
            .find(|p| p.colour == colour)
            .unwrap_or_else(|| panic!("no {colour:?} pole at pan {pan}: {detections:?}"));
        let (d, b) = errors(pole.sighting.body, truth.0, truth.1);
        assert!(d < 0.3 && b < 0.04, "{colour:?} pole {:?} vs {truth:?}: {d:.3} m, {b:.3} rad", pole.sighting.body);
        assert!(percepts.poles.iter().all(|p| p.colour == colour), "{:?}", percepts.poles);
    }
}

#[test]
fn rendered_line_crossings_are_found_where_the_map_has_them_and_of_a_kind_they_could_be() {
    use csbp::localisation::crossing_measurement::map_crossings;
    use csbp::world::percepts::CrossingKind;
    let (renderer, vision) = setup(640, 480);
    let map = map_crossings(&csbp::localisation::LocalisationParams::defaults().unwrap().map);
    // (x, y, heading, the crossings that view must find: kind and place on the field)
    type Expected = &'static [(CrossingKind, f64, f64)];
    let views: [(f64, f64, f64, Expected); 5] = [
        (0.0, -1.0, -std::f64::consts::FRAC_PI_2, &[(CrossingKind::Junction, 0.0, -2.0)]),
        (2.0, -0.8, -0.6, &[(CrossingKind::Corner, 2.4, -1.5), (CrossingKind::Junction, 3.0, -1.5)]),
        (-2.0, 1.0, 2.6, &[(CrossingKind::Corner, -2.4, 1.5), (CrossingKind::Corner, -3.0, 2.0)]),
        (-1.5, -0.5, std::f64::consts::PI, &[(CrossingKind::Junction, -3.0, -1.5)]),
        (0.5, 0.3, 0.0, &[]),
    ];
    let mut found_count = 0;
    for (x, y, heading, expected) in views {
        let body = AbsolutePose::new(x, y, heading);
        let (percepts, detections) = field_view(&renderer, &vision, body, HeadJoints { pan: 0.0, tilt: 0.4 });
        assert_eq!(percepts.marks.crossings.len(), detections.crossings.len(), "every crossing is a percept");
        let (sin, cos) = heading.sin_cos();
        let on_field: Vec<(CrossingKind, f64, f64)> = detections
            .crossings
            .iter()
            .map(|c| (c.kind, x + cos * c.body.x - sin * c.body.y, y + sin * c.body.x + cos * c.body.y))
            .collect();
        for &(kind, cx, cy) in &on_field {
            let explained = map.iter().any(|m| kind.could_be(m.kind) && (m.at.x - cx).hypot(m.at.y - cy) < 0.1);
            assert!(explained, "from ({x}, {y}, {heading}): a {kind:?} at ({cx:.2}, {cy:.2}) the map does not have");
        }
        for &(kind, ex, ey) in expected {
            let seen = on_field.iter().any(|&(k, cx, cy)| k == kind && (ex - cx).hypot(ey - cy) < 0.1);
            assert!(seen, "from ({x}, {y}, {heading}): no {kind:?} at ({ex}, {ey}): {on_field:?}");
        }
        found_count += on_field.len();
    }
    assert!(found_count >= 6, "{found_count} crossings in five views");
}

#[test]
fn over_eighty_seeded_views_no_crossing_is_found_where_the_map_has_none() {
    use csbp::localisation::crossing_measurement::map_crossings;
    use rand::Rng;
    let (renderer, vision) = setup(640, 480);
    let map = map_crossings(&csbp::localisation::LocalisationParams::defaults().unwrap().map);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let (mut right, mut wrong, mut in_view) = (0, Vec::new(), 0);
    for _ in 0..80 {
        let (x, y, heading): (f64, f64, f64) =
            (rng.gen_range(-2.8..2.8), rng.gen_range(-1.8..1.8), rng.gen_range(-3.1..3.1));
        let body = AbsolutePose::new(x, y, heading);
        let (_, detections) = field_view(&renderer, &vision, body, HeadJoints { pan: 0.0, tilt: 0.4 });
        let (sin, cos) = heading.sin_cos();
        for c in &detections.crossings {
            let (cx, cy) = (x + cos * c.body.x - sin * c.body.y, y + sin * c.body.x + cos * c.body.y);
            if map.iter().any(|m| c.kind.could_be(m.kind) && (m.at.x - cx).hypot(m.at.y - cy) < 0.1) {
                right += 1;
            } else {
                wrong.push((x, y, heading, c.kind, cx, cy));
            }
        }
        // The map's crossings 0.3 to 2.5 m in front, within 70 degrees of the view's axis.
        in_view += map
            .iter()
            .filter(|m| {
                let (dx, dy) = (m.at.x - x, m.at.y - y);
                let (forward, left) = (cos * dx + sin * dy, -sin * dx + cos * dy);
                forward > 0.3 && forward.hypot(left) < 2.5 && left.atan2(forward).abs() < 1.2
            })
            .count();
    }
    println!("80 views: {right} crossings found where the map has them, {} elsewhere; {in_view} in view", wrong.len());
    assert!(wrong.is_empty(), "crossings the map does not have: {wrong:?}");
    assert!(right * 2 >= in_view, "found {right} of about {in_view} in view");
}
