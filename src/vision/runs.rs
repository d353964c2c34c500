//! Run-length encoding of colour runs along the scan lines of a subsampled grid.
//!
//! Vertical scan lines run from where rays rise `scan_start_elevation` above the horizon down to
//! the bottom of the image (the field, the ball and the feet of goals, poles and robots are below
//! the horizon; the tops of goals and poles a little above it); horizontal ones cross the whole
//! image every `row_spacing` rows. Only the samples on these lines are classified: about a
//! quarter of a 320×240 frame's pixels at the shipped spacing.

use super::blobs::is_object_class;
use super::colour_table::ColourTable;
use super::config::VisionConfig;
use super::geometry::FrameGeometry;
use crate::hw::camera::{ColourClass, YuyvImage};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// Down a column: `position` is the column, `start` and `end` rows.
    Vertical,
    /// Along a row: `position` is the row, `start` and `end` columns.
    Horizontal,
}

/// One run of samples of the same class: the first and the last sample's pixel coordinate along
/// its line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Run {
    pub class: ColourClass,
    pub line: u16,
    pub start: u16,
    pub end: u16,
}

/// One scan line and where its runs are.
#[derive(Debug, Clone, PartialEq)]
pub struct ScanLine {
    pub direction: Direction,
    /// The column of a vertical line, the row of a horizontal one.
    pub position: u16,
    /// The first and last sample's coordinate along the line.
    pub first: u16,
    pub last: u16,
    /// The indices of its runs in [`ScanRuns::runs`], in order along the line.
    pub runs: std::ops::Range<usize>,
}

/// Every run of one frame.
#[derive(Debug, Clone, Default)]
pub struct ScanRuns {
    pub runs: Vec<Run>,
    pub lines: Vec<ScanLine>,
    /// Vertical lines are `lines[..vertical_lines]`, horizontal ones follow.
    pub vertical_lines: usize,
    /// Column spacing of the vertical lines, row spacing of the horizontal ones, sample step.
    pub column_spacing: u16,
    pub row_spacing: u16,
    pub step: u16,
    /// Samples classified (the work done).
    pub samples: usize,
}

/// Reads the pixel at (x, y) straight from the YUYV bytes and classifies it.
#[inline]
pub fn classify_at(table: &ColourTable, bytes: &[u8], width: usize, x: usize, y: usize) -> ColourClass {
    let at = (y * width + (x & !1)) * 2;
    match bytes.get(at..at + 4) {
        Some(quad) => table.classify(quad[(x & 1) * 2], quad[1], quad[3]),
        None => ColourClass::Unknown,
    }
}

impl ScanRuns {
    /// Segments one image (its size must be the lens's; the caller checks).
    pub fn scan(image: &YuyvImage, table: &ColourTable, geometry: &FrameGeometry, config: &VisionConfig) -> ScanRuns {
        let (width, height) = (image.width(), image.height());
        let step = config.sample_step.max(1);
        let mut result = ScanRuns {
            column_spacing: config.column_spacing as u16,
            row_spacing: config.row_spacing as u16,
            step: step as u16,
            ..ScanRuns::default()
        };
        let bytes = image.bytes();
        let stride = width as usize;
        let spacing = config.column_spacing.max(1);
        let mut x = spacing / 2;
        while x < width {
            let top = geometry.first_row_below(f64::from(x) + 0.5, config.scan_start_elevation);
            // Align the first sample to the step so neighbouring lines sample the same rows.
            let first = top.div_ceil(step) * step;
            if first < height {
                let samples = (first..height)
                    .step_by(step as usize)
                    .map(|y| (y, classify_at(table, bytes, stride, x as usize, y as usize)));
                result.push_line(Direction::Vertical, x as u16, samples, config.absorb_single_samples);
            }
            x += spacing;
        }
        result.vertical_lines = result.lines.len();
        let spacing = config.row_spacing.max(1);
        let mut y = spacing / 2;
        while y < height {
            let samples = (0..width)
                .step_by(step as usize)
                .map(|x| (x, classify_at(table, bytes, stride, x as usize, y as usize)));
            result.push_line(Direction::Horizontal, y as u16, samples, config.absorb_single_samples);
            y += spacing;
        }
        result
    }

    fn push_line(
        &mut self,
        direction: Direction,
        position: u16,
        samples: impl Iterator<Item = (u32, ColourClass)>,
        absorb: bool,
    ) {
        let line = self.lines.len() as u16;
        let begin = self.runs.len();
        let mut first = None;
        let mut last = 0u16;
        for (at, class) in samples {
            let at = at as u16;
            first.get_or_insert(at);
            last = at;
            self.samples += 1;
            let count = self.runs.len() - begin;
            match self.runs.last_mut() {
                Some(run) if count > 0 && run.class == class => run.end = at,
                _ => {
                    // A single sample between two runs of this class is noise inside one run:
                    // inside an object, or an unclassified one anywhere. A single white or
                    // coloured sample on green is a thin line or a far object and stays.
                    if absorb && count >= 2 {
                        let single = self.runs[self.runs.len() - 1];
                        let before = self.runs[self.runs.len() - 2];
                        let noise = is_object_class(class) || single.class == ColourClass::Unknown;
                        if single.start == single.end && before.class == class && noise {
                            self.runs.pop();
                            if let Some(run) = self.runs.last_mut() {
                                run.end = at;
                            }
                            continue;
                        }
                    }
                    self.runs.push(Run { class, line, start: at, end: at });
                }
            }
        }
        if let Some(first) = first {
            self.lines.push(ScanLine { direction, position, first, last, runs: begin..self.runs.len() });
        } else {
            self.runs.truncate(begin);
        }
    }

    pub fn line_of(&self, run: &Run) -> &ScanLine {
        &self.lines[usize::from(run.line)]
    }

    /// The run before (`-1`) or after (`+1`) run `index` on its line.
    pub fn neighbour(&self, index: usize, after: bool) -> Option<&Run> {
        let line = self.line_of(self.runs.get(index)?);
        let other = if after { index.checked_add(1)? } else { index.checked_sub(1)? };
        line.runs.contains(&other).then(|| &self.runs[other])
    }

    pub fn vertical(&self) -> &[ScanLine] {
        &self.lines[..self.vertical_lines]
    }

    pub fn horizontal(&self) -> &[ScanLine] {
        &self.lines[self.vertical_lines..]
    }
}
