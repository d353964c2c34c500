//! The byte-level pieces of the viewer's wire format ([`super::encoding`]): a bounds-checked
//! little-endian reader that names what it was reading when the bytes ran out, the writers, and
//! the unit conversions (millimetres, 1e-4 rad, whole units) with their clamping of NaN and of
//! values beyond the field's range.

use super::encoding::FrameError;
use crate::world::percepts::GoalColour;
use crate::world::GamePhase;

pub(super) struct Reader<'a> {
    pub(super) bytes: &'a [u8],
    pub(super) at: usize,
}

impl Reader<'_> {
    pub(super) fn take(&mut self, n: usize, what: &str) -> Result<&[u8], FrameError> {
        let slice = self
            .bytes
            .get(self.at..self.at + n)
            .ok_or_else(|| FrameError { what: format!("truncated {what}"), at: self.at })?;
        self.at += n;
        Ok(slice)
    }
    pub(super) fn u8(&mut self, what: &str) -> Result<u8, FrameError> {
        Ok(self.take(1, what)?[0])
    }
    pub(super) fn u16(&mut self, what: &str) -> Result<u16, FrameError> {
        let b = self.take(2, what)?;
        Ok(u16::from_le_bytes([b[0], b[1]]))
    }
    pub(super) fn i16(&mut self, what: &str) -> Result<i16, FrameError> {
        let b = self.take(2, what)?;
        Ok(i16::from_le_bytes([b[0], b[1]]))
    }
    pub(super) fn u32(&mut self, what: &str) -> Result<u32, FrameError> {
        let b = self.take(4, what)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
    pub(super) fn end(&self) -> Result<(), FrameError> {
        if self.at == self.bytes.len() {
            Ok(())
        } else {
            Err(FrameError { what: format!("{} bytes left over", self.bytes.len() - self.at), at: self.at })
        }
    }
}

pub(super) fn put_u16(out: &mut Vec<u8>, v: u16) {
    out.extend(v.to_le_bytes());
}
pub(super) fn put_i16(out: &mut Vec<u8>, v: i16) {
    out.extend(v.to_le_bytes());
}
pub(super) fn put_u32(out: &mut Vec<u8>, v: u32) {
    out.extend(v.to_le_bytes());
}
pub(super) fn put_name(out: &mut Vec<u8>, index: u16, name: &str) {
    // At most 255 bytes, cut at a character boundary.
    let mut end = name.len().min(255);
    while !name.is_char_boundary(end) {
        end -= 1;
    }
    put_u16(out, index);
    out.push(end as u8);
    out.extend(&name.as_bytes()[..end]);
}
/// A non-negative quantity in whole units, 0..=255 (degrees of the camera opening, decimetres of
/// its range).
pub(super) fn unit_byte(units: f64) -> u8 {
    if units.is_finite() {
        units.round().clamp(0.0, 255.0) as u8
    } else {
        0
    }
}
pub(super) fn millimetres(metres: f64) -> i16 {
    if metres.is_finite() {
        (metres * 1e3).round().clamp(f64::from(i16::MIN), f64::from(i16::MAX)) as i16
    } else {
        0
    }
}
/// A length that cannot be negative (NaN and negatives: 0), up to 65.5 m.
pub(super) fn unsigned_millimetres(metres: f64) -> u16 {
    if metres.is_finite() {
        (metres * 1e3).round().clamp(0.0, f64::from(u16::MAX)) as u16
    } else {
        0
    }
}
pub(super) fn metres(millimetres: i16) -> f64 {
    f64::from(millimetres) * 1e-3
}
pub(super) fn angle_code(radians: f64) -> i16 {
    if radians.is_finite() {
        (radians * 1e4).round().clamp(-31416.0, 31416.0) as i16
    } else {
        0
    }
}
pub(super) fn colour_code(colour: GoalColour) -> u8 {
    match colour {
        GoalColour::Yellow => 0,
        GoalColour::Blue => 1,
    }
}
pub(super) fn phase_code(phase: GamePhase) -> u8 {
    match phase {
        GamePhase::Initial => 0,
        GamePhase::Ready => 1,
        GamePhase::Set => 2,
        GamePhase::Playing => 3,
        GamePhase::Finished => 4,
    }
}
pub(super) fn phase_from(code: u8) -> Option<GamePhase> {
    [GamePhase::Initial, GamePhase::Ready, GamePhase::Set, GamePhase::Playing, GamePhase::Finished]
        .get(usize::from(code))
        .copied()
}
