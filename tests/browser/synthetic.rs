//! A short but realistic match as an event log, built by hand for the report and replay
//! tests: two halves of 18 s PLAYING, referee phases, role and strategy ids, ground-truth
//! samples every 100 ms, a replay snapshot every 2 s, a fall and stand-up, a goal.

use std::path::Path;

use csbp::clock::Timestamp;
use csbp::log::{Event, EventKind, EventLog, MatchEvent};
use csbp::replay::SnapshotWriter;
use csbp::sim::field::{AbsolutePose, AbsolutePosition};
use csbp::viewer::frame::{CameraView, RobotFrame, TeamFrame};
use csbp::viewer::Frame;
use csbp::vocabulary::body::LyingPose;
use csbp::vocabulary::ids::{BehaviorId, Level, RoleId, ScenarioId, StrategyId};
use csbp::vocabulary::robot::{Generation, RobotIdentity};
use csbp::world::percepts::GoalColour;
use csbp::world::GamePhase;

pub const TEAMS: [u8; 2] = [3, 7];
pub const FALL_AT_MS: u64 = 8_000;
pub const STOOD_UP_AT_MS: u64 = 11_000;
pub const ROLE_SWAP_AT_MS: u64 = 10_000;
pub const GOAL_AT_MS: u64 = 15_000;
pub const END_MS: u64 = 40_000;
pub const SNAPSHOT_PERIOD_MS: u64 = 2_000;

fn identity(team: u8, number: u8) -> RobotIdentity {
    RobotIdentity { number, team_number: team, generation: Generation::Gen2009, goal_keeper: false }
}

/// Ground truth of robot `k` (0..6, world order: team 3 robots 1..3, then team 7) at `t`.
pub fn truth_pose(k: usize, t_ms: u64) -> AbsolutePose {
    let t = t_ms as f64 / 1000.0;
    let side = if k < 3 { -1.0 } else { 1.0 };
    let phase = k as f64;
    AbsolutePose::new(
        side * (0.5 + 0.4 * k as f64 % 1.2) + 0.6 * (t / 3.0 + phase).sin(),
        -1.2 + 0.8 * (k % 3) as f64 + 0.3 * (t / 2.0 + phase).cos(),
        (t / 4.0 + phase).sin() * 3.0,
    )
}

/// The true ball at `t`: rolls towards the yellow goal, back to the centre after the goal.
pub fn truth_ball(t_ms: u64) -> AbsolutePosition {
    let since = if t_ms >= GOAL_AT_MS { t_ms - GOAL_AT_MS } else { t_ms };
    AbsolutePosition::new((since as f64 / 1000.0 * 0.2).min(2.9), 0.1 * (since as f64 / 2000.0).sin())
}

fn cm(v: f64) -> i32 {
    (v * 100.0).round() as i32
}

