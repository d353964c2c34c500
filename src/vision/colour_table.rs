//! The colour table: a lookup from a pixel's YUV to its colour class, the classic approach for a
//! colour-coded field (one memory access per classified pixel, no arithmetic on colours).
//!
//! Each channel keeps its top `bits` bits (6 per channel: 64³ cells, 256 KiB); the cell index is
//! Y, then U, then V, most significant first.

use crate::hw::camera::{ColourClass, Yuv};

/// How many bits of each channel (Y, U, V) index the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChannelBits {
    pub y: u8,
    pub u: u8,
    pub v: u8,
}

impl ChannelBits {
    /// 6 bits per channel: fine enough to separate the field's colours, small enough for a cache.
    pub const STANDARD: ChannelBits = ChannelBits { y: 6, u: 6, v: 6 };

    /// Every channel has 1..=8 bits.
    pub fn is_valid(self) -> bool {
        [self.y, self.u, self.v].iter().all(|bits| (1..=8).contains(bits))
    }

    /// Cells of a table with these bits.
    pub fn cells(self) -> usize {
        1usize << (u32::from(self.y) + u32::from(self.u) + u32::from(self.v))
    }
}

/// A YUV → colour class lookup.
#[derive(Clone, PartialEq, Eq)]
pub struct ColourTable {
    bits: ChannelBits,
    cells: Vec<ColourClass>,
}

impl std::fmt::Debug for ColourTable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ColourTable({}/{}/{} bits)", self.bits.y, self.bits.u, self.bits.v)
    }
}

impl ColourTable {
    /// A table that classifies everything as `class`. None when `bits` is not a valid choice.
    pub fn uniform(bits: ChannelBits, class: ColourClass) -> Option<ColourTable> {
        bits.is_valid().then(|| ColourTable { bits, cells: vec![class; bits.cells()] })
    }

    /// A table of 6 bits per channel that classifies everything as `class`.
    pub fn standard(class: ColourClass) -> ColourTable {
        let bits = ChannelBits::STANDARD;
        ColourTable { bits, cells: vec![class; bits.cells()] }
    }

    /// A table from its cells (as many as `bits` asks for).
    pub fn from_cells(bits: ChannelBits, cells: Vec<ColourClass>) -> Option<ColourTable> {
        (bits.is_valid() && cells.len() == bits.cells()).then_some(ColourTable { bits, cells })
    }

    pub fn bits(&self) -> ChannelBits {
        self.bits
    }

    pub fn cells(&self) -> &[ColourClass] {
        &self.cells
    }

    /// The cell a colour falls into.
    #[inline]
    pub fn index(&self, y: u8, u: u8, v: u8) -> usize {
        let ChannelBits { y: by, u: bu, v: bv } = self.bits;
        let y = usize::from(y >> (8 - by));
        let u = usize::from(u >> (8 - bu));
        let v = usize::from(v >> (8 - bv));
        (y << (bu + bv)) | (u << bv) | v
    }

    /// The centre colour of a cell (for tables built from rules).
    pub fn cell_centre(&self, index: usize) -> Yuv {
        let ChannelBits { y: by, u: bu, v: bv } = self.bits;
        let channel = |value: usize, bits: u8| {
            let width = 1usize << (8 - bits);
            (value * width + width / 2).min(255) as u8
        };
        let v = index & ((1 << bv) - 1);
        let u = (index >> bv) & ((1 << bu) - 1);
        let y = index >> (bu + bv);
        Yuv { y: channel(y, by), u: channel(u, bu), v: channel(v, bv) }
    }

    /// The colour class of one pixel.
    #[inline]
    pub fn classify(&self, y: u8, u: u8, v: u8) -> ColourClass {
        // The index is below `cells()` by construction of the shifts.
        self.cells.get(self.index(y, u, v)).copied().unwrap_or_default()
    }

    pub fn classify_yuv(&self, colour: Yuv) -> ColourClass {
        self.classify(colour.y, colour.u, colour.v)
    }

    /// Sets one cell.
    pub fn set(&mut self, index: usize, class: ColourClass) {
        if let Some(cell) = self.cells.get_mut(index) {
            *cell = class;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neighbouring_colours_share_a_cell_and_the_centre_is_inside_it() {
        let mut table = ColourTable::uniform(ChannelBits::STANDARD, ColourClass::Field).unwrap();
        let index = table.index(200, 60, 220);
        table.set(index, ColourClass::Orange);
        assert_eq!(table.classify(203, 61, 223), ColourClass::Orange);
        assert_eq!(table.classify(196, 60, 220), ColourClass::Field);
        assert_eq!(
            table.index(table.cell_centre(index).y, table.cell_centre(index).u, table.cell_centre(index).v),
            index
        );
        assert_eq!(table.cells().len(), 1 << 18);
        assert!(ColourTable::uniform(ChannelBits { y: 0, u: 6, v: 6 }, ColourClass::Field).is_none());
    }
}
