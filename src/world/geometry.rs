//! Coordinate frames in the types.
//!
//! * [`FieldPosition`]: the team's field frame, in metres. Origin at the centre spot, +x towards
//!   the opponent goal, +y to the left when looking at the opponent goal. Teammates share it, so
//!   it is what goes into team packets.
//! * [`BodyPosition`]: the robot's body frame, in metres. Origin between the feet, +x forwards,
//!   +y to the left.
//! * [`Pose`]: a robot's position and heading (radians, counter-clockwise from +x) in the field
//!   frame.
//!
//! Angles are radians, distances metres, everywhere.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// A point in the team's field frame (metres, +x towards the opponent goal).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FieldPosition {
    pub x: f64,
    pub y: f64,
}

/// A point in the robot's body frame (metres, +x forwards, +y left).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct BodyPosition {
    pub x: f64,
    pub y: f64,
}

/// Position and heading of a robot in the team's field frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Pose {
    pub position: FieldPosition,
    /// Radians, counter-clockwise from +x.
    pub heading: f64,
}

impl FieldPosition {
    pub const fn new(x: f64, y: f64) -> Self {
        FieldPosition { x, y }
    }
    pub fn vector(self) -> Vector2<f64> {
        Vector2::new(self.x, self.y)
    }
    pub fn from_vector(v: Vector2<f64>) -> Self {
        FieldPosition { x: v.x, y: v.y }
    }
    pub fn distance(self, other: FieldPosition) -> f64 {
        (self.vector() - other.vector()).norm()
    }
}

impl BodyPosition {
    pub const fn new(x: f64, y: f64) -> Self {
        BodyPosition { x, y }
    }
    pub fn vector(self) -> Vector2<f64> {
        Vector2::new(self.x, self.y)
    }
    pub fn from_vector(v: Vector2<f64>) -> Self {
        BodyPosition { x: v.x, y: v.y }
    }
    pub fn distance(self) -> f64 {
        self.vector().norm()
    }
    /// Bearing of the point seen from the robot, radians, 0 straight ahead, positive to the left.
    pub fn angle(self) -> f64 {
        self.y.atan2(self.x)
    }
}

impl Pose {
    pub const fn new(x: f64, y: f64, heading: f64) -> Self {
        Pose { position: FieldPosition { x, y }, heading }
    }

    /// A field point expressed in this robot's body frame.
    pub fn to_body(&self, point: FieldPosition) -> BodyPosition {
        let d = point.vector() - self.position.vector();
        let (sin, cos) = self.heading.sin_cos();
        BodyPosition { x: cos * d.x + sin * d.y, y: -sin * d.x + cos * d.y }
    }

    /// A body-frame point of this robot expressed in the field frame.
    pub fn to_field(&self, point: BodyPosition) -> FieldPosition {
        let (sin, cos) = self.heading.sin_cos();
        FieldPosition {
            x: self.position.x + cos * point.x - sin * point.y,
            y: self.position.y + sin * point.x + cos * point.y,
        }
    }
}

/// Wraps an angle to (−π, π].
pub fn normalize_angle(angle: f64) -> f64 {
    // The remainder of a value smaller than the divisor is the value itself, exactly; skipping
    // the division there gives the same bits for a fraction of the cost (the filter wraps
    // differences of wrapped angles millions of times a match).
    let mut a = if angle.abs() < std::f64::consts::TAU { angle } else { angle % std::f64::consts::TAU };
    if a <= -std::f64::consts::PI {
        a += std::f64::consts::TAU;
    } else if a > std::f64::consts::PI {
        a -= std::f64::consts::TAU;
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn body_and_field_frames_round_trip() {
        let pose = Pose::new(1.0, -0.5, 0.7);
        let p = FieldPosition::new(2.0, 0.3);
        let back = pose.to_field(pose.to_body(p));
        assert!((back.x - p.x).abs() < 1e-12 && (back.y - p.y).abs() < 1e-12);
    }

    #[test]
    fn a_point_ahead_is_at_positive_x() {
        let pose = Pose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        let b = pose.to_body(FieldPosition::new(0.0, 1.0));
        assert!((b.x - 1.0).abs() < 1e-12 && b.y.abs() < 1e-12);
    }

    #[test]
    fn angles_wrap() {
        assert!((normalize_angle(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((normalize_angle(-0.5) + 0.5).abs() < 1e-12);
    }

    /// The wrap without the division below a turn is the wrap with it, bit for bit: the
    /// simulation's log hash rests on it.
    #[test]
    fn the_wrap_below_a_turn_has_the_bits_of_the_division() {
        let by_division = |angle: f64| {
            let mut a = angle % std::f64::consts::TAU;
            if a <= -std::f64::consts::PI {
                a += std::f64::consts::TAU;
            } else if a > std::f64::consts::PI {
                a -= std::f64::consts::TAU;
            }
            a
        };
        let tau = std::f64::consts::TAU;
        let mut angles = vec![0.0, -0.0, tau, -tau, std::f64::consts::PI, -std::f64::consts::PI, f64::NAN];
        // The neighbours of a turn: just below it (no division) and just above it (division).
        let (below, above) = (f64::from_bits(tau.to_bits() - 1), f64::from_bits(tau.to_bits() + 1));
        angles.extend([below, -below, above, -above, 1e-300, -7.0 * tau + 0.1]);
        angles.extend((0..20_000).map(|k| (k as f64 - 10_000.0) * 0.001_37));
        for angle in angles {
            assert_eq!(normalize_angle(angle).to_bits(), by_division(angle).to_bits(), "angle {angle:e}");
        }
    }
}
