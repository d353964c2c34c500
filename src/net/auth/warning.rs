//! A rate-limited warning: at most one line per interval, with the count of suppressed ones.

use std::time::Duration;

use crate::clock::Timestamp;

#[derive(Debug, Clone)]
pub struct RateLimitedWarning {
    what: &'static str,
    interval: Duration,
    last: Option<Timestamp>,
    suppressed: u64,
}

impl RateLimitedWarning {
    pub fn new(what: &'static str, interval: Duration) -> Self {
        RateLimitedWarning { what, interval, last: None, suppressed: 0 }
    }

    /// Notes one occurrence at `now`; warns unless the last warning is too recent.
    /// Returns whether it warned.
    pub fn note(&mut self, now: Timestamp, detail: &dyn std::fmt::Display) -> bool {
        let due = self.last.map_or(true, |last| now.since(last) >= self.interval);
        if due {
            tracing::warn!(suppressed = self.suppressed, "{}: {detail}", self.what);
            self.last = Some(now);
            self.suppressed = 0;
        } else {
            self.suppressed += 1;
        }
        due
    }
}
