//! DefendGoal (R-BEH-9, R-ROLE-4): the goalkeeper only. It stands `line_offset` in front of
//! the own goal line, between the ball and the goal centre, facing the field; a ball coming
//! fast at the goal and passing beside it makes it dive (GoalkeeperDive — a keeper-only motion,
//! after which it lies: Fallen, so the role stands it up).
//!
//! | situation (in this order) | reaction |
//! |---|---|
//! | Fallen from the motion level, or the dive ended | Done(Fallen) |
//! | diving | wait for the dive |
//! | ball nearer than `clear_distance` | Done(Success): the role clears the ball |
//! | ball seen nearer than `dive_distance`, approaching faster than `dive_approach_speed`, passing `dive_min_offset` beside | dive |
//! | no pose | stand, track the ball with the head |
//! | the game does not allow walking | stand |
//! | near the spot (hysteresis) | stand |
//! | otherwise | walk to the spot, facing the opponent goal |

use super::go_to_position::steer;
use super::helpers::ball::ball;
use super::helpers::drive::{fallen, motion_status, Hold, HoldTolerances, Legs};
use super::helpers::field::{obstacles, HALF_LENGTH};
use super::helpers::head_control::follow_ball;
use crate::actors::levels::Behavior;
use crate::actors::motion::PlayStatic;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::clock::Timestamp;
use crate::vocabulary::body::StaticMotion;
use crate::vocabulary::ids::{BehaviorId, MotionId, ScenarioId};
use crate::vocabulary::status::{Report, Status};
use crate::world::FieldPosition;
use serde::{Deserialize, Serialize};

use super::params::WalkGains;
use crate::config::{Validate, Validation};

pub struct DefendGoal {
    diving: bool,
    previous_ball: Option<(FieldPosition, Timestamp)>,
    hold: Hold,
    legs: Legs,
}

impl DefendGoal {
    pub fn new() -> Self {
        DefendGoal { diving: false, previous_ball: None, hold: Hold::default(), legs: Legs::Unknown }
    }

    fn frame(&mut self, ctx: &Ctx<Behavior>) -> Progress {
        let params = &ctx.params().behavior;
        let k = &params.defend_goal;
        let now = ctx.now();
        let world = ctx.world();
        let belief = ball(&world, now, &params.ball);
        let pose = world.own_pose();
        let sensors = world.sensors;
        let may_walk = world.game.may_walk();
        let obstacles = obstacles(&world);
        if let Some(belief) = belief {
            let lens = params.camera.lens(ctx.me().generation);
            let (pan, tilt) = follow_ball(&belief, belief.body, &sensors, lens, &params.head);
            ctx.motion().head(pan, tilt);
            if belief.body.distance() < k.clear_distance {
                return Progress::Done(Report::new(Status::Success));
            }
        }
        // The ball's velocity in the field frame from consecutive sightings.
        let seen_field = belief.filter(|b| b.image.is_some()).and_then(|b| b.field);
        let velocity = match (seen_field, self.previous_ball) {
            (Some(now_at), Some((before, then))) => {
                let dt = now.since(then).as_secs_f64();
                (dt > 1e-3).then(|| ((now_at.x - before.x) / dt, (now_at.y - before.y) / dt))
            }
            _ => None,
        };
        self.previous_ball = seen_field.map(|f| (f, now));
        if let (Some(pose), Some(b), Some((vx, vy))) = (pose, seen_field, velocity) {
            let approaching = -vx;
            if b.distance(pose.position) < k.dive_distance && approaching > k.dive_approach_speed {
                // Where the ball crosses the keeper's x line, relative to the keeper.
                let t = (b.x - pose.position.x) / approaching;
                let crossing = b.y + vy * t - pose.position.y;
                if crossing.abs() > k.dive_min_offset {
                    self.diving = true;
                    self.legs.play(ctx, Box::new(PlayStatic::new(StaticMotion::GoalkeeperDive)));
                    return Progress::Running;
                }
            }
        }
        let Some(pose) = pose else {
            self.legs.stand(ctx);
            return Progress::Running;
        };
        if !may_walk {
            self.legs.stand(ctx);
            return Progress::Running;
        }
        let ball_y = belief.and_then(|b| b.field).map_or(0.0, |f| f.y);
        let spot =
            FieldPosition::new(-HALF_LENGTH + k.line_offset, (ball_y * k.ball_follow_factor).clamp(-k.max_y, k.max_y));
        let gp = &params.go_to_position;
        let s = steer(pose, spot, Some(0.0), gp.face_travel_distance, &k.walk, &obstacles, params);
        let tolerances =
            HoldTolerances { stop: k.stop_tolerance, restart: k.restart_tolerance, heading: gp.heading_tolerance };
        self.hold.stand_or_walk(ctx, &mut self.legs, (s.distance, s.heading_error), s.request, tolerances);
        Progress::Running
    }
}

impl Default for DefendGoal {
    fn default() -> Self {
        Self::new()
    }
}

impl Scenario<Behavior> for DefendGoal {
    fn id(&self) -> BehaviorId {
        BehaviorId::DefendGoal
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if fallen(&trigger) {
            return Progress::Done(Report::new(Status::Fallen));
        }
        if self.diving {
            // After the dive the keeper lies on the ground.
            return match motion_status(&trigger) {
                Some((ScenarioId::Motion(MotionId::PlayStatic(StaticMotion::GoalkeeperDive)), report))
                    if report.status.is_terminal() =>
                {
                    Progress::Done(Report::new(Status::Fallen))
                }
                _ => Progress::Running,
            };
        }
        match trigger {
            Trigger::Started | Trigger::Percepts | Trigger::Game => self.frame(ctx),
            _ => Progress::Running,
        }
    }
}

/// `[planning.behavior.defend_goal]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DefendGoalParams {
    pub line_offset: f64,
    pub max_y: f64,
    pub ball_follow_factor: f64,
    pub dive_distance: f64,
    pub dive_min_offset: f64,
    pub dive_approach_speed: f64,
    pub clear_distance: f64,
    pub stop_tolerance: f64,
    pub restart_tolerance: f64,
    pub walk: WalkGains,
}

impl Validate for DefendGoalParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.line_offset, 0.0, 1.5);
        crate::check_range!(v, self.max_y, 0.0, 2.0);
        crate::check_range!(v, self.ball_follow_factor, 0.0, 1.0);
        crate::check_range!(v, self.dive_distance, 0.0, 3.0);
        crate::check_range!(v, self.dive_min_offset, 0.0, 1.0);
        crate::check_range!(v, self.dive_approach_speed, 0.0, 10.0);
        crate::check_range!(v, self.clear_distance, 0.0, 3.0);
        crate::check_range!(v, self.stop_tolerance, 0.01, 2.0);
        crate::check_range!(v, self.restart_tolerance, self.stop_tolerance, 5.0);
        v.section("walk", &self.walk);
    }
}
