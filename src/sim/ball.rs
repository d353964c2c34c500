//! Ball physics: rolling with constant friction deceleration, kicks, bounces off posts, goal
//! walls and robots. Ground truth, absolute frame.

use super::config::BallConfig;
use super::field::{AbsolutePosition, Field};
use crate::world::hypot::hypot;

/// A circle the ball can hit this step: a robot's footprint with its velocity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingCircle {
    pub centre: AbsolutePosition,
    pub radius: f64,
    /// Velocity (m/s) of the circle.
    pub velocity: (f64, f64),
    /// Index of the robot (for "last touched").
    pub robot: usize,
}

/// The ball's ground-truth state.
#[derive(Debug, Clone, PartialEq)]
pub struct Ball {
    pub position: AbsolutePosition,
    /// m/s.
    pub velocity: (f64, f64),
    /// The robot (world index) that touched it last.
    pub last_touch: Option<usize>,
}

/// What happened to the ball in one step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct BallStep {
    pub hit_post: bool,
    pub touched_by: Option<usize>,
}

impl Ball {
    pub fn at(position: AbsolutePosition) -> Ball {
        Ball { position, velocity: (0.0, 0.0), last_touch: None }
    }

    pub fn speed(&self) -> f64 {
        hypot(self.velocity.0, self.velocity.1)
    }

    /// Sets the ball rolling in `direction` (radians, absolute) at `speed` (m/s).
    pub fn kick(&mut self, direction: f64, speed: f64, by: usize) {
        let (sin, cos) = direction.sin_cos();
        self.velocity = (cos * speed, sin * speed);
        self.last_touch = Some(by);
    }

    /// Where a ball rolling at `speed` comes to rest, measured along its path: v² / (2a).
    pub fn stopping_distance(config: &BallConfig, speed: f64) -> f64 {
        speed * speed / (2.0 * config.deceleration)
    }

    /// Advances the ball by `dt` seconds: friction, then collisions.
    pub fn step(&mut self, dt: f64, config: &BallConfig, field: &Field, robots: &[MovingCircle]) -> BallStep {
        let mut result = BallStep::default();
        self.roll(dt, config);
        for (centre, radius) in field.round_obstacles() {
            if bounce_off_circle(self, centre, radius + config.radius, (0.0, 0.0), config.post_restitution) {
                result.hit_post = true;
            }
        }
        for (a, b) in field.goal_walls() {
            if bounce_off_segment(self, a, b, config.radius, config.post_restitution) {
                result.hit_post = true;
            }
        }
        for robot in robots {
            if bounce_off_circle(
                self,
                robot.centre,
                robot.radius + config.radius,
                robot.velocity,
                config.robot_restitution,
            ) {
                self.last_touch = Some(robot.robot);
                result.touched_by = Some(robot.robot);
            }
        }
        result
    }

    /// Friction: constant deceleration; a ball slower than what one step removes stops exactly
    /// after v²/(2a).
    fn roll(&mut self, dt: f64, config: &BallConfig) {
        let speed = self.speed();
        if speed <= 1e-12 {
            self.velocity = (0.0, 0.0);
            return;
        }
        let (ux, uy) = (self.velocity.0 / speed, self.velocity.1 / speed);
        let dv = config.deceleration * dt;
        // Slower than one step of friction takes, or than the rest speed: it rolls out the
        // rest of its stopping distance and lies still.
        if speed <= dv.max(config.rest_speed) {
            let d = speed * speed / (2.0 * config.deceleration);
            self.position = AbsolutePosition::new(self.position.x + ux * d, self.position.y + uy * d);
            self.velocity = (0.0, 0.0);
        } else {
            let d = speed * dt - 0.5 * config.deceleration * dt * dt;
            self.position = AbsolutePosition::new(self.position.x + ux * d, self.position.y + uy * d);
            let v = speed - dv;
            self.velocity = (ux * v, uy * v);
        }
    }
}

/// Bounces the ball off a circle of combined radius `reach` around `centre` moving at
/// `velocity`; returns whether they touched.
fn bounce_off_circle(
    ball: &mut Ball,
    centre: AbsolutePosition,
    reach: f64,
    velocity: (f64, f64),
    restitution: f64,
) -> bool {
    let (dx, dy) = (ball.position.x - centre.x, ball.position.y - centre.y);
    let distance = hypot(dx, dy);
    if distance >= reach {
        return false;
    }
    let (nx, ny) = if distance > 1e-9 { (dx / distance, dy / distance) } else { (1.0, 0.0) };
    // Out of the overlap.
    ball.position = AbsolutePosition::new(centre.x + nx * reach, centre.y + ny * reach);
    let (rx, ry) = (ball.velocity.0 - velocity.0, ball.velocity.1 - velocity.1);
    let approach = rx * nx + ry * ny;
    if approach < 0.0 {
        let k = (1.0 + restitution) * approach;
        ball.velocity = (velocity.0 + rx - k * nx, velocity.1 + ry - k * ny);
    }
    true
}

/// Bounces the ball off the wall segment a–b; returns whether it touched.
fn bounce_off_segment(
    ball: &mut Ball,
    a: AbsolutePosition,
    b: AbsolutePosition,
    radius: f64,
    restitution: f64,
) -> bool {
    let Some(closest) = ball.position.closest_on_segment(a, b) else { return false };
    bounce_off_circle(ball, closest, radius, (0.0, 0.0), restitution)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::config::SimConfig;

    #[test]
    fn a_ball_against_a_post_bounces_back() {
        let config = SimConfig::defaults().unwrap_or_else(|e| panic!("{e}"));
        let field = Field::new(&config.field);
        let post = field.goals[0].left_post;
        let mut ball = Ball::at(AbsolutePosition::new(post.x - 0.5, post.y));
        ball.kick(0.0, 2.0, 0);
        let mut hit = false;
        for _ in 0..100 {
            hit |= ball.step(0.02, &config.ball, &field, &[]).hit_post;
        }
        assert!(hit);
        assert!(ball.position.x < post.x, "ball came back: {:?}", ball.position);
    }
}
