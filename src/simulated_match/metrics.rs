//! Coordination metrics of a match, computed from its event log alone (so a saved log gives
//! the same numbers as the live match).
//!
//! PLAYING time is read from the referee's phase events; a robot's role from the role level's
//! id events; falls and stand-ups from the bodies' match events. A striker counts as on the
//! field while it is not lying down (between its fall and its stand-up). A role switch is a
//! playing role replaced by another playing role; the roles the game state imposes (Inactive,
//! KickOffPosition) and Benched are not counted as switches.

use std::collections::BTreeMap;

use serde::Serialize;

use crate::log::{Event, EventKind, MatchEvent};
use crate::vocabulary::ids::{Level, RoleId, ScenarioId};
use crate::world::GamePhase;

/// Per robot.
#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct RobotMetrics {
    pub team: u8,
    pub id: u8,
    /// Seconds of PLAYING time in each role (by role name).
    pub role_seconds: BTreeMap<String, f64>,
    pub role_switches: u32,
    pub falls: u32,
    pub standups: u32,
    pub goals: u32,
    /// Longest time between a fall and the next stand-up.
    pub down_max_seconds: f64,
}

/// Per team.
#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct TeamMetrics {
    pub team: u8,
    /// Share of PLAYING time with exactly one striker.
    pub one_striker_fraction: f64,
    /// Longest stretch of PLAYING time with no striker.
    pub no_striker_max_seconds: f64,
    pub role_switches_per_robot_minute: f64,
}

#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct Metrics {
    pub playing_seconds: f64,
    pub teams: Vec<TeamMetrics>,
    pub robots: Vec<RobotMetrics>,
    pub falls: u32,
    pub standups: u32,
    pub down_max_seconds: f64,
    pub invariant_violations: u32,
}

#[derive(Default)]
struct RobotTrack {
    role: Option<RoleId>,
    role_since_ms: u64,
    down_since_ms: Option<u64>,
    metrics: RobotMetrics,
}

/// Computes the metrics of a match. `teams` are the two team numbers, `robots` the
/// (team, robot) pairs taking part.
pub fn compute(events: &[Event], teams: &[u8], robots: &[(u8, u8)], end_ms: u64) -> Metrics {
    let mut tracker = MetricsTracker::new(teams, robots);
    for event in events {
        tracker.observe(event);
    }
    tracker.finish(end_ms)
}

/// The metrics of a match as its events come, one at a time: what [`compute`] does over a
/// whole log, without keeping the log (a live match feeds it from the log's tap).
#[derive(Default)]
pub struct MetricsTracker {
    teams: Vec<u8>,
    tracks: BTreeMap<(u8, u8), RobotTrack>,
    playing: bool,
    playing_ms: u64,
    // Per team: time with exactly one striker, current no-striker stretch start, longest.
    one_striker_ms: BTreeMap<u8, u64>,
    no_striker_since: BTreeMap<u8, Option<u64>>,
    no_striker_max: BTreeMap<u8, u64>,
    last_ms: u64,
    invariant_violations: u32,
}

impl MetricsTracker {
    /// Nothing seen yet. `teams` are the two team numbers, `robots` the (team, robot) pairs
    /// taking part.
    pub fn new(teams: &[u8], robots: &[(u8, u8)]) -> Self {
        let track = |&(team, id): &(u8, u8)| {
            let metrics = RobotMetrics { team, id, ..RobotMetrics::default() };
            ((team, id), RobotTrack { metrics, ..RobotTrack::default() })
        };
        Self {
            teams: teams.to_vec(),
            tracks: robots.iter().map(track).collect(),
            one_striker_ms: teams.iter().map(|&t| (t, 0)).collect(),
            no_striker_since: teams.iter().map(|&t| (t, None)).collect(),
            no_striker_max: teams.iter().map(|&t| (t, 0)).collect(),
            ..Self::default()
        }
    }

    /// Counts PLAYING time (and time with one striker) up to `to_ms`.
    fn advance(&mut self, to_ms: u64) {
        if self.playing && to_ms > self.last_ms {
            let dt = to_ms - self.last_ms;
            self.playing_ms += dt;
            for (&team, total) in self.one_striker_ms.iter_mut() {
                if active_strikers(&self.tracks, team) == 1 {
                    *total += dt;
                }
            }
        }
        self.last_ms = to_ms.max(self.last_ms);
    }

