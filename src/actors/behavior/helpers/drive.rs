//! What every moving behavior shares: turning errors into walk requests (before the central
//! filter of the walk engine), the motor schema, and commanding the Motion level without
//! restarting what runs (R-ARCH-7).

use nalgebra::Vector2;

use super::motor_schema;
use crate::actors::behavior::params::BehaviorParams;
use crate::actors::levels::{Behavior, Motion};
use crate::actors::motion::{Stand, Walk};
use crate::actors::scenario::{Ctx, Scenario, Trigger};
use crate::vocabulary::body::WalkRequest;
use crate::vocabulary::ids::Level;
use crate::vocabulary::status::{Report, Status};
use crate::world::geometry::normalize_angle;
use crate::world::BodyPosition;
use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};

/// The walk request for a wished (forward, sideways) error and rotation error:
/// f, s proportional, |(f, s)| ≤ max_speed, then bent by the motor schema; r proportional and
/// limited; and never fast rotation together with fast sideways walking (the known walk
/// instability, R-MOT-4): |r| / `walk_safety.rotation` + |s| / `walk_safety.sideways` ≤ 1, the
/// sideways speed giving way.
pub fn request(
    gains: &WalkGains,
    forward: f64,
    sideways: f64,
    rotation: f64,
    obstacles: &[BodyPosition],
    params: &BehaviorParams,
) -> WalkRequest {
    let mut v = Vector2::new(gains.forward_gain * forward, gains.sideways_gain * sideways);
    if v.norm() > gains.max_speed {
        v *= gains.max_speed / v.norm();
    }
    let v = motor_schema::avoid(v, obstacles, &params.motor_schema);
    let safety = &params.walk_safety;
    let r = (gains.rotation_gain * rotation)
        .clamp(-gains.max_rotation, gains.max_rotation)
        .clamp(-safety.rotation, safety.rotation);
    // |r| / rotation + |s| / sideways ≤ 1: a convex set, so the walk filter's blend of two
    // safe requests is safe too.
    let sideways_limit = safety.sideways * (1.0 - r.abs() / safety.rotation).max(0.0);
    let s = v.y.clamp(-sideways_limit, sideways_limit);
    WalkRequest { forward: finite(v.x), sideways: finite(s), rotation: finite(r), inertia: gains.inertia }
}

fn finite(x: f64) -> f64 {
    if x.is_finite() {
        x
    } else {
        0.0
    }
}

/// r from the angle to the ball and the angle to the goal (seed §4.1.4): their arithmetic sum,
/// which turns robot, ball and goal onto one line. Taken as twice the bisector of the two
/// directions, which is the same sum while both lie ahead but stays right when they lie behind
/// (two angles near ±π would sum to a full turn, i.e. no turn at all).
pub fn attack_turn(ball_angle: f64, goal_angle: f64) -> f64 {
    let bisector = ball_angle + normalize_angle(goal_angle - ball_angle) / 2.0;
    2.0 * normalize_angle(bisector)
}

/// The motion level's Fallen reaches a behavior as a status from below (R-ARCH-6).
pub fn fallen(trigger: &Trigger) -> bool {
    matches!(trigger, Trigger::Below(update) if update.from == Level::Motion && update.report.status == Status::Fallen)
}

/// A status from the motion level: (id, report).
pub fn motion_status(trigger: &Trigger) -> Option<(crate::vocabulary::ids::ScenarioId, Report)> {
    match trigger {
        Trigger::Below(update) if update.from == Level::Motion => Some((update.id, update.report)),
        _ => None,
    }
}

/// What this behavior last asked of the legs; switches only on a change, so a running walk is
/// given a new speed (same id: adopted) and a stand is not stopped again and again.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Legs {
    #[default]
    Unknown,
    Walking(WalkRequest),
    Standing,
    /// A motion of its own (a kick, a stand-up motion, ortho-dribble).
    Other,
}

impl Legs {
    pub fn walk(&mut self, ctx: &Ctx<Behavior>, request: WalkRequest) {
        if *self != Legs::Walking(request) {
            ctx.motion().switch(Box::new(Walk::new(request)));
            *self = Legs::Walking(request);
        }
    }

    pub fn stand(&mut self, ctx: &Ctx<Behavior>) {
        if *self != Legs::Standing {
            ctx.motion().switch(Box::new(Stand::new()));
            *self = Legs::Standing;
        }
    }

    pub fn play(&mut self, ctx: &Ctx<Behavior>, motion: Box<dyn Scenario<Motion>>) {
        ctx.motion().switch(motion);
        *self = Legs::Other;
    }

    pub fn walking(&self) -> bool {
        matches!(self, Legs::Walking(_))
    }
}

/// When a held point counts as reached: within `stop` metres and `heading` radians; left
/// again beyond `restart` metres or twice the heading tolerance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoldTolerances {
    pub stop: f64,
    pub restart: f64,
    pub heading: f64,
}

/// Holding a point with hysteresis (R-ARCH-9): stand once within the stop tolerances, walk
/// again only beyond the restart ones. Every behaviour that holds a position goes through here.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Hold {
    holding: bool,
}

impl Hold {
    /// Whether to stand (true) or walk (false).
    pub fn update(&mut self, distance: f64, heading_error: f64, tolerances: HoldTolerances) -> bool {
        self.holding = if self.holding {
            distance <= tolerances.restart && heading_error.abs() <= 2.0 * tolerances.heading
        } else {
            distance <= tolerances.stop && heading_error.abs() <= tolerances.heading
        };
        self.holding
    }

    /// Stands the legs at the point, or walks them with `request` towards it.
    pub fn stand_or_walk(
        &mut self,
        ctx: &Ctx<Behavior>,
        legs: &mut Legs,
        (distance, heading_error): (f64, f64),
        request: WalkRequest,
        tolerances: HoldTolerances,
    ) {
        if self.update(distance, heading_error, tolerances) {
            legs.stand(ctx);
        } else {
            legs.walk(ctx, request);
        }
    }
}

/// Rotation and sideways walking together are unstable (R-MOT-4): behaviors keep
/// |r| / `rotation` + |s| / `sideways` ≤ 1 (rad/s, m/s).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WalkSafetyParams {
    pub sideways: f64,
    pub rotation: f64,
}

impl Validate for WalkSafetyParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.sideways, 0.01, 1.0);
        crate::check_range!(v, self.rotation, 0.05, 10.0);
    }
}

/// How a behavior turns a position error into a walk request (before the central filter).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WalkGains {
    pub forward_gain: f64,
    pub sideways_gain: f64,
    pub rotation_gain: f64,
    pub max_speed: f64,
    pub max_rotation: f64,
    pub inertia: f64,
}

impl Validate for WalkGains {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.forward_gain, 0.0, 20.0);
        crate::check_range!(v, self.sideways_gain, 0.0, 20.0);
        crate::check_range!(v, self.rotation_gain, 0.0, 20.0);
        crate::check_range!(v, self.max_speed, 0.0, 2.0);
        crate::check_range!(v, self.max_rotation, 0.0, 10.0);
        crate::check_range!(v, self.inertia, 0.0, 0.99);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_attack_turn_is_the_angle_sum_ahead_and_turns_round_when_both_are_behind() {
        assert!((attack_turn(0.2, 0.3) - 0.5).abs() < 1e-12);
        assert!((attack_turn(-0.4, 0.1) + 0.3).abs() < 1e-12);
        // Ball and goal both behind the robot: a full turn's worth, not zero.
        assert!(attack_turn(3.0, -3.0).abs() > 3.0);
    }
}
