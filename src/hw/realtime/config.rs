//! `[hardware.realtime]`: the real-time thread (its rate is `hardware.loop_rate_hz`).

use serde::{Deserialize, Serialize};

use crate::config::Validation;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RealtimeConfig {
    /// Core to pin the thread to; −1 = the last core of the machine.
    pub core: i32,
    /// SCHED_FIFO priority (1..=99) where the OS permits it.
    pub fifo_priority: i32,
    /// The loop sleeps until this many µs before the deadline, then spins.
    pub spin_us: u32,
    /// The most of each period the spin may take (percent): the adaptive wake-up margin
    /// (`hw::realtime::wake`) grows up to this to cover late wake-ups.
    pub spin_budget_percent: f64,
    /// Capacity of the command queue (commands beyond it are dropped and counted).
    pub command_queue: u32,
    /// Capacity of the body-event queue.
    pub event_queue: u32,
    /// On shutdown the walk is stopped; the thread waits at most this long for it to settle.
    pub shutdown_timeout_s: f64,
}

impl RealtimeConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("realtime.core", self.core, -1, 1023);
        v.range("realtime.fifo_priority", self.fifo_priority, 1, 99);
        v.range("realtime.spin_us", self.spin_us, 0, 5_000);
        v.range("realtime.spin_budget_percent", self.spin_budget_percent, 0.0, 50.0);
        v.range("realtime.command_queue", self.command_queue, 4, 65_536);
        v.range("realtime.event_queue", self.event_queue, 4, 65_536);
        v.range("realtime.shutdown_timeout_s", self.shutdown_timeout_s, 0.0, 30.0);
    }
}
