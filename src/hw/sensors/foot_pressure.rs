//! The foot pressure module (protocol notes §3): four pressure cells under the sole and the
//! centre of pressure, read as 10 bytes from address 26.
//!
//! | address | size | field |
//! |---|---|---|
//! | 26, 28, 30, 32 | u16 | cells 1–4, millinewtons |
//! | 34 | u8 | centre of pressure along the foot, 0–254 (255: none) |
//! | 35 | u8 | centre of pressure across the foot, 0–254 (255: none) |
//!
//! Where the cells sit is this project's wiring: cells 1 and 2 under the toes, 3 and 4 under
//! the heel (the toes' share says whether a falling robot lands on its front or its back).

use serde::{Deserialize, Serialize};

use crate::hw::walk::FootPressure;

/// The right foot's module.
pub const RIGHT_FOOT_ID: u8 = 111;
/// The left foot's module.
pub const LEFT_FOOT_ID: u8 = 112;
/// The first cell's address.
pub const FIRST_ADDRESS: u8 = 26;
/// The bytes a cycle reads from [`FIRST_ADDRESS`].
pub const READ_LENGTH: usize = 10;
/// The centre-of-pressure value that means "no valid centre" (no load on the foot).
pub const NO_CENTRE: u8 = 255;
/// Cells per foot.
pub const CELLS: usize = 4;

/// One read of a foot module.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct FootReading {
    /// Cells 1–4, millinewtons.
    pub cells_mn: [u16; CELLS],
    /// Centre of pressure (along, across), 0–254 each; None when the module has none.
    pub centre: Option<(u8, u8)>,
}

impl FootReading {
    /// Decodes the 10 bytes read from address 26.
    pub fn decode(bytes: &[u8; READ_LENGTH]) -> FootReading {
        let word = |i: usize| u16::from_le_bytes([bytes[i], bytes[i + 1]]);
        let centre = match (bytes[8], bytes[9]) {
            (NO_CENTRE, _) | (_, NO_CENTRE) => None,
            (along, across) => Some((along, across)),
        };
        FootReading { cells_mn: [word(0), word(2), word(4), word(6)], centre }
    }

    /// The 10 bytes a module holds from address 26 for this reading.
    pub fn encode(&self) -> [u8; READ_LENGTH] {
        let mut bytes = [0u8; READ_LENGTH];
        for (slot, cell) in bytes.chunks_exact_mut(2).zip(self.cells_mn) {
            slot.copy_from_slice(&cell.to_le_bytes());
        }
        let (along, across) = self.centre.unwrap_or((NO_CENTRE, NO_CENTRE));
        bytes[8] = along;
        bytes[9] = across;
        bytes
    }

    /// The cells in newtons, toes and heel, leaving out the cells marked in `ignored` and
    /// scaling the rest up to stand for the whole foot (a dead cell does not make a foot light).
    pub fn pressure(&self, ignored: [bool; CELLS]) -> FootPressure {
        let alive = ignored.iter().filter(|&&i| !i).count();
        if alive == 0 {
            return FootPressure::default();
        }
        let scale = CELLS as f64 / alive as f64 / 1000.0;
        let cell = |i: usize| if ignored[i] { 0.0 } else { f64::from(self.cells_mn[i]) * scale };
        // A half with a cell left out counts its other cell twice.
        let half = |a: usize, b: usize| match (ignored[a], ignored[b]) {
            (true, true) => 0.0,
            (false, false) => cell(a) + cell(b),
            _ => 2.0 * (cell(a) + cell(b)),
        };
        let (front, back) = (half(0, 1), half(2, 3));
        let measured = front + back;
        if measured <= 0.0 {
            return FootPressure::default();
        }
        // Scaled to the total of the cells that work, split as the halves measure it.
        let total: f64 = (0..CELLS).map(cell).sum();
        FootPressure { front: total * front / measured, back: total * back / measured }
    }

    /// The summed cells, newtons.
    pub fn total_newtons(&self) -> f64 {
        self.cells_mn.iter().map(|&c| f64::from(c)).sum::<f64>() / 1000.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_documented_read_decodes_byte_exact() {
        // 1200, 800, 300, 0 mN; centre 127 along, 200 across.
        let bytes = [0xB0, 0x04, 0x20, 0x03, 0x2C, 0x01, 0x00, 0x00, 127, 200];
        let reading = FootReading::decode(&bytes);
        assert_eq!(reading, FootReading { cells_mn: [1200, 800, 300, 0], centre: Some((127, 200)) });
        assert_eq!(reading.encode(), bytes);
        let none =
            FootReading::decode(&[0; 8].iter().chain(&[255, 255]).copied().collect::<Vec<_>>().try_into().unwrap());
        assert_eq!(none.centre, None);
    }

    #[test]
    fn a_left_out_cell_is_made_up_by_the_others() {
        let reading = FootReading { cells_mn: [1000, 1000, 1000, 1000], centre: None };
        let whole = reading.pressure([false; 4]);
        assert!((whole.total() - 4.0).abs() < 1e-9 && (whole.front - 2.0).abs() < 1e-9);
        let dead = FootReading { cells_mn: [0, 1000, 1000, 1000], centre: None };
        let made_up = dead.pressure([true, false, false, false]);
        assert!((made_up.total() - 4.0).abs() < 1e-9, "{made_up:?}");
        assert!((made_up.front - 2.0).abs() < 1e-9, "{made_up:?}");
    }
}
