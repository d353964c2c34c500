//! SupportFront (R-BEH-8, seed §4.3.1, fig. 4.17/4.19): the supporter stands in front of the
//! striker on the ball–goal line, facing the own goal, and walks backwards towards the
//! opponent goal while the striker dribbles — the ball is shielded between the two robots.
//! When a teammate's Kick id appears on the (virtual) id path, a shot is coming: it steps off
//! the shot line at once and stays off until `clear_hold_s` after the Kick id is gone.
//!
//! | situation (in this order) | reaction |
//! |---|---|
//! | Fallen from the motion level | Done(Fallen) |
//! | no ball (own or shared) for `ball.lost_s` | Done(Failure, BallLost) |
//! | a live teammate shows Kick | clearing: target `clear_offset` off the line, on the side it is already on |
//! | clearing, `clear_hold_s` since the Kick id went | back to shielding |
//! | the game does not allow walking | stand |
//! | within `stop_tolerance` (hysteresis to `restart_tolerance`) | stand |
//! | farther than `face_travel_distance` from the target | walk there straight, facing it (the ball in view) |
//! | otherwise | walk to the target facing the own goal (backwards as the ball advances), around robots in view (motor schema) |

use nalgebra::Vector2;

use super::helpers::ball::ball;
use super::helpers::drive::{fallen, request, Hold, HoldTolerances, Legs};
use super::helpers::field::{obstacles, opponent_goal, own_goal};
use super::helpers::head_control::follow_ball;
use crate::actors::levels::Behavior;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::clock::Timestamp;
use crate::vocabulary::ids::BehaviorId;
use crate::vocabulary::status::{Detail, Report, Status};
use crate::world::geometry::normalize_angle;
use crate::world::{BodyPosition, WorldModel};
use serde::{Deserialize, Serialize};

use super::params::WalkGains;
use crate::config::{Validate, Validation};

/// A live teammate is kicking (the striker's Kick id, R-ARCH-8).
pub fn teammate_kicking(world: &WorldModel) -> bool {
    world.alive_teammates().any(|mate| mate.ids.behavior == Some(BehaviorId::Kick))
}

/// The supporter's target in the body frame: `front` beyond the ball on the ball–goal line
/// (`to_goal`: unit vector ball → opponent goal), shifted `clear` to the side the robot is on.
pub fn front_target(ball: BodyPosition, to_goal: Vector2<f64>, front: f64, clear: f64) -> BodyPosition {
    let normal = Vector2::new(-to_goal.y, to_goal.x);
    // The robot (the body origin) relative to the ball, projected on the normal.
    let side = if normal.dot(&(-ball.vector())) >= 0.0 { 1.0 } else { -1.0 };
    BodyPosition::from_vector(ball.vector() + to_goal * front + normal * clear * side)
}

pub struct SupportFront {
    clearing_until: Option<Timestamp>,
    last_ball_at: Timestamp,
    hold: Hold,
    legs: Legs,
}

impl SupportFront {
    pub fn new() -> Self {
        SupportFront { clearing_until: None, last_ball_at: Timestamp::ZERO, hold: Hold::default(), legs: Legs::Unknown }
    }

    /// Whether it is off the shot line for the striker's kick.
    pub fn clearing(&self, now: Timestamp) -> bool {
        self.clearing_until.is_some_and(|until| now < until)
    }

