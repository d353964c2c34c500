//! Status packets `FF FF ID LEN ERR P.. CHK` and their seven error bits.

use serde::{Deserialize, Serialize};

use super::packet::{PacketBuffer, PacketError};
use crate::vocabulary::body::ServoFaultKind;

/// The error byte of a status packet (bit 7 is always 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub struct ErrorBits(pub u8);

/// Each error bit, its name, and the fault kind reported upward.
const BITS: [(u8, &str, ServoFaultKind); 7] = [
    (ErrorBits::INPUT_VOLTAGE, "input voltage", ServoFaultKind::InputVoltage),
    (ErrorBits::ANGLE_LIMIT, "angle limit", ServoFaultKind::AngleLimit),
    (ErrorBits::OVERHEATING, "overheating", ServoFaultKind::Overheating),
    (ErrorBits::RANGE, "range", ServoFaultKind::Range),
    (ErrorBits::CHECKSUM, "checksum", ServoFaultKind::BadChecksum),
    (ErrorBits::OVERLOAD, "overload", ServoFaultKind::Overload),
    (ErrorBits::INSTRUCTION, "instruction", ServoFaultKind::Instruction),
];

impl ErrorBits {
    pub const INPUT_VOLTAGE: u8 = 1 << 0;
    pub const ANGLE_LIMIT: u8 = 1 << 1;
    pub const OVERHEATING: u8 = 1 << 2;
    pub const RANGE: u8 = 1 << 3;
    pub const CHECKSUM: u8 = 1 << 4;
    pub const OVERLOAD: u8 = 1 << 5;
    pub const INSTRUCTION: u8 = 1 << 6;
    /// All seven defined bits.
    pub const ALL: u8 = 0x7F;

    pub const NONE: ErrorBits = ErrorBits(0);

    pub fn is_empty(self) -> bool {
        self.0 & Self::ALL == 0
    }
    pub fn contains(self, bit: u8) -> bool {
        self.0 & bit != 0
    }
    pub fn input_voltage(self) -> bool {
        self.contains(Self::INPUT_VOLTAGE)
    }
    pub fn angle_limit(self) -> bool {
        self.contains(Self::ANGLE_LIMIT)
    }
    pub fn overheating(self) -> bool {
        self.contains(Self::OVERHEATING)
    }
    pub fn range(self) -> bool {
        self.contains(Self::RANGE)
    }
    pub fn checksum(self) -> bool {
        self.contains(Self::CHECKSUM)
    }
    pub fn overload(self) -> bool {
        self.contains(Self::OVERLOAD)
    }
    pub fn instruction(self) -> bool {
        self.contains(Self::INSTRUCTION)
    }

    /// The fault kinds of the set bits, in bit order.
    pub fn kinds(self) -> impl Iterator<Item = ServoFaultKind> {
        BITS.into_iter().filter(move |(bit, _, _)| self.contains(*bit)).map(|(_, _, kind)| kind)
    }

    /// The most severe set bit, for a one-line report. Severity, highest first:
    ///
    /// | bit          | why                                    |
    /// |--------------|----------------------------------------|
    /// | overload     | the joint cannot hold: the walk suffers |
    /// | overheating  | torque will shut down soon              |
    /// | input voltage| battery or wiring                       |
    /// | angle limit  | goal outside the configured limits      |
    /// | range        | a value written out of range            |
    /// | instruction  | unknown or unexpected instruction       |
    /// | checksum     | the servo received a damaged packet     |
    pub fn primary(self) -> Option<ServoFaultKind> {
        const ORDER: [(u8, ServoFaultKind); 7] = [
            (ErrorBits::OVERLOAD, ServoFaultKind::Overload),
            (ErrorBits::OVERHEATING, ServoFaultKind::Overheating),
            (ErrorBits::INPUT_VOLTAGE, ServoFaultKind::InputVoltage),
            (ErrorBits::ANGLE_LIMIT, ServoFaultKind::AngleLimit),
            (ErrorBits::RANGE, ServoFaultKind::Range),
            (ErrorBits::INSTRUCTION, ServoFaultKind::Instruction),
            (ErrorBits::CHECKSUM, ServoFaultKind::BadChecksum),
        ];
        ORDER.into_iter().find(|(bit, _)| self.contains(*bit)).map(|(_, kind)| kind)
    }
}

impl std::fmt::Display for ErrorBits {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.is_empty() {
            return write!(f, "no error");
        }
        let mut first = true;
        for (bit, name, _) in BITS {
            if self.contains(bit) {
                if !first {
                    write!(f, ", ")?;
                }
                write!(f, "{name}")?;
                first = false;
            }
        }
        Ok(())
    }
}

/// A decoded status packet; `parameters` borrows from the decoder's buffer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StatusPacket<'a> {
    pub id: u8,
    pub errors: ErrorBits,
    pub parameters: &'a [u8],
}

impl StatusPacket<'_> {
    /// Encodes this status packet (what a servo sends).
    pub fn encode(&self, out: &mut PacketBuffer) -> Result<(), PacketError> {
        encode_status(self.id, self.errors, self.parameters, out)
    }
}

/// Encodes a status packet without building a [`StatusPacket`].
pub fn encode_status(id: u8, errors: ErrorBits, parameters: &[u8], out: &mut PacketBuffer) -> Result<(), PacketError> {
    out.begin(id, errors.0 & ErrorBits::ALL, parameters.len())?;
    out.push(parameters);
    out.finish();
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ping_reply_example_encodes_byte_exact() {
        let mut out = PacketBuffer::new();
        encode_status(1, ErrorBits::NONE, &[], &mut out).ok();
        assert_eq!(out.as_bytes(), &[0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC]);
    }

    #[test]
    fn the_temperature_reply_example_encodes_byte_exact() {
        let mut out = PacketBuffer::new();
        encode_status(1, ErrorBits::NONE, &[0x20], &mut out).ok();
        assert_eq!(out.as_bytes(), &[0xFF, 0xFF, 0x01, 0x03, 0x00, 0x20, 0xDB]);
    }

    #[test]
    fn error_bits_decode_to_names_and_kinds() {
        let bits = ErrorBits(ErrorBits::OVERLOAD | ErrorBits::RANGE);
        assert_eq!(bits.to_string(), "range, overload");
        assert_eq!(bits.kinds().collect::<Vec<_>>(), vec![ServoFaultKind::Range, ServoFaultKind::Overload]);
        assert_eq!(bits.primary(), Some(ServoFaultKind::Overload));
        assert!(ErrorBits(0x80).is_empty(), "bit 7 is not an error");
        assert_eq!(ErrorBits(0x7F).kinds().count(), 7);
    }
}
