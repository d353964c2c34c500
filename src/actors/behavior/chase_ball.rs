//! ChaseBall (baseline `naive`): every robot for itself — no team data, no roles. Walk
//! straight at the ball while turning towards the opponent goal, kick when it lies in front
//! of a foot, chase again. It runs until switched; it ends only with Fallen.
//!
//! | phase | situation (in this order) | reaction |
//! |---|---|---|
//! | any | Fallen from the motion level | Done(Fallen) |
//! | chasing | no own ball (seen / remembered) | turn on the spot, head sweeping |
//! | chasing | the game does not allow walking | stand |
//! | chasing | ball within `kick_distance`, `kick_half_width`, goal within `kick_angle_tolerance` | stop, then kick with the foot on the ball's side |
//! | chasing | otherwise | walk at the ball, r = ball angle + goal angle |
//! | stopping | the walk stopped | static kick |
//! | kicking | the kick ended | chasing |

use super::helpers::ball::own_ball;
use super::helpers::drive::{attack_turn, fallen, motion_status, request, Legs};
use super::helpers::field::{obstacles, opponent_goal};
use super::helpers::head_control::follow_ball;
use super::helpers::position_error::position_error;
use crate::actors::levels::Behavior;
use crate::actors::motion::StaticKick;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::body::Side;
use crate::vocabulary::ids::{BehaviorId, MotionId, ScenarioId};
use crate::vocabulary::status::{Report, Status};
use crate::world::BodyPosition;
use serde::{Deserialize, Serialize};

use super::params::WalkGains;
use crate::config::{Validate, Validation};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Chasing,
    Stopping(Side),
    Kicking(Side),
}

pub struct ChaseBall {
    phase: Phase,
    frames: u32,
    legs: Legs,
}

impl ChaseBall {
    pub fn new() -> Self {
        ChaseBall { phase: Phase::Chasing, frames: 0, legs: Legs::Unknown }
    }

    /// Whether a kick is under way (it cannot be interrupted).
    pub fn kicking(&self) -> bool {
        self.phase != Phase::Chasing
    }

    /// One chasing step on a percept frame.
    pub fn chase(&mut self, ctx: &Ctx<Behavior>) -> Progress {
        if self.phase != Phase::Chasing {
            return Progress::Running;
        }
        let params = &ctx.params().behavior;
        let c = &params.chase_ball;
        let now = ctx.now();
        let (belief, goal, sensors, may_walk, obstacles) = {
            let world = ctx.world();
            (
                own_ball(&world, now, &params.ball),
                opponent_goal(&world),
                world.sensors,
                world.game.may_walk(),
                obstacles(&world),
            )
        };
        self.frames = self.frames.wrapping_add(1);
        if !may_walk {
            self.legs.stand(ctx);
            return Progress::Running;
        }
        let Some(belief) = belief else {
            if self.frames % params.search_ball.head_step_frames.max(1) == 0 {
                let pattern = super::find_ball::scan_pattern(ctx.me().generation, params, 0.0);
                if let Some(&(pan, tilt)) = pattern
                    .get((self.frames / params.search_ball.head_step_frames.max(1)) as usize % pattern.len().max(1))
                {
                    ctx.motion().head(pan, tilt);
                }
            }
            let turn = request(&c.walk, 0.0, 0.0, c.search_rotation / c.walk.rotation_gain.max(1e-6), &[], params);
            self.legs.walk(ctx, turn);
            return Progress::Running;
        };
        let lens = params.camera.lens(ctx.me().generation);
        let (pan, tilt) = follow_ball(&belief, belief.body, &sensors, lens, &params.head);
        ctx.motion().head(pan, tilt);
        let b = belief.body;
        let goal_angle = goal.map_or(0.0, |g| g.angle());
        if b.x > 0.0
            && b.x < c.kick_distance
            && b.y.abs() < c.kick_half_width
            && goal_angle.abs() < c.kick_angle_tolerance
        {
            let side = if b.y >= 0.0 { Side::Left } else { Side::Right };
            self.phase = Phase::Stopping(side);
            self.legs.stand(ctx);
            return Progress::Running;
        }
        let error = position_error(b, BodyPosition::new(0.8 * c.kick_distance, 0.0));
        let turn = attack_turn(error.angle, goal_angle);
        let r = request(&c.walk, error.forward, error.sideways, turn, &obstacles, params);
        self.legs.walk(ctx, r);
        Progress::Running
    }

    /// The motion level's statuses while stopping and kicking.
    pub fn motion(&mut self, trigger: &Trigger, ctx: &Ctx<Behavior>) {
        let Some((ScenarioId::Motion(id), report)) = motion_status(trigger) else { return };
        if !report.status.is_terminal() {
            return;
        }
        match (self.phase, id) {
            (Phase::Stopping(side), MotionId::Stand) => {
                self.phase = Phase::Kicking(side);
                self.legs.play(ctx, Box::new(StaticKick::new(side)));
            }
            (Phase::Kicking(side), MotionId::PlayStatic(motion)) if motion == StaticKick::motion(side) => {
                self.phase = Phase::Chasing;
                self.legs = Legs::Unknown;
            }
            _ => {}
        }
    }

    pub fn start(&mut self) {
        self.phase = Phase::Chasing;
        self.legs = Legs::Unknown;
    }
}

impl Default for ChaseBall {
    fn default() -> Self {
        Self::new()
    }
}

impl Scenario<Behavior> for ChaseBall {
    fn id(&self) -> BehaviorId {
        BehaviorId::ChaseBall
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if fallen(&trigger) {
            return Progress::Done(Report::new(Status::Fallen));
        }
        match trigger {
            Trigger::Started => {
                self.start();
                self.chase(ctx)
            }
            Trigger::Percepts => self.chase(ctx),
            Trigger::Below(_) => {
                self.motion(&trigger, ctx);
                Progress::Running
            }
            _ => Progress::Running,
        }
    }
}

/// `[planning.behavior.chase_ball]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChaseBallParams {
    pub kick_distance: f64,
    pub kick_half_width: f64,
    pub kick_angle_tolerance: f64,
    pub search_rotation: f64,
    pub walk: WalkGains,
}

impl Validate for ChaseBallParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.kick_distance, 0.05, 1.0);
        crate::check_range!(v, self.kick_half_width, 0.01, 0.5);
        crate::check_range!(v, self.kick_angle_tolerance, 0.01, 3.2);
        crate::check_range!(v, self.search_rotation, 0.05, 3.0);
        v.section("walk", &self.walk);
    }
}
