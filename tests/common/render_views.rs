//! Seeded camera views for rendering tests: the viewer anywhere on the field, looking anywhere.
#![allow(dead_code)]

use csbp::hw::camera::HeadJoints;
use csbp::sim::config::SimConfig;
use csbp::sim::field::{AbsolutePose, AbsolutePosition};
use csbp::sim::render::{CameraMotion, CameraView, Lighting, RenderScene, SceneBall, SceneRobot};
use csbp::vocabulary::robot::TeamColour;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Seeded scenes: the viewer anywhere, the ball near or far, robots, the camera turning (blurred)
/// or still (sharp), lighting drawn per scene.
pub fn scenes(sim: &SimConfig, count: usize) -> Vec<(RenderScene, CameraView, Lighting)> {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let (half_length, half_width) = (sim.field.length / 2.0, sim.field.width / 2.0);
    (0..count)
        .map(|index| {
            let mut spot = || {
                AbsolutePosition::new(rng.gen_range(-half_length..half_length), rng.gen_range(-half_width..half_width))
            };
            let body = AbsolutePose { position: spot(), heading: 0.0 };
            let ball = SceneBall { position: spot(), radius: sim.ball.radius };
            let robots = (0..4)
                .map(|k| SceneRobot {
                    position: spot(),
                    radius: sim.physics.robot_radius,
                    team: if k % 2 == 0 { TeamColour::Blue } else { TeamColour::Red },
                })
                .collect();
            let heading = rng.gen_range(-3.1..3.1);
            let head = HeadJoints { pan: rng.gen_range(-1.4..1.4), tilt: rng.gen_range(-0.1..0.9) };
            let motion = if index % 2 == 0 {
                CameraMotion::default()
            } else {
                CameraMotion { pan_rate: rng.gen_range(-3.0..3.0), tilt_rate: rng.gen_range(-1.0..1.0), turn_rate: 0.5 }
            };
            let lighting = Lighting::draw(&sim.render.lighting, &mut rng);
            let body = AbsolutePose { heading, ..body };
            (
                RenderScene { ball: Some(ball), robots },
                CameraView { body, head, motion, ..CameraView::default() },
                lighting,
            )
        })
        .collect()
}
