//! Pointing the head (R-MOT-7, seed §4.1.1 centerBall, §4.1.4 eq. 4.1).
//!
//! Conventions: pan positive turns the head to the left, tilt positive looks down; image
//! coordinates are normalised, x to the right, y downwards, ±1 at the borders.

use super::ball::BallBelief;
use crate::actors::behavior::params::LensAngles;
use crate::world::percepts::ImagePoint;
use crate::world::{BodyPosition, BodySensors};
use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};

/// Where the head follows the ball: centerBall while the ball is in the image, else look at its
/// believed body-frame position (`at`: usually `belief.body`). Every behaviour that watches the
/// ball points its head this way.
pub fn follow_ball(
    belief: &BallBelief,
    at: BodyPosition,
    sensors: &BodySensors,
    lens: LensAngles,
    head: &HeadParams,
) -> (f64, f64) {
    match belief.image {
        Some(image) => center_ball(sensors.head_pan, sensors.head_tilt, image, lens, head),
        None => look_at(at, sensors.head_pan, sensors.head_tilt, head),
    }
}

/// centerBall: turn pan/tilt by the ball's normalised offset from the image centre, converted
/// to angles by the opening angle, clamped to the league's maximum head angle.
pub fn center_ball(pan: f64, tilt: f64, image: ImagePoint, lens: LensAngles, head: &HeadParams) -> (f64, f64) {
    let pan = pan - head.center_gain * image.x * lens.fov_horizontal / 2.0;
    let tilt = tilt + head.center_gain * image.y * lens.fov_vertical / 2.0;
    clamp(pan, tilt, head)
}

/// The ball is centred in the image.
pub fn centred(image: ImagePoint, head: &HeadParams) -> bool {
    image.x.abs() <= head.center_tolerance && image.y.abs() <= head.center_tolerance
}

/// The head cannot turn further towards the ball (it lies beyond the maximum head angle).
pub fn at_limit(pan: f64, image: ImagePoint, head: &HeadParams) -> bool {
    let tolerance = 1e-3;
    (pan >= head.max_pan - tolerance && image.x < 0.0) || (pan <= -head.max_pan + tolerance && image.x > 0.0)
}

pub fn clamp(pan: f64, tilt: f64, head: &HeadParams) -> (f64, f64) {
    (pan.clamp(-head.max_pan, head.max_pan), tilt.clamp(head.min_tilt, head.max_tilt))
}

/// Eq. 4.1: an object position seen in the frame of the camera, whose head is panned by α,
/// rotated into the body frame.
pub fn camera_to_body(camera: BodyPosition, alpha: f64) -> BodyPosition {
    let (sin, cos) = alpha.sin_cos();
    BodyPosition::new(cos * camera.x - sin * camera.y, sin * camera.x + cos * camera.y)
}

/// The inverse of eq. 4.1: a body-frame position as the camera panned by α sees it.
pub fn body_to_camera(body: BodyPosition, alpha: f64) -> BodyPosition {
    camera_to_body(body, -alpha)
}

/// Head pan/tilt that bring a body-frame point (a remembered or shared ball) into the image
/// centre horizontally: the camera-frame bearing of the point, added to the current pan.
pub fn look_at(body: BodyPosition, pan: f64, tilt: f64, head: &HeadParams) -> (f64, f64) {
    let camera = body_to_camera(body, pan);
    clamp(pan + camera.angle(), tilt, head)
}

/// `[planning.behavior.head]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeadParams {
    pub max_pan: f64,
    pub min_tilt: f64,
    pub max_tilt: f64,
    pub walk_tilt: f64,
    pub center_tolerance: f64,
    pub center_gain: f64,
}

impl Validate for HeadParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.max_pan, 0.0, 2.5);
        crate::check_range!(v, self.min_tilt, -1.6, 1.6);
        crate::check_range!(v, self.max_tilt, -1.6, 1.6);
        crate::check_rule!(v, self.max_tilt, self.max_tilt >= self.min_tilt, "max_tilt >= min_tilt");
        crate::check_range!(v, self.walk_tilt, self.min_tilt, self.max_tilt);
        crate::check_range!(v, self.center_tolerance, 0.0, 1.0);
        crate::check_range!(v, self.center_gain, 0.05, 1.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq_4_1_rotates_by_the_head_pan_and_back() {
        // A ball straight ahead of a camera panned 90° left lies to the robot's left.
        let body = camera_to_body(BodyPosition::new(1.0, 0.0), std::f64::consts::FRAC_PI_2);
        assert!(body.x.abs() < 1e-12 && (body.y - 1.0).abs() < 1e-12);
        let back = body_to_camera(body, std::f64::consts::FRAC_PI_2);
        assert!((back.x - 1.0).abs() < 1e-12 && back.y.abs() < 1e-12);
        // α = 0 leaves the position unchanged.
        assert_eq!(camera_to_body(BodyPosition::new(0.3, -0.2), 0.0), BodyPosition::new(0.3, -0.2));
    }

    #[test]
    fn center_ball_turns_towards_the_ball_and_stops_at_the_limit() {
        let head = HeadParams {
            max_pan: 1.0,
            min_tilt: -0.2,
            max_tilt: 1.2,
            walk_tilt: 0.3,
            center_tolerance: 0.1,
            center_gain: 1.0,
        };
        let lens = LensAngles { fov_horizontal: 1.4, fov_vertical: 1.05 };
        // Ball at the right border: pan right by half the opening angle.
        let (pan, tilt) = center_ball(0.0, 0.3, ImagePoint { x: 1.0, y: 0.0 }, lens, &head);
        assert!((pan + 0.7).abs() < 1e-12 && (tilt - 0.3).abs() < 1e-12);
        let (pan, _) = center_ball(-0.9, 0.3, ImagePoint { x: 1.0, y: 0.0 }, lens, &head);
        assert_eq!(pan, -1.0);
    }
}
