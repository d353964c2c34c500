//! Kick (R-BEH-6, seed §4.1.6, fig. 4.13): started at the shot distance with no obstacle ahead.
//! Choose the left or right foot by the ball position relative to the feet; filter the ball
//! (new = 0.9·measured + 0.1·old, first sample as is); feet from the image, constant fallback
//! positions when not seen for long. isBallKickableLeft/Right: |target − ball| within a
//! per-axis constant; several consecutive positive checks before the kick; otherwise
//! reposition. Success after the kick motion; early end on ball lost, ball too far, fallen.
//!
//! Against the thesis' failure modes (R-ARCH-9):
//! * left/right oscillation for a ball near the centre line: the foot choice has hysteresis
//!   (switch only `switch_margin` beyond the centre line) and is locked while confirming;
//! * repositioning deadlock: inside the kickable window the robot stops at once (zero speed,
//!   high inertia), and after `relax_after_s` the window widens by `relax_per_s` per second.
//!
//! | phase | situation | reaction |
//! |---|---|---|
//! | any | Fallen from the motion level | Done(Fallen) |
//! | positioning | ball not seen for `ball.lost_s` | Done(Failure, BallLost) |
//! | positioning | ball farther than `ball_too_far` | Done(Failure, BallTooFar) |
//! | positioning | kickable `confirmations` frames in a row | stop walking (static) / kick (dynamic) |
//! | (choice) | `use_dynamic_kick`, or a robot in view nearer than `dynamic_kick_robot_distance` | dynamic kick (fast) |
//! | positioning | kickable | stand still in place, count |
//! | positioning | not kickable | reset the count, reposition (around robots in view: motor schema) |
//! | stopping | the walk stopped | play the static kick |
//! | kicking | kick motion ended with Success | Done(Success, Kicked) |
//! | kicking | kick motion failed | Done(Failure) |

use super::helpers::ball::{seen_within, PositionFilter};
use super::helpers::drive::{fallen, motion_status, request, Legs};
use super::helpers::feet::Feet;
use super::helpers::field::{obstacles, opponent_goal};
use super::helpers::position_error::position_error;
use crate::actors::levels::Behavior;
use crate::actors::motion::{DynamicKick, StaticKick};
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::clock::Timestamp;
use crate::vocabulary::body::{Side, WalkRequest};
use crate::vocabulary::ids::{BehaviorId, MotionId, ScenarioId};
use crate::vocabulary::status::{Detail, Report, Status};
use crate::world::BodyPosition;
use serde::{Deserialize, Serialize};

use super::params::WalkGains;
use crate::config::{Validate, Validation};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Positioning,
    Stopping,
    Kicking,
}

/// The foot choice with hysteresis: `current` is kept unless the ball lies more than `margin`
/// beyond the centre line between the feet on the other foot's side.
pub fn choose_foot(current: Option<Side>, ball_y: f64, centre_y: f64, margin: f64) -> Side {
    match current {
        None if ball_y >= centre_y => Side::Left,
        None => Side::Right,
        Some(Side::Left) if ball_y < centre_y - margin => Side::Right,
        Some(Side::Right) if ball_y > centre_y + margin => Side::Left,
        Some(side) => side,
    }
}

pub struct Kick {
    phase: Phase,
    foot: Option<Side>,
    filter: PositionFilter,
    feet: Feet,
    confirmed: u32,
    started_at: Timestamp,
    /// The kick being played is the dynamic one.
    dynamic: bool,
    legs: Legs,
}

impl Kick {
    pub fn new() -> Self {
        Kick {
            phase: Phase::Positioning,
            foot: None,
            filter: PositionFilter::default(),
            feet: Feet::default(),
            confirmed: 0,
            started_at: Timestamp::ZERO,
            dynamic: false,
            legs: Legs::Unknown,
        }
    }

    /// The foot chosen so far (None before the first ball sighting).
    pub fn foot(&self) -> Option<Side> {
        self.foot
    }

    fn kick_motion_id(&self, side: Side, dynamic: bool) -> MotionId {
        if dynamic {
            MotionId::DynamicKick(side)
        } else {
            MotionId::PlayStatic(StaticKick::motion(side))
        }
    }

    fn position(&mut self, ctx: &Ctx<Behavior>) -> Progress {
        let params = &ctx.params().behavior;
        let k = &params.kick;
        let now = ctx.now();
        let old_weight = ctx.params().position_filter_old_weight;
        let (measured, goal, feet, obstacles) = {
            let world = ctx.world();
            if !seen_within(&world, now, params.ball.lost_s) {
                return Progress::Done(Report::with(Status::Failure, Detail::BallLost));
            }
            let feet = self.feet.update(&world, now, k.feet_fallback_s, k);
            (world.percepts.ball.map(|b| b.body), opponent_goal(&world), feet, obstacles(&world))
        };
        let robot_near = obstacles.iter().any(|o| o.distance() < k.dynamic_kick_robot_distance);
        let Some(measured) = measured else {
            // A dropped frame: hold still until the ball is seen again.
            self.legs.walk(ctx, WalkRequest { inertia: k.walk.inertia, ..WalkRequest::default() });
            return Progress::Running;
        };
        let ball = self.filter.update(measured, old_weight);
        if ball.distance() > k.ball_too_far {
            return Progress::Done(Report::with(Status::Failure, Detail::BallTooFar));
        }
        let (left, right) = feet;
        // Locked while confirming: no switching once the position was found kickable.
        if self.confirmed == 0 {
            self.foot = Some(choose_foot(self.foot, ball.y, (left.y + right.y) / 2.0, k.switch_margin));
        }
        let side = self.foot.unwrap_or(Side::Left);
        let foot = if side == Side::Left { left } else { right };
        let target = BodyPosition::new(foot.x + k.ball_ahead_of_foot, foot.y);
        let overtime = (now.since(self.started_at).as_secs_f64() - k.relax_after_s).max(0.0);
        let relax = 1.0 + k.relax_per_s * overtime;
        let error = position_error(ball, target);
        let kickable = error.forward.abs() <= k.tolerance_x * relax && error.sideways.abs() <= k.tolerance_y * relax;
        if kickable {
            self.confirmed += 1;
            if self.confirmed >= k.confirmations {
                return self.kick(ctx, side, k.use_dynamic_kick || robot_near);
            }
            // Stop in the right place at once.
            self.legs.walk(ctx, WalkRequest { inertia: k.walk.inertia, ..WalkRequest::default() });
            return Progress::Running;
        }
        self.confirmed = 0;
        let goal_angle = goal.map_or(0.0, |g| g.angle());
        // Repositioning walks around robots in view like every moving behavior (R-BEH-10).
        let r = request(&k.walk, error.forward, error.sideways, goal_angle, &obstacles, params);
        self.legs.walk(ctx, r);
        Progress::Running
    }

