//! Invariant checks, every tick: violations are counted per kind and the first occurrences of
//! each kind are written to the event log.
//!
//! | invariant | violated when |
//! |---|---|
//! | `robot_inside_robot` | two robots' footprints overlap by more than the tolerance |
//! | `ball_outside_field` | the ball is outside the field (fully across a line) while the referee is not replacing it (in SET or PLAYING, not out) |
//! | `behavior_stuck` | a robot showed one behavior longer than `stuck_behavior_s` while neither it nor the ball moved `stuck_progress_m` (behaviors that hold a place, also one relative to the ball, excepted) |
//! | `ball_stalled` | in PLAYING, the ball moved less than `stuck_progress_m` for longer than `stuck_behavior_s` (the game made no progress: robots pressing on it from both sides, or nobody going for it) |
//! | `wrong_stand_up` | a stand-up motion not matching the lying pose was played |
//! | `packet_too_long` | a team packet longer than the limit (128 bytes) was sent |

use std::collections::BTreeMap;

use super::config::InvariantConfig;
use super::field::AbsolutePosition;
use crate::clock::Timestamp;
use crate::log::{EventLog, MatchEvent};
use crate::vocabulary::ids::BehaviorId;

pub const ROBOT_INSIDE_ROBOT: &str = "robot_inside_robot";
pub const BALL_OUTSIDE_FIELD: &str = "ball_outside_field";
pub const BEHAVIOR_STUCK: &str = "behavior_stuck";
pub const BALL_STALLED: &str = "ball_stalled";
pub const WRONG_STAND_UP: &str = "wrong_stand_up";
pub const PACKET_TOO_LONG: &str = "packet_too_long";

/// Where a robot's current behavior started, to measure its progress.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Anchor {
    behavior: BehaviorId,
    since_ms: u64,
    robot_at: AbsolutePosition,
    ball_at: AbsolutePosition,
    reported: bool,
}

/// The counters and the per-robot progress anchors.
pub struct Invariants {
    config: InvariantConfig,
    pub counts: BTreeMap<&'static str, u64>,
    anchors: BTreeMap<(u8, u8), Anchor>,
    /// Where the ball was when it last moved `stuck_progress_m` in PLAYING, since when (ms),
    /// and whether its stall was reported; None outside PLAYING.
    ball_anchor: Option<(AbsolutePosition, u64, bool)>,
}

/// Behaviors that hold still by design (never "stuck"): standing, the keeper's and the held
/// spots, and the supporters' places beside and in front of the ball, which stay put while the
/// ball does (a ball that does not move is `ball_stalled`'s to report).
fn holds_still(behavior: BehaviorId) -> bool {
    matches!(
        behavior,
        BehaviorId::Stand
            | BehaviorId::DefendGoal
            | BehaviorId::HoldSpot
            | BehaviorId::SupportLeft
            | BehaviorId::SupportRight
            | BehaviorId::SupportFront
    )
}

impl Invariants {
    pub fn new(config: &InvariantConfig) -> Self {
        Invariants { config: config.clone(), counts: BTreeMap::new(), anchors: BTreeMap::new(), ball_anchor: None }
    }

    pub fn total(&self) -> u64 {
        self.counts.values().sum()
    }

    /// Counts one violation of `name` by (team, robot) (0, 0 for the world) and logs the first.
    pub fn violated(&mut self, name: &'static str, at: Timestamp, team: u8, robot: u8, log: &EventLog) {
        let count = self.counts.entry(name).or_insert(0);
        *count += 1;
        if *count <= u64::from(self.config.log_first) {
            log.record_match(at, team, robot, MatchEvent::Invariant(name.to_string()));
        }
    }

    /// Robots (team, number, centre, radius) must not be inside each other.
    pub fn check_overlaps(&mut self, at: Timestamp, robots: &[(u8, u8, AbsolutePosition, f64)], log: &EventLog) {
        for (i, a) in robots.iter().enumerate() {
            for b in &robots[i + 1..] {
                if a.2.distance(b.2) < a.3 + b.3 - self.config.robot_overlap_tolerance {
                    self.violated(ROBOT_INSIDE_ROBOT, at, a.0, a.1, log);
                }
            }
        }
    }

