//! Where the camera sits on the body and how the head turns it (seed eq. 4.1): a ray in the
//! camera frame is turned by the head tilt (about the camera's left axis, positive looking down)
//! and then by the head pan (about the vertical, positive to the left) into the body frame.
//!
//! Body frame: origin on the floor below the pan axis, x forwards, y to the left, z up. The
//! camera's optical centre is on the pan and tilt axes, `height` above the floor.

use nalgebra::{Rotation3, Vector3};
use serde::{Deserialize, Serialize};

use super::frame::HeadJoints;
use crate::world::BodyPosition;

/// A direction (or a point relative to the optical centre) in the camera frame: x along the
/// optical axis, y left, z up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraRay(pub Vector3<f64>);

/// A direction or point in the body frame (metres): x forwards, y left, z up from the floor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyVector(pub Vector3<f64>);

/// The camera on the head.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CameraMount {
    /// Height of the optical centre above the floor (m) with the robot standing.
    pub height: f64,
}

impl CameraMount {
    /// Camera frame → body frame for this head position: pan ∘ tilt.
    pub fn rotation(head: HeadJoints) -> Rotation3<f64> {
        Rotation3::from_axis_angle(&Vector3::z_axis(), head.pan)
            * Rotation3::from_axis_angle(&Vector3::y_axis(), head.tilt)
    }

    /// The optical centre in the body frame.
    pub fn optical_centre(&self) -> BodyVector {
        BodyVector(Vector3::new(0.0, 0.0, self.height))
    }

    /// A camera-frame direction as a body-frame direction.
    pub fn to_body(&self, head: HeadJoints, ray: CameraRay) -> BodyVector {
        BodyVector(Self::rotation(head) * ray.0)
    }

    /// A body-frame point as seen from the optical centre, in the camera frame.
    pub fn to_camera(&self, head: HeadJoints, point: BodyVector) -> CameraRay {
        CameraRay(Self::rotation(head).inverse() * (point.0 - self.optical_centre().0))
    }

    /// Where a camera ray meets the horizontal plane `plane_height` above the floor (the floor
    /// itself, or the ball's centre height), when it goes down to it.
    pub fn ground_point(&self, head: HeadJoints, ray: CameraRay, plane_height: f64) -> Option<BodyPosition> {
        let direction = self.to_body(head, ray).0;
        let drop = self.height - plane_height;
        if !(direction.z < -1e-9 && drop > 0.0) {
            return None;
        }
        let t = drop / -direction.z;
        let point = direction * t;
        (point.x.is_finite() && point.y.is_finite()).then(|| BodyPosition { x: point.x, y: point.y })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_straight_ahead_is_found_again_with_the_head_panned() {
        let mount = CameraMount { height: 0.5 };
        let ball = BodyVector(Vector3::new(1.0, 0.0, 0.0));
        for pan in [-1.0, 0.0, 1.0] {
            let head = HeadJoints { pan, tilt: 0.4 };
            let ray = mount.to_camera(head, ball);
            let found = mount.ground_point(head, ray, 0.0).unwrap();
            assert!((found.x - 1.0).abs() < 1e-9 && found.y.abs() < 1e-9, "pan {pan}: {found:?}");
        }
    }

    #[test]
    fn positive_tilt_looks_down_and_positive_pan_left() {
        let body = CameraMount::rotation(HeadJoints { pan: 0.0, tilt: 0.5 }) * Vector3::x();
        assert!(body.z < 0.0);
        let body = CameraMount::rotation(HeadJoints { pan: 0.5, tilt: 0.0 }) * Vector3::x();
        assert!(body.y > 0.0);
        let mount = CameraMount { height: 0.5 };
        assert_eq!(mount.ground_point(HeadJoints::default(), CameraRay(Vector3::x()), 0.0), None);
    }
}
