//! Goal posts, field lines and line crossings as measurements: a robot that sees no whole goal
//! and no pole — only goal posts and points on the painted lines, as the vision reports them
//! where a goal is cut off by the image border or out of view — finds its pose and keeps it on a
//! walk, and without those two measurements it does not; a localised robot that sees nothing but
//! line crossings keeps its pose on the walk, and without them it drifts with the odometry.

use rand::Rng;
use rand_distr::StandardNormal;

use csbp::clock::Timestamp;
use csbp::localisation::crossing_measurement::{map_crossings, MapCrossing};
use csbp::localisation::line_map::painted_points;
use csbp::localisation::map::{FieldMap, MapPoint, MapPose};
use csbp::localisation::LocalisationParams;
use csbp::sim::field::AbsolutePose;
use csbp::world::odometry::OdometryStep;
use csbp::world::percepts::{CrossingSighting, FieldMarks, GoalColour, PostSighting};
use csbp::world::{BodyPosition, Percepts, PoseCertainty, Sighting};

use crate::localisation_harness::{params, Scripted};

/// Half the opening of the view the line points come from (rad), and their range (m): the
/// vision finds line points in the lower, sharper part of the image.
const VIEW: f64 = 0.7;
const RANGE: (f64, f64) = (0.3, 2.5);

/// One frame of only posts, line points and crossings, from the truth, the head sweeping, with
/// noise.
fn posts_and_lines(robot: &mut Scripted, lines: &[MapPoint], crossings: &[MapCrossing], map: &FieldMap) -> Percepts {
    robot.now_ms += 83;
    let pan = 1.2 * (robot.frames as f64 * 0.15).sin();
    let truth = MapPose { x: robot.truth.position.x, y: robot.truth.position.y, heading: robot.truth.heading };
    let mut seen = |point: MapPoint, range: (f64, f64)| -> Option<BodyPosition> {
        let (forward, left) = truth.to_body(point);
        let distance = forward.hypot(left);
        let in_view = (left.atan2(forward) - pan).abs() < VIEW && distance >= range.0 && distance <= range.1;
        let sigma = 0.01 + 0.03 * distance;
        let (nx, ny): (f64, f64) = (robot.rng.sample(StandardNormal), robot.rng.sample(StandardNormal));
        in_view.then(|| BodyPosition::new(forward + sigma * nx, left + sigma * ny))
    };
    let line_points = lines.iter().filter_map(|&p| seen(p, RANGE)).collect();
    let mut posts = Vec::new();
    for colour in [GoalColour::Yellow, GoalColour::Blue] {
        for post in map.posts(colour) {
            if let Some(body) = seen(post, (0.3, 6.0)) {
                posts.push(PostSighting { colour, sighting: Sighting { image: Default::default(), body } });
            }
        }
    }
    let crossings = crossings
        .iter()
        .filter_map(|c| seen(c.at, RANGE).map(|body| CrossingSighting { kind: c.kind, body }))
        .collect();
    let marks = Box::new(FieldMarks { posts, line_points, crossings });
    Percepts { frame_time: Timestamp::from_millis(robot.now_ms), marks, ..Percepts::default() }
}

/// A rounded square through both halves, 0.2 m/s, 12 frames per second.
fn walk() -> Vec<OdometryStep> {
    let straight = OdometryStep { forward: 0.2 / 12.0, left: 0.0, turn: 0.0 };
    let corner = OdometryStep { forward: 0.05 / 12.0, left: 0.0, turn: 0.3 / 12.0 };
    let mut path = Vec::new();
    for _ in 0..4 {
        path.extend(std::iter::repeat(straight).take(120));
        path.extend(std::iter::repeat(corner).take(63));
    }
    path
}

struct Run {
    /// Frames until localised within 0.3 m for 6 frames (None: not within 5 s).
    found: Option<u32>,
    /// Position errors along the walk, None for a frame without a published pose.
    errors: Vec<Option<f64>>,
}