    /// A robot's behavior this tick (None: no behavior running or the robot is not playing).
    #[allow(clippy::too_many_arguments)]
    pub fn check_progress(
        &mut self,
        at: Timestamp,
        team: u8,
        robot: u8,
        behavior: Option<BehaviorId>,
        robot_at: AbsolutePosition,
        ball_at: AbsolutePosition,
        log: &EventLog,
    ) {
        let now = at.as_millis();
        let Some(behavior) = behavior.filter(|b| !holds_still(*b)) else {
            self.anchors.remove(&(team, robot));
            return;
        };
        let fresh = Anchor { behavior, since_ms: now, robot_at, ball_at, reported: false };
        let anchor = self.anchors.entry((team, robot)).or_insert(fresh);
        let moved = anchor.robot_at.distance(robot_at) > self.config.stuck_progress_m
            || anchor.ball_at.distance(ball_at) > self.config.stuck_progress_m;
        if anchor.behavior != behavior || moved {
            *anchor = fresh;
            return;
        }
        let stuck_ms = (self.config.stuck_behavior_s * 1000.0) as u64;
        if !anchor.reported && now.saturating_sub(anchor.since_ms) > stuck_ms {
            anchor.reported = true;
            self.violated(BEHAVIOR_STUCK, at, team, robot, log);
        }
    }

    /// The ball this tick, and whether the game is PLAYING (outside it the ball is placed and
    /// held by the referee: nothing to measure).
    pub fn check_ball(&mut self, at: Timestamp, playing: bool, ball_at: AbsolutePosition, log: &EventLog) {
        let now = at.as_millis();
        if !playing {
            self.ball_anchor = None;
            return;
        }
        let (anchor, since, reported) = *self.ball_anchor.get_or_insert((ball_at, now, false));
        if anchor.distance(ball_at) > self.config.stuck_progress_m {
            self.ball_anchor = Some((ball_at, now, false));
            return;
        }
        let stalled_ms = (self.config.stuck_behavior_s * 1000.0) as u64;
        if !reported && now.saturating_sub(since) > stalled_ms {
            self.ball_anchor = Some((anchor, since, true));
            self.violated(BALL_STALLED, at, 0, 0, log);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::config::SimConfig;

    fn invariants() -> (Invariants, EventLog) {
        (Invariants::new(&SimConfig::defaults().unwrap().invariants), EventLog::in_memory())
    }

    fn at(seconds: f64) -> Timestamp {
        Timestamp::from_millis((seconds * 1000.0) as u64)
    }

    #[test]
    fn a_ball_still_for_a_minute_of_playing_is_one_stall_and_another_after_it_moved() {
        let (mut checks, log) = invariants();
        let (here, there) = (AbsolutePosition::new(1.0, 0.5), AbsolutePosition::new(1.5, 0.5));
        // Outside PLAYING (SET, a break) the referee holds the ball: no stall however long.
        for tick in 0..=1000 {
            checks.check_ball(at(f64::from(tick) * 0.1), false, here, &log);
        }
        // Still for 60 s of play: nothing yet; past it: one, and only one.
        for tick in 0..=600 {
            checks.check_ball(at(100.0 + f64::from(tick) * 0.1), true, here, &log);
        }
        assert_eq!(checks.counts.get(BALL_STALLED), None);
        for tick in 1..=300 {
            checks.check_ball(at(160.0 + f64::from(tick) * 0.1), true, here, &log);
        }
        assert_eq!(checks.counts.get(BALL_STALLED), Some(&1));
        // Rolling a little (less than the progress distance) is no progress; then it is kicked
        // and stalls again where it stopped.
        checks.check_ball(at(190.1), true, AbsolutePosition::new(1.1, 0.5), &log);
        for tick in 0..=700 {
            checks.check_ball(at(200.0 + f64::from(tick) * 0.1), true, there, &log);
        }
        assert_eq!(checks.counts.get(BALL_STALLED), Some(&2));
    }

    #[test]
    fn a_supporter_waiting_beside_a_still_ball_is_not_stuck_a_searcher_that_does_not_move_is() {
        let (mut checks, log) = invariants();
        let (ball, spot) = (AbsolutePosition::new(0.0, 0.0), AbsolutePosition::new(-0.3, -0.6));
        for tick in 0..=700 {
            let now = at(f64::from(tick) * 0.1);
            checks.check_progress(now, 1, 2, Some(BehaviorId::SupportRight), spot, ball, &log);
            checks.check_progress(now, 1, 3, Some(BehaviorId::SearchBall), spot, ball, &log);
        }
        assert_eq!(checks.counts.get(BEHAVIOR_STUCK), Some(&1));
    }
}
