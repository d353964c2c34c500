//! Blobs: runs of one object colour connected across neighbouring scan lines (vertical runs on
//! neighbouring columns that overlap, horizontal runs on neighbouring rows, and a horizontal run
//! crossing a vertical one), joined by a union-find.

use super::runs::{Direction, Run, ScanRuns};
use crate::hw::camera::ColourClass;

/// The classes that form objects (the field's green and the white lines are read from the runs).
pub fn is_object_class(class: ColourClass) -> bool {
    matches!(
        class,
        ColourClass::Orange
            | ColourClass::Yellow
            | ColourClass::Blue
            | ColourClass::Dark
            | ColourClass::Cyan
            | ColourClass::Magenta
    )
}

/// One connected region of one colour.
#[derive(Debug, Clone, PartialEq)]
pub struct Blob {
    pub class: ColourClass,
    /// Its runs (indices into [`ScanRuns::runs`]), in the order of the runs.
    pub runs: Vec<usize>,
    /// Bounding box in pixels (inclusive).
    pub min_x: u16,
    pub max_x: u16,
    pub min_y: u16,
    pub max_y: u16,
    /// Samples of its vertical runs, and of all its runs.
    pub vertical_samples: u32,
    pub samples: u32,
}

impl Blob {
    pub fn width(&self) -> u16 {
        self.max_x - self.min_x + 1
    }

    pub fn height(&self) -> u16 {
        self.max_y - self.min_y + 1
    }

    pub fn centre(&self) -> (f64, f64) {
        (
            (f64::from(self.min_x) + f64::from(self.max_x) + 1.0) / 2.0,
            (f64::from(self.min_y) + f64::from(self.max_y) + 1.0) / 2.0,
        )
    }

    /// The boxes of two blobs are within `margin` pixels of each other.
    pub fn near(&self, other: &Blob, margin: u16) -> bool {
        self.min_x <= other.max_x.saturating_add(margin)
            && other.min_x <= self.max_x.saturating_add(margin)
            && self.min_y <= other.max_y.saturating_add(margin)
            && other.min_y <= self.max_y.saturating_add(margin)
    }
}

struct UnionFind(Vec<u32>);

impl UnionFind {
    fn find(&mut self, mut a: usize) -> usize {
        while self.0[a] as usize != a {
            let parent = self.0[a] as usize;
            self.0[a] = self.0[parent];
            a = parent;
        }
        a
    }

    fn union(&mut self, a: usize, b: usize) {
        let (a, b) = (self.find(a), self.find(b));
        if a != b {
            // The smaller index is the root: blob order follows the runs, whatever the order of unions.
            let (low, high) = if a < b { (a, b) } else { (b, a) };
            self.0[high] = low as u32;
        }
    }
}

fn overlaps(a: &Run, b: &Run, slack: u16) -> bool {
    a.class == b.class && a.start <= b.end.saturating_add(slack) && b.start <= a.end.saturating_add(slack)
}

/// Joins the runs of neighbouring lines in `lines` (one direction).
fn join_neighbours(scan: &ScanRuns, lines: std::ops::Range<usize>, slack: u16, sets: &mut UnionFind) {
    for pair in lines.collect::<Vec<_>>().windows(2) {
        let (a, b) = (&scan.lines[pair[0]], &scan.lines[pair[1]]);
        let (mut i, mut j) = (a.runs.start, b.runs.start);
        while i < a.runs.end && j < b.runs.end {
            let (ra, rb) = (&scan.runs[i], &scan.runs[j]);
            if is_object_class(ra.class) && overlaps(ra, rb, slack) {
                sets.union(i, j);
            }
            if ra.end <= rb.end {
                i += 1;
            } else {
                j += 1;
            }
        }
    }
}

/// The blobs of one frame's runs, in the order of their first run.
pub fn find_blobs(scan: &ScanRuns) -> Vec<Blob> {
    let mut sets = UnionFind((0..scan.runs.len() as u32).collect());
    join_neighbours(scan, 0..scan.vertical_lines, scan.step, &mut sets);
    join_neighbours(scan, scan.vertical_lines..scan.lines.len(), scan.step, &mut sets);
    // Horizontal runs crossing vertical lines.
    let columns: Vec<(u16, std::ops::Range<usize>)> =
        scan.vertical().iter().map(|line| (line.position, line.runs.clone())).collect();
    for line in scan.horizontal() {
        let row = line.position;
        for index in line.runs.clone() {
            let run = scan.runs[index];
            if !is_object_class(run.class) {
                continue;
            }
            let from = columns.partition_point(|(x, _)| *x < run.start);
            for (x, runs) in &columns[from..] {
                if *x > run.end {
                    break;
                }
                let found = runs.clone().find(|&k| scan.runs[k].start <= row && row <= scan.runs[k].end);
                if let Some(k) = found {
                    if scan.runs[k].class == run.class {
                        sets.union(index, k);
                    }
                }
            }
        }
    }
    let mut blob_of_root: Vec<Option<u32>> = vec![None; scan.runs.len()];
    let mut blobs: Vec<Blob> = Vec::new();
    for (index, run) in scan.runs.iter().enumerate() {
        if !is_object_class(run.class) {
            continue;
        }
        let root = sets.find(index);
        let line = scan.line_of(run);
        let (x0, x1, y0, y1) = match line.direction {
            Direction::Vertical => (line.position, line.position, run.start, run.end),
            Direction::Horizontal => (run.start, run.end, line.position, line.position),
        };
        let samples = u32::from((run.end - run.start) / scan.step.max(1) + 1);
        let vertical = if line.direction == Direction::Vertical { samples } else { 0 };
        match blob_of_root[root] {
            Some(b) => {
                let blob = &mut blobs[b as usize];
                blob.runs.push(index);
                blob.min_x = blob.min_x.min(x0);
                blob.max_x = blob.max_x.max(x1);
                blob.min_y = blob.min_y.min(y0);
                blob.max_y = blob.max_y.max(y1);
                blob.samples += samples;
                blob.vertical_samples += vertical;
            }
            None => {
                blob_of_root[root] = Some(blobs.len() as u32);
                blobs.push(Blob {
                    class: run.class,
                    runs: vec![index],
                    min_x: x0,
                    max_x: x1,
                    min_y: y0,
                    max_y: y1,
                    vertical_samples: vertical,
                    samples,
                });
            }
        }
    }
    blobs
}
