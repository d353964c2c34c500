//! Seeded rendered scenes with their truth, for `csbp bench vision` and `csbp vision calibrate`:
//! a robot somewhere on the field looking about, the ball somewhere around it (mostly in view),
//! up to three other robots, a lighting condition drawn from `[render.lighting]`, and now and
//! then a head turning during the exposure (motion blur).

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::clock::Timestamp;
use crate::hw::camera::HeadJoints;
use crate::sim::field::AbsolutePose;
use crate::sim::render::{
    CameraMotion, CameraView, Lighting, RenderConfig, RenderError, RenderScene, RenderedFrame, Renderer, SceneBall,
    SceneRobot,
};
use crate::vision::LabelledFrame;
use crate::vocabulary::robot::TeamColour;

/// One rendered scene and where the ball truly is in the viewer's body frame.
pub struct TruthScene {
    pub rendered: RenderedFrame,
    pub view: CameraView,
    pub ball_body: Option<(f64, f64)>,
}

/// The ball's radius in the rendered scenes (the shipped `[ball] radius`).
pub const BALL_RADIUS: f64 = 0.04;

/// One random scene; the draws are in a fixed order, so a seed gives the same scenes.
pub fn random_scene(
    renderer: &Renderer,
    config: &RenderConfig,
    rng: &mut ChaCha8Rng,
) -> Result<TruthScene, RenderError> {
    let body = AbsolutePose::new(
        rng.gen_range(-2.8..2.8),
        rng.gen_range(-1.9..1.9),
        rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI),
    );
    let head = HeadJoints { pan: rng.gen_range(-1.2..1.2), tilt: rng.gen_range(0.1..0.8) };
    let distance: f64 = rng.gen_range(0.25..4.5);
    let bearing = head.pan + rng.gen_range(-1.3..1.3);
    let in_play = rng.gen::<f64>() < 0.9;
    let ball_position = body.body_to_absolute(distance * bearing.cos(), distance * bearing.sin());
    let ball = (in_play && ball_position.x.abs() < 3.6 && ball_position.y.abs() < 2.6)
        .then_some(SceneBall { position: ball_position, radius: BALL_RADIUS });
    let robot_count = rng.gen_range(0..=3);
    let mut robots = Vec::new();
    for index in 0..robot_count {
        let (d, b): (f64, f64) = (rng.gen_range(0.5..3.0), head.pan + rng.gen_range(-1.5..1.5));
        let position = body.body_to_absolute(d * b.cos(), d * b.sin());
        let team = if index % 2 == 0 { TeamColour::Blue } else { TeamColour::Red };
        let clear_of_ball = ball.map_or(true, |ball| ball.position.distance(position) > 0.2);
        if clear_of_ball {
            robots.push(SceneRobot { position, radius: 0.11, team });
        }
    }
    let motion = if rng.gen::<f64>() < 0.2 {
        CameraMotion { pan_rate: rng.gen_range(-3.0..3.0), tilt_rate: 0.0, turn_rate: 0.0 }
    } else {
        CameraMotion::default()
    };
    let lighting = Lighting::draw(&config.lighting, rng);
    let view = CameraView { body, head, motion, ..CameraView::default() };
    let scene = RenderScene { ball, robots };
    let rendered = renderer.render(&scene, &view, &lighting, Timestamp::ZERO, rng)?;
    let ball_body = ball.map(|ball| body.absolute_to_body(ball.position));
    Ok(TruthScene { rendered, view, ball_body })
}

/// The ball at a given body-frame place, seen by a robot at the centre circle facing the yellow
/// goal with its head as given, under `lighting` and `motion`, with `robots` (body frame).
pub fn ball_scene(
    renderer: &Renderer,
    ball: Option<(f64, f64)>,
    robots: &[(f64, f64)],
    head: HeadJoints,
    lighting: &Lighting,
    motion: CameraMotion,
    rng: &mut ChaCha8Rng,
) -> Result<TruthScene, RenderError> {
    let body = AbsolutePose::new(-1.0, 0.0, 0.0);
    let place = |(x, y): (f64, f64)| body.body_to_absolute(x, y);
    let scene = RenderScene {
        ball: ball.map(|b| SceneBall { position: place(b), radius: BALL_RADIUS }),
        robots: robots
            .iter()
            .map(|&r| SceneRobot { position: place(r), radius: 0.11, team: TeamColour::Red })
            .collect(),
    };
    let view = CameraView { body, head, motion, ..CameraView::default() };
    let rendered = renderer.render(&scene, &view, lighting, Timestamp::ZERO, rng)?;
    Ok(TruthScene { rendered, view, ball_body: ball })
}

/// A rendered frame with the renderer's labels, for colour calibration.
pub fn labelled(scene: &TruthScene) -> Option<LabelledFrame> {
    let labels = scene.rendered.labels.classes().iter().map(|&class| Some(class)).collect();
    LabelledFrame::new(scene.rendered.frame.image.clone(), scene.rendered.frame.head, labels)
}
