//! How many strikers each team had on the field over PLAYING time (0, 1, 2 or more), read from
//! the log as the coordination metrics count them: a robot whose role is Striker and that is not
//! lying down (`crate::simulated_match::metrics`).

use std::collections::BTreeMap;

use crate::log::{Event, EventKind, MatchEvent};
use crate::vocabulary::ids::{Level, RoleId, ScenarioId};
use crate::world::GamePhase;

/// A stretch of PLAYING time with a constant striker count.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StrikerSpan {
    pub start_ms: u64,
    pub end_ms: u64,
    pub strikers: usize,
}

/// Per team (in `teams` order), the spans of PLAYING time with their striker count.
pub fn striker_spans(events: &[Event], teams: &[u8], end_ms: u64) -> Vec<Vec<StrikerSpan>> {
    let mut roles: BTreeMap<(u8, u8), Option<RoleId>> = BTreeMap::new();
    let mut down: BTreeMap<(u8, u8), bool> = BTreeMap::new();
    let mut playing = false;
    let mut spans: Vec<Vec<StrikerSpan>> = vec![Vec::new(); teams.len()];
    // Per team: (since, count) of the open span while playing.
    let mut open: Vec<Option<(u64, usize)>> = vec![None; teams.len()];
    for event in events {
        let key = (event.team, event.robot);
        match (&event.kind, event.level) {
            (EventKind::Match(MatchEvent::Phase(phase)), None) => playing = *phase == GamePhase::Playing,
            (EventKind::Id(id), Some(Level::Role)) => {
                let role = match id {
                    Some(ScenarioId::Role(role)) => Some(*role),
                    _ => None,
                };
                // As the metrics: a switch clears the id and sets the next one at the same
                // instant; in play the cleared moment keeps the old role.
                if role.is_some() || !playing {
                    roles.insert(key, role);
                }
            }
            (EventKind::Match(MatchEvent::Fall(_)), None) => {
                down.insert(key, true);
            }
            (EventKind::Match(MatchEvent::StoodUp), None) => {
                down.insert(key, false);
            }
            _ => continue,
        }
        for (k, &team) in teams.iter().enumerate() {
            let count = roles
                .iter()
                .filter(|(&(t, r), role)| {
                    t == team && **role == Some(RoleId::Striker) && !down.get(&(t, r)).copied().unwrap_or(false)
                })
                .count();
            let now = playing.then_some(count);
            match (open[k], now) {
                (Some((_, was)), Some(count)) if was == count => {}
                (previous, now) => {
                    if let Some((since, was)) = previous {
                        if event.time_ms > since {
                            spans[k].push(StrikerSpan { start_ms: since, end_ms: event.time_ms, strikers: was });
                        }
                    }
                    open[k] = now.map(|count| (event.time_ms, count));
                }
            }
        }
    }
    for (k, open) in open.into_iter().enumerate() {
        if let Some((since, count)) = open {
            if end_ms > since {
                spans[k].push(StrikerSpan { start_ms: since, end_ms, strikers: count });
            }
        }
    }
    spans
}

/// Seconds of PLAYING time with no striker, exactly one, and two or more.
pub fn seconds_by_count(spans: &[StrikerSpan]) -> [f64; 3] {
    let mut seconds = [0.0; 3];
    for span in spans {
        seconds[span.strikers.min(2)] += (span.end_ms - span.start_ms) as f64 / 1000.0;
    }
    seconds
}
