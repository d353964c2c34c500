//! SupportSide (R-BEH-7, seed §4.2.1, fig. 4.15/4.16): the wing stays beside the striker,
//! ready to take over, at P_l or P_r — beside the ball, towards the attack, facing the
//! opponent goal. Three ids tell the teammates where it stands in its decision:
//!
//! * SupportLr — neutral, side not chosen; shown for at least `neutral_min_s` so that the
//!   teammates see it before this robot commits;
//! * SupportLeft / SupportRight — committed.
//!
//! The wished side is the one nearer to the robot (ball to its left: it is on the right).
//!
//! | situation (in this order) | decision |
//! |---|---|
//! | Fallen from the motion level | Done(Fallen) |
//! | no ball (own or shared) for `ball.lost_s` | Done(Failure, BallLost) |
//! | neutral, both sides announced by teammates | stay neutral |
//! | neutral, the wished side announced by a teammate | wish the other side |
//! | neutral, a teammate with a higher robot id is neutral too | wait: it decides first |
//! | neutral, neutral long enough | commit to the wish, show SupportLeft/Right |
//! | committed, a higher-id teammate announces the same side | take the other side (or neutral if taken) |
//! | committed | stay: no re-deciding, no oscillation |
//!
//! Positioning: walk to the point (moved out of the centre circle while the opponent's kick-off
//! rule holds, [`super::helpers::kick_off_rule`]), stand within `stop_tolerance`, walk again beyond
//! `restart_tolerance`. Lost teammates are left out of every decision. Without localisation (the
//! 2008 robots) the point is computed in the body frame, as the thesis does: beside the ball
//! across the attack direction, which is the opponent goal's direction when it is in view and
//! the robot's own forward direction otherwise ([`body_frame_point`]).

use super::go_to_position::{steer, steer_body};
use super::helpers::ball::ball;
use super::helpers::drive::{fallen, Hold, HoldTolerances, Legs};
use super::helpers::field::{goal_sighting, obstacles, OPPONENT_GOAL};
use super::helpers::head_control::follow_ball;
use super::helpers::kick_off_rule::{outside_circle, KickOffGuard};
use crate::actors::levels::Behavior;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::clock::Timestamp;
use crate::vocabulary::body::Side;
use crate::vocabulary::ids::BehaviorId;
use crate::vocabulary::status::{Detail, Report, Status};
use crate::world::{BodyPosition, FieldPosition, WorldModel};
use serde::{Deserialize, Serialize};

use super::params::WalkGains;
use crate::config::{Validate, Validation};

fn other(side: Side) -> Side {
    match side {
        Side::Left => Side::Right,
        Side::Right => Side::Left,
    }
}

/// The support point in the body frame, without localisation: `ahead` metres from the ball
/// towards the attack and `lateral` metres to its left (negative: right). The attack direction
/// is the opponent goal's when it is in view (then also the heading to turn to, facing it),
/// else the robot's own forward direction (no turn).
pub fn body_frame_point(
    ball: BodyPosition,
    opponent_goal: Option<BodyPosition>,
    ahead: f64,
    lateral: f64,
) -> (BodyPosition, Option<f64>) {
    let towards_goal = opponent_goal.map(|goal| goal.y.atan2(goal.x));
    let attack = towards_goal.unwrap_or(0.0);
    let (sin, cos) = attack.sin_cos();
    let point = BodyPosition::new(ball.x + ahead * cos - lateral * sin, ball.y + ahead * sin + lateral * cos);
    (point, towards_goal)
}

/// What the live teammates announce: (sides taken with the announcer's robot id, neutral ids).
fn announcements(world: &WorldModel) -> (Vec<(Side, u8)>, Vec<u8>) {
    let mut taken = Vec::new();
    let mut neutral = Vec::new();
    for mate in world.alive_teammates() {
        match mate.ids.behavior {
            Some(BehaviorId::SupportLeft) => taken.push((Side::Left, mate.robot)),
            Some(BehaviorId::SupportRight) => taken.push((Side::Right, mate.robot)),
            Some(BehaviorId::SupportLr) => neutral.push(mate.robot),
            _ => {}
        }
    }
    (taken, neutral)
}

