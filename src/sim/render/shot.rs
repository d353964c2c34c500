//! One robot's exposure, owned: everything its frame is rendered from (the scene, the camera's
//! view and motion, the camera's light and its noise generator), so that it can be rendered on
//! another thread and later than it was taken.

use rand_chacha::ChaCha8Rng;

use super::lighting::Lighting;
use super::renderer::Renderer;
use super::scene::{CameraView, RenderScene};
use super::RenderError;
use crate::clock::Timestamp;
use crate::hw::camera::{CameraFrame, LensError};
use crate::sim::config::SimConfig;
use crate::vocabulary::robot::Generation;
use crate::world::Pose;

/// The simulated cameras of both generations' profiles.
#[derive(Debug, Clone)]
pub struct Renderers {
    gen2009: Renderer,
    gen2008: Renderer,
}

impl Renderers {
    /// Both profiles' cameras at their configured resolutions.
    pub fn new(sim: &SimConfig) -> Result<Renderers, LensError> {
        Ok(Renderers {
            gen2009: Renderer::for_profile(Generation::Gen2009, sim)?,
            gen2008: Renderer::for_profile(Generation::Gen2008, sim)?,
        })
    }

    /// The same cameras rendering each frame on the calling thread alone.
    pub fn single_threaded(self) -> Renderers {
        Renderers { gen2009: self.gen2009.on_threads(1), gen2008: self.gen2008.on_threads(1) }
    }

    /// The camera a robot of `generation` carries (the 2010 robots kept the 2009 camera).
    pub fn of(&self, generation: Generation) -> &Renderer {
        match generation {
            Generation::Gen2009 | Generation::Gen2010 => &self.gen2009,
            Generation::Gen2008 => &self.gen2008,
        }
    }
}

/// What robot `robot`'s camera takes at `exposure`.
#[derive(Debug, Clone)]
pub struct Shot {
    pub robot: usize,
    pub generation: Generation,
    pub scene: RenderScene,
    pub view: CameraView,
    pub lighting: Lighting,
    pub exposure: Timestamp,
    /// The camera's noise generator as the exposure finds it (the camera's own has moved on
    /// past this frame's noise).
    pub rng: ChaCha8Rng,
    /// Carried along to the frame, not rendered: the pose the simulator's localisation model
    /// gave at the exposure.
    pub pose_oracle: Option<Pose>,
}

/// A rendered shot: a frame exposed at an earlier body cycle, ready for its robot, with the
/// shot's localisation-model pose.
#[derive(Debug)]
pub struct Developed {
    pub robot: usize,
    pub frame: Result<CameraFrame, RenderError>,
    pub pose_oracle: Option<Pose>,
}

impl Shot {
    /// The frame the robot receives (no label image).
    pub fn develop(mut self, renderers: &Renderers) -> Developed {
        let renderer = renderers.of(self.generation);
        let frame = renderer.render_frame(&self.scene, &self.view, &self.lighting, self.exposure, &mut self.rng);
        Developed { robot: self.robot, frame, pose_oracle: self.pose_oracle }
    }
}
