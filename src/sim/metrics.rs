//! What a simulated match produced, for reports, the CLI's JSON and tests.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::network::NetworkStats;

/// A goal: when, for which team (GameController number), and who touched the ball last
/// (None for an own goal or an untouched ball).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GoalRecord {
    pub time_s: f64,
    pub team: u8,
    pub scorer: Option<u8>,
}

/// Per-robot physical metrics.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RobotMetrics {
    pub team: u8,
    pub number: u8,
    pub falls: u32,
    /// Falls started by a push, by a collision with another robot, by an unstable walk command.
    pub falls_pushed: u32,
    pub falls_collision: u32,
    pub falls_unstable: u32,
    pub standups: u32,
    pub failed_standups: u32,
    pub wrong_standups: u32,
    pub down_seconds: f64,
    pub down_max_seconds: f64,
    pub kicks: u32,
    pub goals: u32,
    pub distance_m: f64,
    /// Accumulated |intended − actual| walk displacement (m): the odometry cross-check.
    pub odometry_error_m: f64,
    pub penalties: u32,
    pub localisation_jumps: u32,
    pub frames: u64,
}

/// The result of a match (or of any run of the world).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct MatchResult {
    pub seed: u64,
    pub sim_seconds: f64,
    pub ticks: u64,
    /// Goals of (home, away).
    pub score: (u8, u8),
    pub goals: Vec<GoalRecord>,
    pub robots: Vec<RobotMetrics>,
    pub invariant_violations: BTreeMap<String, u64>,
    pub invariant_total: u64,
    pub network: NetworkStats,
    pub game_controller_packets: u64,
    pub finished: bool,
    pub log_hash: String,
    pub log_events: u64,
}
