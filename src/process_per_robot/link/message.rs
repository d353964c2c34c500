//! The messages of the world link and their codec (see `docs/world-protocol.md`).
//!
//! One datagram is one message: the 4 magic bytes `CSBW`, the protocol version (one byte),
//! then the message in bincode 1 (fixed-width little-endian integers, enum variants as a
//! `u32` index, `Vec`s with a `u64` length). Anything else is rejected with a [`LinkError`].

use serde::{Deserialize, Serialize};

use crate::hw::walk::fall::BodyInputs;
use crate::vocabulary::body::{Side, StaticMotion};
use crate::world::{BodySensors, Percepts};

/// The first bytes of every datagram.
pub const MAGIC: [u8; 4] = *b"CSBW";
/// The protocol version this build speaks.
pub const VERSION: u8 = 1;
/// The largest datagram either side reads whole.
pub const MAX_DATAGRAM: usize = 16 * 1024;

/// Which robot a message is about: GameController team number and player number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct RobotKey {
    pub team: u8,
    pub robot: u8,
}

/// What the robot's motion engine did in its latest cycle, for the world's physics: the
/// displacement the walk intends (body frame, metres and radians per cycle), the static motion
/// being played and a dynamic kick in progress.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct EngineStatus {
    pub forward: f64,
    pub left: f64,
    pub turn: f64,
    pub playing: Option<StaticMotion>,
    pub dynamic_kick: Option<Side>,
}

/// One datagram of the world link.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Message {
    /// Robot → world, on the robot's control socket: "I am this robot"; repeated until
    /// [`Message::Welcome`] comes back. The world sends sensors and frames to this address.
    Hello(RobotKey),
    /// World → robot: the robot is in the match.
    Welcome(RobotKey),
    /// World → robot: there is no such robot in the match.
    Unknown(RobotKey),
    /// Robot → world, on the robot's bus socket: Dynamixel protocol 1.0 bytes for the robot's
    /// servo chain (one instruction packet as the bus would carry it).
    Bus { robot: RobotKey, bytes: Vec<u8> },
    /// World → robot, to the socket the `Bus` came from: the chain's status packets, as the bus
    /// would carry them back (only sent when the servos answered).
    BusReply { robot: RobotKey, bytes: Vec<u8> },
    /// Robot → world, every engine cycle the robot observes.
    Engine { robot: RobotKey, status: EngineStatus },
    /// World → robot, every body cycle: the body's raw sensors (foot pressure, tilt) for the
    /// engine and the processed sensors for the world model.
    Sensors { inputs: BodyInputs, sensors: BodySensors },
    /// World → robot: one camera frame's percepts.
    Frame(Percepts),
    /// Robot → world: the robot process is ending.
    Bye(RobotKey),
}

/// A datagram that is not a message of this protocol.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LinkError {
    #[error("datagram of {0} bytes is shorter than the 5-byte header")]
    Short(usize),
    #[error("datagram does not start with the magic bytes CSBW")]
    Magic,
    #[error("protocol version {0}, this build speaks version {VERSION}")]
    Version(u8),
    #[error("message body does not decode: {0}")]
    Body(String),
    #[error("message does not encode: {0}")]
    Encode(String),
}

impl Message {
    /// The datagram's bytes.
    pub fn encode(&self) -> Result<Vec<u8>, LinkError> {
        let mut bytes = Vec::with_capacity(64);
        bytes.extend_from_slice(&MAGIC);
        bytes.push(VERSION);
        bincode::serialize_into(&mut bytes, self).map_err(|e| LinkError::Encode(e.to_string()))?;
        Ok(bytes)
    }

