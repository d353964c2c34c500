//! The calibration of the simulated camera of each profile: what the world's renderer uses
//! (`[render.genXXXX].lens`, `[perception.genXXXX]` opening angle, camera height and frame rate).
//! The world hands it to each robot in its frame stream's welcome; a real robot without a
//! calibration of its own camera takes the shipped simulated camera's, which models it.

use crate::hw::camera::{CameraCalibration, CameraMount};
use crate::sim::config::SimConfig;
use crate::vocabulary::robot::Generation;

/// The calibration of a `generation` robot's simulated camera and its frame period (ms).
pub fn calibration(generation: Generation, sim: &SimConfig) -> (CameraCalibration, u32) {
    let camera = sim.perception.camera(generation);
    let calibration = CameraCalibration {
        lens: sim.render.profile(generation).lens,
        horizontal_fov: camera.fov_horizontal,
        mount: CameraMount { height: camera.camera_height },
    };
    let period_ms = (1000.0 / camera.fps.max(0.5)).round().max(1.0) as u32;
    (calibration, period_ms)
}

/// The same from the shipped simulation configuration.
pub fn shipped_calibration(generation: Generation) -> anyhow::Result<CameraCalibration> {
    let sim = SimConfig::defaults().map_err(|e| anyhow::anyhow!("the shipped camera calibration: {e}"))?;
    Ok(calibration(generation, &sim).0)
}
