//! ApproachBall (R-BEH-4, seed §4.1.4, fig. 4.7–4.10): one scenario, two internal states —
//! "go to ball" and "go behind ball" (robot, ball and opponent goal on one line, robot facing
//! the goal). The first flows into the second along an arc: the wished ball distance grows
//! with the misalignment, so the robot circles the ball at a constant high speed, turns to
//! attack on the way and touches the ball only at the end.
//!
//! Each camera frame: the head keeps the ball centred (centerBall; positions of a panned
//! camera are rotated into the body frame by eq. 4.1 in [`super::helpers::head_control`]);
//! getPositionError gives the error to the target point (the ball 20 cm straight ahead);
//! f and s come from it, r from the sum of the angle to the goal and the angle to the ball;
//! then the motor schema; the walk engine filters the triple.
//!
//! The internal state is the id (GoToBall / GoBehindBall): dropping back to GoToBall when the
//! ball was pushed away is the team's reliable near-ball signal (R-STR-5). Hysteresis between
//! the two keeps it from oscillating (R-ARCH-9).
//!
//! | situation (in this order) | reaction |
//! |---|---|
//! | Fallen from the motion level | Done(Fallen) |
//! | ball not seen for `ball.lost_s` | Done(Failure, BallLost) |
//! | the game does not allow walking | stand, wait |
//! | the opponent's kick-off rule holds ([`super::helpers::kick_off_rule`]) | wait at the centre circle's edge, facing the ball |
//! | go-to-ball, nearer than `enter_distance`, misaligned < `enter_angle` | go-behind-ball |
//! | go-behind-ball, farther than `exit_distance` or misaligned > `exit_angle` | go-to-ball |
//! | go-behind-ball, errors within tolerance `confirm_frames` frames in a row | Done(Success) |
//! | ball beyond `turn_in_place_angle` to the side | turn towards it on the spot |
//! | otherwise | walk the arc |

use super::go_to_position::steer;
use super::helpers::ball::{ball, seen_within};
use super::helpers::drive::Hold;
use super::helpers::drive::{attack_turn, fallen, request, Legs};
use super::helpers::field::{obstacles, opponent_goal};
use super::helpers::head_control::follow_ball;
use super::helpers::kick_off_rule::{edge_point, KickOffGuard};
use super::helpers::position_error::position_error;
use crate::actors::levels::Behavior;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::body::WalkRequest;
use crate::vocabulary::ids::BehaviorId;
use crate::vocabulary::status::{Detail, Report, Status};
use crate::world::geometry::normalize_angle;
use crate::world::BodyPosition;
use serde::{Deserialize, Serialize};

use super::params::WalkGains;
use crate::config::{Validate, Validation};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    GoToBall,
    GoBehindBall,
}

/// The geometry of robot, ball and goal in the body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Alignment {
    /// Angle between robot→ball and ball→goal, [0, π]: 0 when robot, ball and goal are on a line.
    pub misalignment: f64,
    /// Bearing of the goal (of the ball when the goal is unknown).
    pub goal_angle: f64,
}

pub fn alignment(ball: BodyPosition, goal: Option<BodyPosition>) -> Alignment {
    match goal {
        Some(goal) => {
            let to_goal = goal.vector() - ball.vector();
            let misalignment = normalize_angle(to_goal.y.atan2(to_goal.x) - ball.angle()).abs();
            Alignment { misalignment, goal_angle: goal.angle() }
        }
        None => Alignment { misalignment: 0.0, goal_angle: ball.angle() },
    }
}

pub struct ApproachBall {
    state: State,
    confirmed: u32,
    /// The turning direction kept while the goal lies behind (r would flip sign at ±π).
    turn_sign: f64,
    kick_off: KickOffGuard,
    hold: Hold,
    legs: Legs,
}

impl ApproachBall {
    pub fn new() -> Self {
        ApproachBall {
            state: State::GoToBall,
            confirmed: 0,
            turn_sign: 1.0,
            kick_off: KickOffGuard::default(),
            hold: Hold::default(),
            legs: Legs::Unknown,
        }
    }

