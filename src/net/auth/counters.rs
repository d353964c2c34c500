//! What happened to the team packets of one robot, counted by reason.

use serde::{Deserialize, Serialize};

/// Counts of received and sent team packets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct PacketCounters {
    /// Valid teammate packets delivered to the proxies.
    pub accepted: u64,
    /// Bytes that are no team packet of ours: wrong length, magic or undecodable body.
    pub malformed: u64,
    /// Well-formed but of another protocol version.
    pub wrong_version: u64,
    /// Another team's packets (same group, other team number).
    pub other_team: u64,
    /// Our own packets, heard back through the multicast loop.
    pub own: u64,
    /// The tag does not match: a wrong key or a forgery.
    pub forged: u64,
    /// A sequence already seen inside the replay window.
    pub duplicated: u64,
    /// A sequence older than the replay window.
    pub replayed: u64,
    /// Packets this robot sent.
    pub sent: u64,
    /// Sends the transport failed.
    pub send_failed: u64,
    /// Send slots skipped because the message budget was running low or spent.
    pub budget_skipped: u64,
}

impl PacketCounters {
    /// Every packet that was dropped on receipt.
    pub fn dropped(&self) -> u64 {
        self.malformed + self.wrong_version + self.other_team + self.own + self.forged + self.duplicated + self.replayed
    }
}
