//! One camera frame as the vision receives it.

use super::image::YuyvImage;
use crate::clock::Timestamp;

/// The head joint angles read back from the head servos at the frame's exposure (radians; pan
/// positive to the left, tilt positive looking down).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct HeadJoints {
    pub pan: f64,
    pub tilt: f64,
}

/// An image with the time it was exposed and where the head pointed then.
#[derive(Debug, Clone, PartialEq)]
pub struct CameraFrame {
    /// The middle of the exposure.
    pub exposure: Timestamp,
    pub image: YuyvImage,
    pub head: HeadJoints,
}
