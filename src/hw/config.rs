//! `[hardware]` configuration: servo bus, real-time loop, walk engine.

use serde::{Deserialize, Serialize};

use crate::config::Validation;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HardwareConfig {
    /// Serial baud rate of the Dynamixel bus.
    pub baud_rate: u32,
    /// Rate of the real-time loop, Hz.
    pub loop_rate_hz: u32,
}

impl HardwareConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("baud_rate", self.baud_rate, 9_600, 3_000_000);
        v.range("loop_rate_hz", self.loop_rate_hz, 10, 1_000);
    }
}
