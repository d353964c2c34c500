//! A deadline for the Motion-level scenarios that wait for a body event.

use std::time::Duration;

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
