//! Dribble (R-BEH-5, seed §4.1.5, fig. 4.12): like ApproachBall, but the target is the ball
//! centred between the feet (feet located in the image); moves the ball towards the opponent
//! goal until it is `shot_distance_m` from it. Two sub-scenarios, shown in the id:
//! frontal dribbling (Dribble, the walk) and ortho-dribbling (OrthoDribble, pushing the ball
//! sideways) when an obstacle is directly in front. The 2008 robots have no ortho-dribble: they
//! keep r = 0 and push on until the ball rolls free.
//!
//! | situation (in this order) | reaction |
//! |---|---|
//! | Fallen from the motion level | Done(Fallen) |
//! | ball not seen for `ball.lost_s` | Done(Failure, BallLost) |
//! | ball farther than `ball_too_far` (control lost) | Done(Failure, BallTooFar) |
//! | ball within `shot_distance_m` of the opponent goal | Done(Success) |
//! | the game does not allow walking | stand, wait |
//! | frontal, 2009, obstacle ahead | ortho-dribble away from it |
//! | ortho, no obstacle for `obstacle_clear_frames` frames | frontal |
//! | frontal | walk: f, s from the error to the feet target plus the push, bent around robots beside the path (motor schema), r = ball + goal angle |

use super::helpers::ball::{ball, seen_within};
use super::helpers::drive::{attack_turn, fallen, request, Legs};
use super::helpers::feet::Feet;
use super::helpers::field::{obstacles, opponent_goal, OPPONENT_GOAL};
use super::helpers::head_control::center_ball;
use super::helpers::position_error::position_error;
use crate::actors::levels::Behavior;
use crate::actors::motion::OrthoDribble;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::body::Side;
use crate::vocabulary::ids::BehaviorId;
use crate::vocabulary::robot::Generation;
use crate::vocabulary::status::{Detail, Report, Status};
use crate::world::BodyPosition;
use serde::{Deserialize, Serialize};

use super::params::WalkGains;
use crate::config::{Validate, Validation};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Frontal,
    Ortho(Side),
}

pub struct Dribble {
    shot_distance: f64,
    mode: Mode,
    clear_frames: u32,
    feet: Feet,
    legs: Legs,
}

impl Dribble {
    /// `shot_distance_m`: dribble until the ball is this close to the opponent goal centre
    /// (0: dribble over the line).
    pub fn new(shot_distance_m: f64) -> Self {
        Dribble {
            shot_distance: shot_distance_m.max(0.0),
            mode: Mode::Frontal,
            clear_frames: 0,
            feet: Feet::default(),
            legs: Legs::Unknown,
        }
    }

