//! What the report draws, taken from the event log in one pass: position samples (from the
//! simulator's ground-truth samples, or snapshots when there are none), role spans, falls,
//! stand-ups, goals, and the match metrics.

use std::collections::BTreeMap;

use crate::log::{Event, EventKind, MatchEvent};
use crate::replay::Timeline;
use crate::simulated_match::metrics::{self, Metrics};
use crate::vocabulary::ids::{Level, RoleId, ScenarioId};

/// Positions at one instant; `robots` in roster order (None: robot not in the sample).
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub time_ms: u64,
    pub first_half: bool,
    pub ball: Option<(f64, f64)>,
    pub robots: Vec<Option<(f64, f64)>>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoleSpan {
    pub start_ms: u64,
    pub end_ms: u64,
    pub role: Option<RoleId>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct MatchData {
    pub roster: Vec<(u8, u8)>,
    pub teams: Vec<u8>,
    pub start_ms: u64,
    pub end_ms: u64,
    pub samples: Vec<Sample>,
    /// Per robot of the roster.
    pub roles: Vec<Vec<RoleSpan>>,
    pub falls: Vec<(usize, u64)>,
    pub standups: Vec<(usize, u64)>,
    /// (time, scoring team).
    pub goals: Vec<(u64, u8)>,
    pub events: usize,
    pub metrics: Metrics,
}

impl MatchData {
    pub fn from_events(events: &[Event]) -> anyhow::Result<MatchData> {
        let timeline = Timeline::new(events.to_vec());
        let roster = timeline.roster().to_vec();
        let teams = timeline.teams().to_vec();
        let slot: BTreeMap<(u8, u8), usize> = roster.iter().enumerate().map(|(i, &k)| (k, i)).collect();
        let has_truth = events.iter().any(|e| matches!(e.kind, EventKind::Match(MatchEvent::GroundTruth { .. })));
        let mut samples = Vec::new();
        let mut roles: Vec<Vec<RoleSpan>> = vec![Vec::new(); roster.len()];
        let mut open: Vec<(u64, Option<RoleId>)> = vec![(timeline.start_ms, None); roster.len()];
        let (mut falls, mut standups, mut goals) = (Vec::new(), Vec::new(), Vec::new());
        timeline.walk(|event, frame| {
            let robot = slot.get(&(event.team, event.robot)).copied();
            // match table: event → what the report keeps of it.
            match (&event.kind, event.level, robot) {
                (EventKind::Match(MatchEvent::GroundTruth { .. }), _, _) => samples.push(sample(frame, &roster)),
                (EventKind::Match(MatchEvent::Snapshot(_)), _, _) if !has_truth => samples.push(sample(frame, &roster)),
                (EventKind::Id(id), Some(Level::Role), Some(i)) => {
                    let role = match id {
                        Some(ScenarioId::Role(role)) => Some(*role),
                        _ => None,
                    };
                    let (since, was) = open[i];
                    if role != was {
                        if event.time_ms > since {
                            roles[i].push(RoleSpan { start_ms: since, end_ms: event.time_ms, role: was });
                        }
                        open[i] = (event.time_ms, role);
                    }
                }
                (EventKind::Match(MatchEvent::Fall(_)), _, Some(i)) => falls.push((i, event.time_ms)),
                (EventKind::Match(MatchEvent::StoodUp), _, Some(i)) => standups.push((i, event.time_ms)),
                (EventKind::Match(MatchEvent::Goal { team }), _, _) => goals.push((event.time_ms, *team)),
                _ => {}
            }
        })?;
        for (i, &(since, role)) in open.iter().enumerate() {
            if timeline.end_ms > since {
                roles[i].push(RoleSpan { start_ms: since, end_ms: timeline.end_ms, role });
            }
        }
        let metrics = metrics::compute(events, &teams, &roster, timeline.end_ms);
        Ok(MatchData {
            roster,
            teams,
            start_ms: timeline.start_ms,
            end_ms: timeline.end_ms,
            samples,
            roles,
            falls,
            standups,
            goals,
            events: events.len(),
            metrics,
        })
    }

    pub fn score(&self, team: u8) -> usize {
        self.goals.iter().filter(|&&(_, t)| t == team).count()
    }

    pub fn team_index(&self, team: u8) -> usize {
        self.teams.iter().position(|&t| t == team).unwrap_or(self.teams.len())
    }

    pub fn robot_label(&self, i: usize) -> String {
        self.roster.get(i).map_or_else(|| "?".into(), |(team, id)| format!("team {team} #{id}"))
    }
}

fn sample(frame: &crate::viewer::Frame, roster: &[(u8, u8)]) -> Sample {
    Sample {
        time_ms: frame.time_ms,
        first_half: frame.first_half,
        ball: frame.ball.map(|b| (b.x, b.y)),
        robots: roster
            .iter()
            .map(|&(team, id)| frame.robot(team, id).map(|r| (r.pose.position.x, r.pose.position.y)))
            .collect(),
    }
}
