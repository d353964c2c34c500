//! Replay protection: a sliding window over each sender's sequence numbers (the IPsec/DTLS
//! scheme, RFC 4303 §3.4.3): the highest sequence seen, and a bitmap of the 64 below it.

/// How far behind the highest sequence a late packet is still accepted.
pub const WINDOW: u64 = 64;

/// What a sequence number means for a sender's window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Freshness {
    /// Not seen before and inside (or ahead of) the window.
    Fresh,
    /// Seen before (a duplicate on the network, or an immediate replay).
    Duplicate,
    /// Older than the window: a replay of an old packet (or a very late one).
    TooOld,
}

/// The window of one sender.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ReplayWindow {
    highest: Option<u64>,
    /// Bit i set: sequence `highest - i` was accepted (bit 0 is `highest` itself).
    seen: u64,
}

impl ReplayWindow {
    pub fn check(&self, sequence: u64) -> Freshness {
        let Some(highest) = self.highest else { return Freshness::Fresh };
        if sequence > highest {
            return Freshness::Fresh;
        }
        let behind = highest - sequence;
        match behind {
            b if b >= WINDOW => Freshness::TooOld,
            b if self.seen & (1u64 << b) != 0 => Freshness::Duplicate,
            _ => Freshness::Fresh,
        }
    }

    /// Marks `sequence` as seen (call only after [`check`](Self::check) said Fresh and the
    /// packet was accepted).
    pub fn accept(&mut self, sequence: u64) {
        match self.highest {
            None => {
                self.highest = Some(sequence);
                self.seen = 1;
            }
            Some(highest) if sequence > highest => {
                let shift = sequence - highest;
                self.seen = if shift >= WINDOW { 0 } else { self.seen << shift };
                self.seen |= 1;
                self.highest = Some(sequence);
            }
            Some(highest) => {
                let behind = highest - sequence;
                if behind < WINDOW {
                    self.seen |= 1u64 << behind;
                }
            }
        }
    }

    pub fn highest(&self) -> Option<u64> {
        self.highest
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn late_packets_inside_the_window_pass_once() {
        let mut w = ReplayWindow::default();
        for s in [10, 12, 11] {
            assert_eq!(w.check(s), Freshness::Fresh);
            w.accept(s);
        }
        assert_eq!(w.check(11), Freshness::Duplicate);
        assert_eq!(w.check(12), Freshness::Duplicate);
        w.accept(100);
        assert_eq!(w.check(36), Freshness::TooOld);
        assert_eq!(w.check(37), Freshness::Fresh);
        assert_eq!(w.check(100), Freshness::Duplicate);
    }
}
