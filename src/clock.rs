//! The one clock every actor reads.
//!
//! Actor logic never calls `std::time::Instant::now()` or `SystemTime`: it asks a [`Clock`].
//! The clock is built on `tokio::time::Instant`, so the same code runs in real time and on
//! tokio's paused clock (virtual time), where a simulated match runs far faster than real time
//! and is deterministic.

use std::time::Duration;

/// A point in match time: the time since the clock was started.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Default, serde::Serialize, serde::Deserialize)]
pub struct Timestamp(pub Duration);

impl Timestamp {
    pub const ZERO: Timestamp = Timestamp(Duration::ZERO);

    pub fn from_millis(ms: u64) -> Self {
        Timestamp(Duration::from_millis(ms))
    }
    pub fn as_millis(self) -> u64 {
        self.0.as_millis() as u64
    }
    pub fn as_secs_f64(self) -> f64 {
        self.0.as_secs_f64()
    }
    /// Time elapsed from `earlier` to `self`, zero if `earlier` is later.
    pub fn since(self, earlier: Timestamp) -> Duration {
        self.0.saturating_sub(earlier.0)
    }
    pub fn plus(self, duration: Duration) -> Timestamp {
        Timestamp(self.0 + duration)
    }
}

impl std::fmt::Display for Timestamp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let ms = self.as_millis();
        write!(f, "{:02}:{:02}.{:03}", ms / 60_000, (ms / 1000) % 60, ms % 1000)
    }
}

/// The clock of one process (a robot, or a whole simulated match).
///
/// Cloning is cheap; all clones share the same start instant.
#[derive(Debug, Clone, Copy)]
pub struct Clock {
    start: tokio::time::Instant,
}

impl Clock {
    /// Starts a clock now. Must be called inside a tokio runtime when the runtime's clock is
    /// paused, so that the start instant is on the virtual time line.
    pub fn start() -> Self {
        Clock { start: tokio::time::Instant::now() }
    }

    /// The current match time.
    pub fn now(&self) -> Timestamp {
        Timestamp(tokio::time::Instant::now().saturating_duration_since(self.start))
    }

    /// The tokio instant of a match time, for timers.
    pub fn instant_of(&self, at: Timestamp) -> tokio::time::Instant {
        self.start + at.0
    }
}
