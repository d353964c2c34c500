//! The kick-off rule (RoboCup KidSize): after the whistle to PLAYING the defending team stays
//! outside the centre circle until the kick-off team has touched the ball or `free_s` have
//! passed. The behaviors that walk to the ball or beside it (ApproachBall, SupportSide) keep
//! their target outside the circle while the rule holds.
//!
//! The robot knows the rule holds from the game state (PLAYING, the opponent's kick-off) and
//! the ball still lying on the centre spot (not touched yet); the guard counts `free_s` from
//! the first frame it saw the opponent's kick-off in PLAYING. A ball estimate that jitters off
//! the spot for a frame does not restart the count.
//!
//! | situation | rule holds |
//! |---|---|
//! | not PLAYING, or our kick-off, or drop ball | no |
//! | ball farther than `ball_on_spot_distance` from the centre spot | no (touched) |
//! | the rule held for `free_s` already | no |
//! | otherwise | yes |

use super::field::CENTRE;
use crate::clock::Timestamp;
use crate::world::{FieldPosition, GamePhase, GameState};
use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};

/// Remembers since when the rule has held (per behavior run).
#[derive(Debug, Clone, Copy, Default)]
pub struct KickOffGuard {
    since: Option<Timestamp>,
}

impl KickOffGuard {
    /// Whether the robot must stay outside the centre circle now (the table above).
    pub fn holds(
        &mut self,
        game: &GameState,
        ball: Option<FieldPosition>,
        now: Timestamp,
        params: &KickOffRuleParams,
    ) -> bool {
        let on_spot = ball.is_some_and(|b| b.distance(CENTRE) <= params.ball_on_spot_distance);
        let defending = game.phase == GamePhase::Playing && game.our_kick_off == Some(false);
        if !defending {
            self.since = None;
            return false;
        }
        let since = *self.since.get_or_insert(now);
        on_spot && now.since(since).as_secs_f64() < params.free_s
    }
}

/// `point` moved radially out of the centre circle (plus the margin); a point at the centre
/// itself goes towards the own goal. Points outside are kept.
pub fn outside_circle(point: FieldPosition, params: &KickOffRuleParams) -> FieldPosition {
    let keep_out = params.circle_radius + params.margin;
    let offset = point.vector() - CENTRE.vector();
    let distance = offset.norm();
    if distance >= keep_out {
        return point;
    }
    if distance < 1e-6 {
        return FieldPosition::new(CENTRE.x - keep_out, CENTRE.y);
    }
    FieldPosition::from_vector(CENTRE.vector() + offset * (keep_out / distance))
}

/// The waiting point on the keep-out circle in the direction of `from` (the robot's position)
/// as seen from the centre spot; towards the own goal for a robot on the spot.
pub fn edge_point(from: FieldPosition, params: &KickOffRuleParams) -> FieldPosition {
    let keep_out = params.circle_radius + params.margin;
    let offset = from.vector() - CENTRE.vector();
    let distance = offset.norm();
    if distance < 1e-6 {
        return FieldPosition::new(CENTRE.x - keep_out, CENTRE.y);
    }
    FieldPosition::from_vector(CENTRE.vector() + offset * (keep_out / distance))
}

/// The kick-off rule (see [`super::helpers::kick_off_rule`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KickOffRuleParams {
    pub circle_radius: f64,
    pub margin: f64,
    pub ball_on_spot_distance: f64,
    pub free_s: f64,
}

impl Validate for KickOffRuleParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.circle_radius, 0.0, 3.0);
        crate::check_range!(v, self.margin, 0.0, 2.0);
        crate::check_range!(v, self.ball_on_spot_distance, 0.01, 1.0);
        crate::check_range!(v, self.free_s, 0.0, 60.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> KickOffRuleParams {
        KickOffRuleParams { circle_radius: 0.6, margin: 0.25, ball_on_spot_distance: 0.15, free_s: 10.0 }
    }

    fn game(our_kick_off: Option<bool>) -> GameState {
        GameState { phase: GamePhase::Playing, our_kick_off, ..GameState::default() }
    }

    #[test]
    fn holds_only_for_the_defending_team_while_the_ball_is_on_the_spot_and_not_for_ever() {
        let p = params();
        let spot = Some(FieldPosition::new(0.02, -0.03));
        let at = |s: u64| Timestamp::from_millis(s * 1000);
        let t0 = at(30);
        let mut guard = KickOffGuard::default();
        assert!(!guard.holds(&game(Some(true)), spot, t0, &p));
        assert!(!guard.holds(&game(None), spot, t0, &p));
        assert!(guard.holds(&game(Some(false)), spot, t0, &p));
        assert!(guard.holds(&game(Some(false)), spot, at(39), &p));
        assert!(!guard.holds(&game(Some(false)), spot, at(40), &p));
        // Touched: the ball left the spot.
        let mut guard = KickOffGuard::default();
        assert!(!guard.holds(&game(Some(false)), Some(FieldPosition::new(0.5, 0.0)), t0, &p));
    }

    #[test]
    fn a_ball_estimate_jittering_off_the_spot_does_not_restart_the_count() {
        let p = params();
        let spot = Some(FieldPosition::new(0.02, -0.03));
        let jitter = Some(FieldPosition::new(0.2, 0.0));
        let at = |s: u64| Timestamp::from_millis(s * 1000);
        let mut guard = KickOffGuard::default();
        assert!(guard.holds(&game(Some(false)), spot, at(30), &p));
        assert!(!guard.holds(&game(Some(false)), jitter, at(35), &p));
        assert!(guard.holds(&game(Some(false)), spot, at(36), &p));
        // Still counted from 30 s: free after 10 s, not 10 s after the jitter.
        assert!(!guard.holds(&game(Some(false)), spot, at(40), &p));
        // A new kick-off (the phase left PLAYING) starts a new count.
        assert!(!guard.holds(&GameState::default(), spot, at(50), &p));
        assert!(guard.holds(&game(Some(false)), spot, at(60), &p));
    }

    #[test]
    fn points_inside_the_circle_move_to_its_edge() {
        let p = params();
        let moved = outside_circle(FieldPosition::new(-0.2, 0.0), &p);
        assert!((moved.x + 0.85).abs() < 1e-9 && moved.y.abs() < 1e-9);
        let centre = outside_circle(CENTRE, &p);
        assert!((centre.x + 0.85).abs() < 1e-9);
        let outside = FieldPosition::new(-1.0, 0.5);
        assert_eq!(outside_circle(outside, &p), outside);
        // The waiting point: on the keep-out circle, in the robot's direction.
        let wait = edge_point(FieldPosition::new(-2.0, 0.0), &p);
        assert!((wait.x + 0.85).abs() < 1e-9 && wait.y.abs() < 1e-9);
    }
}
