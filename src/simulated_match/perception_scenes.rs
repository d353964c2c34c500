//! The seeded scenes `csbp calibrate perception` fits the analytic camera model to: each is
//! rendered for the 2009 camera, the robot's own vision reads it, and every object of the scene
//! — the ball, the two goals, the two poles, the other robots — is compared with the truth and
//! with where the model would have put it.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::clock::Timestamp;
use crate::hw::camera::HeadJoints;
use crate::sim::config::{CameraConfig, SimConfig};
use crate::sim::field::{AbsolutePose, AbsolutePosition, Field};
use crate::sim::perception::{Camera, HeadAngles, ObjectKind, ObjectView, Scene, Viewer};
use crate::sim::render::{CameraMotion, CameraView, Lighting, RenderScene, Renderer, SceneBall, SceneRobot};
use crate::vision::{table_file, Vision, VisionConfig};
use crate::vocabulary::robot::{Generation, TeamColour};
use crate::world::percepts::GoalColour;
use crate::world::Sighting;

/// Farthest ball the scenes place (m).
pub const FARTHEST_BALL: f64 = 5.0;
/// Farthest other robot the scenes place (m).
pub const FARTHEST_ROBOT: f64 = 7.0;

/// One rendered scene: the ball's truth, the model's view of it, what the vision made of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallSample {
    /// Present on the field, in the model's full image (±1), not hidden by a robot.
    pub visible: bool,
    pub distance: f64,
    /// The model's border share (0 centre, 1 the lens's border).
    pub border: f64,
    /// The vision's ball minus the truth (body frame, m), when it found this ball.
    pub error: Option<(f64, f64)>,
    /// The vision saw a ball that is not there (none in the scene, or far from it).
    pub false_ball: bool,
}

/// One goal, pole or robot of a rendered scene, as [`BallSample`] for the ball.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectSample {
    pub kind: ObjectKind,
    /// In the model's full image (±1), not hidden by a robot, not closer than `min_range`.
    pub visible: bool,
    pub distance: f64,
    /// The truth's bearing in the body frame (rad).
    pub bearing: f64,
    pub border: f64,
    /// The vision's detection of this object minus the truth (body frame, m).
    pub error: Option<(f64, f64)>,
}

/// Everything the scenes measured.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Samples {
    pub balls: Vec<BallSample>,
    pub objects: Vec<ObjectSample>,
    /// The distances (m) of the detections of each kind (in [`ObjectKind::ALL`]'s order) that
    /// matched no object of the scene: goals, poles and robots the vision saw where there were
    /// none.
    pub false_objects: [Vec<f64>; 3],
}

impl Samples {
    pub fn scenes(&self) -> usize {
        self.balls.len()
    }
}

/// The vision of robot 1 of the 2009 team with the shipped colour table, on `renderer`'s camera.
pub fn shipped_vision(renderer: &Renderer) -> anyhow::Result<Vision> {
    let config = VisionConfig::shipped()?;
    let table = table_file::load(&config.colour_table_file(Generation::Gen2009, 1))?;
    Ok(Vision::new(config, table, *renderer.lens(), renderer.mount()))
}

/// A detection within this of the truth (m) is of that object; farther, of another thing.
fn gate(distance: f64) -> f64 {
    0.2 + 0.25 * distance
}

/// Draws the other robots of a scene: up to three, apart from each other and from the ball.
fn draw_robots(
    rng: &mut ChaCha8Rng,
    body: AbsolutePose,
    pan: f64,
    ball: Option<SceneBall>,
    radius: f64,
) -> Vec<SceneRobot> {
    let mut robots: Vec<SceneRobot> = Vec::new();
    for index in 0..rng.gen_range(0..=3) {
        let (d, b): (f64, f64) = (rng.gen_range(0.3..FARTHEST_ROBOT), pan + rng.gen_range(-1.75..1.75));
        let position = body.body_to_absolute(d * b.cos(), d * b.sin());
        let team = if index % 2 == 0 { TeamColour::Blue } else { TeamColour::Red };
        let clear_of_ball = ball.map_or(true, |ball| ball.position.distance(position) > 0.25);
        let clear_of_robots = robots.iter().all(|r| r.position.distance(position) > 2.0 * radius + 0.05);
        let on_carpet = position.x.abs() < 3.6 && position.y.abs() < 2.6;
        if clear_of_ball && clear_of_robots && on_carpet {
            robots.push(SceneRobot { position, radius, team });
        }
    }
    robots
}

/// The model's verdict on an object: visible to it, and its border share.
fn judged(view: ObjectView, min_range: f64) -> (bool, f64) {
    let border = view.image.map_or(f64::INFINITY, Camera::border_share);
    (view.image.is_some() && !view.occluded && view.distance >= min_range, border)
}

