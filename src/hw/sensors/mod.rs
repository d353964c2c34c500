//! The sensor devices on the servo bus (protocol notes §3) and their drivers: two foot pressure
//! modules (2009, 2010) and an IMU (2010, the gyroscope the thesis plans, R-EXT-4).
//!
//! * [`foot_pressure`], [`imu`]: the devices' registers and the byte-exact decode (and encode,
//!   for the emulated devices);
//! * [`spec`]: what a body profile declares (`[[sensor]]`: kind, id);
//! * the emulated devices are [`crate::hw::bus::emulated_sensor`], on the emulated chain.

pub mod foot_pressure;
pub mod imu;
pub mod spec;

pub use foot_pressure::FootReading;
pub use imu::{BodyVector, ImuReading};
pub use spec::{SensorKind, SensorSpec};
