//! Instruction packets `FF FF ID LEN INST P1..PN CHK`: encode (the controller side) and parse
//! (the servo side, used by the emulated chain).

use super::packet::{PacketBuffer, PacketError};
use super::BROADCAST_ID;

/// Instruction codes.
pub mod code {
    pub const PING: u8 = 0x01;
    pub const READ: u8 = 0x02;
    pub const WRITE: u8 = 0x03;
    pub const REG_WRITE: u8 = 0x04;
    pub const ACTION: u8 = 0x05;
    pub const RESET: u8 = 0x06;
    pub const SYNC_WRITE: u8 = 0x83;
}

/// One instruction; data borrows from the caller (encode) or the decoder (parse).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Instruction<'a> {
    /// Answered whatever the status return level.
    Ping,
    /// Read `length` bytes from `address`.
    Read { address: u8, length: u8 },
    /// Write `data` from `address` on.
    Write { address: u8, data: &'a [u8] },
    /// Register a write, executed on ACTION.
    RegWrite { address: u8, data: &'a [u8] },
    /// Execute the registered writes.
    Action,
    /// Back to factory settings.
    Reset,
    /// To 0xFE: `data_length` bytes from `address` for each entry; `entries` is N × (id, data).
    SyncWrite { address: u8, data_length: u8, entries: &'a [u8] },
}

/// Why an instruction packet's parameters do not make an instruction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum InstructionError {
    #[error("unknown instruction 0x{0:02X}")]
    Unknown(u8),
    #[error("instruction 0x{code:02X} with {got} parameter bytes, expected {expected}")]
    WrongParameterCount { code: u8, got: usize, expected: &'static str },
    #[error("SYNC_WRITE with data length {data_length} and {entries} entry bytes: not N × (1 + L)")]
    RaggedSyncWrite { data_length: u8, entries: usize },
}

impl<'a> Instruction<'a> {
    pub fn code(&self) -> u8 {
        match self {
            Instruction::Ping => code::PING,
            Instruction::Read { .. } => code::READ,
            Instruction::Write { .. } => code::WRITE,
            Instruction::RegWrite { .. } => code::REG_WRITE,
            Instruction::Action => code::ACTION,
            Instruction::Reset => code::RESET,
            Instruction::SyncWrite { .. } => code::SYNC_WRITE,
        }
    }

    /// Encodes the instruction to servo `id` (SYNC_WRITE always goes to the broadcast id).
    pub fn encode(&self, id: u8, out: &mut PacketBuffer) -> Result<(), PacketError> {
        match *self {
            Instruction::Ping | Instruction::Action | Instruction::Reset => out.begin(id, self.code(), 0)?,
            Instruction::Read { address, length } => {
                out.begin(id, self.code(), 2)?;
                out.push(&[address, length]);
            }
            Instruction::Write { address, data } | Instruction::RegWrite { address, data } => {
                out.begin(id, self.code(), 1 + data.len())?;
                out.push_byte(address);
                out.push(data);
            }
            Instruction::SyncWrite { address, data_length, entries } => {
                out.begin(BROADCAST_ID, self.code(), 2 + entries.len())?;
                out.push(&[address, data_length]);
                out.push(entries);
            }
        }
        out.finish();
        Ok(())
    }

    /// Parses the instruction byte and parameters of a decoded frame.
    pub fn parse(instruction: u8, parameters: &'a [u8]) -> Result<Self, InstructionError> {
        let wrong =
            |expected| InstructionError::WrongParameterCount { code: instruction, got: parameters.len(), expected };
        match instruction {
            code::PING | code::ACTION | code::RESET => {
                if !parameters.is_empty() {
                    return Err(wrong("0"));
                }
                Ok(match instruction {
                    code::PING => Instruction::Ping,
                    code::ACTION => Instruction::Action,
                    _ => Instruction::Reset,
                })
            }
            code::READ => match parameters {
                [address, length] => Ok(Instruction::Read { address: *address, length: *length }),
                _ => Err(wrong("2")),
            },
            code::WRITE | code::REG_WRITE => match parameters.split_first() {
                Some((address, data)) if !data.is_empty() => Ok(if instruction == code::WRITE {
                    Instruction::Write { address: *address, data }
                } else {
                    Instruction::RegWrite { address: *address, data }
                }),
                _ => Err(wrong("at least 2")),
            },
            code::SYNC_WRITE => match parameters {
                [address, data_length, entries @ ..] => {
                    let stride = usize::from(*data_length) + 1;
                    if *data_length == 0 || entries.is_empty() || entries.len() % stride != 0 {
                        return Err(InstructionError::RaggedSyncWrite {
                            data_length: *data_length,
                            entries: entries.len(),
                        });
                    }
                    Ok(Instruction::SyncWrite { address: *address, data_length: *data_length, entries })
                }
                _ => Err(wrong("at least 4")),
            },
            other => Err(InstructionError::Unknown(other)),
        }
    }
}

/// The (id, data) entries of a SYNC_WRITE's flat entry bytes.
pub fn sync_entries(data_length: u8, entries: &[u8]) -> impl Iterator<Item = (u8, &[u8])> {
    entries.chunks_exact(usize::from(data_length) + 1).filter_map(|chunk| chunk.split_first().map(|(id, d)| (*id, d)))
}

/// Encodes a SYNC_WRITE of `N` bytes from `address` to each (id, data) entry, without allocating.
pub fn encode_sync_write<const N: usize>(
    address: u8,
    entries: &[(u8, [u8; N])],
    out: &mut PacketBuffer,
) -> Result<(), PacketError> {
    let parameters = 2 + entries.len() * (N + 1);
    if N == 0 || N > 255 {
        return Err(PacketError::TooLong { parameters });
    }
    out.begin(BROADCAST_ID, code::SYNC_WRITE, parameters)?;
    out.push(&[address, N as u8]);
    for (id, data) in entries {
        out.push_byte(*id);
        out.push(data);
    }
    out.finish();
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ping_example_encodes_byte_exact() {
        let mut out = PacketBuffer::new();
        Instruction::Ping.encode(1, &mut out).ok();
        assert_eq!(out.as_bytes(), &[0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB]);
    }

    #[test]
    fn the_read_temperature_example_encodes_byte_exact() {
        let mut out = PacketBuffer::new();
        Instruction::Read { address: 0x2B, length: 1 }.encode(1, &mut out).ok();
        assert_eq!(out.as_bytes(), &[0xFF, 0xFF, 0x01, 0x04, 0x02, 0x2B, 0x01, 0xCC]);
    }

    #[test]
    fn the_sync_write_example_encodes_byte_exact() {
        let expected = [
            0xFF, 0xFF, 0xFE, 0x18, 0x83, 0x1E, 0x04, 0x00, 0x10, 0x00, 0x50, 0x01, 0x01, 0x20, 0x02, 0x60, 0x03, 0x02,
            0x30, 0x00, 0x70, 0x01, 0x03, 0x20, 0x02, 0x80, 0x03, 0x12,
        ];
        let entries = [
            (0u8, [0x10, 0x00, 0x50, 0x01]),
            (1, [0x20, 0x02, 0x60, 0x03]),
            (2, [0x30, 0x00, 0x70, 0x01]),
            (3, [0x20, 0x02, 0x80, 0x03]),
        ];
        let mut typed = PacketBuffer::new();
        encode_sync_write(0x1E, &entries, &mut typed).ok();
        assert_eq!(typed.as_bytes(), &expected);
        // LEN = (L + 1)·N + 4 = 5·4 + 4 = 24.
        assert_eq!(typed.as_bytes()[3], 24);
        let flat: Vec<u8> = entries.iter().flat_map(|(id, d)| std::iter::once(*id).chain(d.iter().copied())).collect();
        let mut generic = PacketBuffer::new();
        Instruction::SyncWrite { address: 0x1E, data_length: 4, entries: &flat }.encode(7, &mut generic).ok();
        assert_eq!(generic.as_bytes(), &expected, "SYNC_WRITE goes to 0xFE whatever id is given");
    }

    #[test]
    fn parse_rejects_malformed_parameters() {
        assert_eq!(Instruction::parse(0x07, &[]), Err(InstructionError::Unknown(0x07)));
        assert!(Instruction::parse(code::READ, &[1]).is_err());
        assert!(Instruction::parse(code::WRITE, &[30]).is_err());
        assert!(Instruction::parse(code::SYNC_WRITE, &[30, 2, 1, 0]).is_err());
        assert_eq!(
            Instruction::parse(code::SYNC_WRITE, &[30, 2, 1, 0, 2]),
            Ok(Instruction::SyncWrite { address: 30, data_length: 2, entries: &[1, 0, 2] })
        );
        let pairs: Vec<(u8, Vec<u8>)> =
            sync_entries(2, &[1, 10, 11, 2, 20, 21]).map(|(i, d)| (i, d.to_vec())).collect();
        assert_eq!(pairs, vec![(1, vec![10, 11]), (2, vec![20, 21])]);
    }
}