    /// The next event of the match (events come in log order).
    pub fn observe(&mut self, event: &Event) {
        self.advance(event.time_ms);
        let playing = self.playing;
        match (&event.kind, event.level) {
            (EventKind::Match(MatchEvent::Phase(phase)), None) => {
                let now_playing = *phase == GamePhase::Playing;
                if now_playing != playing {
                    // Close role time of the stretch that ends, open the one that starts.
                    for track in self.tracks.values_mut() {
                        if playing {
                            close_role_time(track, event.time_ms);
                        }
                        track.role_since_ms = event.time_ms;
                    }
                    self.playing = now_playing;
                }
            }
            (EventKind::Id(id), Some(Level::Role)) => {
                let Some(track) = self.tracks.get_mut(&(event.team, event.robot)) else { return };
                let new_role = match id {
                    Some(ScenarioId::Role(role)) => Some(*role),
                    _ => None,
                };
                if playing {
                    close_role_time(track, event.time_ms);
                }
                // A switch clears the id and shows the next one at the same instant: count a
                // switch only when a different playing role replaces a playing role. The roles
                // the game state imposes (Inactive in SET, KickOffPosition in READY, Benched)
                // are not re-assignments: leaving them is the kick-off's assignment.
                if let (Some(new), Some(old), true) = (new_role, track.role, playing) {
                    if new != old && is_playing_role(new) && is_playing_role(old) {
                        track.metrics.role_switches += 1;
                    }
                }
                if new_role.is_some() || !playing {
                    track.role = new_role;
                }
                track.role_since_ms = event.time_ms;
            }
            (EventKind::Match(MatchEvent::Fall(_)), None) => {
                if let Some(track) = self.tracks.get_mut(&(event.team, event.robot)) {
                    track.metrics.falls += 1;
                    track.down_since_ms.get_or_insert(event.time_ms);
                }
            }
            (EventKind::Match(MatchEvent::StoodUp), None) => {
                if let Some(track) = self.tracks.get_mut(&(event.team, event.robot)) {
                    track.metrics.standups += 1;
                    if let Some(since) = track.down_since_ms.take() {
                        let down = (event.time_ms - since) as f64 / 1000.0;
                        track.metrics.down_max_seconds = track.metrics.down_max_seconds.max(down);
                    }
                }
            }
            (EventKind::Match(MatchEvent::Goal { .. }), None) => {
                if let Some(track) = self.tracks.get_mut(&(event.team, event.robot)) {
                    track.metrics.goals += 1;
                }
            }
            (EventKind::Match(MatchEvent::Invariant(_)), None) => self.invariant_violations += 1,
            _ => {}
        }
        // No-striker stretches, per team, only while playing.
        for &team in &self.teams {
            let strikers = active_strikers(&self.tracks, team);
            let since = self.no_striker_since.entry(team).or_insert(None);
            match (self.playing && strikers == 0, *since) {
                (true, None) => *since = Some(event.time_ms),
                (false, Some(start)) => {
                    let longest = self.no_striker_max.entry(team).or_insert(0);
                    *longest = (*longest).max(event.time_ms - start);
                    *since = None;
                }
                _ => {}
            }
        }
    }

    /// The metrics of the match that ended at `end_ms`.
    pub fn finish(mut self, end_ms: u64) -> Metrics {
        self.advance(end_ms);
        let (playing, playing_ms) = (self.playing, self.playing_ms);
        for track in self.tracks.values_mut() {
            if playing {
                close_role_time(track, end_ms);
            }
            if let Some(since) = track.down_since_ms {
                let down = end_ms.saturating_sub(since) as f64 / 1000.0;
                track.metrics.down_max_seconds = track.metrics.down_max_seconds.max(down);
            }
        }
        for (&team, since) in &self.no_striker_since {
            if let Some(start) = since {
                let longest = self.no_striker_max.entry(team).or_insert(0);
                *longest = (*longest).max(end_ms.saturating_sub(*start));
            }
        }

        let playing_seconds = playing_ms as f64 / 1000.0;
        let robots: Vec<RobotMetrics> = self.tracks.into_values().map(|t| t.metrics).collect();
        let teams = self
            .teams
            .iter()
            .map(|&team| {
                let members: Vec<_> = robots.iter().filter(|r| r.team == team).collect();
                let switches: u32 = members.iter().map(|r| r.role_switches).sum();
                let robot_minutes = members.len() as f64 * playing_seconds / 60.0;
                TeamMetrics {
                    team,
                    one_striker_fraction: if playing_ms > 0 {
                        self.one_striker_ms.get(&team).copied().unwrap_or(0) as f64 / playing_ms as f64
                    } else {
                        0.0
                    },
                    no_striker_max_seconds: self.no_striker_max.get(&team).copied().unwrap_or(0) as f64 / 1000.0,
                    role_switches_per_robot_minute: if robot_minutes > 0.0 {
                        f64::from(switches) / robot_minutes
                    } else {
                        0.0
                    },
                }
            })
            .collect();
        Metrics {
            playing_seconds,
            falls: robots.iter().map(|r| r.falls).sum(),
            standups: robots.iter().map(|r| r.standups).sum(),
            down_max_seconds: robots.iter().map(|r| r.down_max_seconds).fold(0.0, f64::max),
            invariant_violations: self.invariant_violations,
            teams,
            robots,
        }
    }
}

/// Roles the strategy assigns in play (as opposed to the ones the game state or the operator
/// imposes).
fn is_playing_role(role: RoleId) -> bool {
    !matches!(role, RoleId::Inactive | RoleId::KickOffPosition | RoleId::Benched)
}

