//! Which sensor devices a body carries on its bus: declared in the body profile as
//! `[[sensor]]` entries (kind and bus id).

use serde::{Deserialize, Serialize};

/// A sensor device on the servo bus.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SensorKind {
    /// The right foot's pressure module.
    RightFoot,
    /// The left foot's pressure module.
    LeftFoot,
    /// The gyroscope and accelerometer sub-controller.
    Imu,
}

impl SensorKind {
    /// The id the device answers at, as shipped (protocol notes §3).
    pub fn standard_id(self) -> u8 {
        match self {
            SensorKind::RightFoot => super::foot_pressure::RIGHT_FOOT_ID,
            SensorKind::LeftFoot => super::foot_pressure::LEFT_FOOT_ID,
            SensorKind::Imu => super::imu::IMU_ID,
        }
    }

    /// The model number the device reports at address 0. This project's numbers for the
    /// emulated devices (the protocol notes give none): 0x7310 foot module, 0x7300 IMU.
    pub fn model_number(self) -> u16 {
        match self {
            SensorKind::RightFoot | SensorKind::LeftFoot => 0x7310,
            SensorKind::Imu => 0x7300,
        }
    }

    pub fn is_foot(self) -> bool {
        matches!(self, SensorKind::RightFoot | SensorKind::LeftFoot)
    }

    /// A short name for messages and tables.
    pub fn name(self) -> &'static str {
        match self {
            SensorKind::RightFoot => "right foot pressure",
            SensorKind::LeftFoot => "left foot pressure",
            SensorKind::Imu => "IMU",
        }
    }
}

/// One sensor device of a body profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorSpec {
    pub kind: SensorKind,
    /// Bus id, 0..=253.
    pub id: u8,
}
