//! A robot's own vision (perception mode `rendered`): the vision parameters, the robot's colour
//! table, and its camera's calibration (lens and mount), which the caller hands in — in a
//! simulated match the simulated camera's, as a real robot's would come from calibrating its
//! camera. Nothing here reads the simulator.

use std::path::Path;

use crate::hw::camera::{CameraMount, Lens};
use crate::vision::{table_file, Vision, VisionConfig};
use crate::vocabulary::robot::RobotIdentity;

/// The vision of robot `identity` with its camera's `lens` and `mount`: `vision_file` (None:
/// the shipped `configs/vision/vision.toml`) and the robot's colour table from it. A missing or
/// corrupt table is an error naming the file and the reason.
pub fn load_vision(
    identity: RobotIdentity,
    lens: Lens,
    mount: CameraMount,
    vision_file: Option<&Path>,
) -> anyhow::Result<Vision> {
    let config = match vision_file {
        Some(file) => VisionConfig::load(file)?,
        None => VisionConfig::shipped()?,
    };
    let table = table_file::load(&config.colour_table_file(identity.generation, identity.number))?;
    Ok(Vision::new(config, table, lens, mount))
}
