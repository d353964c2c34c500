//! A saved match as a timeline: the frame at any time, found quickly from the last snapshot
//! before it plus the few events after it, with robot and ball positions interpolated between
//! ground-truth samples.

use crate::log::{Event, EventKind, MatchEvent};
use crate::sim::field::{AbsolutePose, AbsolutePosition};
use crate::viewer::frame::{Alarm, CameraView, RobotFrame, TeamFrame};
use crate::viewer::hello::{self, Mark};
use crate::viewer::Frame;
use crate::world::geometry::normalize_angle;
use crate::world::percepts::GoalColour;
use crate::world::GamePhase;

use super::camera_track::CameraTrack;
use super::snapshot;
use crate::viewer::tracker::{alarm_text, apply, truth_pose};

/// Ground-truth samples further apart than this are not interpolated (a gap in the log).
const MAX_INTERPOLATION_GAP_MS: u64 = 5_000;

/// A snapshot in the log that does not decode.
#[derive(Debug, thiserror::Error)]
#[error("event {index} (t = {time_ms} ms): {error}")]
pub struct ReplayError {
    pub index: usize,
    pub time_ms: u64,
    pub error: snapshot::SnapshotError,
}

pub struct Timeline {
    events: Vec<Event>,
    /// (time, event index) of every snapshot.
    snapshots: Vec<(u64, usize)>,
    /// (time, event index) of every ground-truth sample.
    truths: Vec<(u64, usize)>,
    /// (team, robot) of every robot seen in the log, sorted: the world order when no
    /// snapshot says otherwise.
    roster: Vec<(u8, u8)>,
    teams: Vec<u8>,
    /// The robots' logged camera frames and the beliefs logged with them.
    pub cameras: CameraTrack,
    pub start_ms: u64,
    pub end_ms: u64,
}

impl Timeline {
    pub fn new(mut events: Vec<Event>) -> Timeline {
        // The log is written in time order; a stable sort keeps the order within one instant.
        events.sort_by_key(|e| e.time_ms);
        let mut snapshots = Vec::new();
        let mut truths = Vec::new();
        let mut roster = std::collections::BTreeSet::new();
        for (index, event) in events.iter().enumerate() {
            match &event.kind {
                EventKind::Match(MatchEvent::Snapshot(_)) => snapshots.push((event.time_ms, index)),
                EventKind::Match(MatchEvent::GroundTruth { .. }) => truths.push((event.time_ms, index)),
                _ => {}
            }
            if event.team != 0 && event.robot != 0 {
                roster.insert((event.team, event.robot));
            }
        }
        let roster: Vec<(u8, u8)> = roster.into_iter().collect();
        let mut teams: Vec<u8> = roster.iter().map(|&(t, _)| t).collect();
        teams.dedup();
        let start_ms = events.first().map_or(0, |e| e.time_ms);
        let end_ms = events.last().map_or(0, |e| e.time_ms);
        let cameras = CameraTrack::new(&events);
        Timeline { events, snapshots, truths, roster, teams, cameras, start_ms, end_ms }
    }

    pub fn events(&self) -> &[Event] {
        &self.events
    }
    pub fn snapshot_count(&self) -> usize {
        self.snapshots.len()
    }
    pub fn roster(&self) -> &[(u8, u8)] {
        &self.roster
    }
    pub fn teams(&self) -> &[u8] {
        &self.teams
    }

    /// The frame at `time_ms`; alarms raised in (`since_ms`, `time_ms`] go with it.
    pub fn frame_at(&self, time_ms: u64, since_ms: Option<u64>) -> Result<Frame, ReplayError> {
        let keyframe = self.snapshots.partition_point(|&(t, _)| t <= time_ms).checked_sub(1);
        let (mut frame, mut base_ms, first) = match keyframe.map(|k| self.snapshots[k]) {
            Some((t, index)) => (self.decode_snapshot(index)?, t, index + 1),
            None => (self.initial_frame(), self.start_ms, 0),
        };
        let mut half_over = false;
        for event in self.events[first..].iter().take_while(|e| e.time_ms <= time_ms) {
            if let EventKind::Match(MatchEvent::GroundTruth { .. }) = event.kind {
                base_ms = event.time_ms;
            }
            apply(&mut frame, event, &mut half_over);
            let fresh = since_ms.map_or(true, |since| event.time_ms > since);
            if let (true, Some(text)) = (fresh, alarm_text(event)) {
                frame.alarms.push(Alarm { team: event.team, robot: event.robot, text });
            }
        }
        self.interpolate(&mut frame, base_ms, time_ms);
        self.cameras.fill_beliefs(&mut frame, time_ms);
        if frame.phase == GamePhase::Playing {
            let elapsed = (time_ms.saturating_sub(frame.time_ms) / 1000) as i32;
            frame.seconds_remaining -= elapsed;
        }
        frame.time_ms = time_ms;
        Ok(frame)
    }

