//! When the next team packet goes out: the configured rate, slowed and then stopped by an
//! optional message budget (the SPL gives a team 1200 messages a game).
//!
//! | remaining budget | interval to the next packet |
//! |---|---|
//! | no budget configured | 1 / send_rate |
//! | ≥ `slow_below` | 1 / send_rate |
//! | 1 ..= `slow_below` − 1 | 1 / send_rate × `slow_below` / remaining (the rate falls in proportion) |
//! | 0 | none: stop sending |

use std::time::Duration;

use crate::net::config::NetworkConfig;

#[derive(Debug, Clone)]
pub struct SendPacer {
    interval: Duration,
    budget: Option<u32>,
    slow_below: u32,
    sent: u32,
}

impl SendPacer {
    /// `budget` None: unlimited.
    pub fn new(send_rate_hz: f64, budget: Option<u32>, slow_below: u32) -> Self {
        let rate = if send_rate_hz.is_finite() && send_rate_hz > 0.0 { send_rate_hz } else { 1.0 };
        SendPacer { interval: Duration::from_secs_f64(1.0 / rate), budget, slow_below, sent: 0 }
    }

    pub fn from_config(config: &NetworkConfig) -> Self {
        let budget = (config.message_budget > 0).then_some(config.message_budget);
        Self::new(config.send_rate_hz, budget, config.budget_slow_below)
    }

    /// Messages left (None: no budget).
    pub fn remaining(&self) -> Option<u32> {
        self.budget.map(|b| b.saturating_sub(self.sent))
    }

    /// The wait before the next packet; None once the budget is spent.
    pub fn next_interval(&self) -> Option<Duration> {
        match self.remaining() {
            None => Some(self.interval),
            Some(0) => None,
            Some(left) if left >= self.slow_below => Some(self.interval),
            Some(left) => Some(self.interval.mul_f64(f64::from(self.slow_below) / f64::from(left))),
        }
    }

    /// Whether a packet may go out now (the budget is not spent).
    pub fn may_send(&self) -> bool {
        self.remaining() != Some(0)
    }

    pub fn record_sent(&mut self) {
        self.sent = self.sent.saturating_add(1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_budget_first_slows_then_stops_sending() {
        let mut pacer = SendPacer::new(5.0, Some(10), 4);
        let mut intervals = Vec::new();
        while let Some(interval) = pacer.next_interval() {
            intervals.push(interval.as_millis());
            pacer.record_sent();
        }
        assert_eq!(intervals, vec![200, 200, 200, 200, 200, 200, 200, 266, 400, 800]);
        assert!(!pacer.may_send());
    }

    #[test]
    fn without_a_budget_the_rate_stays() {
        let mut pacer = SendPacer::new(4.0, None, 100);
        for _ in 0..10_000 {
            pacer.record_sent();
        }
        assert_eq!(pacer.next_interval(), Some(Duration::from_millis(250)));
    }
}
