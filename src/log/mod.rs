//! The structured event log: every switch, status and id of every level of every robot, with
//! its timestamp, plus match events. Encoded with bincode as it is recorded and hashed with
//! SHA-256, so two runs can be compared byte for byte (determinism) and a match can be
//! replayed. Recording one event is an append to a buffer: cheap enough to stay on in
//! simulation.

pub mod match_event;

use std::cell::RefCell;
use std::io::Write;
use std::rc::Rc;

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

pub use match_event::MatchEvent;

use crate::clock::Timestamp;
use crate::vocabulary::ids::{Level, ScenarioId};
use crate::vocabulary::robot::RobotIdentity;
use crate::vocabulary::status::Report;

/// What happened.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum EventKind {
    /// The level was told to switch to this scenario (None: to stop).
    Switch(Option<ScenarioId>),
    Started(ScenarioId),
    Stopped(ScenarioId),
    Status(ScenarioId, Report),
    /// The id the level shows (None: cleared).
    Id(Option<ScenarioId>),
    Match(MatchEvent),
}

/// One log entry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Event {
    pub time_ms: u64,
    /// GameController team number (0 for the referee / the world).
    pub team: u8,
    /// Robot number (0 for the referee / the world).
    pub robot: u8,
    pub level: Option<Level>,
    pub kind: EventKind,
}

struct Inner {
    bytes: Vec<u8>,
    count: u64,
    hasher: Sha256,
    keep: bool,
    sink: Option<Box<dyn Write>>,
    taps: Vec<EventTap>,
}

/// A callback that sees every event as it is appended.
pub type EventTap = Box<dyn FnMut(&Event)>;

/// A shared, append-only event log (one per process: a robot, or a whole simulated match).
#[derive(Clone)]
pub struct EventLog(Rc<RefCell<Inner>>);

impl Default for EventLog {
    fn default() -> Self {
        Self::in_memory()
    }
}

impl EventLog {
    /// Keeps the encoded events in memory (for replay, reports and tests).
    pub fn in_memory() -> Self {
        EventLog(Rc::new(RefCell::new(Inner {
            bytes: Vec::new(),
            count: 0,
            hasher: Sha256::new(),
            keep: true,
            sink: None,
            taps: Vec::new(),
        })))
    }

    /// Only hashes and counts (and writes to a sink, if one is set).
    pub fn hash_only() -> Self {
        let log = Self::in_memory();
        log.0.borrow_mut().keep = false;
        log
    }

    /// Also writes every encoded event to `sink` (a log file).
    pub fn set_sink(&self, sink: Box<dyn Write>) {
        self.0.borrow_mut().sink = Some(sink);
    }

    /// Calls `tap` with every event recorded from now on (viewers, metrics).
    pub fn tap(&self, tap: Box<dyn FnMut(&Event)>) {
        self.0.borrow_mut().taps.push(tap);
    }

    /// Records a planning event of a robot's level.
    pub fn record(&self, at: Timestamp, robot: RobotIdentity, level: Level, kind: EventKind) {
        self.push(Event {
            time_ms: at.as_millis(),
            team: robot.team_number,
            robot: robot.number,
            level: Some(level),
            kind,
        });
    }

    /// Records a match event (team/robot 0 for the world).
    pub fn record_match(&self, at: Timestamp, team: u8, robot: u8, event: MatchEvent) {
        self.push(Event { time_ms: at.as_millis(), team, robot, level: None, kind: EventKind::Match(event) });
    }

    fn push(&self, event: Event) {
        let mut inner = self.0.borrow_mut();
        let inner = &mut *inner;
        let start = inner.bytes.len();
        // Serialising plain data into a Vec cannot fail.
        if bincode::serialize_into(&mut inner.bytes, &event).is_ok() {
            let encoded = &inner.bytes[start..];
            inner.hasher.update((encoded.len() as u32).to_le_bytes());
            inner.hasher.update(encoded);
            if let Some(sink) = inner.sink.as_mut() {
                let _ = sink.write_all(&(encoded.len() as u32).to_le_bytes());
                let _ = sink.write_all(encoded);
            }
            if !inner.keep {
                inner.bytes.truncate(start);
            }
        }
        inner.count += 1;
        for tap in inner.taps.iter_mut() {
            tap(&event);
        }
    }

    pub fn len(&self) -> u64 {
        self.0.borrow().count
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// SHA-256 of everything recorded so far, hex.
    pub fn hash(&self) -> String {
        let digest = self.0.borrow().hasher.clone().finalize();
        digest.iter().map(|b| format!("{b:02x}")).collect()
    }

    /// The encoded events kept in memory.
    pub fn bytes(&self) -> Vec<u8> {
        self.0.borrow().bytes.clone()
    }

    /// The events kept in memory, decoded.
    pub fn events(&self) -> Vec<Event> {
        decode_all(&self.0.borrow().bytes).unwrap_or_default()
    }

    pub fn flush(&self) {
        if let Some(sink) = self.0.borrow_mut().sink.as_mut() {
            let _ = sink.flush();
        }
    }
}

/// Decodes a concatenation of bincode events (the in-memory form).
pub fn decode_all(mut bytes: &[u8]) -> Result<Vec<Event>, bincode::Error> {
    let mut events = Vec::new();
    while !bytes.is_empty() {
        let event: Event = bincode::deserialize_from(&mut bytes)?;
        events.push(event);
    }
    Ok(events)
}

/// Reads a log file: length-prefixed bincode events.
pub fn read_log_file(path: &std::path::Path) -> anyhow::Result<Vec<Event>> {
    let bytes = std::fs::read(path).map_err(|e| anyhow::anyhow!("{}: cannot read the log: {e}", path.display()))?;
    let mut events = Vec::new();
    let mut offset = 0usize;
    while offset < bytes.len() {
        let header = bytes
            .get(offset..offset + 4)
            .ok_or_else(|| anyhow::anyhow!("{}: truncated length at byte {offset}", path.display()))?;
        let len = u32::from_le_bytes([header[0], header[1], header[2], header[3]]) as usize;
        let body = bytes
            .get(offset + 4..offset + 4 + len)
            .ok_or_else(|| anyhow::anyhow!("{}: truncated event at byte {offset}", path.display()))?;
        let event: Event = bincode::deserialize(body)
            .map_err(|e| anyhow::anyhow!("{}: bad event at byte {offset}: {e}", path.display()))?;
        events.push(event);
        offset += 4 + len;
    }
    Ok(events)
}