    fn decode_snapshot(&self, index: usize) -> Result<Frame, ReplayError> {
        let event = &self.events[index];
        let EventKind::Match(MatchEvent::Snapshot(bytes)) = &event.kind else {
            return Ok(self.initial_frame());
        };
        snapshot::decode(bytes).map_err(|error| ReplayError { index, time_ms: event.time_ms, error })
    }

    /// Moves poses and ball from their state at `base_ms` towards the next ground-truth sample.
    fn interpolate(&self, frame: &mut Frame, base_ms: u64, time_ms: u64) {
        let next = self.truths.partition_point(|&(t, _)| t <= time_ms);
        let Some(&(next_ms, index)) = self.truths.get(next) else { return };
        if next_ms <= base_ms || next_ms - base_ms > MAX_INTERPOLATION_GAP_MS || time_ms <= base_ms {
            return;
        }
        let EventKind::Match(MatchEvent::GroundTruth { ball, robots }) = &self.events[index].kind else { return };
        let f = (time_ms - base_ms) as f64 / (next_ms - base_ms) as f64;
        let lerp = |a: f64, b: f64| a + (b - a) * f;
        if robots.len() == frame.robots.len() {
            for (robot, &(x, y, heading)) in frame.robots.iter_mut().zip(robots) {
                let to = truth_pose(x, y, heading);
                let p = &mut robot.pose;
                p.position =
                    AbsolutePosition::new(lerp(p.position.x, to.position.x), lerp(p.position.y, to.position.y));
                p.heading = normalize_angle(p.heading + normalize_angle(to.heading - p.heading) * f);
            }
        }
        if let Some(b) = frame.ball.as_mut() {
            *b = AbsolutePosition::new(lerp(b.x, f64::from(ball.0) / 100.0), lerp(b.y, f64::from(ball.1) / 100.0));
        }
    }

    /// Before the first snapshot: every robot of the log beside the field, no ids yet.
    pub fn initial_frame(&self) -> Frame {
        let teams = self
            .teams
            .iter()
            .enumerate()
            .map(|(i, &team)| TeamFrame {
                team,
                attacks: if i == 0 { GoalColour::Yellow } else { GoalColour::Blue },
                score: 0,
                strategy: None,
                captain: None,
            })
            .collect();
        let robots = self
            .roster
            .iter()
            .enumerate()
            .map(|(i, &(team, id))| {
                let pose = AbsolutePose::new(-2.5 + 0.5 * i as f64, -2.3, std::f64::consts::FRAC_PI_2);
                RobotFrame::new(team, id, pose, CameraView::default())
            })
            .collect();
        Frame {
            time_ms: self.start_ms,
            first_half: true,
            seconds_remaining: 600,
            teams,
            robots,
            ball: Some(AbsolutePosition::default()),
            ..Frame::default()
        }
    }

    /// Calls `visit` after every event with the state it leaves (one pass over the log).
    pub fn walk(&self, mut visit: impl FnMut(&Event, &Frame)) -> Result<(), ReplayError> {
        let mut frame = self.initial_frame();
        let mut half_over = false;
        for (index, event) in self.events.iter().enumerate() {
            if let EventKind::Match(MatchEvent::Snapshot(_)) = event.kind {
                frame = self.decode_snapshot(index)?;
            } else {
                apply(&mut frame, event, &mut half_over);
            }
            frame.time_ms = event.time_ms;
            visit(event, &frame);
        }
        Ok(())
    }

    /// Ticks for the scrubber: goals, phase changes, falls.
    pub fn marks(&self) -> Vec<Mark> {
        let mut marks = Vec::new();
        for e in &self.events {
            let label = match &e.kind {
                EventKind::Match(MatchEvent::Goal { team }) => format!("goal team {team}"),
                EventKind::Match(MatchEvent::Phase(phase)) => format!("{phase:?}"),
                EventKind::Match(MatchEvent::Fall(_)) => format!("fall {}/{}", e.team, e.robot),
                _ => continue,
            };
            marks.push(Mark { time_ms: e.time_ms, label });
        }
        marks
    }

    pub fn hello_timeline(&self) -> hello::Timeline {
        hello::Timeline { start_ms: self.start_ms, end_ms: self.end_ms, marks: self.marks() }
    }
}
