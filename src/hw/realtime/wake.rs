//! The adaptive wake-up margin of the real-time loop: how long before a deadline to wake up so
//! the spin covers how late the OS actually wakes the thread.
//!
//! A fixed margin (`spin_us`) fails where wake-ups are late by more than it (a virtual machine
//! wakes a sleeping thread hundreds of µs late): the loop then starts late every time. The
//! margin here learns: after each wake-up it records how late the thread woke against the
//! time it asked for, and the next margin is the largest such lateness of the last
//! [`WINDOW`] cycles plus `spin_us`, bounded by the CPU budget
//! (`realtime.spin_budget_percent` of the period). Spinning costs CPU; the time spun is
//! counted so the cost is reported next to the lateness it buys.

use super::timing::{now_ns, sleep_until_ns};

/// Wake-ups remembered (about 1.3 s at 200 Hz): long enough to cover the machine's occasional
/// slow wake-up, short enough to give the CPU back when the machine calms down.
pub const WINDOW: usize = 256;

/// What one wait did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Wait {
    /// How late after the requested wake-up time the thread woke (0 when it did not sleep).
    pub woke_late_ns: u64,
    /// How long it spun before the deadline.
    pub spun_ns: u64,
}

/// The learned margin and the spin cost so far. No allocation after creation.
#[derive(Debug, Clone)]
pub struct WakeMargin {
    /// The margin a calm machine gets (`spin_us`).
    base_ns: u64,
    /// The largest margin the CPU budget allows.
    budget_ns: u64,
    late: [u64; WINDOW],
    next: usize,
    margin_ns: u64,
    /// Nanoseconds spent spinning since creation.
    pub spun_total_ns: u64,
    pub waits: u64,
}

impl WakeMargin {
    /// For a loop of `period_ns` that spins at least `spin_us` and at most `budget_percent` of
    /// each period. A budget below the base margin caps the base margin too.
    pub fn new(period_ns: u64, spin_us: u32, budget_percent: f64) -> WakeMargin {
        let share = if budget_percent.is_finite() { budget_percent.clamp(0.0, 100.0) / 100.0 } else { 0.0 };
        let budget_ns = (period_ns as f64 * share) as u64;
        let base_ns = (u64::from(spin_us) * 1_000).min(budget_ns);
        WakeMargin { base_ns, budget_ns, late: [0; WINDOW], next: 0, margin_ns: base_ns, spun_total_ns: 0, waits: 0 }
    }

    /// The margin the next wait will use.
    pub fn margin_ns(&self) -> u64 {
        self.margin_ns
    }

    /// The most the margin may grow to.
    pub fn budget_ns(&self) -> u64 {
        self.budget_ns
    }

    /// Records one wake-up's lateness and recomputes the margin.
    pub fn learn(&mut self, woke_late_ns: u64) {
        if let Some(slot) = self.late.get_mut(self.next) {
            *slot = woke_late_ns;
        }
        self.next = (self.next + 1) % WINDOW;
        let worst = self.late.iter().copied().max().unwrap_or(0);
        self.margin_ns = worst.saturating_add(self.base_ns).min(self.budget_ns);
    }

    /// Waits for `deadline_ns`: sleeps until the margin before it, spins the rest, learns.
    pub fn wait(&mut self, deadline_ns: u64) -> Wait {
        let wake = deadline_ns.saturating_sub(self.margin_ns);
        let mut woke_late_ns = 0;
        if now_ns() < wake {
            sleep_until_ns(wake);
            woke_late_ns = now_ns().saturating_sub(wake);
            self.learn(woke_late_ns);
        }
        let spin_start = now_ns();
        while now_ns() < deadline_ns {
            std::hint::spin_loop();
        }
        let spun_ns = deadline_ns.saturating_sub(spin_start);
        self.spun_total_ns += spun_ns;
        self.waits += 1;
        Wait { woke_late_ns, spun_ns }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_margin_covers_the_latest_wake_ups_within_the_budget() {
        // 100 Hz, 300 µs base, at most 20 % of the period (2 ms).
        let mut margin = WakeMargin::new(10_000_000, 300, 20.0);
        assert_eq!(margin.margin_ns(), 300_000);
        margin.learn(1_200_000);
        assert_eq!(margin.margin_ns(), 1_500_000, "the late wake-up plus the base margin");
        margin.learn(5_000_000);
        assert_eq!(margin.margin_ns(), 2_000_000, "capped by the budget");
        // The slow wake-ups leave the window: the margin shrinks back to the base.
        for _ in 0..WINDOW {
            margin.learn(10_000);
        }
        assert_eq!(margin.margin_ns(), 310_000);
    }

    #[test]
    fn a_zero_budget_never_spins_and_a_wait_reaches_its_deadline() {
        let margin = WakeMargin::new(5_000_000, 300, 0.0);
        assert_eq!(margin.margin_ns(), 0);
        let mut margin = WakeMargin::new(5_000_000, 200, 10.0);
        let deadline = now_ns() + 2_000_000;
        let wait = margin.wait(deadline);
        assert!(now_ns() >= deadline);
        assert!(wait.spun_ns <= 500_000 + wait.woke_late_ns, "{wait:?}");
        assert_eq!(margin.waits, 1);
    }
}
