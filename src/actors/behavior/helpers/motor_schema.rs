//! Motor schema obstacle avoidance (R-BEH-10, seed §2.3.3): v = f(Σ gᵢ·vᵢ). The goal (the
//! wished walk direction) attracts, every obstacle within the radius repels — the more, the
//! nearer — each weighted; the sum is normalised back to the wished speed. Applied to (f, s)
//! of the walk triple before the central filter.

use nalgebra::Vector2;

use crate::world::BodyPosition;
use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};

/// The wished (f, s) bent around the obstacles (body frame).
pub fn avoid(wished: Vector2<f64>, obstacles: &[BodyPosition], params: &MotorSchemaParams) -> Vector2<f64> {
    let speed = wished.norm();
    if speed < 1e-9 {
        return wished;
    }
    let mut sum = wished / speed * params.goal_weight;
    let mut any = false;
    for obstacle in obstacles {
        let d = obstacle.distance();
        if d < params.obstacle_radius && d > 1e-6 {
            let away = -obstacle.vector() / d;
            // Only obstacles the robot walks towards matter.
            if away.dot(&wished) < 0.0 {
                sum += away * params.obstacle_weight * (params.obstacle_radius - d) / params.obstacle_radius;
                any = true;
            }
        }
    }
    if !any {
        return wished;
    }
    let norm = sum.norm();
    if norm < 1e-9 {
        // Goal and obstacles cancel: step aside to the left of the obstacle.
        return Vector2::new(-wished.y, wished.x);
    }
    sum / norm * speed
}

/// `[planning.behavior.motor_schema]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorSchemaParams {
    pub goal_weight: f64,
    pub obstacle_weight: f64,
    pub obstacle_radius: f64,
}

impl Validate for MotorSchemaParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.goal_weight, 0.0, 10.0);
        crate::check_range!(v, self.obstacle_weight, 0.0, 10.0);
        crate::check_range!(v, self.obstacle_radius, 0.0, 3.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> MotorSchemaParams {
        MotorSchemaParams { goal_weight: 1.0, obstacle_weight: 1.5, obstacle_radius: 0.6 }
    }

    #[test]
    fn no_obstacle_keeps_the_wish() {
        let v = avoid(Vector2::new(0.2, 0.0), &[BodyPosition::new(-0.3, 0.0)], &params());
        assert_eq!(v, Vector2::new(0.2, 0.0));
    }

    #[test]
    fn an_obstacle_ahead_left_bends_the_walk_to_the_right_at_the_same_speed() {
        let v = avoid(Vector2::new(0.2, 0.0), &[BodyPosition::new(0.3, 0.1)], &params());
        assert!(v.y < 0.0);
        assert!((v.norm() - 0.2).abs() < 1e-9);
    }
}
