//! The streaming decoder: bytes in, frames out.
//!
//! It keeps a fixed buffer (no allocation), so bytes can arrive in any split — one at a time,
//! half a packet per read, several packets per read. Resynchronisation rules:
//!
//! | situation                                  | what the decoder does                                |
//! |--------------------------------------------|------------------------------------------------------|
//! | bytes before `FF FF`                        | skipped (counted in [`Decoder::skipped_bytes`])      |
//! | `FF FF FF …`                                | the header is the last two `FF`s (id 0xFF is invalid) |
//! | LEN < 2                                     | not a frame: skip one byte and search again          |
//! | frame incomplete                            | wait for more bytes                                  |
//! | checksum wrong                              | report [`DecodeEvent::BadChecksum`], skip one byte, search again inside the bad frame |
//! | checksum right                              | report [`DecodeEvent::Frame`], continue after it     |

use super::instruction::{Instruction, InstructionError};
use super::scan::scan;
use super::status::{ErrorBits, StatusPacket};

/// Bytes the decoder can hold: several maximal packets.
pub const CAPACITY: usize = 1024;

/// A frame with a valid checksum. `first` is the instruction (instruction packet) or the error
/// byte (status packet); which one is the caller's knowledge of the direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Frame<'a> {
    pub id: u8,
    pub first: u8,
    pub parameters: &'a [u8],
}

impl<'a> Frame<'a> {
    /// Reads the frame as a status packet (servo → controller).
    pub fn as_status(&self) -> StatusPacket<'a> {
        StatusPacket { id: self.id, errors: ErrorBits(self.first), parameters: self.parameters }
    }

    /// Reads the frame as an instruction packet (controller → servo).
    pub fn as_instruction(&self) -> Result<Instruction<'a>, InstructionError> {
        Instruction::parse(self.first, self.parameters)
    }
}

/// What the decoder found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DecodeEvent<'a> {
    Frame(Frame<'a>),
    /// A complete frame whose checksum did not match.
    BadChecksum {
        id: u8,
        expected: u8,
        received: u8,
    },
}

/// The streaming decoder.
pub struct Decoder {
    buffer: [u8; CAPACITY],
    start: usize,
    end: usize,
    skipped: u64,
}

impl Default for Decoder {
    fn default() -> Self {
        Self { buffer: [0; CAPACITY], start: 0, end: 0, skipped: 0 }
    }
}

impl std::fmt::Debug for Decoder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Decoder").field("buffered", &self.buffered()).field("skipped", &self.skipped).finish()
    }
}

impl Decoder {
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends bytes; returns how many were taken (all of them unless the buffer is full of an
    /// incomplete frame — then call [`Decoder::next_event`] until `None` and feed the rest).
    pub fn feed(&mut self, bytes: &[u8]) -> usize {
        if self.end + bytes.len() > CAPACITY && self.start > 0 {
            self.buffer.copy_within(self.start..self.end, 0);
            self.end -= self.start;
            self.start = 0;
        }
        let take = bytes.len().min(CAPACITY - self.end);
        if let (Some(target), Some(source)) = (self.buffer.get_mut(self.end..self.end + take), bytes.get(..take)) {
            target.copy_from_slice(source);
            self.end += take;
        }
        take
    }

    /// Forgets buffered bytes (after a response timeout: a new transaction starts clean).
    pub fn reset(&mut self) {
        self.start = 0;
        self.end = 0;
    }

    /// Bytes held and not yet decoded.
    pub fn buffered(&self) -> usize {
        self.end - self.start
    }

    /// Bytes skipped while resynchronising, since creation.
    pub fn skipped_bytes(&self) -> u64 {
        self.skipped
    }

    /// The next frame or checksum error in the buffered bytes, if complete.
    pub fn next_event(&mut self) -> Option<DecodeEvent<'_>> {
        let available = self.buffer.get(self.start..self.end).unwrap_or(&[]);
        let found = scan(available);
        self.start += found.skipped;
        self.skipped += found.skipped as u64;
        match found.found {
            Some((event, used)) => {
                self.start += used;
                Some(event)
            }
            None => {
                if self.start == self.end {
                    self.start = 0;
                    self.end = 0;
                }
                None
            }
        }
    }

