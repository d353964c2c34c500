//! The simulated cameras of a running [`World`]: each robot's frame rendered from the world's
//! ground truth — the body pose, the head servos' present positions, the ball and the other
//! robots with their team markers.
//!
//! Each robot has its own noise stream and its own lighting (a camera's gain and white balance
//! differ from robot to robot), both seeded from the world's seed and the robot's index, so
//! rendering never draws from the world's random numbers: a match plays the same with or
//! without cameras rendering.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::lighting::Lighting;
use super::renderer::{RenderedFrame, Renderer};
use super::scene::{BodyLean, CameraMotion, CameraView, RenderScene, SceneBall, SceneRobot};
use super::RenderError;
use crate::clock::Timestamp;
use crate::hw::camera::{CameraFrame, HeadJoints, LensError};
use crate::sim::field::AbsolutePose;
use crate::sim::world::World;
use crate::vocabulary::robot::Generation;

/// The stream of a robot's rendering random numbers (ChaCha stream id), apart from any other.
const RENDER_STREAM: u64 = 0x5265_6e64;

/// One robot's camera state between frames.
struct RobotCamera {
    rng: ChaCha8Rng,
    lighting: Lighting,
    /// The previous frame's pose, head and time (s): the camera's motion is estimated from it.
    previous: Option<(AbsolutePose, HeadJoints, f64)>,
}

/// Renderers per generation and per-robot camera state.
pub struct WorldCameras {
    gen2009: Renderer,
    gen2008: Renderer,
    robots: Vec<RobotCamera>,
    seed: u64,
}

impl WorldCameras {
    /// Cameras at the profiles' configured resolutions.
    pub fn new(world: &World) -> Result<WorldCameras, LensError> {
        Ok(WorldCameras {
            gen2009: Renderer::for_profile(Generation::Gen2009, &world.config)?,
            gen2008: Renderer::for_profile(Generation::Gen2008, &world.config)?,
            robots: Vec::new(),
            seed: world.seed,
        })
    }

    pub fn renderer(&self, generation: Generation) -> &Renderer {
        match generation {
            Generation::Gen2009 | Generation::Gen2010 => &self.gen2009,
            Generation::Gen2008 => &self.gen2008,
        }
    }

    fn camera(&mut self, index: usize) -> Option<&mut RobotCamera> {
        while self.robots.len() <= index {
            let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
            rng.set_stream(RENDER_STREAM + self.robots.len() as u64);
            let lighting = Lighting::draw(&self.gen2009.config().lighting, &mut rng);
            self.robots.push(RobotCamera { rng, lighting, previous: None });
        }
        self.robots.get_mut(index)
    }

    /// The frame robot `index` takes now with the truth behind its pixels, or None for a robot
    /// not in the world.
    pub fn render(&mut self, world: &World, index: usize) -> Option<Result<RenderedFrame, RenderError>> {
        self.take(world, index, |renderer, scene, view, lighting, exposure, rng| {
            renderer.render(scene, view, lighting, exposure, rng)
        })
    }

    /// The same frame alone, as the robot receives it (the same bytes as [`Self::render`]).
    pub fn frame(&mut self, world: &World, index: usize) -> Option<Result<CameraFrame, RenderError>> {
        self.take(world, index, |renderer, scene, view, lighting, exposure, rng| {
            renderer.render_frame(scene, view, lighting, exposure, rng)
        })
    }

    /// Robot `index`'s view now, handed to `shoot` with its camera's renderer, light and noise.
    fn take<T>(
        &mut self,
        world: &World,
        index: usize,
        shoot: impl FnOnce(&Renderer, &RenderScene, &CameraView, &Lighting, Timestamp, &mut ChaCha8Rng) -> T,
    ) -> Option<T> {
        let robot = world.robots.get(index)?;
        let scene = scene_for(world, index);
        let now_ms = world.ticks * world.tick_ms();
        let now = now_ms as f64 / 1000.0;
        let pose = robot.body.pose;
        let head = HeadJoints { pan: robot.body.state.head_pan, tilt: robot.body.state.head_tilt };
        let generation = robot.identity.generation;
        // A falling or lying body leans: its camera looks where the leaning head points.
        let lean = robot.body.load().tilt;
        let camera = self.camera(index)?;
        let motion = match camera.previous {
            Some((before, head_before, then)) if now > then => {
                let dt = now - then;
                CameraMotion {
                    pan_rate: (head.pan - head_before.pan) / dt,
                    tilt_rate: (head.tilt - head_before.tilt) / dt,
                    turn_rate: crate::world::geometry::normalize_angle(pose.heading - before.heading) / dt,
                }
            }
            _ => CameraMotion::default(),
        };
        camera.previous = Some((pose, head, now));
        let view = CameraView { body: pose, head, motion, lean: BodyLean { pitch: lean.pitch, roll: lean.roll } };
        let (lighting, mut rng) = (camera.lighting, camera.rng.clone());
        let shot = shoot(self.renderer(generation), &scene, &view, &lighting, Timestamp::from_millis(now_ms), &mut rng);
        if let Some(camera) = self.robots.get_mut(index) {
            camera.rng = rng;
        }
        Some(shot)
    }
}

/// What robot `index` can see: the ball in play and every other robot on the field.
pub fn scene_for(world: &World, index: usize) -> RenderScene {
    let radius = world.config.physics.robot_radius;
    let robots = world
        .robots
        .iter()
        .enumerate()
        .filter(|(other, robot)| *other != index && !robot.removed)
        .map(|(_, robot)| SceneRobot {
            position: robot.body.pose.position,
            radius,
            team: world.teams[robot.team.min(1)].colour,
        })
        .collect();
    let ball =
        world.ball_in_play.then_some(SceneBall { position: world.ball.position, radius: world.config.ball.radius });
    RenderScene { ball, robots }
}
