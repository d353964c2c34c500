//! The detectors on painted scenes (flat colours from the painter's ray caster): the ball at 0.3,
//! 1, 2 and 4 m, at the fisheye's border, half hidden behind a robot; a goal and its posts; the
//! two poles; a robot and its marker; line points; a frame of the wrong size.

use csbp::clock::Timestamp;
use csbp::hw::camera::{CameraFrame, ColourClass, HeadJoints, Yuv, YuyvImage};
use csbp::vision::{Detections, Vision, VisionError};
use csbp::world::percepts::GoalColour;
use csbp::world::{BodyPosition, Percepts};

use crate::painter::{self, Scene};
use crate::vision_geometry::vision;

fn look(vision: &Vision, scene: &Scene, head: HeadJoints) -> (Percepts, Detections) {
    let frame = CameraFrame { exposure: Timestamp::from_millis(40), image: scene.paint(&vision.lens, head), head };
    vision.see(&frame).unwrap()
}

fn distance_and_bearing_error(found: BodyPosition, x: f64, y: f64) -> (f64, f64) {
    let distance = (found.x.hypot(found.y) - x.hypot(y)).abs();
    let bearing = csbp::world::geometry::normalize_angle(found.y.atan2(found.x) - y.atan2(x)).abs();
    (distance, bearing)
}

const LOOK: HeadJoints = HeadJoints { pan: 0.0, tilt: 0.4 };

#[test]
fn the_ball_is_found_from_0_3_to_4_metres_within_stated_bounds() {
    // (distance, allowed distance error as a fraction, at 640×480 and at 320×240)
    for (width, height) in [(640, 480), (320, 240)] {
        let vision = vision(width, height);
        for (distance, bound) in [(0.3, 0.05), (1.0, 0.05), (2.0, 0.08), (4.0, 0.15)] {
            let y = distance * 0.1;
            let scene = Scene { ball: painter::ball_at(distance, y), ..Scene::default() };
            let (percepts, detections) = look(&vision, &scene, LOOK);
            if width == 320 && distance >= 4.0 {
                // Two pixels across at 320×240: not required.
                continue;
            }
            let ball = percepts.ball.unwrap_or_else(|| panic!("{width}: no ball at {distance} m: {detections:?}"));
            let (d, b) = distance_and_bearing_error(ball.body, distance, y);
            assert!(d < bound * distance, "{width}: ball at {distance} m found {:?}: {d:.3} m off", ball.body);
            assert!(b < 0.03, "{width}: ball at {distance} m: bearing {b:.3} rad off");
            let detection = detections.ball.unwrap();
            assert!(detection.confidence > 0.5, "{detection:?}");
        }
    }
}

#[test]
fn the_ball_at_the_fisheye_border_and_half_hidden_behind_a_robot() {
    let vision = vision(640, 480);
    // 85° to the left, 1 m away: 5° inside the image's left border.
    let bearing = 85f64.to_radians();
    let (x, y) = (bearing.cos(), bearing.sin());
    let scene = Scene { ball: painter::ball_at(x, y), ..Scene::default() };
    let (percepts, detections) = look(&vision, &scene, LOOK);
    let ball = percepts.ball.unwrap_or_else(|| panic!("no ball at the border: {detections:?}"));
    assert!(ball.image.x < -0.8, "{:?}", ball.image);
    let (d, b) = distance_and_bearing_error(ball.body, x, y);
    assert!(d < 0.1 && b < 0.05, "border: {:?}: {d:.3} m, {b:.3} rad", ball.body);

    // A robot 0.6 m ahead hides the ball's left half at 1.2 m.
    let mut scene = Scene { ball: painter::ball_at(1.2, -0.1), ..Scene::default() };
    painter::robot_at(&mut scene, 0.6, 0.05);
    let (percepts, detections) = look(&vision, &scene, LOOK);
    let ball = percepts.ball.unwrap_or_else(|| panic!("no half-hidden ball: {detections:?}"));
    let (d, b) = distance_and_bearing_error(ball.body, 1.2, -0.1);
    assert!(d < 0.1 && b < 0.04, "hidden: {:?}: {d:.3} m, {b:.3} rad", ball.body);
    assert_eq!(percepts.robots.len(), 1, "{:?}", detections.robots);
}

