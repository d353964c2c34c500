//! What the report draws, taken from the event log in one pass: position samples (from the
//! simulator's ground-truth samples, or snapshots when there are none), role spans, falls,
//! stand-ups, goals, placements (the referee moving a robot or the ball), the game phases, the
//! teams' strategies and attack directions, and the match metrics.

use std::collections::BTreeMap;

use crate::log::{Event, EventKind, MatchEvent};
use crate::replay::Timeline;
use crate::simulated_match::metrics::{self, Metrics};
use crate::vocabulary::ids::{Level, RoleId, ScenarioId, StrategyId};
use crate::world::percepts::GoalColour;
use crate::world::GamePhase;

/// Positions at one instant; `robots` in roster order (None: robot not in the sample, or off
/// the field while penalised; ball None: out of play).
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub time_ms: u64,
    pub first_half: bool,
    /// The game was in PLAYING (the ball in play, not the kick-off preparation).
    pub playing: bool,
    pub ball: Option<(f64, f64)>,
    pub robots: Vec<Option<(f64, f64)>>,
    /// Per robot of the roster: how many placements it had before this sample (two samples
    /// with different counts must not be joined by a line).
    pub robot_placements: Vec<u32>,
    /// How many times the ball was placed (or went out) before this sample.
    pub ball_placements: u32,
}

/// What the referee moved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Placed {
    /// The robot of this roster slot.
    Robot(usize),
    Ball,
}

/// Why it moved without walking or rolling there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlacementKind {
    /// Taken off the field (penalised).
    Removed,
    /// Put back on the touch line.
    Returned,
    /// The ball left the field.
    BallOut,
    /// The ball was put down (kick-off spot, throw-in point).
    BallPlaced,
}

/// A placement or teleport: the trajectory breaks here.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub time_ms: u64,
    pub first_half: bool,
    pub what: Placed,
    pub kind: PlacementKind,
}