    /// Parses one datagram. Trailing bytes after the message are an error too.
    pub fn decode(bytes: &[u8]) -> Result<Message, LinkError> {
        let (header, body) = bytes.split_at_checked(5).ok_or(LinkError::Short(bytes.len()))?;
        if header.get(..4) != Some(&MAGIC[..]) {
            return Err(LinkError::Magic);
        }
        match header.get(4) {
            Some(&VERSION) => {}
            Some(&other) => return Err(LinkError::Version(other)),
            None => return Err(LinkError::Short(bytes.len())),
        }
        use bincode::Options;
        bincode::DefaultOptions::new()
            .with_fixint_encoding()
            .with_little_endian()
            .reject_trailing_bytes()
            .with_limit(MAX_DATAGRAM as u64)
            .deserialize(body)
            .map_err(|e| LinkError::Body(e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::walk::fall::{FeetPressure, FootPressure, Tilt};

    const KEY: RobotKey = RobotKey { team: 11, robot: 2 };

    #[test]
    fn hello_is_byte_exact() {
        // magic, version 1, variant 0 (u32 LE), team 11, robot 2.
        let expected = [b'C', b'S', b'B', b'W', 1, 0, 0, 0, 0, 11, 2];
        assert_eq!(Message::Hello(KEY).encode().unwrap(), expected);
        assert_eq!(Message::decode(&expected).unwrap(), Message::Hello(KEY));
    }

    #[test]
    fn bus_is_byte_exact() {
        // A PING of servo 1 (FF FF 01 02 01 FB) for robot 11/2: variant 3, key, u64 length 6, bytes.
        let ping = vec![0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB];
        let message = Message::Bus { robot: KEY, bytes: ping.clone() };
        let mut expected = vec![b'C', b'S', b'B', b'W', 1, 3, 0, 0, 0, 11, 2, 6, 0, 0, 0, 0, 0, 0, 0];
        expected.extend_from_slice(&ping);
        assert_eq!(message.encode().unwrap(), expected);
        assert_eq!(Message::decode(&expected).unwrap(), message);
    }

    #[test]
    fn every_message_round_trips() {
        let inputs = BodyInputs {
            feet: Some(FeetPressure {
                left: FootPressure { front: 3.0, back: 4.5 },
                right: FootPressure { front: 0.0, back: 1.0 },
            }),
            tilt: Some(Tilt { pitch: 0.1, roll: -0.2 }),
        };
        let sensors = BodySensors {
            head_pan: 0.3,
            head_tilt: 0.4,
            foot_pressure: [7.5, 1.0],
            fallen: true,
            ..BodySensors::default()
        };
        let status = EngineStatus {
            forward: 0.01,
            left: -0.002,
            turn: 0.003,
            playing: Some(StaticMotion::KickLeft),
            dynamic_kick: Some(Side::Right),
        };
        let messages = [
            Message::Hello(KEY),
            Message::Welcome(KEY),
            Message::Unknown(KEY),
            Message::Bus { robot: KEY, bytes: vec![1, 2, 3] },
            Message::BusReply { robot: KEY, bytes: vec![] },
            Message::Engine { robot: KEY, status },
            Message::Sensors { inputs, sensors },
            Message::Frame(Percepts::default()),
            Message::Bye(KEY),
        ];
        for message in messages {
            let bytes = message.encode().unwrap();
            assert_eq!(Message::decode(&bytes).unwrap(), message);
        }
    }

    #[test]
    fn foreign_datagrams_are_rejected_with_a_reason() {
        assert_eq!(Message::decode(b"CSB"), Err(LinkError::Short(3)));
        assert_eq!(Message::decode(b"XSBW\x01\0\0\0\0\x0b\x02"), Err(LinkError::Magic));
        assert_eq!(Message::decode(b"CSBW\x02\0\0\0\0\x0b\x02"), Err(LinkError::Version(2)));
        // Unknown variant, truncated body, trailing bytes.
        assert!(matches!(Message::decode(b"CSBW\x01\x63\0\0\0"), Err(LinkError::Body(_))));
        assert!(matches!(Message::decode(b"CSBW\x01\0\0\0\0\x0b"), Err(LinkError::Body(_))));
        assert!(matches!(Message::decode(b"CSBW\x01\0\0\0\0\x0b\x02\x00"), Err(LinkError::Body(_))));
        // A Bus message claiming a huge length does not allocate it.
        let huge = [b'C', b'S', b'B', b'W', 1, 3, 0, 0, 0, 11, 2, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x7F];
        assert!(matches!(Message::decode(&huge), Err(LinkError::Body(_))));
    }

    proptest::proptest! {
        #[test]
        fn random_bytes_never_panic(bytes in proptest::collection::vec(proptest::num::u8::ANY, 0..300)) {
            let _ = Message::decode(&bytes);
            let mut framed = MAGIC.to_vec();
            framed.push(VERSION);
            framed.extend_from_slice(&bytes);
            let _ = Message::decode(&framed);
        }
    }
}
