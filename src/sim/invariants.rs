//! Invariant checks, every tick: violations are counted per kind and the first occurrences of
//! each kind are written to the event log.
//!
//! | invariant | violated when |
//! |---|---|
//! | `robot_inside_robot` | two robots' footprints overlap by more than the tolerance |
//! | `ball_outside_field` | the ball is outside the field (fully across a line) while the referee is not replacing it (in SET or PLAYING, not out) |
//! | `behavior_stuck` | a robot showed one behavior longer than `stuck_behavior_s` while neither it nor the ball moved `stuck_progress_m` |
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
}

/// Behaviors that hold still by design (never "stuck").
fn holds_still(behavior: BehaviorId) -> bool {
    matches!(behavior, BehaviorId::Stand | BehaviorId::DefendGoal | BehaviorId::HoldSpot)
}

impl Invariants {
    pub fn new(config: &InvariantConfig) -> Self {
        Invariants { config: config.clone(), counts: BTreeMap::new(), anchors: BTreeMap::new() }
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
}