/// Matches `truths` (body frame) with `seen` one to one, nearest pairs first, each within the
/// gate of its truth's distance: the error of each truth's detection, and the distances of the
/// detections that matched none.
fn matched(truths: &[(f64, f64)], seen: &[(f64, f64)]) -> (Vec<Option<(f64, f64)>>, Vec<f64>) {
    let mut pairs = Vec::new();
    for (t, truth) in truths.iter().enumerate() {
        for (s, sighting) in seen.iter().enumerate() {
            let error = (sighting.0 - truth.0, sighting.1 - truth.1);
            let apart = error.0.hypot(error.1);
            if apart <= gate(truth.0.hypot(truth.1)) {
                pairs.push((apart, t, s, error));
            }
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut errors = vec![None; truths.len()];
    let mut used = vec![false; seen.len()];
    for (_, t, s, error) in pairs {
        if errors[t].is_none() && !used[s] {
            errors[t] = Some(error);
            used[s] = true;
        }
    }
    let unmatched = seen.iter().zip(used).filter(|(_, used)| !used).map(|(s, _)| s.0.hypot(s.1)).collect();
    (errors, unmatched)
}

fn body_of(sighting: &Sighting) -> (f64, f64) {
    (sighting.body.x, sighting.body.y)
}

/// Renders `scenes` seeded scenes for the 2009 camera and has `vision` read them.
pub fn sample(sim: &SimConfig, vision: &Vision, scenes: usize, seed: u64) -> anyhow::Result<Samples> {
    let renderer = Renderer::for_profile(Generation::Gen2009, sim)?;
    let field = Field::new(&sim.field);
    // The model's geometry over its whole image: the fit finds where the vision stops seeing.
    let camera = Camera::new(&CameraConfig { fov_edge: 1.0, ..sim.perception.gen2009.clone() });
    let min_range = camera.config.min_range;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (ball_radius, robot_radius) = (sim.ball.radius, sim.physics.robot_radius);
    let mut samples = Samples { balls: Vec::with_capacity(scenes), ..Samples::default() };
    for _ in 0..scenes {
        let body = AbsolutePose::new(
            rng.gen_range(-2.8..2.8),
            rng.gen_range(-1.9..1.9),
            rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI),
        );
        let head = HeadJoints { pan: rng.gen_range(-1.2..1.2), tilt: rng.gen_range(0.0..0.8) };
        let distance: f64 = rng.gen_range(0.2..FARTHEST_BALL);
        // Beyond the lens's half opening angle too: the fit finds the edge.
        let bearing = head.pan + rng.gen_range(-1.75..1.75);
        let present = rng.gen::<f64>() < 0.92;
        let ball_at = body.body_to_absolute(distance * bearing.cos(), distance * bearing.sin());
        let on_carpet = ball_at.x.abs() < 3.6 && ball_at.y.abs() < 2.6;
        let ball = (present && on_carpet).then_some(SceneBall { position: ball_at, radius: ball_radius });
        let robots = draw_robots(&mut rng, body, head.pan, ball, robot_radius);
        let motion = if rng.gen::<f64>() < 0.2 {
            CameraMotion { pan_rate: rng.gen_range(-3.0..3.0), tilt_rate: 0.0, turn_rate: 0.0 }
        } else {
            CameraMotion::default()
        };
        let lighting = Lighting::draw(&sim.render.lighting, &mut rng);
        let view = CameraView { body, head, motion, ..CameraView::default() };
        let scene = RenderScene { ball, robots };
        let frame = renderer.render_frame(&scene, &view, &lighting, Timestamp::ZERO, &mut rng)?;
        let (percepts, _) = vision.see(&frame)?;

        let blockers: Vec<_> = scene.robots.iter().map(|r| (r.position, r.radius)).collect();
        let model_scene = Scene { field: &field, ball: ball.map(|b| b.position), ball_radius, robots: &blockers };
        let viewer = Viewer { pose: body, head: HeadAngles { pan: head.pan, tilt: head.tilt }, feet: None };

        let seen = percepts.ball.as_ref().map(body_of);
        let (visible, border) = match ball {
            Some(b) => judged(camera.ball_view(&viewer, &model_scene, b.position), min_range),
            None => (false, f64::INFINITY),
        };
        let truth = ball.map(|b| body.absolute_to_body(b.position));
        let error = match (seen, truth) {
            (Some(s), Some(t)) => {
                let error = (s.0 - t.0, s.1 - t.1);
                (error.0.hypot(error.1) <= gate(distance)).then_some(error)
            }
            _ => None,
        };
        samples.balls.push(BallSample {
            visible,
            distance,
            border,
            error,
            false_ball: seen.is_some() && error.is_none(),
        });

        // Goals and poles by colour, robots (whose team the model does not tell) all together.
        let mut record = |kind: ObjectKind, views: Vec<(ObjectView, AbsolutePosition)>, seen: Vec<(f64, f64)>| {
            let truths: Vec<(f64, f64)> = views.iter().map(|(_, at)| body.absolute_to_body(*at)).collect();
            let (errors, unmatched) = matched(&truths, &seen);
            for (((view, _), error), truth) in views.into_iter().zip(errors).zip(truths) {
                let (visible, border) = judged(view, min_range);
                let (distance, bearing) = (view.distance, truth.1.atan2(truth.0));
                samples.objects.push(ObjectSample { kind, visible, distance, bearing, border, error });
            }
            samples.false_objects[kind as usize].extend(unmatched);
        };
        for colour in [GoalColour::Yellow, GoalColour::Blue] {
            let goals = field.goals.iter().filter(|g| g.colour == colour);
            let views = goals.map(|g| (camera.goal_view(&viewer, &model_scene, g), g.centre)).collect();
            let seen = percepts.goals.iter().filter(|g| g.colour == colour).map(|g| body_of(&g.sighting)).collect();
            record(ObjectKind::Goal, views, seen);
            let poles = field.poles.iter().filter(|p| p.0 == colour);
            let views = poles.map(|&(_, at)| (camera.pole_view(&viewer, &model_scene, at), at)).collect();
            let seen = percepts.poles.iter().filter(|p| p.colour == colour).map(|p| body_of(&p.sighting)).collect();
            record(ObjectKind::Pole, views, seen);
        }
        let views = (0..blockers.len())
            .filter_map(|index| camera.robot_view(&viewer, &model_scene, index).map(|v| (v, blockers[index].0)))
            .collect();
        record(ObjectKind::Robot, views, percepts.robots.iter().map(|r| body_of(&r.sighting)).collect());
    }
    Ok(samples)
}
