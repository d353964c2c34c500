//! The head, moved independently of the walk (R-MOT-7).
//!
//! Angles in radians: pan positive turns the head to the left, tilt positive looks down. Every
//! target is clamped to the league's maximum head angles from `[hardware.head]`.

use serde::{Deserialize, Serialize};

use crate::config::Validation;

/// `[hardware.head]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeadConfig {
    /// Largest |pan| the league allows (radians).
    pub max_pan: f64,
    /// Largest tilt downwards and upwards (radians, both positive).
    pub max_tilt_down: f64,
    pub max_tilt_up: f64,
    /// centerBall: share of the measured offset corrected per call (1 = all of it at once).
    pub center_gain: f64,
    /// Head servo speed, radians per second.
    pub speed: f64,
}

impl HeadConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("head.max_pan", self.max_pan, 0.0, std::f64::consts::PI);
        v.range("head.max_tilt_down", self.max_tilt_down, 0.0, 1.6);
        v.range("head.max_tilt_up", self.max_tilt_up, 0.0, 1.6);
        v.range("head.center_gain", self.center_gain, 0.05, 1.0);
        v.range("head.speed", self.speed, 0.1, 20.0);
    }

    /// `(pan, tilt)` inside the league limits; a non-finite angle becomes 0.
    pub fn clamp(&self, pan: f64, tilt: f64) -> (f64, f64) {
        let finite = |x: f64| if x.is_finite() { x } else { 0.0 };
        (finite(pan).clamp(-self.max_pan, self.max_pan), finite(tilt).clamp(-self.max_tilt_up, self.max_tilt_down))
    }
}

/// The camera's opening angles (radians): 2009 ≈ 180° fisheye, 2008 80° lens.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraOpening {
    pub horizontal: f64,
    pub vertical: f64,
}

/// The ball's offset from the image centre, normalised: −1 … 1 from the left / top edge to the
/// right / bottom edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImageOffset {
    pub right: f64,
    pub down: f64,
}

/// centerBall (seed §4.1.1): turn pan and tilt by the normalised pixel offset of the ball,
/// converted to an angle with the camera's opening, clamped to the league's maximum head angle.
pub fn center_ball(head: &HeadConfig, camera: CameraOpening, pan: f64, tilt: f64, offset: ImageOffset) -> (f64, f64) {
    let right = offset.right.clamp(-1.0, 1.0);
    let down = offset.down.clamp(-1.0, 1.0);
    let pan = pan - head.center_gain * right * camera.horizontal / 2.0;
    let tilt = tilt + head.center_gain * down * camera.vertical / 2.0;
    head.clamp(pan, tilt)
}

/// The head's state: where it is commanded to point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HeadTarget {
    pub pan: f64,
    pub tilt: f64,
}

impl HeadTarget {
    /// A new target; returns the clamped angles.
    pub fn point(&mut self, head: &HeadConfig, pan: f64, tilt: f64) -> (f64, f64) {
        let (pan, tilt) = head.clamp(pan, tilt);
        self.pan = pan;
        self.tilt = tilt;
        (pan, tilt)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config() -> HeadConfig {
        HeadConfig { max_pan: 1.5, max_tilt_down: 1.2, max_tilt_up: 0.4, center_gain: 1.0, speed: 5.0 }
    }

    #[test]
    fn center_ball_turns_towards_the_ball_and_respects_the_limit() {
        let camera = CameraOpening { horizontal: 80f64.to_radians(), vertical: 60f64.to_radians() };
        // Ball at the right edge: the head turns right by half the opening angle.
        let (pan, tilt) = center_ball(&config(), camera, 0.0, 0.0, ImageOffset { right: 1.0, down: 0.0 });
        assert!((pan + 40f64.to_radians()).abs() < 1e-12);
        assert_eq!(tilt, 0.0);
        // Already far left: the limit holds.
        let (pan, _) = center_ball(&config(), camera, 1.4, 0.0, ImageOffset { right: -1.0, down: 0.0 });
        assert_eq!(pan, 1.5);
        let (_, tilt) = center_ball(&config(), camera, 0.0, 0.0, ImageOffset { right: 0.0, down: -1.0 });
        assert_eq!(tilt, -0.4);
    }
}