#[test]
fn a_goal_its_posts_and_a_robot_with_its_marker() {
    let vision = vision(640, 480);
    let mut scene = Scene::default();
    painter::goal_at(&mut scene, 3.0, 0.3, painter::yellow());
    painter::robot_at(&mut scene, 1.5, -0.8);
    let (percepts, detections) = look(&vision, &scene, HeadJoints { pan: 0.0, tilt: 0.2 });
    let goal = detections.goals.first().unwrap_or_else(|| panic!("no goal: {detections:?}"));
    assert_eq!(goal.colour, GoalColour::Yellow);
    let (d, b) = distance_and_bearing_error(goal.body, 3.0, 0.3);
    assert!(d < 0.25 && b < 0.05, "goal {:?}: {d:.3} m, {b:.3} rad", goal.body);
    let (d, _) = distance_and_bearing_error(goal.left.body, 3.0, 1.1);
    assert!(d < 0.25, "left post {:?}", goal.left.body);
    assert_eq!(percepts.goals.len(), 1);
    let robot = detections.robots.first().unwrap_or_else(|| panic!("no robot: {detections:?}"));
    assert_eq!(robot.marker, Some(ColourClass::Magenta));
    let (d, b) = distance_and_bearing_error(robot.body, 1.5, -0.8);
    assert!(d < 0.15 && b < 0.05, "robot {:?}", robot.body);
}

#[test]
fn the_two_poles_are_told_apart_by_their_outer_bands() {
    let vision = vision(640, 480);
    let mut scene = Scene::default();
    painter::pole_at(&mut scene, 2.0, 1.2, painter::yellow(), painter::blue());
    painter::pole_at(&mut scene, 2.5, -1.5, painter::blue(), painter::yellow());
    let (percepts, detections) = look(&vision, &scene, HeadJoints { pan: 0.0, tilt: 0.2 });
    assert_eq!(detections.poles.len(), 2, "{detections:?}");
    assert!(detections.goals.is_empty() && detections.posts.is_empty(), "{detections:?}");
    for (colour, x, y) in [(GoalColour::Yellow, 2.0, 1.2), (GoalColour::Blue, 2.5, -1.5)] {
        let pole = percepts.poles.iter().find(|p| p.colour == colour).unwrap();
        let (d, b) = distance_and_bearing_error(pole.sighting.body, x, y);
        assert!(d < 0.15 && b < 0.04, "{colour:?} pole {:?}: {d:.3} m, {b:.3} rad", pole.sighting.body);
    }
}

#[test]
fn line_points_lie_on_the_painted_line_and_the_border_is_found() {
    let vision = vision(320, 240);
    let scene = Scene { lines: vec![((1.0, -2.0), (1.0, 2.0), 0.05)], ..Scene::default() };
    // The floor ends 3 m ahead: beyond it the background.
    let mut scene = scene;
    scene.boxes.push(painter::Cuboid {
        min: nalgebra::Vector3::new(3.0, -10.0, -0.01),
        max: nalgebra::Vector3::new(3.01, 10.0, 2.0),
        colour: painter::background(),
    });
    let (_, detections) = look(&vision, &scene, LOOK);
    assert!(detections.line_points.len() >= 10, "{} line points", detections.line_points.len());
    for point in &detections.line_points {
        assert!((point.body.x - 1.0).abs() < 0.08, "{point:?}");
    }
    assert!(detections.field_border.len() >= 20, "{} border points", detections.field_border.len());
    let near_wall = detections.field_border.iter().filter(|p| (p.body.x - 3.0).abs() < 0.3).count();
    assert!(near_wall * 10 >= detections.field_border.len() * 8, "{:?}", detections.field_border);
}

#[test]
fn a_frame_of_the_wrong_size_is_an_error_not_a_panic() {
    let vision = vision(320, 240);
    let image = YuyvImage::filled(640, 480, Yuv { y: 90, u: 100, v: 110 }).unwrap();
    let frame = CameraFrame { exposure: Timestamp::ZERO, image, head: HeadJoints::default() };
    let error = vision.see(&frame).unwrap_err();
    assert!(matches!(error, VisionError::WrongSize { width: 320, actual_width: 640, .. }));
    assert!(error.to_string().contains("640×480"), "{error}");
}
