//! Sensor faults: a device that stops answering, answers damaged, or a foot cell that sticks.
//! Each fault is raised once, when it starts; a device that answers cleanly again is healthy
//! again (its fault can be raised anew).

use super::config::SensorConfig;
use super::foot_pressure::CELLS;
use crate::hw::bus::BusError;
use crate::vocabulary::body::SensorFaultKind;

/// The answers of one device, read by read.
#[derive(Debug, Clone, Copy, Default)]
pub struct DeviceHealth {
    silent_reads: u32,
    damaged_reads: u32,
    fault: Option<SensorFaultKind>,
}

impl DeviceHealth {
    /// The outcome of this cycle's read; Some(kind) when a fault starts now.
    pub fn observe(&mut self, config: &SensorConfig, outcome: Result<(), BusError>) -> Option<SensorFaultKind> {
        match outcome {
            Ok(()) => {
                self.silent_reads = 0;
                self.damaged_reads = 0;
                // A stuck cell is the cell's own matter, cleared by [`StuckCells`].
                if !matches!(self.fault, Some(SensorFaultKind::StuckCell { .. })) {
                    self.fault = None;
                }
                None
            }
            Err(BusError::Checksum { .. } | BusError::Malformed { .. }) => {
                self.damaged_reads += 1;
                self.raise(self.damaged_reads >= config.damaged_after_reads, SensorFaultKind::BadChecksum)
            }
            Err(_) => {
                self.silent_reads += 1;
                self.raise(self.silent_reads >= config.silent_after_reads, SensorFaultKind::NoAnswer)
            }
        }
    }

    fn raise(&mut self, now: bool, kind: SensorFaultKind) -> Option<SensorFaultKind> {
        if !now || self.fault == Some(kind) {
            return None;
        }
        self.fault = Some(kind);
        Some(kind)
    }

    /// The device answers: its readings are fresh (it may still have a stuck cell).
    pub fn answering(&self) -> bool {
        !matches!(self.fault, Some(SensorFaultKind::NoAnswer | SensorFaultKind::BadChecksum))
    }

    pub fn fault(&self) -> Option<SensorFaultKind> {
        self.fault
    }

    /// A stuck cell found by [`StuckCells`]: raised once.
    pub fn stuck(&mut self, cell: u8) -> Option<SensorFaultKind> {
        self.raise(true, SensorFaultKind::StuckCell { cell })
    }
}

/// For each cell of a foot module: how long its value has not changed, and how far the other
/// cells moved meanwhile. A cell that never changes while the others do is stuck (or dead).
#[derive(Debug, Clone, Copy, Default)]
pub struct StuckCells {
    last: [u16; CELLS],
    still_for: [f64; CELLS],
    /// Largest change of any other cell since this one last changed (mN).
    others_moved: [u16; CELLS],
    stuck: [bool; CELLS],
    started: bool,
}

impl StuckCells {
    /// One reading; returns the cell that became stuck now, if one.
    pub fn observe(&mut self, config: &SensorConfig, cells: [u16; CELLS], dt: f64) -> Option<usize> {
        if !self.started {
            self.started = true;
            self.last = cells;
            return None;
        }
        let change: [u16; CELLS] = std::array::from_fn(|i| cells[i].abs_diff(self.last[i]));
        let mut newly = None;
        for cell in 0..CELLS {
            if change[cell] != 0 {
                self.still_for[cell] = 0.0;
                self.others_moved[cell] = 0;
                self.stuck[cell] = false;
                continue;
            }
            self.still_for[cell] += dt.max(0.0);
            let moved = (0..CELLS).filter(|&o| o != cell).map(|o| change[o]).max().unwrap_or(0);
            self.others_moved[cell] = self.others_moved[cell].saturating_add(moved);
            let stuck =
                self.still_for[cell] >= config.stuck_cell_s && self.others_moved[cell] >= config.stuck_cell_change_mn;
            if stuck && !self.stuck[cell] {
                self.stuck[cell] = true;
                newly = newly.or(Some(cell));
            }
        }
        self.last = cells;
        newly
    }

    /// The cells to leave out of the foot's pressure.
    pub fn stuck(&self) -> [bool; CELLS] {
        self.stuck
    }
}
