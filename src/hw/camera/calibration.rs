//! A camera's calibration as the vision needs it: the lens's projection and opening angle (the
//! pixel grid follows from each frame's size) and where the camera sits on the body. A robot's
//! own camera has one from calibrating it; the simulated camera hands over the one it renders
//! with.

use serde::{Deserialize, Serialize};

use super::lens::{Lens, LensError, LensKind};
use super::mount::CameraMount;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CameraCalibration {
    pub lens: LensKind,
    /// The horizontal opening angle (radians) across the full image width.
    pub horizontal_fov: f64,
    pub mount: CameraMount,
}

impl CameraCalibration {
    /// The lens for frames of `width` × `height` pixels.
    pub fn lens_for(&self, width: u32, height: u32) -> Result<Lens, LensError> {
        Lens::new(self.lens, width, height, self.horizontal_fov)
    }
}
