//! What a match prints: the readable summary and the JSON object of `csbp sim --json`.

use std::collections::BTreeMap;
use std::fmt::Write;

use serde::Serialize;

use super::play::MatchOutcome;

/// Per robot, in the JSON.
#[derive(Debug, Serialize)]
pub struct RobotSummary {
    pub team: u8,
    pub id: u8,
    pub role_seconds: BTreeMap<String, f64>,
    pub falls: u32,
    pub standups: u32,
    pub goals: u32,
}

#[derive(Debug, Serialize)]
pub struct Score {
    pub home: u8,
    pub away: u8,
}

#[derive(Debug, Serialize)]
pub struct MetricsSummary {
    /// Per team number.
    pub one_striker_fraction: BTreeMap<u8, f64>,
    pub no_striker_max_seconds: BTreeMap<u8, f64>,
    pub role_switches_per_robot_minute: BTreeMap<u8, f64>,
    pub falls: u32,
    pub standups: u32,
    pub down_max_seconds: f64,
    pub invariant_violations: u64,
    pub packets_sent: u64,
    pub packets_delivered: u64,
}

/// The JSON object of `csbp sim --json`.
#[derive(Debug, Serialize)]
pub struct MatchJson {
    pub seed: u64,
    pub sim_seconds: f64,
    pub wall_seconds: f64,
    pub score: Score,
    pub robots: Vec<RobotSummary>,
    pub metrics: MetricsSummary,
    pub log_hash: String,
}

impl MatchJson {
    pub fn of(outcome: &MatchOutcome) -> Self {
        let r = &outcome.result;
        let m = &outcome.metrics;
        MatchJson {
            seed: r.seed,
            sim_seconds: r.sim_seconds,
            wall_seconds: outcome.wall_seconds,
            score: Score { home: r.score.0, away: r.score.1 },
            robots: m
                .robots
                .iter()
                .map(|robot| {
                    let body = r.robots.iter().find(|b| b.team == robot.team && b.number == robot.id);
                    RobotSummary {
                        team: robot.team,
                        id: robot.id,
                        role_seconds: robot.role_seconds.clone(),
                        falls: body.map_or(robot.falls, |b| b.falls),
                        standups: body.map_or(robot.standups, |b| b.standups),
                        goals: body.map_or(robot.goals, |b| b.goals),
                    }
                })
                .collect(),
            metrics: MetricsSummary {
                one_striker_fraction: m.teams.iter().map(|t| (t.team, t.one_striker_fraction)).collect(),
                no_striker_max_seconds: m.teams.iter().map(|t| (t.team, t.no_striker_max_seconds)).collect(),
                role_switches_per_robot_minute: m
                    .teams
                    .iter()
                    .map(|t| (t.team, t.role_switches_per_robot_minute))
                    .collect(),
                falls: r.robots.iter().map(|b| b.falls).sum(),
                standups: r.robots.iter().map(|b| b.standups).sum(),
                down_max_seconds: r.robots.iter().map(|b| b.down_max_seconds).fold(0.0, f64::max),
                invariant_violations: r.invariant_total,
                packets_sent: r.network.sent,
                packets_delivered: r.network.delivered,
            },
            log_hash: r.log_hash.clone(),
        }
    }
}

/// The readable summary.
pub fn text(outcome: &MatchOutcome) -> String {
    let r = &outcome.result;
    let json = MatchJson::of(outcome);
    let mut out = String::new();
    let _ = writeln!(out, "csbp match — {} (home) vs {} (away), seed {}", outcome.home, outcome.away, r.seed);
    let _ = writeln!(
        out,
        "score {}:{} after {:.0} s of match time ({:.1} s wall, {:.0}x real time)",
        r.score.0,
        r.score.1,
        r.sim_seconds,
        outcome.wall_seconds,
        r.sim_seconds / outcome.wall_seconds.max(1e-9)
    );
    let _ = writeln!(out, "\ngoals:");
    if r.goals.is_empty() {
        let _ = writeln!(out, "  none");
    }
    for goal in &r.goals {
        let scorer = goal.scorer.map_or("unknown".to_string(), |s| format!("robot {s}"));
        let minutes = goal.time_s / 60.0;
        let _ = writeln!(out, "  {:5.1} min  team {}  scorer {}", minutes, goal.team, scorer);
    }
    let _ = writeln!(out, "\nrobots (team/robot: falls, stand-ups, goals; seconds per role while playing):");
    for robot in &json.robots {
        let roles: Vec<String> = robot.role_seconds.iter().map(|(k, v)| format!("{k} {v:.0}")).collect();
        let _ = writeln!(
            out,
            "  {:>3}/{}: falls {:2}, stand-ups {:2}, goals {}; {}",
            robot.team,
            robot.id,
            robot.falls,
            robot.standups,
            robot.goals,
            roles.join(", ")
        );
    }
    let m = &json.metrics;
    let _ = writeln!(out, "\ncoordination:");
    for team in outcome.metrics.teams.iter() {
        let _ = writeln!(
            out,
            "  team {:>3}: exactly one striker {:5.1} % of playing time, longest without striker {:.1} s, {:.2} role switches per robot-minute",
            team.team,
            team.one_striker_fraction * 100.0,
            team.no_striker_max_seconds,
            team.role_switches_per_robot_minute
        );
    }
    let _ = writeln!(
        out,
        "  falls {}, stand-ups {}, longest down {:.1} s, invariant violations {}",
        m.falls, m.standups, m.down_max_seconds, m.invariant_violations
    );
    let _ = writeln!(out, "  team packets sent {}, delivered {}", m.packets_sent, m.packets_delivered);
    let _ = writeln!(out, "  event log hash {}", r.log_hash);
    out
}
