//! The world link: the small loopback UDP protocol between `csbp world` (the simulator in real
//! time) and the `csbp robot` processes whose bodies it simulates. Specified in
//! `docs/world-protocol.md`.
//!
//! * [`message`]: the datagrams and their codec;
//! * [`servo_bus`]: the robot's [`crate::hw::bus::ServoBus`] over the link (Dynamixel bytes to
//!   the world's emulated chain and back).

pub mod message;
pub mod servo_bus;

pub use message::{EngineStatus, LinkError, Message, RobotKey, MAX_DATAGRAM};
pub use servo_bus::{RemoteServoBus, WorldLine};