    fn frame(&mut self, ctx: &Ctx<Behavior>) -> Progress {
        let params = &ctx.params().behavior;
        let p = &params.support_front;
        let now = ctx.now();
        let world = ctx.world();
        if teammate_kicking(&world) {
            self.clearing_until = Some(now.plus(std::time::Duration::from_secs_f64(p.clear_hold_s)));
        }
        let Some(belief) = ball(&world, now, &params.ball) else {
            if now.since(self.last_ball_at).as_secs_f64() > params.ball.lost_s {
                return Progress::Done(Report::with(Status::Failure, Detail::BallLost));
            }
            self.legs.stand(ctx);
            return Progress::Running;
        };
        self.last_ball_at = now;
        let b = belief.body;
        // Ball → opponent goal: from the opponent goal, else away from the own goal (2008).
        let to_goal = match (opponent_goal(&world), own_goal(&world)) {
            (Some(goal), _) => goal.vector() - b.vector(),
            (None, Some(own)) => b.vector() - own.vector(),
            (None, None) => Vector2::new(1.0, 0.0),
        };
        let to_goal = if to_goal.norm() > 1e-6 { to_goal / to_goal.norm() } else { Vector2::new(1.0, 0.0) };
        let clear = if self.clearing(now) { p.clear_offset } else { 0.0 };
        let target = front_target(b, to_goal, p.front_distance, clear);
        // Far from the target it walks there straight, facing where it goes — the ball, which
        // lies on the way, stays in view (R-ROLE-3's straight go-to-ball, the 2008 robots have
        // no pose to go by); near it, it faces the own goal: the direction −to_goal.
        let heading_error = if target.distance() > p.face_travel_distance {
            target.angle()
        } else {
            normalize_angle((-to_goal.y).atan2(-to_goal.x))
        };
        let sensors = world.sensors;
        let may_walk = world.game.may_walk();
        let lens = params.camera.lens(ctx.me().generation);
        let (pan, tilt) = follow_ball(&belief, b, &sensors, lens, &params.head);
        ctx.motion().head(pan, tilt);
        if !may_walk {
            self.legs.stand(ctx);
            return Progress::Running;
        }
        let heading = params.go_to_position.heading_tolerance;
        let tolerances = HoldTolerances { stop: p.stop_tolerance, restart: p.restart_tolerance, heading };
        // Around robots in view (the striker behind the ball among them), R-BEH-10.
        let walk = request(&p.walk, target.x, target.y, heading_error, &obstacles(&world), params);
        self.hold.stand_or_walk(ctx, &mut self.legs, (target.distance(), heading_error), walk, tolerances);
        Progress::Running
    }
}

impl Default for SupportFront {
    fn default() -> Self {
        Self::new()
    }
}

impl Scenario<Behavior> for SupportFront {
    fn id(&self) -> BehaviorId {
        BehaviorId::SupportFront
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if fallen(&trigger) {
            return Progress::Done(Report::new(Status::Fallen));
        }
        match trigger {
            Trigger::Started => {
                self.last_ball_at = ctx.now();
                self.frame(ctx)
            }
            Trigger::Percepts | Trigger::Teammates | Trigger::Game => self.frame(ctx),
            _ => Progress::Running,
        }
    }
}

/// `[planning.behavior.support_front]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportFrontParams {
    pub front_distance: f64,
    pub clear_offset: f64,
    pub clear_hold_s: f64,
    pub stop_tolerance: f64,
    pub restart_tolerance: f64,
    pub face_travel_distance: f64,
    pub walk: WalkGains,
}

impl Validate for SupportFrontParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.front_distance, 0.1, 3.0);
        crate::check_range!(v, self.clear_offset, 0.1, 3.0);
        crate::check_range!(v, self.clear_hold_s, 0.0, 30.0);
        crate::check_range!(v, self.stop_tolerance, 0.01, 2.0);
        crate::check_range!(v, self.restart_tolerance, self.stop_tolerance, 5.0);
        crate::check_range!(v, self.face_travel_distance, 0.0, 10.0);
        v.section("walk", &self.walk);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_target_is_on_the_line_and_clearing_moves_it_off_on_the_robots_side() {
        // Ball 1 m ahead, goal straight on: the robot itself is on the line (side +1 by tie).
        let on = front_target(BodyPosition::new(1.0, 0.0), Vector2::new(1.0, 0.0), 0.45, 0.0);
        assert!((on.x - 1.45).abs() < 1e-12 && on.y.abs() < 1e-12);
        // A robot right of the ball–goal line clears to the right.
        let off = front_target(BodyPosition::new(1.0, 0.3), Vector2::new(1.0, 0.0), 0.45, 0.7);
        assert!(off.y < 0.3 - 0.69);
    }
}