    /// Decodes `bytes` (any split, any length) and hands every event to `on_event`, in order.
    /// When nothing is buffered the frames are read where they lie in `bytes` and only an
    /// incomplete tail is copied in: the same events, the same state afterwards, as feeding
    /// the bytes and calling [`Decoder::next_event`] until `None`.
    pub fn decode(&mut self, bytes: &[u8], mut on_event: impl FnMut(DecodeEvent<'_>)) {
        let mut rest = bytes;
        if self.buffered() == 0 {
            loop {
                let found = scan(rest);
                self.skipped += found.skipped as u64;
                rest = rest.get(found.skipped..).unwrap_or(&[]);
                let Some((event, used)) = found.found else { break };
                on_event(event);
                rest = rest.get(used..).unwrap_or(&[]);
            }
            // The tail is at most one incomplete frame (< MAX_PACKET bytes): it fits.
            self.reset();
            if rest.is_empty() {
                return;
            }
        }
        loop {
            let taken = self.feed(rest);
            rest = rest.get(taken..).unwrap_or(&[]);
            while let Some(event) = self.next_event() {
                on_event(event);
            }
            if rest.is_empty() {
                return;
            }
            if taken == 0 {
                self.reset();
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A decoded frame (id, first byte, parameters), or the id of a damaged one.
    type Seen = Result<(u8, u8, Vec<u8>), u8>;

    fn frames(decoder: &mut Decoder) -> Vec<Seen> {
        let mut out = Vec::new();
        while let Some(event) = decoder.next_event() {
            out.push(match event {
                DecodeEvent::Frame(f) => Ok((f.id, f.first, f.parameters.to_vec())),
                DecodeEvent::BadChecksum { id, .. } => Err(id),
            });
        }
        out
    }

    #[test]
    fn the_temperature_reply_decodes_from_single_bytes() {
        let mut decoder = Decoder::new();
        let mut seen = Vec::new();
        for byte in [0xFF, 0xFF, 0x01, 0x03, 0x00, 0x20, 0xDB] {
            decoder.feed(&[byte]);
            seen.extend(frames(&mut decoder));
        }
        assert_eq!(seen, vec![Ok((1, 0, vec![0x20]))]);
        let status = Frame { id: 1, first: 0, parameters: &[0x20] }.as_status();
        assert_eq!(status.errors, ErrorBits::NONE);
    }

    #[test]
    fn garbage_and_a_bad_checksum_are_skipped() {
        let mut decoder = Decoder::new();
        // garbage, a ping reply with a wrong checksum, then the good ping reply.
        decoder.feed(&[0x00, 0x13, 0xFF, 0x07, 0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFD, 0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC]);
        assert_eq!(frames(&mut decoder), vec![Err(1), Ok((1, 0, vec![]))]);
        assert_eq!(decoder.buffered(), 0);
    }

    #[test]
    fn a_triple_ff_header_and_a_short_length_resynchronise() {
        let mut decoder = Decoder::new();
        decoder.feed(&[
            0xFF, 0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB, 0xFF, 0xFF, 0x05, 0x01, 0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB,
        ]);
        let parsed = frames(&mut decoder);
        assert_eq!(parsed, vec![Ok((1, 1, vec![])), Ok((1, 1, vec![]))]);
    }

    #[test]
    fn a_bad_frame_hiding_a_good_one_yields_the_good_one() {
        let mut decoder = Decoder::new();
        // A "frame" with LEN 6 whose body contains a complete ping packet.
        decoder.feed(&[0xFF, 0xFF, 0x09, 0x06, 0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB]);
        assert_eq!(frames(&mut decoder), vec![Err(9), Ok((1, 1, vec![]))]);
    }

    #[test]
    fn a_full_buffer_keeps_accepting_after_draining() {
        let mut decoder = Decoder::new();
        let garbage = [0x55u8; 3000];
        let mut offset = 0;
        while offset < garbage.len() {
            offset += decoder.feed(&garbage[offset..]);
            assert!(frames(&mut decoder).is_empty());
        }
        decoder.feed(&[0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC]);
        assert_eq!(frames(&mut decoder), vec![Ok((1, 0, vec![]))]);
        assert_eq!(decoder.skipped_bytes(), 3000);
    }
}
