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
    /// This robot's offset file (R-MOT-2, `configs/offsets/…`); empty: no offsets.
    pub offsets: String,
    /// `[hardware.servo_bus]`: response timeout, retries, status return level, return delay.
    pub servo_bus: crate::hw::bus::ServoBusConfig,
    /// `[hardware.walk]`: central filter, gait and leg geometry per generation.
    pub walk: crate::hw::walk::WalkConfig,
    /// `[hardware.head]`: head limits and centerBall.
    pub head: crate::hw::walk::HeadConfig,
    /// `[hardware.fall]`: fall detection and the standing check.
    pub fall: crate::hw::walk::FallConfig,
    /// `[hardware.motion]`: motion files and the raise-arms test.
    pub motion: crate::hw::motion::MotionConfig,
    /// `[hardware.realtime]`: the real-time thread.
    pub realtime: crate::hw::realtime::RealtimeConfig,
    /// `[hardware.sensors]`: the sensor devices' drivers.
    pub sensors: crate::hw::sensors::SensorConfig,
}

impl HardwareConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("baud_rate", self.baud_rate, 9_600, 3_000_000);
        v.range("loop_rate_hz", self.loop_rate_hz, 10, 1_000);
        self.servo_bus.validate(v);
        self.walk.validate(v);
        self.head.validate(v);
        self.fall.validate(v);
        self.motion.validate(v);
        self.realtime.validate(v);
        self.sensors.validate(v);
    }
}