/// One negotiation step (the table above). Returns the new side (None: neutral) and the wish.
pub fn negotiate(
    current: Option<Side>,
    wish: Side,
    me: u8,
    taken: &[(Side, u8)],
    neutral: &[u8],
    neutral_long_enough: bool,
) -> (Option<Side>, Side) {
    let is_taken = |side: Side| taken.iter().any(|&(s, _)| s == side);
    let taken_by_higher = |side: Side| taken.iter().any(|&(s, robot)| s == side && robot > me);
    match current {
        None => {
            if is_taken(Side::Left) && is_taken(Side::Right) {
                return (None, wish);
            }
            let wish = if is_taken(wish) { other(wish) } else { wish };
            let higher_neutral = neutral.iter().any(|&robot| robot > me);
            if neutral_long_enough && !higher_neutral {
                (Some(wish), wish)
            } else {
                (None, wish)
            }
        }
        Some(side) if taken_by_higher(side) => {
            if taken_by_higher(other(side)) || is_taken(other(side)) {
                (None, side)
            } else {
                (Some(other(side)), other(side))
            }
        }
        Some(side) => (Some(side), side),
    }
}

pub struct SupportSide {
    side: Option<Side>,
    wish: Option<Side>,
    neutral_since: Timestamp,
    last_ball_at: Timestamp,
    kick_off: KickOffGuard,
    hold: Hold,
    legs: Legs,
}

impl SupportSide {
    pub fn new() -> Self {
        SupportSide {
            side: None,
            wish: None,
            neutral_since: Timestamp::ZERO,
            last_ball_at: Timestamp::ZERO,
            kick_off: KickOffGuard::default(),
            hold: Hold::default(),
            legs: Legs::Unknown,
        }
    }

    /// The committed side (None while neutral).
    pub fn side(&self) -> Option<Side> {
        self.side
    }

    fn decide(&mut self, ctx: &Ctx<Behavior>) -> Progress {
        let params = &ctx.params().behavior;
        let w = &params.support_side;
        let now = ctx.now();
        let world = ctx.world();
        let Some(belief) = ball(&world, now, &params.ball) else {
            if now.since(self.last_ball_at).as_secs_f64() > params.ball.lost_s {
                return Progress::Done(Report::with(Status::Failure, Detail::BallLost));
            }
            self.legs.stand(ctx);
            return Progress::Running;
        };
        self.last_ball_at = now;
        let pose = world.own_pose();
        // The ball to my left (I am right of it): the right side is nearer, and vice versa.
        let ball_left_of_me = match (pose, belief.field) {
            (Some(pose), Some(field)) => field.y > pose.position.y,
            _ => belief.body.y > 0.0,
        };
        let first_wish = if ball_left_of_me { Side::Right } else { Side::Left };
        let (taken, neutral) = announcements(&world);
        let long_enough = now.since(self.neutral_since).as_secs_f64() >= w.neutral_min_s;
        let (side, wish) =
            negotiate(self.side, self.wish.unwrap_or(first_wish), ctx.me().number, &taken, &neutral, long_enough);
        if self.side.is_some() && side.is_none() {
            self.neutral_since = now;
        }
        self.side = side;
        self.wish = Some(wish);

        // Head on the ball.
        let sensors = world.sensors;
        let lens = params.camera.lens(ctx.me().generation);
        let (pan, tilt) = follow_ball(&belief, belief.body, &sensors, lens, &params.head);
        let may_walk = world.game.may_walk();
        let game = world.game;
        let obstacles = obstacles(&world);
        ctx.motion().head(pan, tilt);
        if !may_walk {
            self.legs.stand(ctx);
            return Progress::Running;
        }
        let lateral = if wish == Side::Left { w.side } else { -w.side };
        let gp = &params.go_to_position;
        let tolerances =
            HoldTolerances { stop: w.stop_tolerance, restart: w.restart_tolerance, heading: gp.heading_tolerance };
        let (Some(pose), Some(ball_field)) = (pose, belief.field) else {
            // No localisation (the 2008 robots): P_l / P_r in the body frame (seed §4.2.1).
            let opponent_goal = goal_sighting(&world, true);
            let (point, heading_error) = body_frame_point(belief.body, opponent_goal, w.ahead, lateral);
            // Without a turn unless the goal is seen: the body frame then stays the one P is in.
            let s = steer_body(point, heading_error, f64::INFINITY, &w.walk, &obstacles, params);
            self.hold.stand_or_walk(ctx, &mut self.legs, (s.distance, s.heading_error), s.request, tolerances);
            return Progress::Running;
        };
        let mut point = FieldPosition::new(ball_field.x + w.ahead, ball_field.y + lateral);
        // The opponent's kick-off: stay outside the centre circle (RoboCup kick-off rule).
        if self.kick_off.holds(&game, Some(ball_field), now, &params.kick_off_rule) {
            point = outside_circle(point, &params.kick_off_rule);
        }
        let heading = (OPPONENT_GOAL.y - point.y).atan2(OPPONENT_GOAL.x - point.x);
        let s = steer(pose, point, Some(heading), gp.face_travel_distance, &w.walk, &obstacles, params);
        self.hold.stand_or_walk(ctx, &mut self.legs, (s.distance, s.heading_error), s.request, tolerances);
        Progress::Running
    }
}

