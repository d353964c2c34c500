//! Colour calibration: a colour table from labelled frames. Each labelled pixel votes for its
//! class in the cell its colour falls into; a cell takes the class with most votes. Cells no
//! pixel fell into take the class of the nearest voted cell within `fill_radius` cells (colours
//! close to seen ones: sensor noise, a slightly different light), the rest stay unknown.

use std::collections::VecDeque;

use super::colour_table::{ChannelBits, ColourTable};
use super::labelled_frame::LabelledFrame;
use crate::hw::camera::ColourClass;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibrationParams {
    /// Votes a cell needs to take a class.
    pub min_votes: u32,
    /// How far (cells, steps along one channel) a class spreads into cells without votes.
    pub fill_radius: u32,
}

impl Default for CalibrationParams {
    fn default() -> Self {
        CalibrationParams { min_votes: 1, fill_radius: 3 }
    }
}

/// What a calibration saw.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CalibrationSummary {
    pub labelled_pixels: u64,
    /// Cells that got a class from votes, and from the fill.
    pub voted_cells: usize,
    pub filled_cells: usize,
    /// Labelled pixels the finished table classifies as labelled, per class value.
    pub agreement: f64,
}

const CLASSES: usize = ColourClass::ALL.len();

/// The table of these frames.
pub fn calibrate(frames: &[LabelledFrame], params: CalibrationParams) -> (ColourTable, CalibrationSummary) {
    let mut table = ColourTable::standard(ColourClass::Unknown);
    let bits = ChannelBits::STANDARD;
    let mut votes = vec![[0u32; CLASSES]; bits.cells()];
    let mut summary = CalibrationSummary::default();
    for frame in frames {
        let width = frame.image.width();
        for (pixel, label) in frame.labels.iter().enumerate() {
            let Some(class) = label else { continue };
            let (x, y) = (pixel as u32 % width, pixel as u32 / width);
            let Some(colour) = frame.image.pixel(x, y) else { continue };
            votes[table.index(colour.y, colour.u, colour.v)][*class as usize] += 1;
            summary.labelled_pixels += 1;
        }
    }
    let mut assigned = vec![false; bits.cells()];
    let mut queue = VecDeque::new();
    for (index, cell) in votes.iter().enumerate() {
        let total: u32 = cell.iter().sum();
        if total < params.min_votes.max(1) {
            continue;
        }
        // Most votes wins; a tie goes to the lower class value (the same table every time).
        let mut best = 0;
        for class in 1..CLASSES {
            if cell[class] > cell[best] {
                best = class;
            }
        }
        table.set(index, ColourClass::ALL[best]);
        assigned[index] = true;
        summary.voted_cells += 1;
        queue.push_back((index, 0u32));
    }
    // Breadth first from every voted cell at once: each empty cell takes the class of a nearest one.
    let (by, bu, bv) = (u32::from(bits.y), u32::from(bits.u), u32::from(bits.v));
    while let Some((index, distance)) = queue.pop_front() {
        if distance >= params.fill_radius {
            continue;
        }
        let class = table.cells()[index];
        let (y, u, v) = (index >> (bu + bv), (index >> bv) & ((1 << bu) - 1), index & ((1 << bv) - 1));
        let limits = [(y, 1usize << by, bu + bv), (u, 1usize << bu, bv), (v, 1usize << bv, 0)];
        for (value, size, shift) in limits {
            for neighbour_value in [value.wrapping_sub(1), value + 1] {
                if neighbour_value >= size {
                    continue;
                }
                let neighbour = index - (value << shift) + (neighbour_value << shift);
                if !assigned[neighbour] {
                    assigned[neighbour] = true;
                    table.set(neighbour, class);
                    summary.filled_cells += 1;
                    queue.push_back((neighbour, distance + 1));
                }
            }
        }
    }
    let mut agree = 0u64;
    for frame in frames {
        let width = frame.image.width();
        for (pixel, label) in frame.labels.iter().enumerate() {
            let Some(class) = label else { continue };
            if frame.image.pixel(pixel as u32 % width, pixel as u32 / width).map(|c| table.classify_yuv(c))
                == Some(*class)
            {
                agree += 1;
            }
        }
    }
    summary.agreement = if summary.labelled_pixels > 0 { agree as f64 / summary.labelled_pixels as f64 } else { 0.0 };
    (table, summary)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::camera::{HeadJoints, Yuv, YuyvImage};

    #[test]
    fn labelled_colours_and_their_neighbours_get_the_label() {
        let mut image = YuyvImage::filled(4, 2, Yuv { y: 100, u: 90, v: 80 }).unwrap();
        image.set_pair(0, 1, 180, 180, 60, 200);
        let labels = vec![
            Some(ColourClass::Field),
            Some(ColourClass::Field),
            Some(ColourClass::Field),
            None,
            Some(ColourClass::Orange),
            Some(ColourClass::Orange),
            Some(ColourClass::Field),
            Some(ColourClass::Field),
        ];
        let frame = LabelledFrame::new(image, HeadJoints::default(), labels).unwrap();
        let (table, summary) = calibrate(&[frame], CalibrationParams::default());
        assert_eq!(table.classify(180, 60, 200), ColourClass::Orange);
        assert_eq!(table.classify(186, 58, 204), ColourClass::Orange);
        assert_eq!(table.classify(100, 90, 80), ColourClass::Field);
        assert_eq!(table.classify(20, 200, 20), ColourClass::Unknown);
        assert_eq!(summary.labelled_pixels, 7);
        assert!((summary.agreement - 1.0).abs() < 1e-12);
    }
}
