//! getPositionError (seed §4.1.4, fig. 4.8): the error between where an object is and where
//! the behavior wants it relative to the robot, plus the object's angle. The thesis' target
//! P(x, y) = (0, 20 cm) (x sideways, y forwards) is the body-frame point (0.20, 0) here.

use crate::world::BodyPosition;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PositionError {
    /// How far the object is ahead of where it should be (walk forwards to reduce it).
    pub forward: f64,
    /// How far it is to the left of where it should be (walk left to reduce it).
    pub sideways: f64,
    /// The object's bearing, radians, positive to the left.
    pub angle: f64,
}

impl PositionError {
    pub fn distance(&self) -> f64 {
        self.forward.hypot(self.sideways)
    }
}

/// The error of `object` (body frame) against the wished body-frame position `target`.
pub fn position_error(object: BodyPosition, target: BodyPosition) -> PositionError {
    PositionError { forward: object.x - target.x, sideways: object.y - target.y, angle: object.angle() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_error_is_zero_with_the_ball_20_cm_ahead() {
        let e = position_error(BodyPosition::new(0.2, 0.0), BodyPosition::new(0.2, 0.0));
        assert_eq!((e.forward, e.sideways, e.angle), (0.0, 0.0, 0.0));
        let e = position_error(BodyPosition::new(1.0, -0.5), BodyPosition::new(0.2, 0.0));
        assert!((e.forward - 0.8).abs() < 1e-12 && (e.sideways + 0.5).abs() < 1e-12 && e.angle < 0.0);
    }
}
