//! Receiving side: every incoming datagram goes through [`Opener::open`], which drops and
//! counts what must not reach the proxies.
//!
//! | check, in order | on failure |
//! |---|---|
//! | length, magic | `malformed` |
//! | protocol version | `wrong_version` |
//! | team number is ours | `other_team` |
//! | robot number is not ours (multicast loop) | `own` |
//! | tag (HMAC, constant time) | `forged` |
//! | sequence inside the sender's window, not seen | `duplicated` / `replayed` |
//! | body decodes | `malformed` |
//!
//! Only a packet that passes everything is marked in the replay window, so garbage cannot
//! move a sender's window.

use std::collections::BTreeMap;

use super::counters::PacketCounters;
use super::replay::{Freshness, ReplayWindow};
use super::tag::Authenticator;
use crate::net::packet::frame::{decode_body, split, FrameError};
use crate::net::packet::TeamPacket;

/// Why a datagram was dropped.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Rejection {
    #[error("malformed team packet: {0}")]
    Malformed(FrameError),
    #[error("team packet of protocol version {0}")]
    WrongVersion(u8),
    #[error("packet of team {0}")]
    OtherTeam(u8),
    #[error("our own packet")]
    Own,
    #[error("packet from robot {0} with a wrong tag")]
    Forged(u8),
    #[error("duplicate of packet {sequence} from robot {robot}")]
    Duplicated { robot: u8, sequence: u64 },
    #[error("replay of old packet {sequence} from robot {robot}")]
    Replayed { robot: u8, sequence: u64 },
}

/// Verifies the packets one robot receives.
#[derive(Debug, Clone)]
pub struct Opener {
    team: u8,
    me: u8,
    auth: Authenticator,
    windows: BTreeMap<u8, ReplayWindow>,
    counters: PacketCounters,
}

impl Opener {
    pub fn new(team: u8, me: u8, auth: Authenticator) -> Self {
        Opener { team, me, auth, windows: BTreeMap::new(), counters: PacketCounters::default() }
    }

    /// Checks and decodes one datagram (never panics, whatever the bytes).
    pub fn open(&mut self, bytes: &[u8]) -> Result<TeamPacket, Rejection> {
        let result = self.check(bytes);
        let c = &mut self.counters;
        match &result {
            Ok(_) => c.accepted += 1,
            Err(Rejection::Malformed(_)) => c.malformed += 1,
            Err(Rejection::WrongVersion(_)) => c.wrong_version += 1,
            Err(Rejection::OtherTeam(_)) => c.other_team += 1,
            Err(Rejection::Own) => c.own += 1,
            Err(Rejection::Forged(_)) => c.forged += 1,
            Err(Rejection::Duplicated { .. }) => c.duplicated += 1,
            Err(Rejection::Replayed { .. }) => c.replayed += 1,
        }
        result
    }

    fn check(&mut self, bytes: &[u8]) -> Result<TeamPacket, Rejection> {
        let frame = split(bytes).map_err(|e| match e {
            FrameError::Version(v) => Rejection::WrongVersion(v),
            other => Rejection::Malformed(other),
        })?;
        let header = frame.header;
        if header.team != self.team {
            return Err(Rejection::OtherTeam(header.team));
        }
        if header.robot == self.me {
            return Err(Rejection::Own);
        }
        if !self.auth.verify(frame.signed, frame.tag) {
            return Err(Rejection::Forged(header.robot));
        }
        let window = self.windows.entry(header.robot).or_default();
        match window.check(header.sequence) {
            Freshness::Fresh => {}
            Freshness::Duplicate => {
                return Err(Rejection::Duplicated { robot: header.robot, sequence: header.sequence })
            }
            Freshness::TooOld => return Err(Rejection::Replayed { robot: header.robot, sequence: header.sequence }),
        }
        let body = decode_body(frame.body).map_err(Rejection::Malformed)?;
        window.accept(header.sequence);
        Ok(TeamPacket { header, body })
    }

    pub fn counters(&self) -> &PacketCounters {
        &self.counters
    }
    pub fn counters_mut(&mut self) -> &mut PacketCounters {
        &mut self.counters
    }
}
