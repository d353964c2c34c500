//! Scripted matches in the simulator, and what scenario tests read from their event logs.
#![allow(dead_code)]

use std::path::Path;
use std::time::Duration;

use csbp::assembly::robot_config::{load_team, TeamConfig};
use csbp::log::{Event, EventKind, MatchEvent};
use csbp::sim::config::SimConfig;
use csbp::sim::faults::FaultSpec;
use csbp::simulated_match::play::{play, MatchOutcome, MatchSetup};
use csbp::vocabulary::ids::{BehaviorId, Level, RoleId, ScenarioId};
use csbp::world::GamePhase;

/// A shipped team (`configs/<name>/team.toml`) with only the robots `numbers`.
pub fn team(name: &str, numbers: &[u8]) -> TeamConfig {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs").join(name).join("team.toml");
    let mut team = load_team(&file).unwrap_or_else(|e| panic!("{e}"));
    team.robots.retain(|r| numbers.contains(&r.robot.number));
    team.section.robots.retain(|n| numbers.contains(n));
    for robot in &mut team.robots {
        robot.team.robots = team.section.robots.clone();
    }
    team
}

/// The shipped simulation parameters with a quick start: PLAYING after `quick_start_s()`.
pub fn quick_sim(half_s: f64) -> SimConfig {
    let mut sim = SimConfig::defaults().unwrap_or_else(|e| panic!("{e}"));
    sim.referee.initial_s = 1.0;
    sim.referee.ready_s = 5.0;
    sim.referee.set_s = 1.0;
    sim.referee.half_duration_s = half_s;
    sim
}

/// [`quick_sim`] with the simulator's pose model (the shipped fit of the filter's errors)
/// instead of the filter: scripted situations found on a seed keep their course when the
/// filter changes.
pub fn quick_sim_with_the_pose_model(half_s: f64) -> SimConfig {
    let mut sim = quick_sim(half_s);
    sim.localisation.pose = csbp::sim::config::PoseSource::Model;
    sim
}

/// Plays a match keeping its event log. `limit`: stop after this much match time.
pub fn play_scripted(
    home: TeamConfig,
    away: TeamConfig,
    sim: SimConfig,
    seed: u64,
    faults: &[&str],
    limit: Option<f64>,
) -> MatchOutcome {
    let faults = faults.iter().map(|f| FaultSpec::parse(f).unwrap_or_else(|e| panic!("{e}"))).collect();
    let setup = MatchSetup {
        home,
        away,
        sim,
        seed,
        faults,
        limit: limit.map(Duration::from_secs_f64),
        log_file: None,
        vision_file: None,
        keep_events: true,
    };
    play(&setup).unwrap_or_else(|e| panic!("the match runs: {e:#}"))
}

pub fn events(outcome: &MatchOutcome) -> &[Event] {
    outcome.events.as_deref().unwrap_or(&[])
}

/// When the first PLAYING phase began (ms).
pub fn playing_start_ms(events: &[Event]) -> Option<u64> {
    events.iter().find(|e| e.kind == EventKind::Match(MatchEvent::Phase(GamePhase::Playing))).map(|e| e.time_ms)
}

/// The [start, end) stretches of PLAYING (ms).
pub fn playing_stretches(events: &[Event], end_ms: u64) -> Vec<(u64, u64)> {
    let mut stretches = Vec::new();
    let mut since = None;
    for e in events {
        if let EventKind::Match(MatchEvent::Phase(phase)) = &e.kind {
            match (*phase == GamePhase::Playing, since) {
                (true, None) => since = Some(e.time_ms),
                (false, Some(start)) => {
                    stretches.push((start, e.time_ms));
                    since = None;
                }
                _ => {}
            }
        }
    }
    if let Some(start) = since {
        stretches.push((start, end_ms));
    }
    stretches
}

/// The ids a robot's level showed, in order: (time, id or None).
pub fn timeline(events: &[Event], team: u8, robot: u8, level: Level) -> Vec<(u64, Option<ScenarioId>)> {
    events
        .iter()
        .filter(|e| e.team == team && e.robot == robot && e.level == Some(level))
        .filter_map(|e| match &e.kind {
            EventKind::Id(id) => Some((e.time_ms, *id)),
            _ => None,
        })
        .collect()
}

/// The role a robot had at `t` (the last role id shown at or before t; a momentary clear during
/// a switch does not count).
pub fn role_at(events: &[Event], team: u8, robot: u8, t: u64) -> Option<RoleId> {
    timeline(events, team, robot, Level::Role)
        .into_iter()
        .take_while(|(time, _)| *time <= t)
        .filter_map(|(_, id)| match id {
            Some(ScenarioId::Role(r)) => Some(r),
            _ => None,
        })
        .last()
}

pub fn behavior_at(events: &[Event], team: u8, robot: u8, t: u64) -> Option<BehaviorId> {
    let mut current = None;
    for (time, id) in timeline(events, team, robot, Level::Behavior) {
        if time > t {
            break;
        }
        current = match id {
            Some(ScenarioId::Behavior(b)) => Some(b),
            _ => None,
        };
    }
    current
}

/// Match events of one robot (team, robot) with their times.
pub fn match_events(events: &[Event], team: u8, robot: u8) -> Vec<(u64, MatchEvent)> {
    events
        .iter()
        .filter(|e| e.team == team && e.robot == robot && e.level.is_none())
        .filter_map(|e| match &e.kind {
            EventKind::Match(m) => Some((e.time_ms, m.clone())),
            _ => None,
        })
        .collect()
}

/// Goals as (time ms, team).
pub fn goals(events: &[Event]) -> Vec<(u64, u8)> {
    events
        .iter()
        .filter_map(|e| match e.kind {
            EventKind::Match(MatchEvent::Goal { team }) => Some((e.time_ms, team)),
            _ => None,
        })
        .collect()
}
