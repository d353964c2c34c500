//! The simulated camera: each robot's YUYV frame rendered from ground truth, through its
//! profile's lens, with a label image of what every pixel truly shows.
//!
//! Rendering one robot's frame:
//!
//! ```text
//! let renderer = Renderer::for_profile(Generation::Gen2009, &sim_config)?;   // once
//! let scene = RenderScene { ball: Some(SceneBall { position, radius }), robots: vec![…] };
//! let view = CameraView { body: pose, head: HeadJoints { pan, tilt }, ..CameraView::default() };
//! let rendered = renderer.render(&scene, &view, &Lighting::NEUTRAL, exposure, &mut rng)?;
//! // rendered.frame: CameraFrame (YUYV image, exposure, head joints); rendered.labels: truth
//! ```
//!
//! `WorldCameras` renders the robots of a running `World` the same way, on a render thread of
//! its own (`frame_pipeline`): a frame exposed at one body cycle reaches its robot
//! `perception.delivery_cycles` body cycles later (the camera's readout and transfer).
//! Rendering draws only from the RNG it is handed, a fixed number of draws per frame: same
//! seed, same bytes.

pub mod bands;
pub mod blur;
pub mod cast;
pub mod config;
pub mod culling;
pub mod frame_buffers;
pub mod frame_pipeline;
pub mod ground;
pub mod labels;
pub mod lighting;
pub mod rays;
pub mod renderer;
pub mod scene;
pub mod sensor;
pub mod shapes;
pub mod shot;
pub mod solids;
pub mod uniform_tiles;
pub mod wall_tiles;
pub mod world_cameras;

pub use config::RenderConfig;
pub use labels::{LabelImage, ObjectExtent, SceneObject};
pub use lighting::Lighting;
pub use renderer::{RenderedFrame, Renderer};
pub use scene::{BodyLean, CameraMotion, CameraView, RenderScene, SceneBall, SceneRobot};
pub use shot::{Developed, Renderers, Shot};
pub use world_cameras::WorldCameras;

/// A frame that cannot be rendered.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderError {
    #[error("the scene has {solids} solids, the renderer holds at most {limit}")]
    TooManyObjects { solids: usize, limit: usize },
    #[error("rendered image: {0}")]
    Image(#[from] crate::hw::camera::FrameError),
}