/// A goal on the match clock.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Goal {
    pub time_ms: u64,
    /// The scoring team.
    pub team: u8,
    /// The scorer's number (0: unknown).
    pub scorer: u8,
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
    pub goals: Vec<Goal>,
    pub placements: Vec<Placement>,
    /// The referee's phase changes (time, new phase).
    pub phases: Vec<(u64, GamePhase)>,
    /// Per team (in `teams` order): the strategies it ran, in the order they first appeared.
    pub strategies: Vec<Vec<StrategyId>>,
    /// Per team (in `teams` order): the goal it attacked in the first and the second half. The
    /// log does not say; a team lines up in its own half for the kick-off (SET), so the goal
    /// it attacks is the one at the other end (see [`attack_directions`]).
    pub attacks: Vec<[GoalColour; 2]>,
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
        let (mut placements, mut phases) = (Vec::new(), Vec::new());
        let mut strategies: Vec<Vec<StrategyId>> = vec![Vec::new(); teams.len()];
        // Per half, per team: (sum of x, samples) in SET and over the whole half.
        let mut lined_up = vec![[(0.0, 0u32); 2]; teams.len()];
        let mut anywhere = vec![[(0.0, 0u32); 2]; teams.len()];
        let mut robot_placements = vec![0u32; roster.len()];
        let mut ball_placements = 0u32;
        timeline.walk(|event, frame| {
            let robot = slot.get(&(event.team, event.robot)).copied();
            // match table: event → what the referee moved without a walk or a roll.
            let placed = match (&event.kind, robot) {
                (EventKind::Match(MatchEvent::Penalised), Some(i)) => Some((Placed::Robot(i), PlacementKind::Removed)),
                (EventKind::Match(MatchEvent::Unpenalised), Some(i)) => {
                    Some((Placed::Robot(i), PlacementKind::Returned))
                }
                (EventKind::Match(MatchEvent::BallOut), _) => Some((Placed::Ball, PlacementKind::BallOut)),
                (EventKind::Match(MatchEvent::BallPlaced { .. }), _) => Some((Placed::Ball, PlacementKind::BallPlaced)),
                _ => None,
            };
            if let Some((what, kind)) = placed {
                match what {
                    Placed::Robot(i) => robot_placements[i] += 1,
                    Placed::Ball => ball_placements += 1,
                }
                placements.push(Placement { time_ms: event.time_ms, first_half: frame.first_half, what, kind });
            }
            // match table: event → what the report keeps of it.
            match (&event.kind, event.level, robot) {
                (EventKind::Match(MatchEvent::GroundTruth { .. }), _, _) => {
                    let s = sample(frame, &roster, &robot_placements, ball_placements);
                    let half = usize::from(!s.first_half);
                    for (i, position) in s.robots.iter().enumerate() {
                        let k = roster.get(i).and_then(|r| teams.iter().position(|&t| t == r.0));
                        if let (Some(k), Some((x, _))) = (k, position) {
                            let sums = if frame.phase == GamePhase::Set { &mut lined_up } else { &mut anywhere };
                            sums[k][half].0 += x;
                            sums[k][half].1 += 1;
                        }
                    }
                    samples.push(s)
                }
                (EventKind::Match(MatchEvent::Snapshot(_)), _, _) if !has_truth => {
                    samples.push(sample(frame, &roster, &robot_placements, ball_placements))
                }
                (EventKind::Match(MatchEvent::Phase(phase)), _, _) => phases.push((event.time_ms, *phase)),
                (EventKind::Id(Some(ScenarioId::Strategy(strategy))), Some(Level::Strategy), _) => {
                    let k = teams.iter().position(|&t| t == event.team);
                    if let (Some(k), false) = (k, *strategy == StrategyId::Stopped) {
                        if !strategies[k].contains(strategy) {
                            strategies[k].push(*strategy);
                        }
                    }
                }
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
                (EventKind::Match(MatchEvent::Goal { team }), _, _) => {
                    goals.push(Goal { time_ms: event.time_ms, team: *team, scorer: event.robot })
                }
                _ => {}
            }
        })?;
        for (i, &(since, role)) in open.iter().enumerate() {
            if timeline.end_ms > since {
                roles[i].push(RoleSpan { start_ms: since, end_ms: timeline.end_ms, role });
            }
        }
        let metrics = metrics::compute(events, &teams, &roster, timeline.end_ms);
        let attacks = attack_directions(&lined_up, &anywhere);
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
            placements,
            phases,
            strategies,
            attacks,
            events: events.len(),
            metrics,
        })
    }

    /// When the second half starts: the first phase change after the first FINISHED.
    pub fn second_half_ms(&self) -> Option<u64> {
        let finished = self.phases.iter().position(|&(_, p)| p == GamePhase::Finished)?;
        self.phases.get(finished + 1).map(|&(t, _)| t)
    }

    pub fn score(&self, team: u8) -> usize {
        self.goals.iter().filter(|g| g.team == team).count()
    }

    pub fn team_index(&self, team: u8) -> usize {
        self.teams.iter().position(|&t| t == team).unwrap_or(self.teams.len())
    }

    pub fn robot_label(&self, i: usize) -> String {
        self.roster.get(i).map_or_else(|| "?".into(), |(team, id)| format!("team {team} #{id}"))
    }
}

/// The goal each team attacked per half, from where its robots stood: in SET if there were
/// samples then, else over the half. A team standing at negative x (the blue goal's end)
/// attacks the yellow goal; without samples the first team attacks yellow and ends swap at
/// half time.
pub fn attack_directions(lined_up: &[[(f64, u32); 2]], anywhere: &[[(f64, u32); 2]]) -> Vec<[GoalColour; 2]> {
    (0..lined_up.len())
        .map(|k| {
            let default = if k == 0 { GoalColour::Yellow } else { GoalColour::Blue };
            let mut halves = [default, default.other()];
            for (half, goal) in halves.iter_mut().enumerate() {
                let (sum, n) = match (lined_up[k][half], anywhere.get(k).map(|a| a[half])) {
                    ((sum, n), _) if n > 0 => (sum, n),
                    (_, Some((sum, n))) => (sum, n),
                    (none, None) => none,
                };
                if n > 0 {
                    *goal = if sum / f64::from(n) < 0.0 { GoalColour::Yellow } else { GoalColour::Blue };
                }
            }
            halves
        })
        .collect()
}

fn sample(frame: &crate::viewer::Frame, roster: &[(u8, u8)], robot_placements: &[u32], ball_placements: u32) -> Sample {
    Sample {
        time_ms: frame.time_ms,
        first_half: frame.first_half,
        playing: frame.phase == GamePhase::Playing,
        ball: frame.ball.map(|b| (b.x, b.y)),
        robots: roster
            .iter()
            .map(|&(team, id)| {
                frame.robot(team, id).filter(|r| !r.state.penalised).map(|r| (r.pose.position.x, r.pose.position.y))
            })
            .collect(),
        robot_placements: robot_placements.to_vec(),
        ball_placements,
    }
}
