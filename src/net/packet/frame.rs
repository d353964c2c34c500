//! The wire layout of a team packet (protocol version 1), ≤ 128 bytes (the SPL limit):
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 2 | magic `"CB"` |
//! | 2 | 1 | protocol version (1) |
//! | 3 | 1 | team number |
//! | 4 | 1 | robot number, 1 ..= 11 |
//! | 5 | 8 | sequence number, u64 little-endian |
//! | 13 | n | [`PacketBody`], bincode (options below) |
//! | 13 + n | 16 | tag: HMAC-SHA256 over bytes 0 .. 13 + n, truncated to its first 16 bytes |
//!
//! The body uses `bincode::DefaultOptions` as they are: **varint** integer encoding (values
//! below 251 take one byte, `i16` are zig-zag encoded, at most 3 bytes), little-endian, trailing
//! bytes rejected, and a byte limit of [`MAX_BODY_LEN`] so a hostile length prefix cannot make
//! the decoder allocate. Enum variants are varint indices in declaration order, so reordering
//! or inserting variants of the id enums changes the protocol: bump [`PROTOCOL_VERSION`].

use bincode::Options;

use super::body::{PacketBody, PacketHeader};
use super::captain::MAX_ROBOTS;

pub const MAGIC: [u8; 2] = *b"CB";
pub const PROTOCOL_VERSION: u8 = 1;
pub const HEADER_LEN: usize = 13;
pub const TAG_LEN: usize = 16;
/// The SPL limit on a team message.
pub const MAX_PACKET_LEN: usize = 128;
pub const MAX_BODY_LEN: usize = MAX_PACKET_LEN - HEADER_LEN - TAG_LEN;

/// The bincode options of the body (see the module documentation).
pub fn body_options() -> impl Options {
    bincode::DefaultOptions::new()
        .with_varint_encoding()
        .with_little_endian()
        .reject_trailing_bytes()
        .with_limit(MAX_BODY_LEN as u64)
}

/// Why bytes are not a team packet (before authentication).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum FrameError {
    #[error("{0} bytes: a team packet has {min} to {MAX_PACKET_LEN} bytes", min = HEADER_LEN + TAG_LEN)]
    Length(usize),
    #[error("wrong magic {0:02x?}, expected \"CB\"")]
    Magic([u8; 2]),
    #[error("protocol version {0}, expected {PROTOCOL_VERSION}")]
    Version(u8),
    #[error("robot number {0}, expected 1 ..= 11")]
    RobotNumber(u8),
    #[error("body does not decode: {0}")]
    Body(String),
    #[error("body of {0} bytes does not fit the {MAX_PACKET_LEN}-byte limit")]
    TooLarge(usize),
}

/// A frame split into its parts, not yet authenticated.
#[derive(Debug, Clone, Copy)]
pub struct Frame<'a> {
    pub header: PacketHeader,
    /// Header and body: what the tag covers.
    pub signed: &'a [u8],
    pub body: &'a [u8],
    pub tag: &'a [u8],
}

/// Splits and checks the fixed parts of a frame (never panics on any input).
pub fn split(bytes: &[u8]) -> Result<Frame<'_>, FrameError> {
    if bytes.len() < HEADER_LEN + TAG_LEN || bytes.len() > MAX_PACKET_LEN {
        return Err(FrameError::Length(bytes.len()));
    }
    let (signed, tag) = bytes.split_at(bytes.len() - TAG_LEN);
    let (head, body) = signed.split_at(HEADER_LEN);
    let magic = [head[0], head[1]];
    if magic != MAGIC {
        return Err(FrameError::Magic(magic));
    }
    if head[2] != PROTOCOL_VERSION {
        return Err(FrameError::Version(head[2]));
    }
    if !(1..=MAX_ROBOTS as u8).contains(&head[4]) {
        return Err(FrameError::RobotNumber(head[4]));
    }
    let mut sequence = [0u8; 8];
    sequence.copy_from_slice(&head[5..13]);
    let header = PacketHeader { team: head[3], robot: head[4], sequence: u64::from_le_bytes(sequence) };
    Ok(Frame { header, signed, body, tag })
}

/// Decodes a body (after authentication).
pub fn decode_body(body: &[u8]) -> Result<PacketBody, FrameError> {
    body_options().deserialize(body).map_err(|e| FrameError::Body(e.to_string()))
}

/// Header and body bytes, ready to be tagged.
pub fn encode_unsigned(header: &PacketHeader, body: &PacketBody) -> Result<Vec<u8>, FrameError> {
    let mut bytes = Vec::with_capacity(MAX_PACKET_LEN);
    bytes.extend_from_slice(&MAGIC);
    bytes.push(PROTOCOL_VERSION);
    bytes.push(header.team);
    bytes.push(header.robot);
    bytes.extend_from_slice(&header.sequence.to_le_bytes());
    let encoded = body_options().serialize(body).map_err(|e| FrameError::Body(e.to_string()))?;
    if encoded.len() > MAX_BODY_LEN {
        return Err(FrameError::TooLarge(encoded.len()));
    }
    bytes.extend_from_slice(&encoded);
    Ok(bytes)
}
