//! The localisation filter on a known path: it finds the robot from nothing, keeps its pose
//! while the walk's odometry drifts (over-reported forward steps, under-reported turns), and
//! recovers when the robot is carried elsewhere (kidnapped) or picked up and put down.

use csbp::sim::field::AbsolutePose;
use csbp::world::odometry::OdometryStep;

use crate::localisation_harness::{params, Scripted};

/// The walk's odometry as the engine reports it: 15 % too long, turns 10 % short.
fn biased(step: OdometryStep) -> OdometryStep {
    OdometryStep { forward: 1.15 * step.forward, left: 1.15 * step.left, turn: 0.9 * step.turn }
}

fn quantile(values: &mut [f64], p: f64) -> f64 {
    values.sort_by(f64::total_cmp);
    values[((p * values.len() as f64).ceil() as usize).clamp(1, values.len()) - 1]
}

/// A rounded square through both halves, 0.2 m/s and 0.3 rad/s in the corners (12 frames/s).
fn square_path() -> Vec<OdometryStep> {
    let straight = OdometryStep { forward: 0.2 / 12.0, left: 0.0, turn: 0.0 };
    let corner = OdometryStep { forward: 0.05 / 12.0, left: 0.0, turn: 0.3 / 12.0 };
    let mut path = Vec::new();
    for _ in 0..2 {
        for _ in 0..4 {
            path.extend(std::iter::repeat(straight).take(150));
            path.extend(std::iter::repeat(corner).take(63));
        }
    }
    path
}

#[test]
fn a_robot_walking_a_known_path_keeps_its_pose_error_under_the_bounds() {
    let mut robot = Scripted::new(params(), AbsolutePose::new(-1.2, -1.2, 0.0));
    // Found from a uniform start within 3 s (36 frames) standing still.
    let found = robot.frames_to_localise(0.3, 6, 36);
    assert!(found.is_some(), "not localised from scratch within 3 s");
    let (mut position, mut heading) = (Vec::new(), Vec::new());
    let (mut dead_reckoning, mut odometry_pose) = (0.0_f64, robot.truth);
    for step in square_path() {
        robot.walk(step, biased(step));
        let reported = biased(step);
        let (sin, cos) = odometry_pose.heading.sin_cos();
        odometry_pose = AbsolutePose::new(
            odometry_pose.position.x + cos * reported.forward,
            odometry_pose.position.y + sin * reported.forward,
            odometry_pose.heading + reported.turn,
        );
        dead_reckoning = dead_reckoning.max(odometry_pose.position.distance(robot.truth.position));
        robot.frame();
        let (p, h) = robot.error().expect("a pose is published all along the path");
        position.push(p);
        heading.push(h);
    }
    // The odometry alone ends far off: the bounds are the filter's doing.
    assert!(dead_reckoning > 1.0, "the path does not test the filter: odometry alone is off {dead_reckoning:.2} m");
    let (p50, p95) = (quantile(&mut position.clone(), 0.5), quantile(&mut position, 0.95));
    let (h50, h95) = (quantile(&mut heading.clone(), 0.5), quantile(&mut heading, 0.95));
    println!("path: position p50 {p50:.3} m p95 {p95:.3} m; heading p50 {h50:.3} p95 {h95:.3} rad; odometry alone {dead_reckoning:.2} m");
    assert!(p50 < 0.15 && p95 < 0.35, "position error p50 {p50:.3} m, p95 {p95:.3} m");
    assert!(h50 < 0.08 && h95 < 0.2, "heading error p50 {h50:.3} rad, p95 {h95:.3} rad");
}

#[test]
fn a_kidnapped_robot_recovers_within_five_seconds() {
    let mut robot = Scripted::new(params(), AbsolutePose::new(1.5, 1.0, 0.5));
    assert!(robot.frames_to_localise(0.3, 6, 36).is_some(), "not localised before the kidnap");
    // Carried to the other half and turned, with no odometry and no pick-up seen by the feet.
    robot.truth = AbsolutePose::new(-1.8, -0.8, 2.5);
    let frames = robot.frames_to_localise(0.3, 6, 60);
    let seconds = frames.map(|f| f as f64 / 12.0);
    println!("kidnap: recovered after {seconds:?} s");
    assert!(seconds.is_some_and(|s| s <= 5.0), "recovery after {seconds:?} s");
}

#[test]
fn a_robot_put_down_after_a_pick_up_relocalises_from_scratch() {
    let mut robot = Scripted::new(params(), AbsolutePose::new(1.5, 1.0, 0.5));
    assert!(robot.frames_to_localise(0.3, 6, 36).is_some());
    // Lifted: both feet unloaded for a second, carried, put down.
    for _ in 0..60 {
        robot.now_ms += 20;
        robot.sensors([0.0, 0.0]);
    }
    robot.truth = AbsolutePose::new(-2.0, 1.2, -1.0);
    robot.sensors([14.0, 14.0]);
    assert_eq!(robot.localiser.watch().pick_ups, 1, "the pick-up was not seen");
    let frames = robot.frames_to_localise(0.3, 6, 60);
    println!("pick-up: relocalised after {:?} s", frames.map(|f| f as f64 / 12.0));
    assert!(frames.is_some_and(|f| f <= 36), "relocalised after {frames:?} frames");
}
