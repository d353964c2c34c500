//! The camera frames a log carries (`csbp sim --log-frames`), per robot in time order: which
//! one a replay shows at a given time, and the localisation belief logged with it.

use std::collections::BTreeMap;

use super::logged_frame::{self, FrameRecord, FrameRecordError};
use crate::log::Event;
use crate::viewer::frame::{BeliefFrame, Frame};

/// A logged frame is shown (and its belief drawn) for at most this long after its time: a robot
/// that stopped seeing (fallen, off the field) shows nothing stale.
pub const HOLD_MS: u64 = 2_000;

#[derive(Debug, Clone, Copy, PartialEq)]
struct Entry {
    time_ms: u64,
    /// The event's index in the sorted log.
    index: usize,
    belief: Option<BeliefFrame>,
}

/// Every robot's logged frames.
#[derive(Debug, Clone, Default)]
pub struct CameraTrack {
    robots: BTreeMap<(u8, u8), Vec<Entry>>,
    /// Records that did not decode (each is skipped).
    pub broken: usize,
}

impl CameraTrack {
    /// The track of `events` (sorted by time).
    pub fn new(events: &[Event]) -> CameraTrack {
        let mut track = CameraTrack::default();
        for (index, event) in events.iter().enumerate() {
            let Some(bytes) = logged_frame::of_event(event) else { continue };
            match logged_frame::decode(bytes) {
                Ok(record) => track.robots.entry((event.team, event.robot)).or_default().push(Entry {
                    time_ms: event.time_ms,
                    index,
                    belief: record.belief,
                }),
                Err(error) => {
                    track.broken += 1;
                    tracing::warn!(%error, index, "replay: a camera frame of the log is skipped");
                }
            }
        }
        track
    }

    /// Whether the log carries any camera frame.
    pub fn is_empty(&self) -> bool {
        self.robots.is_empty()
    }

    /// The robots with logged frames.
    pub fn robots(&self) -> impl Iterator<Item = (u8, u8)> + '_ {
        self.robots.keys().copied()
    }

    fn latest(&self, team: u8, robot: u8, time_ms: u64) -> Option<&Entry> {
        let entries = self.robots.get(&(team, robot))?;
        let at = entries.partition_point(|e| e.time_ms <= time_ms).checked_sub(1)?;
        entries.get(at).filter(|e| time_ms - e.time_ms <= HOLD_MS)
    }

    /// The event index of the frame shown for the robot at `time_ms`.
    pub fn frame_at(&self, team: u8, robot: u8, time_ms: u64) -> Option<usize> {
        self.latest(team, robot, time_ms).map(|e| e.index)
    }

    /// Sets the logged beliefs of the robots with logged frames.
    pub fn fill_beliefs(&self, frame: &mut Frame, time_ms: u64) {
        for robot in &mut frame.robots {
            if self.robots.contains_key(&(robot.team, robot.id)) {
                robot.pose_belief = self.latest(robot.team, robot.id, time_ms).and_then(|e| e.belief);
            }
        }
    }

    /// The record of the event at `index`.
    pub fn record(events: &[Event], index: usize) -> Result<FrameRecord, FrameRecordError> {
        let bytes = events.get(index).and_then(logged_frame::of_event).ok_or(FrameRecordError::Empty)?;
        logged_frame::decode(bytes)
    }
}
