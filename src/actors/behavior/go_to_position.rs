//! GoToPosition(x, y) (R-BEH-9, seed §4.1.2): walk to a point of the field frame (optionally
//! ending with a heading), by the own localisation pose, around obstacles (motor schema).
//!
//! | percept frame | reaction |
//! |---|---|
//! | Fallen from the motion level | Done(Fallen) |
//! | the game does not allow walking | stand, wait |
//! | no pose for `no_pose_s` | Done(Failure, Disoriented) |
//! | no pose (yet) | stand, wait |
//! | within `position_tolerance` and `heading_tolerance` | stand, Done(Success, TargetReached) |
//! | otherwise | walk: far away facing the way, near turning to the heading |

use super::helpers::drive::{fallen, request, HoldTolerances, Legs};
use super::helpers::field::obstacles;
use super::params::{BehaviorParams, WalkGains};
use crate::actors::levels::Behavior;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::clock::Timestamp;
use crate::vocabulary::body::WalkRequest;
use crate::vocabulary::ids::BehaviorId;
use crate::vocabulary::status::{Detail, Report, Status};
use crate::world::geometry::normalize_angle;
use crate::world::{BodyPosition, FieldPosition, Pose};
use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};

/// How far a pose is from a target, and the walk that closes the gap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Steering {
    pub distance: f64,
    /// Remaining turn to the wished heading (0 without one).
    pub heading_error: f64,
    pub request: WalkRequest,
}

/// Steering towards `target` (field frame): the position error in the body frame drives f and
/// s; r turns to the direction of travel when farther than `face_travel_distance`, else to
/// `heading`.
pub fn steer(
    pose: Pose,
    target: FieldPosition,
    heading: Option<f64>,
    face_travel_distance: f64,
    gains: &WalkGains,
    obstacles: &[BodyPosition],
    params: &BehaviorParams,
) -> Steering {
    let heading_error = heading.map(|h| normalize_angle(h - pose.heading));
    steer_body(pose.to_body(target), heading_error, face_travel_distance, gains, obstacles, params)
}

/// Steering towards `target` in the body frame (without localisation): as [`steer`], with the
/// remaining turn to the wished heading given directly.
pub fn steer_body(
    target: BodyPosition,
    heading_error: Option<f64>,
    face_travel_distance: f64,
    gains: &WalkGains,
    obstacles: &[BodyPosition],
    params: &BehaviorParams,
) -> Steering {
    let distance = target.distance();
    let heading_error = heading_error.unwrap_or(0.0);
    let turn = if distance > face_travel_distance { target.angle() } else { heading_error };
    Steering { distance, heading_error, request: request(gains, target.x, target.y, turn, obstacles, params) }
}

pub struct GoToPosition {
    target: FieldPosition,
    heading: Option<f64>,
    legs: Legs,
    last_pose_at: Timestamp,
}

impl GoToPosition {
    /// `target` in the team's field frame; `heading` (radians) to end with, if any.
    pub fn new(target: FieldPosition, heading: Option<f64>) -> Self {
        GoToPosition { target, heading, legs: Legs::Unknown, last_pose_at: Timestamp::ZERO }
    }

    pub fn target(&self) -> FieldPosition {
        self.target
    }

    /// A new target while running (SearchBall follows the teammates' ball).
    pub fn retarget(&mut self, target: FieldPosition, heading: Option<f64>) {
        self.target = target;
        self.heading = heading;
    }

    /// One step on a percept frame (also used by the behaviors built on it).
    pub fn step(&mut self, ctx: &Ctx<Behavior>) -> Progress {
        let params = &ctx.params().behavior;
        let p = &params.go_to_position;
        let (pose, may_walk, obstacles) = {
            let world = ctx.world();
            (world.own_pose(), world.game.may_walk(), obstacles(&world))
        };
        let Some(pose) = pose else {
            if ctx.now().since(self.last_pose_at).as_secs_f64() > p.no_pose_s {
                return Progress::Done(Report::with(Status::Failure, Detail::Disoriented));
            }
            self.legs.stand(ctx);
            return Progress::Running;
        };
        self.last_pose_at = ctx.now();
        if !may_walk {
            self.legs.stand(ctx);
            return Progress::Running;
        }
        let s = steer(pose, self.target, self.heading, p.face_travel_distance, &p.walk, &obstacles, params);
        if s.distance <= p.position_tolerance && s.heading_error.abs() <= p.heading_tolerance {
            self.legs.stand(ctx);
            return Progress::Done(Report::with(Status::Success, Detail::TargetReached));
        }
        self.legs.walk(ctx, s.request);
        Progress::Running
    }

    /// Another part of a composite behavior moved the legs: command them afresh.
    pub fn forget_legs(&mut self) {
        self.legs = Legs::Unknown;
    }

    pub fn start(&mut self, ctx: &Ctx<Behavior>) {
        self.last_pose_at = ctx.now();
        self.legs = Legs::Unknown;
    }
}

impl Scenario<Behavior> for GoToPosition {
    fn id(&self) -> BehaviorId {
        BehaviorId::GoToPosition
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if fallen(&trigger) {
            return Progress::Done(Report::new(Status::Fallen));
        }
        match trigger {
            Trigger::Started => {
                self.start(ctx);
                self.step(ctx)
            }
            Trigger::Percepts | Trigger::Game => self.step(ctx),
            _ => Progress::Running,
        }
    }

    fn adopt(&mut self, newer: Box<dyn Scenario<Behavior>>, _ctx: &mut Ctx<Behavior>) -> Progress {
        if let Ok(newer) = newer.into_any().downcast::<GoToPosition>() {
            self.retarget(newer.target, newer.heading);
        }
        Progress::Running
    }
}

/// `[planning.behavior.go_to_position]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoToPositionParams {
    pub position_tolerance: f64,
    pub heading_tolerance: f64,
    pub restart_distance: f64,
    pub face_travel_distance: f64,
    pub no_pose_s: f64,
    pub walk: WalkGains,
}

impl GoToPositionParams {
    /// Holding a position as GoToPosition reaches one.
    pub fn hold_tolerances(&self) -> HoldTolerances {
        HoldTolerances {
            stop: self.position_tolerance,
            restart: self.restart_distance,
            heading: self.heading_tolerance,
        }
    }
}

impl Validate for GoToPositionParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.position_tolerance, 0.01, 2.0);
        crate::check_range!(v, self.heading_tolerance, 0.01, 3.2);
        crate::check_range!(v, self.restart_distance, self.position_tolerance, 5.0);
        crate::check_range!(v, self.face_travel_distance, 0.0, 10.0);
        crate::check_range!(v, self.no_pose_s, 0.1, 60.0);
        v.section("walk", &self.walk);
    }
}