/// Builds the match; also writes it to `file` as a log file when given.
pub fn synthetic_match(file: Option<&Path>) -> Vec<Event> {
    let log = EventLog::in_memory();
    if let Some(path) = file {
        let sink = std::fs::File::create(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        log.set_sink(Box::new(std::io::BufWriter::new(sink)));
    }
    let at = Timestamp::from_millis;
    let strategies =
        [StrategyId::StrikerWingSupporter { goalkeeper: false }, StrategyId::StrikerTwoWings { goalkeeper: true }];
    let first_roles =
        [[RoleId::Striker, RoleId::Wing, RoleId::Supporter], [RoleId::Goalkeeper, RoleId::Striker, RoleId::Wing]];
    let phases = [
        (0, GamePhase::Initial),
        (500, GamePhase::Ready),
        (1_500, GamePhase::Set),
        (2_000, GamePhase::Playing),
        (20_000, GamePhase::Finished),
        (21_000, GamePhase::Initial),
        (21_500, GamePhase::Ready),
        (21_800, GamePhase::Set),
        (22_000, GamePhase::Playing),
        (END_MS, GamePhase::Finished),
    ];
    let mut writer = SnapshotWriter::new(SNAPSHOT_PERIOD_MS);
    let mut frame = Frame {
        first_half: true,
        seconds_remaining: 600,
        teams: TEAMS
            .iter()
            .enumerate()
            .map(|(i, &team)| TeamFrame {
                team,
                attacks: if i == 0 { GoalColour::Yellow } else { GoalColour::Blue },
                score: 0,
                strategy: Some(strategies[i]),
                captain: None,
            })
            .collect(),
        robots: (0..6)
            .map(|k| {
                RobotFrame::new(
                    TEAMS[k / 3],
                    (k % 3) as u8 + 1,
                    truth_pose(k, 0),
                    CameraView { pan: 0.0, fov: 1.0, range: 3.0 },
                )
            })
            .collect(),
        ball: Some(truth_ball(0)),
        ..Frame::default()
    };
    let set_id =
        |log: &EventLog, frame: &mut Frame, t: u64, team: u8, id: u8, level: Level, scenario: Option<ScenarioId>| {
            log.record(at(t), identity(team, id), level, EventKind::Id(scenario));
            if let Some(r) = frame.robot_mut(team, id) {
                r.ids.set(level, scenario);
            }
        };
    for (i, &team) in TEAMS.iter().enumerate() {
        for id in 1..=3 {
            set_id(&log, &mut frame, 0, team, id, Level::Strategy, Some(ScenarioId::Strategy(strategies[i])));
        }
    }
    let mut t = 0;
    while t <= END_MS {
        for &(when, phase) in &phases {
            if when == t {
                log.record_match(at(t), 0, 0, MatchEvent::Phase(phase));
                if phase == GamePhase::Initial && t > 0 {
                    frame.first_half = false;
                }
                frame.phase = phase;
            }
        }
        if t == 2_000 || t == 22_000 {
            for (i, &team) in TEAMS.iter().enumerate() {
                for id in 1..=3u8 {
                    let role = first_roles[i][usize::from(id) - 1];
                    set_id(&log, &mut frame, t, team, id, Level::Role, Some(ScenarioId::Role(role)));
                    let behavior =
                        if role == RoleId::Striker { BehaviorId::GoToBall } else { BehaviorId::GoToPosition };
                    set_id(&log, &mut frame, t, team, id, Level::Behavior, Some(ScenarioId::Behavior(behavior)));
                }
            }
        }
        if t == ROLE_SWAP_AT_MS {
            for (id, role) in [(1, RoleId::Supporter), (3, RoleId::Striker)] {
                set_id(&log, &mut frame, t, 3, id, Level::Role, None);
                set_id(&log, &mut frame, t, 3, id, Level::Role, Some(ScenarioId::Role(role)));
            }
        }
        if t == FALL_AT_MS {
            log.record_match(at(t), 3, 2, MatchEvent::Fall(LyingPose::Prone));
            frame.robots[1].state.fallen = true;
        }
        if t == STOOD_UP_AT_MS {
            log.record_match(at(t), 3, 2, MatchEvent::StoodUp);
            frame.robots[1].state.fallen = false;
        }
        if t == GOAL_AT_MS {
            log.record_match(at(t), 3, 3, MatchEvent::Goal { team: 3 });
            frame.teams[0].score += 1;
        }
        if t % 100 == 0 {
            let robots: Vec<(i32, i32, i32)> = (0..6)
                .map(|k| {
                    let p = truth_pose(k, t);
                    (cm(p.position.x), cm(p.position.y), (p.heading * 1000.0).round() as i32)
                })
                .collect();
            let b = truth_ball(t);
            log.record_match(at(t), 0, 0, MatchEvent::GroundTruth { ball: (cm(b.x), cm(b.y)), robots });
            for (k, r) in frame.robots.iter_mut().enumerate() {
                r.pose = truth_pose(k, t);
            }
            frame.ball = Some(b);
        }
        frame.time_ms = t;
        writer.offer(&log, &frame);
        t += 100;
    }
    log.flush();
    log.events()
}