    /// `dynamic`: the fast, short kick (an opponent close by); else stop and play the static one.
    fn kick(&mut self, ctx: &Ctx<Behavior>, side: Side, dynamic: bool) -> Progress {
        self.dynamic = dynamic;
        if dynamic {
            self.phase = Phase::Kicking;
            self.legs.play(ctx, Box::new(DynamicKick::new(side)));
        } else {
            self.phase = Phase::Stopping;
            self.legs.stand(ctx);
        }
        Progress::Running
    }
}

impl Default for Kick {
    fn default() -> Self {
        Self::new()
    }
}

impl Scenario<Behavior> for Kick {
    fn id(&self) -> BehaviorId {
        BehaviorId::Kick
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if fallen(&trigger) {
            return Progress::Done(Report::new(Status::Fallen));
        }
        let dynamic = self.dynamic;
        match (self.phase, trigger) {
            (_, Trigger::Started) => {
                self.started_at = ctx.now();
                self.position(ctx)
            }
            (Phase::Positioning, Trigger::Percepts) => self.position(ctx),
            (Phase::Stopping, _) => match motion_status(&trigger) {
                Some((ScenarioId::Motion(MotionId::Stand), report)) if report.status.is_terminal() => {
                    let side = self.foot.unwrap_or(Side::Left);
                    self.phase = Phase::Kicking;
                    self.legs.play(ctx, Box::new(StaticKick::new(side)));
                    Progress::Running
                }
                _ => Progress::Running,
            },
            (Phase::Kicking, _) => {
                let side = self.foot.unwrap_or(Side::Left);
                match motion_status(&trigger) {
                    Some((ScenarioId::Motion(id), report)) if id == self.kick_motion_id(side, dynamic) => {
                        match report.status {
                            Status::Success => Progress::Done(Report::with(Status::Success, Detail::Kicked)),
                            Status::Active => Progress::Running,
                            other => Progress::Done(Report::new(other)),
                        }
                    }
                    _ => Progress::Running,
                }
            }
            _ => Progress::Running,
        }
    }
}

/// `[planning.behavior.kick]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KickParams {
    pub ball_ahead_of_foot: f64,
    pub tolerance_x: f64,
    pub tolerance_y: f64,
    pub confirmations: u32,
    pub switch_margin: f64,
    pub feet_fallback_s: f64,
    pub fallback_foot_x: f64,
    pub fallback_foot_y: f64,
    pub ball_too_far: f64,
    pub relax_after_s: f64,
    pub relax_per_s: f64,
    pub use_dynamic_kick: bool,
    pub dynamic_kick_robot_distance: f64,
    pub walk: WalkGains,
}

impl Validate for KickParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.ball_ahead_of_foot, 0.0, 0.5);
        crate::check_range!(v, self.tolerance_x, 0.005, 0.5);
        crate::check_range!(v, self.tolerance_y, 0.005, 0.5);
        crate::check_range!(v, self.confirmations, 1, 50);
        crate::check_range!(v, self.switch_margin, 0.0, 0.5);
        crate::check_range!(v, self.feet_fallback_s, 0.0, 10.0);
        crate::check_range!(v, self.fallback_foot_x, -0.3, 0.3);
        crate::check_range!(v, self.fallback_foot_y, 0.0, 0.3);
        crate::check_range!(v, self.ball_too_far, 0.1, 5.0);
        crate::check_range!(v, self.relax_after_s, 0.0, 60.0);
        crate::check_range!(v, self.relax_per_s, 0.0, 10.0);
        crate::check_range!(v, self.dynamic_kick_robot_distance, 0.0, 3.0);
        v.section("walk", &self.walk);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ball_wobbling_on_the_centre_line_keeps_the_foot() {
        let mut foot = None;
        let mut chosen = Vec::new();
        for i in 0..40 {
            let wobble = if i % 2 == 0 { 0.01 } else { -0.01 };
            foot = Some(choose_foot(foot, wobble, 0.0, 0.04));
            chosen.push(foot);
        }
        assert!(chosen.iter().all(|f| *f == Some(Side::Left)));
        // A ball clearly on the other side does switch.
        assert_eq!(choose_foot(Some(Side::Left), -0.06, 0.0, 0.04), Side::Right);
    }
}