    fn frame(&mut self, ctx: &Ctx<Behavior>) -> Progress {
        let params = &ctx.params().behavior;
        let a = &params.approach_ball;
        let now = ctx.now();
        let (belief, goal, sensors, may_walk, obstacles, game, pose) = {
            let world = ctx.world();
            if !seen_within(&world, now, params.ball.lost_s) {
                return Progress::Done(Report::with(Status::Failure, Detail::BallLost));
            }
            (
                ball(&world, now, &params.ball),
                opponent_goal(&world),
                world.sensors,
                world.game.may_walk(),
                obstacles(&world),
                world.game,
                world.own_pose(),
            )
        };
        let Some(belief) = belief else {
            return Progress::Done(Report::with(Status::Failure, Detail::BallLost));
        };
        // Head: keep the ball centred.
        let lens = params.camera.lens(ctx.me().generation);
        let (pan, tilt) = follow_ball(&belief, belief.body, &sensors, lens, &params.head);
        ctx.motion().head(pan, tilt);
        if !may_walk {
            self.legs.stand(ctx);
            return Progress::Running;
        }
        if let Some(pose) = pose.filter(|_| self.kick_off.holds(&game, belief.field, now, &params.kick_off_rule)) {
            // The opponent kicks off: wait at the circle's edge, facing the ball, as go-to-ball.
            self.state = State::GoToBall;
            self.confirmed = 0;
            let point = edge_point(pose.position, &params.kick_off_rule);
            let facing = (-point.y).atan2(-point.x);
            let gp = &params.go_to_position;
            let s = steer(pose, point, Some(facing), gp.face_travel_distance, &a.walk, &obstacles, params);
            self.hold.stand_or_walk(
                ctx,
                &mut self.legs,
                (s.distance, s.heading_error),
                s.request,
                gp.hold_tolerances(),
            );
            return Progress::Running;
        }

        let b = belief.body;
        let align = alignment(b, goal);
        // The state table (hysteresis between enter and exit).
        self.state = match self.state {
            State::GoToBall if b.distance() < a.enter_distance && align.misalignment < a.enter_angle => {
                State::GoBehindBall
            }
            State::GoBehindBall if b.distance() > a.exit_distance || align.misalignment > a.exit_angle => {
                State::GoToBall
            }
            same => same,
        };

        // getPositionError to the target point, moved out along the arc while misaligned.
        let wished = a.behind_distance + a.arc_gain * align.misalignment;
        let error = position_error(b, BodyPosition::new(wished, 0.0));
        let mut turn = attack_turn(error.angle, align.goal_angle);
        if turn.abs() > 0.8 * std::f64::consts::PI {
            turn = self.turn_sign * turn.abs();
        } else if turn.abs() > 0.05 {
            self.turn_sign = turn.signum();
        }

        if self.state == State::GoBehindBall
            && error.forward.abs() <= a.success_x_tolerance
            && error.sideways.abs() <= a.success_y_tolerance
            && align.goal_angle.abs() <= a.success_angle_tolerance
        {
            self.confirmed += 1;
            if self.confirmed >= a.confirm_frames {
                // Keep the walk running in place: the next behavior takes it over (R-ARCH-7).
                self.legs.walk(ctx, WalkRequest { inertia: a.walk.inertia, ..WalkRequest::default() });
                return Progress::Done(Report::new(Status::Success));
            }
        } else {
            self.confirmed = 0;
        }
        // A ball far to the side or behind: turn towards it on the spot first (never walk
        // backwards into it).
        let (forward, sideways) =
            if error.angle.abs() > a.turn_in_place_angle { (0.0, 0.0) } else { (error.forward, error.sideways) };
        let r = request(&a.walk, forward, sideways, turn, &obstacles, params);
        self.legs.walk(ctx, r);
        Progress::Running
    }
}

impl Default for ApproachBall {
    fn default() -> Self {
        Self::new()
    }
}

impl Scenario<Behavior> for ApproachBall {
    fn id(&self) -> BehaviorId {
        match self.state {
            State::GoToBall => BehaviorId::GoToBall,
            State::GoBehindBall => BehaviorId::GoBehindBall,
        }
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if fallen(&trigger) {
            return Progress::Done(Report::new(Status::Fallen));
        }
        match trigger {
            Trigger::Started | Trigger::Percepts => self.frame(ctx),
            Trigger::Game if !ctx.world().game.may_walk() => {
                self.legs.stand(ctx);
                Progress::Running
            }
            _ => Progress::Running,
        }
    }
}

/// `[planning.behavior.approach_ball]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ApproachBallParams {
    pub behind_distance: f64,
    pub arc_gain: f64,
    pub enter_distance: f64,
    pub enter_angle: f64,
    pub exit_distance: f64,
    pub exit_angle: f64,
    pub success_x_tolerance: f64,
    pub success_y_tolerance: f64,
    pub success_angle_tolerance: f64,
    pub confirm_frames: u32,
    pub turn_in_place_angle: f64,
    pub walk: WalkGains,
}

impl Validate for ApproachBallParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.behind_distance, 0.05, 1.0);
        crate::check_range!(v, self.arc_gain, 0.0, 2.0);
        crate::check_range!(v, self.enter_distance, 0.1, 3.0);
        crate::check_range!(v, self.enter_angle, 0.01, 3.2);
        crate::check_range!(v, self.exit_distance, self.enter_distance, 5.0);
        crate::check_range!(v, self.exit_angle, self.enter_angle, 3.2);
        crate::check_range!(v, self.success_x_tolerance, 0.005, 0.5);
        crate::check_range!(v, self.success_y_tolerance, 0.005, 0.5);
        crate::check_range!(v, self.success_angle_tolerance, 0.01, 1.5);
        crate::check_range!(v, self.confirm_frames, 1, 100);
        crate::check_range!(v, self.turn_in_place_angle, 0.3, 3.2);
        v.section("walk", &self.walk);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aligned_when_robot_ball_and_goal_are_on_a_line() {
        let a = alignment(BodyPosition::new(1.0, 0.0), Some(BodyPosition::new(3.0, 0.0)));
        assert!(a.misalignment.abs() < 1e-12 && a.goal_angle.abs() < 1e-12);
        // Goal behind the ball as seen from the robot's side: misaligned by 90°.
        let a = alignment(BodyPosition::new(1.0, 0.0), Some(BodyPosition::new(1.0, 2.0)));
        assert!((a.misalignment - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }
}