impl Default for SupportSide {
    fn default() -> Self {
        Self::new()
    }
}

impl Scenario<Behavior> for SupportSide {
    fn id(&self) -> BehaviorId {
        match self.side {
            None => BehaviorId::SupportLr,
            Some(Side::Left) => BehaviorId::SupportLeft,
            Some(Side::Right) => BehaviorId::SupportRight,
        }
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if fallen(&trigger) {
            return Progress::Done(Report::new(Status::Fallen));
        }
        match trigger {
            Trigger::Started => {
                self.neutral_since = ctx.now();
                self.last_ball_at = ctx.now();
                self.decide(ctx)
            }
            Trigger::Percepts | Trigger::Teammates | Trigger::Game => self.decide(ctx),
            _ => Progress::Running,
        }
    }
}

/// `[planning.behavior.support_side]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportSideParams {
    pub ahead: f64,
    pub side: f64,
    pub neutral_min_s: f64,
    pub stop_tolerance: f64,
    pub restart_tolerance: f64,
    pub walk: WalkGains,
}

impl Validate for SupportSideParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.ahead, -3.0, 3.0);
        crate::check_range!(v, self.side, 0.1, 3.0);
        crate::check_range!(v, self.neutral_min_s, 0.0, 10.0);
        crate::check_range!(v, self.stop_tolerance, 0.01, 2.0);
        crate::check_range!(v, self.restart_tolerance, self.stop_tolerance, 5.0);
        v.section("walk", &self.walk);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lower_id_waits_for_a_neutral_higher_id_then_takes_the_free_side() {
        // Robot 2 wishes Left, robot 3 is neutral: wait.
        assert_eq!(negotiate(None, Side::Left, 2, &[], &[3], true), (None, Side::Left));
        // Robot 3 (highest) commits to its wish.
        assert_eq!(negotiate(None, Side::Left, 3, &[], &[2], true), (Some(Side::Left), Side::Left));
        // Robot 2 then sees Left taken: Right.
        assert_eq!(negotiate(None, Side::Left, 2, &[(Side::Left, 3)], &[], true), (Some(Side::Right), Side::Right));
        // A committed lower id on the same side as a higher id yields; the higher one stays.
        assert_eq!(negotiate(Some(Side::Left), Side::Left, 2, &[(Side::Left, 3)], &[], true).0, Some(Side::Right));
        assert_eq!(negotiate(Some(Side::Left), Side::Left, 3, &[(Side::Left, 2)], &[], true).0, Some(Side::Left));
    }

    #[test]
    fn the_body_frame_point_lies_beside_the_ball_across_the_attack_direction() {
        let ball = BodyPosition::new(1.0, 0.0);
        // No goal in view: the attack is the robot's forward direction; left is +y; no turn.
        let (point, turn) = body_frame_point(ball, None, 0.2, 0.9);
        assert!((point.x - 1.2).abs() < 1e-12 && (point.y - 0.9).abs() < 1e-12, "{point:?}");
        assert_eq!(turn, None);
        // The opponent goal to the robot's left: the attack points left, "left of it" is behind.
        let (point, turn) = body_frame_point(ball, Some(BodyPosition::new(0.0, 3.0)), 0.2, 0.9);
        assert!((point.x - 0.1).abs() < 1e-12 && (point.y - 0.2).abs() < 1e-12, "{point:?}");
        assert!(turn.is_some_and(|t| (t - std::f64::consts::FRAC_PI_2).abs() < 1e-12));
    }
}
