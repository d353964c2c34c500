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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn warns_at_most_once_per_interval() {
        let mut warning = RateLimitedWarning::new("test", Duration::from_secs(5));
        let warned: Vec<bool> = [0, 1000, 4999, 5000, 6000, 12_000]
            .iter()
            .map(|ms| warning.note(Timestamp::from_millis(*ms), &"x"))
            .collect();
        assert_eq!(warned, vec![true, false, false, true, false, true]);
    }
}
