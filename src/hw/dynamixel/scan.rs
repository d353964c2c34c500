//! Finding the next frame in a slice of bytes: the one place the resynchronisation rules of
//! [`super::decoder`] are implemented. The streaming [`super::Decoder`] scans its buffer with it;
//! the in-process chain and its client scan the bytes where they already lie (whole packets from
//! one `send`, a whole answer in the reply buffer) and copy only an incomplete tail.
//!
//! A whole frame is checked at once: find `FF FF`, read LEN, check that the frame is complete,
//! sum the checksum over the slice. No per-byte state machine.

use super::decoder::{DecodeEvent, Frame};
use super::packet::checksum;

/// What a scan found at the front of a slice.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Scan<'a> {
    /// Bytes at the front that are no frame (resynchronisation): to be dropped and counted.
    pub skipped: usize,
    /// The event after the skipped bytes and how many bytes after them it took (a frame takes
    /// its length; a bad checksum takes none, the byte it skips is counted in `skipped`).
    /// `None`: the rest (after `skipped`) is the beginning of a frame still incomplete.
    pub found: Option<(DecodeEvent<'a>, usize)>,
}

/// Where the next `FF FF` header starts in `bytes`.
fn find_header(bytes: &[u8]) -> Option<usize> {
    if let [0xFF, 0xFF, ..] = bytes {
        return Some(0);
    }
    let mut offset = 0;
    while let Some(found) = bytes.get(offset..).and_then(|rest| rest.iter().position(|&b| b == 0xFF)) {
        let at = offset + found;
        match bytes.get(at + 1) {
            Some(0xFF) => return Some(at),
            Some(_) => offset = at + 2,
            None => return None,
        }
    }
    None
}

/// The next frame or checksum error at the front of `bytes` (see [`super::decoder`] for the
/// rules: garbage skipped, `FF FF FF` read as the last two, LEN < 2 skipped one byte at a time,
/// a bad checksum skips one byte so a frame hidden inside it is found next).
pub fn scan(bytes: &[u8]) -> Scan<'_> {
    let mut offset = 0;
    loop {
        let rest = bytes.get(offset..).unwrap_or(&[]);
        let Some(header) = find_header(rest) else {
            // Keep a trailing FF: it may be the first header byte of the next packet.
            let keep = usize::from(rest.last() == Some(&0xFF));
            return Scan { skipped: offset + rest.len() - keep, found: None };
        };
        offset += header;
        let rest = bytes.get(offset..).unwrap_or(&[]);
        let [_, _, id, length, ..] = *rest else {
            return Scan { skipped: offset, found: None };
        };
        let length = usize::from(length);
        if id == 0xFF || length < 2 {
            offset += 1;
            continue;
        }
        let total = 4 + length;
        let Some(frame) = rest.get(..total) else {
            return Scan { skipped: offset, found: None };
        };
        let body = frame.get(2..total - 1).unwrap_or(&[]);
        let expected = checksum(body);
        let received = frame.last().copied().unwrap_or(0);
        if expected != received {
            return Scan { skipped: offset + 1, found: Some((DecodeEvent::BadChecksum { id, expected, received }, 0)) };
        }
        let first = frame.get(4).copied().unwrap_or(0);
        let parameters = frame.get(5..total - 1).unwrap_or(&[]);
        return Scan { skipped: offset, found: Some((DecodeEvent::Frame(Frame { id, first, parameters }), total)) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_frame_at_the_front_takes_its_length() {
        let bytes = [0xFF, 0xFF, 0x01, 0x03, 0x00, 0x20, 0xDB, 0xFF];
        let found = scan(&bytes);
        assert_eq!(found.skipped, 0);
        assert_eq!(found.found, Some((DecodeEvent::Frame(Frame { id: 1, first: 0, parameters: &[0x20] }), 7)));
        // What is left is one FF: kept as the possible start of the next header.
        assert_eq!(scan(&bytes[7..]), Scan { skipped: 0, found: None });
    }

    #[test]
    fn garbage_is_skipped_up_to_the_header_and_a_bad_checksum_skips_one_byte() {
        let bytes = [0x00, 0xFF, 0x13, 0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFD];
        let found = scan(&bytes);
        assert_eq!(found.skipped, 4, "garbage, then one byte of the damaged frame");
        assert_eq!(found.found, Some((DecodeEvent::BadChecksum { id: 1, expected: 0xFC, received: 0xFD }, 0)));
    }

    #[test]
    fn an_incomplete_frame_waits_and_a_short_length_resynchronises() {
        assert_eq!(scan(&[0x55, 0xFF, 0xFF, 0x01, 0x04, 0x00]), Scan { skipped: 1, found: None });
        let bytes = [0xFF, 0xFF, 0x05, 0x01, 0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB];
        let found = scan(&bytes);
        assert_eq!(found.skipped, 4);
        assert_eq!(found.found, Some((DecodeEvent::Frame(Frame { id: 1, first: 1, parameters: &[] }), 6)));
    }
}
