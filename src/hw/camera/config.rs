//! `[camera]` (`configs/defaults/camera.toml`, over it the team and robot files): the robot's
//! V4L2 camera — device, resolution, frame rate, exposure and white balance — and how long a
//! silent camera is waited for before it is reopened.

use serde::{Deserialize, Serialize};

use crate::config::Validation;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraConfig {
    /// The V4L2 device (`csbp robot --camera` names another one or a frame file).
    pub device: String,
    pub width: u32,
    pub height: u32,
    /// Frames per second asked of the driver.
    pub fps: f64,
    /// Exposure time (µs); 0 leaves the camera's automatic exposure on.
    pub exposure_us: u32,
    /// White-balance colour temperature (K); 0 leaves the automatic white balance on.
    pub white_balance_k: u32,
    /// A camera silent this long (ms) has stopped delivering: it is closed and reopened.
    pub stall_timeout_ms: u64,
    /// Between two attempts to reopen a missing camera (ms).
    pub reopen_interval_ms: u64,
}

impl CameraConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.rule("device", !self.device.is_empty(), "a device path such as /dev/video0");
        v.range("width", self.width, 16, 4096);
        v.rule("width", self.width % 2 == 0, "an even width (YUYV stores pixel pairs)");
        v.range("height", self.height, 16, 4096);
        v.range("fps", self.fps, 0.5, 120.0);
        v.range("exposure_us", self.exposure_us, 0, 1_000_000);
        v.rule(
            "white_balance_k",
            self.white_balance_k == 0 || (1_500..=15_000).contains(&self.white_balance_k),
            "0 (automatic) or a colour temperature in 1500 ..= 15000 K",
        );
        v.range("stall_timeout_ms", self.stall_timeout_ms, 10, 60_000);
        v.range("reopen_interval_ms", self.reopen_interval_ms, 10, 60_000);
        v.rule(
            "stall_timeout_ms",
            self.stall_timeout_ms as f64 >= 1000.0 / self.fps.max(0.5),
            "at least one frame period (1000 / fps ms)",
        );
    }

    /// The time between two frames (ms).
    pub fn period_ms(&self) -> u64 {
        (1000.0 / self.fps.max(0.5)).round() as u64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shipped() -> CameraConfig {
        let layers = crate::config::default_layers().unwrap();
        layers.section("camera").unwrap()
    }

    #[test]
    fn the_shipped_camera_is_valid_and_bad_values_are_named() {
        let mut v = Validation::default();
        shipped().validate(&mut v);
        assert!(v.into_problems().is_empty());
        let bad = CameraConfig { width: 641, fps: 12.0, white_balance_k: 900, stall_timeout_ms: 20, ..shipped() };
        let mut v = Validation::default();
        bad.validate(&mut v);
        let keys: Vec<String> = v.into_problems().into_iter().map(|p| p.key).collect();
        assert_eq!(keys, ["width", "white_balance_k", "stall_timeout_ms"]);
    }
}
