//! Sending side: numbers, encodes and tags this robot's packets.

use super::tag::Authenticator;
use crate::net::packet::frame::{encode_unsigned, FrameError};
use crate::net::packet::{PacketBody, PacketHeader};

/// Seals the packets of one robot.
#[derive(Debug, Clone)]
pub struct Sealer {
    team: u8,
    robot: u8,
    next_sequence: u64,
    auth: Authenticator,
}

impl Sealer {
    /// `first_sequence` must exceed every sequence this robot sent before (a restarted robot
    /// is otherwise taken for a replay until it catches up): in simulation 0; on a robot
    /// [`production_first_sequence`].
    pub fn new(team: u8, robot: u8, first_sequence: u64, auth: Authenticator) -> Self {
        Sealer { team, robot, next_sequence: first_sequence, auth }
    }

    /// The bytes of the next packet with `body`.
    pub fn seal(&mut self, body: &PacketBody) -> Result<Vec<u8>, FrameError> {
        let header = PacketHeader { team: self.team, robot: self.robot, sequence: self.next_sequence };
        let mut bytes = encode_unsigned(&header, body)?;
        let tag = self.auth.tag(&bytes);
        bytes.extend_from_slice(&tag);
        self.next_sequence = self.next_sequence.wrapping_add(1);
        Ok(bytes)
    }

    pub fn next_sequence(&self) -> u64 {
        self.next_sequence
    }
}

/// A first sequence number that grows across restarts: the Unix time in milliseconds (a robot
/// sends far fewer than 1000 packets a second). For process start-up only, never in simulation.
pub fn production_first_sequence() -> u64 {
    std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_millis() as u64)
}
