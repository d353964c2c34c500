//! The IMU sub-controller (protocol notes §3): a three-axis gyroscope and accelerometer, read
//! as 13 bytes from address 38. Readings are 10 bit with 512 as zero.
//!
//! | address | size | field |
//! |---|---|---|
//! | 38, 40, 42 | u16 | gyro Z, Y, X |
//! | 44, 46, 48 | u16 | accelerometer X, Y, Z |
//! | 50 | u8 | supply voltage, 0.1 V |
//!
//! Scale (the published code's): ±512 counts are ±1600 °/s for the gyro, ±4 g for the
//! accelerometer, so one count is 3.125 °/s or 1/128 g. Axes are the body frame of the
//! robot (x forwards, y left, z up); rates are right-handed about them (a positive Y rate
//! pitches the body forwards, a positive X rate rolls it to the right). At rest the
//! accelerometer reads the specific force: +1 g along z when upright.

use serde::{Deserialize, Serialize};

/// The IMU's id.
pub const IMU_ID: u8 = 200;
/// The gyro Z register, where a cycle's read starts.
pub const FIRST_ADDRESS: u8 = 38;
/// The bytes a cycle reads from [`FIRST_ADDRESS`] (gyro, accelerometer, voltage).
pub const READ_LENGTH: usize = 13;
/// The count that means zero.
pub const ZERO: u16 = 512;
/// The largest count (10 bit).
pub const COUNT_MAX: u16 = 1023;
/// Gyro scale, degrees per second per count.
pub const GYRO_DEGREES_PER_SECOND_PER_COUNT: f64 = 1600.0 / 512.0;
/// Accelerometer scale, g per count.
pub const ACCELERATION_G_PER_COUNT: f64 = 4.0 / 512.0;
/// Standard gravity (m/s²).
pub const GRAVITY: f64 = 9.80665;

/// Body-frame vector (x forwards, y left, z up).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct BodyVector {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

/// One read of the IMU, in counts as on the bus.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ImuReading {
    /// Gyro X, Y, Z counts.
    pub gyro: [u16; 3],
    /// Accelerometer X, Y, Z counts.
    pub acceleration: [u16; 3],
    /// Supply voltage, 0.1 V.
    pub voltage: u8,
}

impl Default for ImuReading {
    fn default() -> Self {
        ImuReading { gyro: [ZERO; 3], acceleration: [ZERO; 3], voltage: 0 }
    }
}

fn to_count(value: f64, per_count: f64) -> u16 {
    let counts = if value.is_finite() { (value / per_count).round() } else { 0.0 };
    (f64::from(ZERO) + counts).clamp(0.0, f64::from(COUNT_MAX)) as u16
}

fn from_count(count: u16, per_count: f64) -> f64 {
    (f64::from(count.min(COUNT_MAX)) - f64::from(ZERO)) * per_count
}

impl ImuReading {
    /// Decodes the 13 bytes read from address 38.
    pub fn decode(bytes: &[u8; READ_LENGTH]) -> ImuReading {
        let word = |i: usize| u16::from_le_bytes([bytes[i], bytes[i + 1]]);
        ImuReading { gyro: [word(4), word(2), word(0)], acceleration: [word(6), word(8), word(10)], voltage: bytes[12] }
    }

    /// The 13 bytes the IMU holds from address 38 for this reading.
    pub fn encode(&self) -> [u8; READ_LENGTH] {
        let mut bytes = [0u8; READ_LENGTH];
        let words = [
            self.gyro[2],
            self.gyro[1],
            self.gyro[0],
            self.acceleration[0],
            self.acceleration[1],
            self.acceleration[2],
        ];
        for (slot, word) in bytes.chunks_exact_mut(2).zip(words) {
            slot.copy_from_slice(&word.to_le_bytes());
        }
        bytes[12] = self.voltage;
        bytes
    }

    /// The counts for an angular rate (rad/s) and a specific force (m/s²), clamped to the range.
    pub fn from_physical(rate: BodyVector, acceleration: BodyVector, voltage: u8) -> ImuReading {
        let gyro = GYRO_DEGREES_PER_SECOND_PER_COUNT.to_radians();
        let accel = ACCELERATION_G_PER_COUNT * GRAVITY;
        ImuReading {
            gyro: [to_count(rate.x, gyro), to_count(rate.y, gyro), to_count(rate.z, gyro)],
            acceleration: [
                to_count(acceleration.x, accel),
                to_count(acceleration.y, accel),
                to_count(acceleration.z, accel),
            ],
            voltage,
        }
    }

    /// Angular rate, rad/s.
    pub fn angular_rate(&self) -> BodyVector {
        let per = GYRO_DEGREES_PER_SECOND_PER_COUNT.to_radians();
        BodyVector {
            x: from_count(self.gyro[0], per),
            y: from_count(self.gyro[1], per),
            z: from_count(self.gyro[2], per),
        }
    }

    /// Specific force, m/s².
    pub fn acceleration(&self) -> BodyVector {
        let per = ACCELERATION_G_PER_COUNT * GRAVITY;
        let a = self.acceleration;
        BodyVector { x: from_count(a[0], per), y: from_count(a[1], per), z: from_count(a[2], per) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_documented_read_decodes_byte_exact() {
        // Gyro Z 512 (0x0200), Y 544 (0x0220: +100 °/s), X 480 (0x01E0: −100 °/s);
        // accelerometer X 512, Y 512, Z 640 (0x0280: +1 g); 12.3 V.
        let bytes = [0x00, 0x02, 0x20, 0x02, 0xE0, 0x01, 0x00, 0x02, 0x00, 0x02, 0x80, 0x02, 123];
        let reading = ImuReading::decode(&bytes);
        assert_eq!(reading, ImuReading { gyro: [480, 544, 512], acceleration: [512, 512, 640], voltage: 123 });
        assert_eq!(reading.encode(), bytes);
        let rate = reading.angular_rate();
        assert!((rate.y.to_degrees() - 100.0).abs() < 1e-9 && (rate.x.to_degrees() + 100.0).abs() < 1e-9);
        assert!((reading.acceleration().z - GRAVITY).abs() < 1e-9);
    }

    #[test]
    fn physical_values_round_trip_within_a_count_and_clamp() {
        let rate = BodyVector { x: 0.5, y: -1.0, z: 0.0 };
        let force = BodyVector { x: 0.0, y: 0.0, z: GRAVITY };
        let reading = ImuReading::from_physical(rate, force, 120);
        assert!((reading.angular_rate().y + 1.0).abs() < GYRO_DEGREES_PER_SECOND_PER_COUNT.to_radians());
        assert_eq!(reading.acceleration[2], 640);
        let huge = ImuReading::from_physical(BodyVector { x: 1e9, y: -1e9, z: f64::NAN }, force, 0);
        assert_eq!(huge.gyro, [COUNT_MAX, 0, ZERO]);
    }
}