/// Localises on posts and lines (and crossings), then walks seeing what `on_the_walk` leaves.
fn run_with(params: LocalisationParams, on_the_walk: fn(&mut FieldMarks)) -> Run {
    let lines = painted_points(&params.map, 0.1);
    let crossings = map_crossings(&params.map);
    let map = FieldMap::new(&params.map);
    let mut robot = Scripted::new(params, AbsolutePose::new(-1.4, -1.0, 0.0));
    let mut found = None;
    let mut streak = 0;
    for k in 1..=60 {
        let percepts = posts_and_lines(&mut robot, &lines, &crossings, &map);
        robot.frame_with(percepts);
        let good = robot.error().is_some_and(|(p, _)| p < 0.3) && robot.certainty() == Some(PoseCertainty::Localised);
        streak = if good { streak + 1 } else { 0 };
        if streak >= 6 {
            found = Some(k - 5);
            break;
        }
    }
    let mut errors = Vec::new();
    for step in walk() {
        // The walk's odometry over-reports steps by 15 % and turns short by 10 %.
        robot.walk(step, OdometryStep { forward: 1.15 * step.forward, left: 0.0, turn: 0.9 * step.turn });
        let mut percepts = posts_and_lines(&mut robot, &lines, &crossings, &map);
        on_the_walk(&mut percepts.marks);
        robot.frame_with(percepts);
        errors.push(robot.error().map(|(p, _)| p));
    }
    Run { found, errors }
}

fn run(params: LocalisationParams) -> Run {
    run_with(params, |_| {})
}

fn quantile(errors: &[Option<f64>], p: f64) -> f64 {
    let mut published: Vec<f64> = errors.iter().flatten().copied().collect();
    published.sort_by(f64::total_cmp);
    published
        .get(((p * published.len() as f64) as usize).min(published.len().saturating_sub(1)))
        .copied()
        .unwrap_or(f64::INFINITY)
}

#[test]
fn with_only_goal_posts_and_lines_in_view_the_robot_finds_and_keeps_its_pose() {
    let with = run(params());
    let mut published: Vec<f64> = with.errors.iter().flatten().copied().collect();
    published.sort_by(f64::total_cmp);
    let share = published.len() as f64 / with.errors.len() as f64;
    let quantile = |p: f64| published[((p * published.len() as f64) as usize).min(published.len() - 1)];
    println!(
        "posts and lines: found after {:?} frames; on the walk published {:.0} %, position p50 {:.3} m, p95 {:.3} m",
        with.found,
        100.0 * share,
        quantile(0.5),
        quantile(0.95)
    );
    assert!(with.found.is_some_and(|f| f <= 48), "not localised within 4 s: {:?}", with.found);
    assert!(share >= 0.95, "a pose published in only {:.0} % of the walk", 100.0 * share);
    assert!(quantile(0.5) < 0.15 && quantile(0.95) < 0.4, "p50 {:.3} m, p95 {:.3} m", quantile(0.5), quantile(0.95));

    // The same robot using neither the posts nor the lines sees nothing it can use.
    let mut blind = params();
    blind.measurement.use_posts = false;
    blind.lines.enabled = false;
    blind.crossings.enabled = false;
    let without = run(blind);
    let kept = without.errors.iter().filter(|e| e.is_some_and(|p| p < 0.4)).count();
    println!("without posts and lines: found after {:?} frames; within 0.4 m in {kept} frames", without.found);
    assert!(without.found.is_none());
    assert!(kept * 4 < without.errors.len(), "kept its pose without posts and lines in {kept} frames");
}

#[test]
fn a_localised_robot_that_sees_only_line_crossings_keeps_its_pose_and_without_them_drifts() {
    let only_crossings = |marks: &mut FieldMarks| {
        marks.posts.clear();
        marks.line_points.clear();
    };
    let with = run_with(params(), only_crossings);
    let seen_share = with.errors.iter().filter(|e| e.is_some()).count() as f64 / with.errors.len() as f64;
    let (p50, p95) = (quantile(&with.errors, 0.5), quantile(&with.errors, 0.95));
    println!("crossings only: published {:.0} %, position p50 {p50:.3} m, p95 {p95:.3} m", 100.0 * seen_share);
    assert!(with.found.is_some(), "not localised before the walk");
    assert!(seen_share >= 0.9, "a pose published in only {:.0} % of the walk", 100.0 * seen_share);
    assert!(p50 < 0.2 && p95 < 0.45, "p50 {p50:.3} m, p95 {p95:.3} m");

    // The filter not using the crossings walks on its odometry alone (15 % long, turns 10 % short).
    let mut without_crossings = params();
    without_crossings.crossings.enabled = false;
    let without = run_with(without_crossings, only_crossings);
    let drift = quantile(&without.errors, 0.95);
    println!("without crossings: position p95 {drift:.3} m (published frames)");
    assert!(drift > 2.0 * p95, "odometry alone kept p95 {drift:.3} m against {p95:.3} m with crossings");
}