    fn frame(&mut self, ctx: &Ctx<Behavior>) -> Progress {
        let params = &ctx.params().behavior;
        let d = &params.dribble;
        let now = ctx.now();
        let (belief, goal, pose, feet, obstacles, sensors, may_walk) = {
            let world = ctx.world();
            if !seen_within(&world, now, params.ball.lost_s) {
                return Progress::Done(Report::with(Status::Failure, Detail::BallLost));
            }
            let feet = self.feet.update(&world, now, d.feet_fallback_s, &params.kick);
            (
                ball(&world, now, &params.ball),
                opponent_goal(&world),
                world.own_pose(),
                feet,
                obstacles(&world),
                world.sensors,
                world.game.may_walk(),
            )
        };
        let Some(belief) = belief else {
            return Progress::Done(Report::with(Status::Failure, Detail::BallLost));
        };
        let b = belief.body;
        if b.distance() > d.ball_too_far {
            return Progress::Done(Report::with(Status::Failure, Detail::BallTooFar));
        }
        let ball_to_goal = match (pose, goal) {
            (Some(pose), _) => Some(pose.to_field(b).distance(OPPONENT_GOAL)),
            (None, Some(goal)) => Some((goal.vector() - b.vector()).norm()),
            (None, None) => None,
        };
        if ball_to_goal.is_some_and(|distance| distance <= self.shot_distance) {
            return Progress::Done(Report::new(Status::Success));
        }
        if let Some(image) = belief.image {
            let lens = params.camera.lens(ctx.me().generation);
            let (pan, tilt) = center_ball(sensors.head_pan, sensors.head_tilt, image, lens, &params.head);
            ctx.motion().head(pan, tilt);
        }
        if !may_walk {
            self.legs.stand(ctx);
            return Progress::Running;
        }
        let is_ahead =
            |o: &BodyPosition| o.x > 0.0 && o.x < d.obstacle_ahead_distance && o.y.abs() < d.obstacle_half_width;
        let ahead = obstacles.iter().copied().filter(is_ahead).min_by(|a, b| a.x.total_cmp(&b.x));
        let generation = ctx.me().generation;
        // Sub-scenario table.
        self.mode = match (self.mode, ahead, generation) {
            (Mode::Frontal, Some(o), Generation::Gen2009 | Generation::Gen2010) => {
                self.clear_frames = 0;
                let side = if o.y >= 0.0 { Side::Right } else { Side::Left };
                self.legs.play(ctx, Box::new(OrthoDribble::new(side)));
                Mode::Ortho(side)
            }
            (Mode::Ortho(side), Some(_), _) => {
                self.clear_frames = 0;
                Mode::Ortho(side)
            }
            (Mode::Ortho(side), None, _) => {
                self.clear_frames += 1;
                if self.clear_frames >= d.obstacle_clear_frames {
                    Mode::Frontal
                } else {
                    Mode::Ortho(side)
                }
            }
            (Mode::Frontal, _, _) => Mode::Frontal,
        };
        if self.mode != Mode::Frontal {
            return Progress::Running;
        }
        let (left, right) = feet;
        let target = BodyPosition::new((left.x + right.x) / 2.0 + d.ball_ahead_of_feet, (left.y + right.y) / 2.0);
        let error = position_error(b, target);
        let goal_angle = goal.map_or(0.0, |g| g.angle());
        // 2008 against an obstacle: r = 0, push on until the ball rolls free.
        let turn = if ahead.is_some() { 0.0 } else { attack_turn(error.angle, goal_angle) };
        let push = d.push_speed * (1.0 - (error.sideways.abs() / d.obstacle_half_width).min(1.0));
        // The robots beside the path bend it (motor schema, R-BEH-10); the one directly ahead is
        // the ortho-dribble's (2009) or is pushed into (2008), not walked around.
        let beside: Vec<BodyPosition> = obstacles.iter().copied().filter(|o| !is_ahead(o)).collect();
        let forward = error.forward + push / d.walk.forward_gain.max(1e-6);
        let r = request(&d.walk, forward, error.sideways, turn, &beside, params);
        self.legs.walk(ctx, r);
        Progress::Running
    }
}

impl Scenario<Behavior> for Dribble {
    fn id(&self) -> BehaviorId {
        match self.mode {
            Mode::Frontal => BehaviorId::Dribble,
            Mode::Ortho(_) => BehaviorId::OrthoDribble,
        }
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if fallen(&trigger) {
            return Progress::Done(Report::new(Status::Fallen));
        }
        match trigger {
            Trigger::Started | Trigger::Percepts => self.frame(ctx),
            _ => Progress::Running,
        }
    }
}

/// `[planning.behavior.dribble]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DribbleParams {
    pub ball_ahead_of_feet: f64,
    pub push_speed: f64,
    pub obstacle_ahead_distance: f64,
    pub obstacle_half_width: f64,
    pub obstacle_clear_frames: u32,
    pub ball_too_far: f64,
    pub feet_fallback_s: f64,
    pub walk: WalkGains,
}

impl Validate for DribbleParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.ball_ahead_of_feet, 0.0, 0.5);
        crate::check_range!(v, self.push_speed, 0.0, 1.0);
        crate::check_range!(v, self.obstacle_ahead_distance, 0.05, 3.0);
        crate::check_range!(v, self.obstacle_half_width, 0.01, 1.0);
        crate::check_range!(v, self.obstacle_clear_frames, 1, 100);
        crate::check_range!(v, self.ball_too_far, 0.1, 5.0);
        crate::check_range!(v, self.feet_fallback_s, 0.0, 10.0);
        v.section("walk", &self.walk);
    }
}
