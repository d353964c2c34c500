//! Dynamixel protocol 1.0 (AX-12, RX-28, RX-64; R-MOT-9), byte-exact to the ROBOTIS e-manual.
//!
//! * [`packet`]: the fixed-size packet buffer and the checksum, no allocation;
//! * [`instruction`]: PING, READ, WRITE, REG_WRITE, ACTION, RESET, SYNC_WRITE — encode and parse;
//! * [`status`]: status packets and the seven error bits;
//! * [`decoder`]: the streaming decoder that finds frames in a byte stream and resynchronises
//!   after garbage bytes, split reads and wrong checksums;
//! * [`scan`]: the next whole frame in a slice (the decoder's rules, without copying).
//!
//! Frame layout (instruction and status alike): `FF FF ID LEN B P1..PN CHK` with LEN = N + 2,
//! B the instruction (instruction packet) or the error byte (status packet), and
//! CHK = !(ID + LEN + B + ΣP) & 0xFF.

pub mod decoder;
pub mod instruction;
pub mod packet;
pub mod scan;
pub mod status;

pub use decoder::{DecodeEvent, Decoder, Frame};
pub use instruction::{Instruction, InstructionError};
pub use packet::{checksum, PacketBuffer, MAX_PACKET};
pub use status::{ErrorBits, StatusPacket};

/// The broadcast id: every servo executes the instruction, none replies.
pub const BROADCAST_ID: u8 = 0xFE;
/// The highest id a single servo can have.
pub const MAX_SERVO_ID: u8 = 253;
/// The two header bytes of every packet.
pub const HEADER: [u8; 2] = [0xFF, 0xFF];
