//! The simulated cameras of a running [`World`]: each robot's frame rendered from the world's
//! ground truth — the body pose, the head servos' present positions, the ball and the other
//! robots with their team markers.
//!
//! Each robot has its own noise stream and its own lighting (a camera's gain and white balance
//! differ from robot to robot), both seeded from the world's seed and the robot's index, so
//! rendering never draws from the world's random numbers: a match plays the same with or
//! without cameras rendering.

use std::collections::VecDeque;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::frame_pipeline::FramePipeline;
use super::lighting::Lighting;
use super::renderer::{RenderedFrame, Renderer};
use super::scene::{BodyLean, CameraMotion, CameraView, RenderScene, SceneBall, SceneRobot};
use super::sensor::Sensor;
use super::shot::{Developed, Renderers, Shot};
use super::RenderError;
use crate::clock::Timestamp;
use crate::hw::camera::{HeadJoints, LensError};
use crate::sim::field::AbsolutePose;
use crate::sim::world::World;
use crate::vocabulary::robot::Generation;
use crate::world::Pose;

/// The stream of a robot's rendering random numbers (ChaCha stream id), apart from any other.
const RENDER_STREAM: u64 = 0x5265_6e64;

/// One robot's camera state between frames.
struct RobotCamera {
    rng: ChaCha8Rng,
    lighting: Lighting,
    /// The previous frame's pose, head and time (s): the camera's motion is estimated from it.
    previous: Option<(AbsolutePose, HeadJoints, f64)>,
}

/// Per-robot camera state, and the renderers and render threads of the frames on their way to
/// the robots.
pub struct WorldCameras {
    robots: Vec<RobotCamera>,
    seed: u64,
    pipeline: FramePipeline,
    /// Where the exposures of the last `delivery_cycles` body cycles begin, oldest first.
    cycle_starts: VecDeque<u64>,
    delivery_cycles: usize,
}

impl WorldCameras {
    /// Cameras at the profiles' configured resolutions.
    pub fn new(world: &World) -> Result<WorldCameras, LensError> {
        // The renderers render each frame on one thread: the pipeline spreads the frames.
        let renderers = Renderers::new(&world.config)?.single_threaded();
        Ok(WorldCameras {
            pipeline: FramePipeline::new(renderers, world.config.render.threads as usize),
            robots: Vec::new(),
            seed: world.seed,
            cycle_starts: VecDeque::new(),
            delivery_cycles: world.config.perception.delivery_cycles.max(1) as usize,
        })
    }

    pub fn renderer(&self, generation: Generation) -> &Renderer {
        self.pipeline.renderers().of(generation)
    }

    fn camera(&mut self, index: usize) -> Option<&mut RobotCamera> {
        while self.robots.len() <= index {
            let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
            rng.set_stream(RENDER_STREAM + self.robots.len() as u64);
            let lighting =
                Lighting::draw(&self.pipeline.renderers().of(Generation::Gen2009).config().lighting, &mut rng);
            self.robots.push(RobotCamera { rng, lighting, previous: None });
        }
        self.robots.get_mut(index)
    }

    /// The frame robot `index` takes now with the truth behind its pixels, rendered here and
    /// now, or None for a robot not in the world.
    pub fn render(&mut self, world: &World, index: usize) -> Option<Result<RenderedFrame, RenderError>> {
        let mut shot = self.shoot(world, index, None)?;
        let renderer = self.pipeline.renderers().of(shot.generation);
        Some(renderer.render(&shot.scene, &shot.view, &shot.lighting, shot.exposure, &mut shot.rng))
    }

    /// Robot `index` exposes a frame now: it is rendered on a render thread and comes back
    /// from [`Self::developed_before`] (the same bytes as [`Self::render`]'s frame). False for a robot
    /// not in the world.
    pub fn expose(&mut self, world: &World, index: usize, pose_oracle: Option<Pose>) -> bool {
        let Some(shot) = self.shoot(world, index, pose_oracle) else { return false };
        self.pipeline.submit(shot);
        true
    }

    /// Where the exposures from now on begin: [`Self::developed_before`] it are the frames
    /// exposed so far.
    pub fn cycle_start(&self) -> u64 {
        self.pipeline.next_number()
    }

    /// A body cycle begins, before its exposures: returns where the exposures of the cycle
    /// `delivery_cycles − 1` cycles back begin (this one's with one cycle of delivery), so
    /// [`Self::developed_before`] it are the frames due now, exposed `delivery_cycles` or more
    /// cycles ago.
    pub fn begin_cycle(&mut self) -> u64 {
        self.cycle_starts.push_back(self.pipeline.next_number());
        while self.cycle_starts.len() > self.delivery_cycles {
            self.cycle_starts.pop_front();
        }
        self.cycle_starts.front().copied().unwrap_or_else(|| self.pipeline.next_number())
    }

    /// Every frame exposed before `due` (from [`Self::begin_cycle`]) and not yet taken, in the
    /// order of exposure (rendering queued shots meanwhile, or waiting for the render threads).
    pub fn developed_before(&mut self, due: u64) -> Vec<Developed> {
        self.pipeline.developed_before(due)
    }

    /// Robot `index`'s view now with its camera's light and noise: the shot takes the noise
    /// generator as it stands, the camera's own moves on past the frame's noise (so the next
    /// shot needs nothing back from this one's rendering).
    fn shoot(&mut self, world: &World, index: usize, pose_oracle: Option<Pose>) -> Option<Shot> {
        let robot = world.robots.get(index)?;
        let scene = scene_for(world, index);
        let now_ms = world.ticks * world.tick_ms();
        let now = now_ms as f64 / 1000.0;
        let pose = robot.body.pose;
        let head = HeadJoints { pan: robot.body.state.head_pan, tilt: robot.body.state.head_tilt };
        let generation = robot.identity.generation;
        // A falling or lying body leans: its camera looks where the leaning head points.
        let lean = robot.body.load().tilt;
        let lens = self.pipeline.renderers().of(generation).lens();
        let pixels = lens.width() as usize * lens.height() as usize;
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
        let rng = camera.rng.clone();
        Sensor::skip(pixels, &mut camera.rng);
        let view = CameraView { body: pose, head, motion, lean: BodyLean { pitch: lean.pitch, roll: lean.roll } };
        Some(Shot {
            robot: index,
            generation,
            scene,
            view,
            lighting: camera.lighting,
            exposure: Timestamp::from_millis(now_ms),
            rng,
            pose_oracle,
        })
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
