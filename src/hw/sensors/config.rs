//! `[hardware.sensors]`: how the drivers judge the sensor devices and filter the tilt.

use serde::{Deserialize, Serialize};

use crate::config::Validation;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorConfig {
    /// A device that has not answered this many reads in a row is silent (a fault).
    pub silent_after_reads: u32,
    /// A device whose answers came damaged (checksum) this many reads in a row is faulty.
    pub damaged_after_reads: u32,
    /// A cell whose value has not changed for this long (s) while another cell of the same
    /// module moved by `stuck_cell_change_mn` is stuck.
    pub stuck_cell_s: f64,
    /// How far (mN) another cell must have moved meanwhile for a still cell to count as stuck.
    pub stuck_cell_change_mn: u16,
    /// Time constant (s) with which the accelerometer's gravity direction corrects the tilt
    /// integrated from the gyro.
    pub tilt_filter_s: f64,
}

impl SensorConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("sensors.silent_after_reads", self.silent_after_reads, 1, 1000);
        v.range("sensors.damaged_after_reads", self.damaged_after_reads, 1, 1000);
        v.range("sensors.stuck_cell_s", self.stuck_cell_s, 0.1, 600.0);
        v.range("sensors.stuck_cell_change_mn", self.stuck_cell_change_mn, 1, 60_000);
        v.range("sensors.tilt_filter_s", self.tilt_filter_s, 0.01, 100.0);
    }
}
