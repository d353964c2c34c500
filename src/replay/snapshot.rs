//! Replay keyframes in the event log: [`MatchEvent::Snapshot`] holds a whole viewer frame, so
//! a replay can jump to any time by decoding the last snapshot before it and applying only the
//! few events after it. Between snapshots the simulator's [`MatchEvent::GroundTruth`] samples
//! move the robots and the ball.
//!
//! Format: one version byte ([`SNAPSHOT_VERSION`]) followed by the bincode of
//! [`Frame`]. Its robots are listed in world order (the order of `GroundTruth`'s robots).

use crate::clock::Timestamp;
use crate::log::{EventLog, MatchEvent};
use crate::viewer::Frame;

pub const SNAPSHOT_VERSION: u8 = 3;

/// What was wrong with a snapshot.
#[derive(Debug, thiserror::Error)]
pub enum SnapshotError {
    #[error("empty snapshot")]
    Empty,
    #[error("snapshot version {0}, this build reads {SNAPSHOT_VERSION}")]
    Version(u8),
    #[error("snapshot does not decode: {0}")]
    Decode(#[from] bincode::Error),
}

pub fn encode(frame: &Frame) -> Vec<u8> {
    let mut bytes = vec![SNAPSHOT_VERSION];
    // Plain data into a Vec: serialising cannot fail; an empty body would fail to decode.
    let _ = bincode::serialize_into(&mut bytes, frame);
    bytes
}

pub fn decode(bytes: &[u8]) -> Result<Frame, SnapshotError> {
    match bytes.split_first() {
        None => Err(SnapshotError::Empty),
        Some((&SNAPSHOT_VERSION, body)) => Ok(bincode::deserialize(body)?),
        Some((&other, _)) => Err(SnapshotError::Version(other)),
    }
}

/// Writes a snapshot every `period_ms` of match time: call [`SnapshotWriter::offer`] with
/// every frame (cheap when none is due).
#[derive(Debug, Clone)]
pub struct SnapshotWriter {
    pub period_ms: u64,
    next_ms: u64,
}

impl SnapshotWriter {
    pub fn new(period_ms: u64) -> SnapshotWriter {
        SnapshotWriter { period_ms: period_ms.max(1), next_ms: 0 }
    }

    /// True when a snapshot is due at `time_ms`.
    pub fn due(&self, time_ms: u64) -> bool {
        time_ms >= self.next_ms
    }

    /// Records `frame` as a snapshot if one is due; true if it did.
    pub fn offer(&mut self, log: &EventLog, frame: &Frame) -> bool {
        if !self.due(frame.time_ms) {
            return false;
        }
        self.next_ms = (frame.time_ms / self.period_ms + 1) * self.period_ms;
        log.record_match(Timestamp::from_millis(frame.time_ms), 0, 0, MatchEvent::Snapshot(encode(frame)));
        true
    }
}
