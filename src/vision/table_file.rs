//! The colour-table file (`*.ctab`), version 1. All numbers little-endian.
//!
//! | bytes | what |
//! |---|---|
//! | 8 | magic `CSBPCTAB` |
//! | 2 | format version, 1 |
//! | 3 | bits of Y, U and V that index the table (each 1..=8) |
//! | 1 | reserved, 0 |
//! | 4 | number of runs N |
//! | 4·N | the cells in index order, run-length coded: per run one byte class value (the `ColourClass` discriminant) and three bytes run length (1..=2²⁴) |
//! | 32 | SHA-256 of every byte before it |
//!
//! A table of a colour-coded field is mostly long runs, so a 256 KiB table takes a few KiB. A file
//! is refused, with the file and the reason, when any of these does not hold: magic, version, bits,
//! length, class values, the runs covering exactly the table, the checksum.

use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use super::colour_table::{ChannelBits, ColourTable};
use crate::hw::camera::ColourClass;

pub const MAGIC: &[u8; 8] = b"CSBPCTAB";
pub const VERSION: u16 = 1;
const HEADER: usize = 18;
const CHECKSUM: usize = 32;
const MAX_RUN: usize = 1 << 24;

/// Why bytes are not a colour table.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TableFormatError {
    #[error("{0} bytes is shorter than the {min} bytes of an empty table", min = HEADER + CHECKSUM)]
    TooShort(usize),
    #[error("it does not start with the magic CSBPCTAB")]
    BadMagic,
    #[error("format version {0} is not supported (this csbp reads version {VERSION})")]
    UnsupportedVersion(u16),
    #[error("bits per channel Y {y} U {u} V {v}: each must be 1..=8")]
    BadBits { y: u8, u: u8, v: u8 },
    #[error("{runs} runs need {expected} bytes, the file has {actual}")]
    WrongLength { runs: usize, expected: usize, actual: usize },
    #[error("the checksum does not match the contents (the file is damaged)")]
    Checksum,
    #[error("run {run} has the class value {value}, not a colour class (0..={max})")]
    UnknownClass { run: usize, value: u8, max: usize },
    #[error("run {run} is empty")]
    EmptyRun { run: usize },
    #[error("the runs cover {actual} cells, the table has {expected}")]
    WrongCellCount { expected: usize, actual: usize },
}

/// A colour-table file that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum TableFileError {
    #[error("colour table {file}: cannot read it: {reason}")]
    Read { file: PathBuf, reason: std::io::Error },
    #[error("colour table {file}: cannot write it: {reason}")]
    Write { file: PathBuf, reason: std::io::Error },
    #[error("colour table {file}: refused: {reason}")]
    Corrupt { file: PathBuf, reason: TableFormatError },
}

/// The file's bytes for a table.
pub fn encode(table: &ColourTable) -> Vec<u8> {
    let bits = table.bits();
    let mut runs: Vec<(ColourClass, usize)> = Vec::new();
    for &class in table.cells() {
        match runs.last_mut() {
            Some((last, length)) if *last == class && *length < MAX_RUN => *length += 1,
            _ => runs.push((class, 1)),
        }
    }
    let mut bytes = Vec::with_capacity(HEADER + runs.len() * 4 + CHECKSUM);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&VERSION.to_le_bytes());
    bytes.extend_from_slice(&[bits.y, bits.u, bits.v, 0]);
    bytes.extend_from_slice(&(runs.len() as u32).to_le_bytes());
    for (class, length) in runs {
        let stored = (length - 1) as u32;
        bytes.push(class as u8);
        bytes.extend_from_slice(&stored.to_le_bytes()[..3]);
    }
    let checksum = Sha256::digest(&bytes);
    bytes.extend_from_slice(&checksum);
    bytes
}

