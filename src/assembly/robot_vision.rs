//! A simulated robot's own vision (perception mode `rendered`): the vision parameters, the
//! robot's colour table, and the lens and mount of its profile's camera — its calibration, the
//! same numbers the simulator's renderer images through. Nothing here reads the world's truth.

use std::path::Path;

use crate::sim::config::SimConfig;
use crate::sim::render::Renderer;
use crate::vision::{table_file, Vision, VisionConfig};
use crate::vocabulary::robot::RobotIdentity;

/// The vision of robot `identity`: `vision_file` (None: the shipped `configs/vision/vision.toml`)
/// and the robot's colour table from it. A missing or corrupt table is an error naming the file
/// and the reason.
pub fn load_vision(identity: RobotIdentity, sim: &SimConfig, vision_file: Option<&Path>) -> anyhow::Result<Vision> {
    let config = match vision_file {
        Some(file) => VisionConfig::load(file)?,
        None => VisionConfig::shipped()?,
    };
    let table = table_file::load(&config.colour_table_file(identity.generation, identity.number))?;
    let camera = Renderer::for_profile(identity.generation, sim)?;
    Ok(Vision::new(config, table, *camera.lens(), camera.mount()))
}
