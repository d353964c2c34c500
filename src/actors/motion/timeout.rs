//! Deadlines and tick periods for the Motion-level scenarios that wait for a body event.

use std::time::Duration;

use super::params::MotionParams;
use crate::clock::Timestamp;

/// Started at some match time, expires after a number of seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deadline {
    at: Option<Timestamp>,
}

impl Deadline {
    pub const NONE: Deadline = Deadline { at: None };

    pub fn after(now: Timestamp, seconds: f64) -> Self {
        Deadline { at: Some(now.plus(Duration::from_secs_f64(seconds.max(0.0)))) }
    }
    pub fn expired(&self, now: Timestamp) -> bool {
        self.at.is_some_and(|at| now >= at)
    }
}

/// The tick period of a waiting scenario.
pub fn tick(seconds: f64) -> Option<Duration> {
    Some(Duration::from_secs_f64(seconds.max(0.001)))
}

/// The waiting part of a Motion-level scenario: its deadline and its tick period (from the
/// motion parameters when it starts).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Waiting {
    deadline: Deadline,
    tick_s: f64,
}

impl Waiting {
    /// Not started: no deadline, a 0.25 s tick until the parameters are read.
    pub const NEW: Waiting = Waiting { deadline: Deadline::NONE, tick_s: 0.25 };

    /// Started at `now`: the deadline `seconds` away, the tick from `timeout_tick_s`.
    pub fn start(&mut self, now: Timestamp, seconds: f64, params: &MotionParams) {
        self.tick_s = params.timeout_tick_s;
        self.deadline = Deadline::after(now, seconds);
    }

    /// A new deadline `seconds` from `now` (the next stage of the wait).
    pub fn extend(&mut self, now: Timestamp, seconds: f64) {
        self.deadline = Deadline::after(now, seconds);
    }

    pub fn expired(&self, now: Timestamp) -> bool {
        self.deadline.expired(now)
    }

    pub fn tick_period(&self) -> Option<Duration> {
        tick(self.tick_s)
    }
}