/// The table in a file's bytes, or why they are not one.
pub fn decode(bytes: &[u8]) -> Result<ColourTable, TableFormatError> {
    if bytes.len() < HEADER + CHECKSUM {
        return Err(TableFormatError::TooShort(bytes.len()));
    }
    if &bytes[..8] != MAGIC {
        return Err(TableFormatError::BadMagic);
    }
    let version = u16::from_le_bytes([bytes[8], bytes[9]]);
    if version != VERSION {
        return Err(TableFormatError::UnsupportedVersion(version));
    }
    let bits = ChannelBits { y: bytes[10], u: bytes[11], v: bytes[12] };
    if !bits.is_valid() {
        return Err(TableFormatError::BadBits { y: bits.y, u: bits.u, v: bits.v });
    }
    let runs = u32::from_le_bytes([bytes[14], bytes[15], bytes[16], bytes[17]]) as usize;
    let expected = runs.checked_mul(4).and_then(|b| b.checked_add(HEADER + CHECKSUM)).unwrap_or(usize::MAX);
    if bytes.len() != expected {
        return Err(TableFormatError::WrongLength { runs, expected, actual: bytes.len() });
    }
    let (body, checksum) = bytes.split_at(bytes.len() - CHECKSUM);
    if Sha256::digest(body).as_slice() != checksum {
        return Err(TableFormatError::Checksum);
    }
    let total = bits.cells();
    let mut cells = Vec::with_capacity(total);
    for (run, chunk) in body[HEADER..].chunks_exact(4).enumerate() {
        let class = ColourClass::from_u8(chunk[0]).ok_or(TableFormatError::UnknownClass {
            run,
            value: chunk[0],
            max: ColourClass::ALL.len() - 1,
        })?;
        let length = u32::from_le_bytes([chunk[1], chunk[2], chunk[3], 0]) as usize + 1;
        if cells.len() + length > total {
            return Err(TableFormatError::WrongCellCount { expected: total, actual: cells.len() + length });
        }
        cells.resize(cells.len() + length, class);
    }
    if runs == 0 {
        return Err(TableFormatError::EmptyRun { run: 0 });
    }
    let actual = cells.len();
    ColourTable::from_cells(bits, cells).ok_or(TableFormatError::WrongCellCount { expected: total, actual })
}

/// Loads a table file (by the asset lookup: working directory, asset directory, built-in copy).
pub fn load(file: &Path) -> Result<ColourTable, TableFileError> {
    let bytes =
        crate::assets::read_bytes(file).map_err(|reason| TableFileError::Read { file: file.to_path_buf(), reason })?;
    decode(&bytes).map_err(|reason| TableFileError::Corrupt { file: file.to_path_buf(), reason })
}

/// Writes a table file.
pub fn save(table: &ColourTable, file: &Path) -> Result<(), TableFileError> {
    std::fs::write(file, encode(table)).map_err(|reason| TableFileError::Write { file: file.to_path_buf(), reason })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_survives_its_file_and_is_small() {
        let mut table = ColourTable::uniform(ChannelBits::STANDARD, ColourClass::Field).unwrap();
        for index in 1000..1200 {
            table.set(index, ColourClass::Orange);
        }
        let bytes = encode(&table);
        assert_eq!(bytes.len(), HEADER + 3 * 4 + CHECKSUM);
        assert_eq!(decode(&bytes).unwrap(), table);
    }

    #[test]
    fn damaged_bytes_are_refused_with_the_reason() {
        let table = ColourTable::uniform(ChannelBits::STANDARD, ColourClass::White).unwrap();
        let bytes = encode(&table);
        assert_eq!(decode(&bytes[..10]), Err(TableFormatError::TooShort(10)));
        let mut flipped = bytes.clone();
        flipped[HEADER] = 9;
        assert_eq!(decode(&flipped), Err(TableFormatError::Checksum));
        let mut truncated = bytes.clone();
        truncated.pop();
        assert!(matches!(decode(&truncated), Err(TableFormatError::WrongLength { .. })));
    }
}
