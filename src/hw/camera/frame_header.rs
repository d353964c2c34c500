//! The 44-byte header that precedes each frame's pixels in a recording
//! (`docs/camera-frames.md`) and on the world's frame stream (`docs/frame-stream.md`): marker
//! `FRAM`, pixel format FourCC, width, height, exposure (µs), head pan and tilt (f64 radians),
//! payload length; all little-endian.

use std::time::Duration;

use super::frame::{CameraFrame, HeadJoints};
use super::frame_file::{FRAME_MARKER, HEADER_BYTES, YUYV_FOURCC};
use super::image::{yuyv_length, YuyvImage};
use super::source::FrameProblem;
use crate::clock::Timestamp;

/// Payloads larger than this are taken for a damaged header.
pub const MAX_PAYLOAD: usize = 64 << 20;

/// One parsed header (not yet checked against the pixels it announces).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameHeader {
    pub fourcc: [u8; 4],
    pub width: u32,
    pub height: u32,
    pub exposure: Timestamp,
    pub head: HeadJoints,
    /// Bytes of pixels that follow.
    pub length: usize,
}

fn word<const N: usize>(bytes: &[u8; HEADER_BYTES], at: usize) -> [u8; N] {
    let mut out = [0u8; N];
    if let Some(slice) = bytes.get(at..at + N) {
        out.copy_from_slice(slice);
    }
    out
}

impl FrameHeader {
    /// The header of `frame`.
    pub fn encode(frame: &CameraFrame) -> [u8; HEADER_BYTES] {
        let image = &frame.image;
        let mut header = [0u8; HEADER_BYTES];
        let length = image.bytes().len() as u32;
        let exposure = frame.exposure.0.as_micros() as u64;
        let fields: [&[u8]; 8] = [
            FRAME_MARKER,
            YUYV_FOURCC,
            &image.width().to_le_bytes(),
            &image.height().to_le_bytes(),
            &exposure.to_le_bytes(),
            &frame.head.pan.to_le_bytes(),
            &frame.head.tilt.to_le_bytes(),
            &length.to_le_bytes(),
        ];
        let mut at = 0;
        for field in fields {
            if let Some(slot) = header.get_mut(at..at + field.len()) {
                slot.copy_from_slice(field);
            }
            at += field.len();
        }
        header
    }

    /// Reads a header. A missing marker or an impossible length means the bytes are not a header
    /// at all (the reader has lost the frame boundaries).
    pub fn parse(bytes: &[u8; HEADER_BYTES]) -> Result<FrameHeader, FrameProblem> {
        if word::<4>(bytes, 0) != *FRAME_MARKER {
            return Err(FrameProblem::BadHeader("no frame marker \"FRAM\" where a frame should start".into()));
        }
        let length = u32::from_le_bytes(word(bytes, 40)) as usize;
        if length > MAX_PAYLOAD {
            return Err(FrameProblem::BadHeader(format!(
                "payload length {length} is over the {MAX_PAYLOAD}-byte limit"
            )));
        }
        Ok(FrameHeader {
            fourcc: word(bytes, 4),
            width: u32::from_le_bytes(word(bytes, 8)),
            height: u32::from_le_bytes(word(bytes, 12)),
            exposure: Timestamp(Duration::from_micros(u64::from_le_bytes(word(bytes, 16)))),
            head: HeadJoints { pan: f64::from_le_bytes(word(bytes, 24)), tilt: f64::from_le_bytes(word(bytes, 32)) },
            length,
        })
    }

    /// What is wrong with the frame this header announces, if anything: a format other than
    /// YUYV, head angles that are not numbers, a length that does not fit the size.
    pub fn problem(&self) -> Option<FrameProblem> {
        if self.fourcc != *YUYV_FOURCC {
            return Some(FrameProblem::UnsupportedFormat { found: String::from_utf8_lossy(&self.fourcc).into_owned() });
        }
        if !(self.head.pan.is_finite() && self.head.tilt.is_finite()) {
            return Some(FrameProblem::BadHeader(format!(
                "head angles pan {}, tilt {} are not numbers",
                self.head.pan, self.head.tilt
            )));
        }
        match yuyv_length(self.width, self.height) {
            Err(error) => Some(FrameProblem::BadHeader(error.to_string())),
            Ok(expected) if expected != self.length => {
                Some(FrameProblem::WrongSize { width: self.width, height: self.height, expected, got: self.length })
            }
            Ok(_) => None,
        }
    }

    /// The frame of this header and its pixels.
    pub fn frame(&self, pixels: Vec<u8>) -> Result<CameraFrame, FrameProblem> {
        if let Some(problem) = self.problem() {
            return Err(problem);
        }
        let image = YuyvImage::from_bytes(self.width, self.height, pixels)
            .map_err(|error| FrameProblem::BadHeader(error.to_string()))?;
        Ok(CameraFrame { exposure: self.exposure, image, head: self.head })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::camera::Yuv;

    #[test]
    fn a_header_round_trips_and_its_damage_is_named() {
        let image = YuyvImage::filled(4, 2, Yuv { y: 1, u: 2, v: 3 }).unwrap();
        let frame = CameraFrame {
            exposure: Timestamp::from_millis(1500),
            image: image.clone(),
            head: HeadJoints { pan: 0.5, tilt: -0.25 },
        };
        let bytes = FrameHeader::encode(&frame);
        assert_eq!(&bytes[..8], b"FRAMYUYV");
        assert_eq!(&bytes[40..], &16u32.to_le_bytes());
        let header = FrameHeader::parse(&bytes).unwrap();
        assert_eq!(header.frame(image.bytes().to_vec()).unwrap(), frame);

        let mut wrong = header;
        wrong.length = 15;
        assert!(matches!(wrong.problem(), Some(FrameProblem::WrongSize { expected: 16, got: 15, .. })));
        let mut mjpeg = header;
        mjpeg.fourcc = *b"MJPG";
        assert_eq!(mjpeg.problem(), Some(FrameProblem::UnsupportedFormat { found: "MJPG".into() }));
        let mut garbage = bytes;
        garbage[0] = b'X';
        assert!(matches!(FrameHeader::parse(&garbage), Err(FrameProblem::BadHeader(_))));
    }
}
