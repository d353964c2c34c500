//! One emulated sensor device on the bus (protocol notes §3): a foot pressure module or the
//! IMU, with a protocol 1.0 control table that answers PING, READ and WRITE like the servos.
//!
//! The table: 0 model number (u16), 2 firmware, 3 id, 4 baud, 5 return delay, 16 status
//! return level; a foot module's cells at 26..=35, the IMU's power at 24, its gyro and
//! accelerometer at 38..=49 and its voltage at 50. Writable: id, baud, return delay, status
//! return level, the IMU's power and the LED (25); any other write is refused with the range
//! bit. The physical readings are set from outside ([`EmulatedSensor::set_foot`],
//! [`EmulatedSensor::set_imu`]): the simulator's body, or a test.

use crate::hw::dynamixel::ErrorBits;
use crate::hw::sensors::{foot_pressure, imu, FootReading, ImuReading, SensorKind};
use crate::hw::servo::control_table::address;

use super::emulated_servo::FaultMode;

/// Addresses 0..SENSOR_TABLE_LENGTH exist.
pub const SENSOR_TABLE_LENGTH: usize = 51;

/// A sensor device of the emulated chain.
#[derive(Debug, Clone)]
pub struct EmulatedSensor {
    kind: SensorKind,
    table: [u8; SENSOR_TABLE_LENGTH],
    fault: Option<FaultMode>,
}

fn factory(kind: SensorKind, id: u8) -> [u8; SENSOR_TABLE_LENGTH] {
    let mut table = [0u8; SENSOR_TABLE_LENGTH];
    table[0..2].copy_from_slice(&kind.model_number().to_le_bytes());
    table[usize::from(address::FIRMWARE_VERSION)] = 1;
    table[usize::from(address::ID)] = id;
    table[usize::from(address::BAUD_RATE)] = 1;
    table[usize::from(address::RETURN_DELAY_TIME)] = 0;
    table[usize::from(address::STATUS_RETURN_LEVEL)] = 2;
    match kind {
        SensorKind::Imu => {
            table[24] = 1;
            let start = usize::from(imu::FIRST_ADDRESS);
            table[start..start + imu::READ_LENGTH]
                .copy_from_slice(&ImuReading { voltage: 120, ..ImuReading::default() }.encode());
        }
        SensorKind::RightFoot | SensorKind::LeftFoot => {
            let start = usize::from(foot_pressure::FIRST_ADDRESS);
            table[start..start + foot_pressure::READ_LENGTH].copy_from_slice(&FootReading::default().encode());
        }
    }
    table
}

impl EmulatedSensor {
    /// A device as shipped, answering at `id`.
    pub fn new(kind: SensorKind, id: u8) -> Self {
        EmulatedSensor { kind, table: factory(kind, id), fault: None }
    }

    pub fn kind(&self) -> SensorKind {
        self.kind
    }
    pub fn id(&self) -> u8 {
        self.table[usize::from(address::ID)]
    }
    pub fn fault(&self) -> Option<FaultMode> {
        self.fault
    }
    pub fn status_return_level(&self) -> u8 {
        self.table[usize::from(address::STATUS_RETURN_LEVEL)]
    }
    /// A sensor has no overload or temperature: only injected faults set no bits here.
    pub fn persistent_errors(&self) -> ErrorBits {
        match self.fault {
            Some(FaultMode::InputVoltage) => ErrorBits(ErrorBits::INPUT_VOLTAGE),
            _ => ErrorBits::NONE,
        }
    }

    pub(crate) fn set_fault(&mut self, fault: Option<FaultMode>) {
        self.fault = fault;
    }

    /// The foot module's cells and centre of pressure (ignored by the IMU).
    pub fn set_foot(&mut self, reading: FootReading) {
        if self.kind.is_foot() {
            let start = usize::from(foot_pressure::FIRST_ADDRESS);
            self.table[start..start + foot_pressure::READ_LENGTH].copy_from_slice(&reading.encode());
        }
    }

    /// The IMU's gyro, accelerometer and voltage (ignored by a foot module).
    pub fn set_imu(&mut self, reading: ImuReading) {
        if self.kind == SensorKind::Imu {
            let start = usize::from(imu::FIRST_ADDRESS);
            self.table[start..start + imu::READ_LENGTH].copy_from_slice(&reading.encode());
        }
    }

    /// The foot module's present reading.
    pub fn foot(&self) -> FootReading {
        let start = usize::from(foot_pressure::FIRST_ADDRESS);
        let mut bytes = [0u8; foot_pressure::READ_LENGTH];
        bytes.copy_from_slice(&self.table[start..start + foot_pressure::READ_LENGTH]);
        FootReading::decode(&bytes)
    }

    pub(crate) fn read(&self, address: u8, length: u8) -> Result<&[u8], ErrorBits> {
        let start = usize::from(address);
        let end = start + usize::from(length);
        if length == 0 || end > SENSOR_TABLE_LENGTH {
            return Err(ErrorBits(ErrorBits::RANGE));
        }
        self.table.get(start..end).ok_or(ErrorBits(ErrorBits::RANGE))
    }

    fn writable(&self, address: usize) -> Option<(u8, u8)> {
        let a = u8::try_from(address).ok()?;
        match a {
            address::ID => Some((0, 253)),
            address::BAUD_RATE | address::RETURN_DELAY_TIME => Some((0, 254)),
            address::STATUS_RETURN_LEVEL => Some((0, 2)),
            address::LED => Some((0, 1)),
            24 if self.kind == SensorKind::Imu => Some((0, 1)),
            _ => None,
        }
    }

    /// WRITE: applied whole or not at all.
    pub(crate) fn write(&mut self, address: u8, data: &[u8]) -> Result<(), ErrorBits> {
        let start = usize::from(address);
        if data.is_empty() {
            return Err(ErrorBits(ErrorBits::RANGE));
        }
        for (offset, &value) in data.iter().enumerate() {
            match self.writable(start + offset) {
                Some((low, high)) if (low..=high).contains(&value) => {}
                _ => return Err(ErrorBits(ErrorBits::RANGE)),
            }
        }
        if let Some(target) = self.table.get_mut(start..start + data.len()) {
            target.copy_from_slice(data);
        }
        Ok(())
    }

    /// RESET: factory table at id 1, readings kept.
    pub(crate) fn reset(&mut self) {
        let readings = self.table;
        self.table = factory(self.kind, 1);
        self.table[24..].copy_from_slice(&readings[24..]);
    }
}
