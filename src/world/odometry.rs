//! The walk's odometry as the body sensors carry it: the displacement the walk engine intended,
//! integrated since the body started, in the body's own odometry frame (its pose at power-on is
//! the origin). Integrated rather than per cycle, so that a sensor message lost on the way (a
//! robot process's world link is UDP) loses no displacement: the receiver takes the difference
//! of two readings.

use serde::{Deserialize, Serialize};

use super::geometry::normalize_angle;

/// The integrated intended displacement: position (metres) and heading (radians) in the
/// odometry frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Odometry {
    pub x: f64,
    pub y: f64,
    pub heading: f64,
}

/// A displacement in the body frame at its start: forward, left (metres), turn (radians).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct OdometryStep {
    pub forward: f64,
    pub left: f64,
    pub turn: f64,
}

impl Odometry {
    /// The odometry after one more step of the walk.
    pub fn step(self, step: OdometryStep) -> Odometry {
        let (sin, cos) = self.heading.sin_cos();
        Odometry {
            x: self.x + cos * step.forward - sin * step.left,
            y: self.y + sin * step.forward + cos * step.left,
            heading: normalize_angle(self.heading + step.turn),
        }
    }

    /// The step that leads from `earlier` to this reading (in `earlier`'s body frame).
    pub fn since(self, earlier: Odometry) -> OdometryStep {
        let (dx, dy) = (self.x - earlier.x, self.y - earlier.y);
        let (sin, cos) = earlier.heading.sin_cos();
        OdometryStep {
            forward: cos * dx + sin * dy,
            left: -sin * dx + cos * dy,
            turn: normalize_angle(self.heading - earlier.heading),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_difference_of_two_readings_is_the_step_between_them() {
        let start = Odometry { x: 1.0, y: -0.5, heading: 0.7 };
        let step = OdometryStep { forward: 0.04, left: -0.01, turn: 0.05 };
        let back = start.step(step).since(start);
        assert!((back.forward - step.forward).abs() < 1e-12);
        assert!((back.left - step.left).abs() < 1e-12);
        assert!((back.turn - step.turn).abs() < 1e-12);
    }
}
