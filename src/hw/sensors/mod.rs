//! The sensor devices on the servo bus (protocol notes §3) and their drivers: two foot pressure
//! modules (2009, 2010) and an IMU (2010, the gyroscope the thesis plans, R-EXT-4).
//!
//! * [`foot_pressure`], [`imu`]: the devices' registers and the byte-exact decode (and encode,
//!   for the emulated devices);
//! * [`spec`]: what a body profile declares (`[[sensor]]`: kind, id);
//! * [`driver`]: one READ per device every engine cycle, inside the engine's bus transaction,
//!   turned into the engine's [`crate::hw::walk::BodyInputs`];
//! * [`health`]: sensor faults (silent, damaged answers, a stuck cell), raised once each;
//! * [`tilt`]: the body's tilt from the gyro and the accelerometer;
//! * [`config`]: the `[hardware.sensors]` section;
//! * the emulated devices are [`crate::hw::bus::emulated_sensor`], on the emulated chain.

pub mod config;
pub mod driver;
pub mod foot_pressure;
pub mod health;
pub mod imu;
pub mod spec;
pub mod tilt;

pub use config::SensorConfig;
pub use driver::SensorDrivers;
pub use foot_pressure::FootReading;
pub use imu::{BodyVector, ImuReading};
pub use spec::{SensorKind, SensorSpec};