/// Strikers on the field: robots with the Striker role that are not lying down. A fallen striker
/// keeps its role while it stands up (R-STR-4) but is not playing; its stand-in is the team's
/// striker meanwhile (R-STR-3).
fn active_strikers(tracks: &BTreeMap<(u8, u8), RobotTrack>, team: u8) -> usize {
    tracks
        .iter()
        .filter(|((t, _), track)| *t == team && track.role == Some(RoleId::Striker) && track.down_since_ms.is_none())
        .count()
}

fn close_role_time(track: &mut RobotTrack, now_ms: u64) {
    if let Some(role) = track.role {
        let seconds = now_ms.saturating_sub(track.role_since_ms) as f64 / 1000.0;
        *track.metrics.role_seconds.entry(format!("{role:?}")).or_insert(0.0) += seconds;
    }
    track.role_since_ms = now_ms;
}

#[cfg(test)]
mod tests {
    use super::*;

    fn role(t: u64, team: u8, robot: u8, role: Option<RoleId>) -> Event {
        Event { time_ms: t, team, robot, level: Some(Level::Role), kind: EventKind::Id(role.map(ScenarioId::Role)) }
    }
    fn phase(t: u64, phase: GamePhase) -> Event {
        Event { time_ms: t, team: 0, robot: 0, level: None, kind: EventKind::Match(MatchEvent::Phase(phase)) }
    }

    #[test]
    fn striker_shares_and_gaps_follow_the_role_ids() {
        let events = vec![
            role(0, 1, 1, Some(RoleId::Striker)),
            role(0, 1, 2, Some(RoleId::Striker)),
            phase(1000, GamePhase::Playing),
            // 1..11 s: two strikers; 11 s robot 2 becomes wing: exactly one striker.
            role(11_000, 1, 2, None),
            role(11_000, 1, 2, Some(RoleId::Wing)),
            // 21 s robot 1 leaves striker for 3 s: no striker.
            role(21_000, 1, 1, None),
            role(21_000, 1, 1, Some(RoleId::Wing)),
            role(24_000, 1, 1, None),
            role(24_000, 1, 1, Some(RoleId::Striker)),
        ];
        let m = compute(&events, &[1], &[(1, 1), (1, 2)], 31_000);
        assert_eq!(m.playing_seconds, 30.0);
        let team = &m.teams[0];
        // one striker: 11..21 and 24..31 = 17 s of 30.
        assert!((team.one_striker_fraction - 17.0 / 30.0).abs() < 1e-9, "{team:?}");
        assert!((team.no_striker_max_seconds - 3.0).abs() < 1e-9, "{team:?}");
        let r1 = &m.robots[0];
        assert_eq!(r1.role_switches, 2);
        assert!((r1.role_seconds["Striker"] - 27.0).abs() < 1e-9, "{r1:?}");
        assert!((r1.role_seconds["Wing"] - 3.0).abs() < 1e-9);
    }

    #[test]
    fn a_fallen_striker_standing_up_is_not_on_the_field() {
        let fall = Event {
            time_ms: 10_000,
            team: 1,
            robot: 1,
            level: None,
            kind: EventKind::Match(MatchEvent::Fall(crate::vocabulary::body::LyingPose::Supine)),
        };
        let up = Event { time_ms: 20_000, kind: EventKind::Match(MatchEvent::StoodUp), ..fall.clone() };
        let events = vec![
            phase(0, GamePhase::Playing),
            role(0, 1, 1, Some(RoleId::Striker)),
            role(0, 1, 2, Some(RoleId::Wing)),
            fall,
            // The wing stands in; the fallen striker keeps its role (R-STR-4).
            role(11_000, 1, 2, None),
            role(11_000, 1, 2, Some(RoleId::Striker)),
            up,
            // Back up, it gives way.
            role(21_000, 1, 1, None),
            role(21_000, 1, 1, Some(RoleId::Wing)),
        ];
        let m = compute(&events, &[1], &[(1, 1), (1, 2)], 30_000);
        // Without a striker on the field 10..11 s, two strikers 20..21 s: 28 of 30 s with one.
        assert!((m.teams[0].one_striker_fraction - 28.0 / 30.0).abs() < 1e-9, "{:?}", m.teams[0]);
        assert!((m.teams[0].no_striker_max_seconds - 1.0).abs() < 1e-9);
    }

    #[test]
    fn down_time_runs_from_fall_to_stand_up() {
        let fall = Event {
            time_ms: 5000,
            team: 1,
            robot: 1,
            level: None,
            kind: EventKind::Match(MatchEvent::Fall(crate::vocabulary::body::LyingPose::Prone)),
        };
        let up = Event { time_ms: 12_500, kind: EventKind::Match(MatchEvent::StoodUp), ..fall.clone() };
        let m = compute(&[phase(0, GamePhase::Playing), fall, up], &[1], &[(1, 1)], 20_000);
        assert_eq!((m.falls, m.standups), (1, 1));
        assert!((m.down_max_seconds - 7.5).abs() < 1e-9);
    }
}
