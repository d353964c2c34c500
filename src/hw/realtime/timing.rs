//! Time on the real-time thread: the monotonic clock in nanoseconds, an absolute-deadline sleep
//! and the spin for the last stretch. This is the real-time driver, the one place in `hw` where
//! the wall clock is read (the engine itself only sees `dt`).

/// Nanoseconds of the monotonic clock.
pub fn now_ns() -> u64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime writes one timespec into the valid, exclusively borrowed `ts`.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_MONOTONIC, &mut ts) };
    if rc != 0 {
        return 0;
    }
    (ts.tv_sec as u64).saturating_mul(1_000_000_000).saturating_add(ts.tv_nsec as u64)
}

/// Sleeps until `deadline_ns` on the monotonic clock (absolute, so no drift accumulates).
pub fn sleep_until_ns(deadline_ns: u64) {
    let ts = libc::timespec {
        tv_sec: (deadline_ns / 1_000_000_000) as libc::time_t,
        tv_nsec: (deadline_ns % 1_000_000_000) as libc::c_long,
    };
    loop {
        // SAFETY: `ts` is a valid timespec; the remainder pointer may be null for TIMER_ABSTIME.
        let rc =
            unsafe { libc::clock_nanosleep(libc::CLOCK_MONOTONIC, libc::TIMER_ABSTIME, &ts, std::ptr::null_mut()) };
        if rc != libc::EINTR {
            return;
        }
    }
}

/// Waits for `deadline_ns`: sleeps until `spin_ns` before it, then spins.
pub fn wait_for(deadline_ns: u64, spin_ns: u64) {
    let wake = deadline_ns.saturating_sub(spin_ns);
    if now_ns() < wake {
        sleep_until_ns(wake);
    }
    while now_ns() < deadline_ns {
        std::hint::spin_loop();
    }
}

/// Lateness samples (µs) kept in a buffer sized up front: recording never allocates.
#[derive(Debug, Clone, Default)]
pub struct LatenessRecord {
    samples: Vec<u32>,
    capacity: usize,
    pub max_us: u32,
    pub count: u64,
}

impl LatenessRecord {
    pub fn with_capacity(capacity: usize) -> Self {
        LatenessRecord { samples: Vec::with_capacity(capacity), capacity, max_us: 0, count: 0 }
    }

    pub fn record(&mut self, lateness_ns: u64) {
        let us = u32::try_from(lateness_ns / 1_000).unwrap_or(u32::MAX);
        self.count += 1;
        self.max_us = self.max_us.max(us);
        if self.samples.len() < self.capacity {
            self.samples.push(us);
        }
    }

    /// Takes in `other`'s kept samples, count and maximum: the record of two runs one after
    /// the other (it grows to hold them: for pooling runs afterwards, not inside a loop).
    pub fn absorb(&mut self, other: &LatenessRecord) {
        self.count += other.count;
        self.max_us = self.max_us.max(other.max_us);
        self.capacity += other.samples.len();
        self.samples.extend_from_slice(&other.samples);
    }

    pub fn samples(&self) -> &[u32] {
        &self.samples
    }

    /// (p50, p99, max) in µs of the kept samples.
    pub fn percentiles(&self) -> (u32, u32, u32) {
        let mut sorted = self.samples.clone();
        sorted.sort_unstable();
        let at = |q: f64| {
            if sorted.is_empty() {
                return 0;
            }
            let index = ((sorted.len() - 1) as f64 * q).round() as usize;
            sorted.get(index).copied().unwrap_or(0)
        };
        (at(0.5), at(0.99), self.max_us)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pooled_record_holds_both_runs_samples_count_and_maximum() {
        let mut first = LatenessRecord::with_capacity(2);
        for lateness_ns in [1_000, 250_000, 7_000] {
            first.record(lateness_ns);
        }
        let mut second = LatenessRecord::with_capacity(4);
        for lateness_ns in [2_000, 3_000] {
            second.record(lateness_ns);
        }
        let mut pooled = LatenessRecord::default();
        pooled.absorb(&first);
        pooled.absorb(&second);
        // The first run kept two of its three samples; its maximum counts all three.
        assert_eq!(pooled.samples(), [1, 250, 2, 3]);
        assert_eq!(pooled.count, 5);
        assert_eq!(pooled.max_us, 250);
        // Sorted 1, 2, 3, 250: the median rounds to the third.
        assert_eq!(pooled.percentiles(), (3, 250, 250));
    }
}
