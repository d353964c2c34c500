//! The sensor devices on the servo bus (protocol notes §3): foot pressure modules (ids 111,
//! 112) and the IMU (id 200), byte-exact on the line of the emulated chain (and so of
//! `csbp servo-emulator`), and their readings set through the chain's hooks.

use csbp::hw::bus::emulated::EmulatedChain;
use csbp::hw::bus::emulated_servo::FaultMode;
use csbp::hw::bus::{BusError, ServoBus};
use csbp::hw::sensors::{foot_pressure, imu, BodyVector, FootReading, ImuReading, SensorKind, SensorSpec};
use csbp::hw::servo::BodyProfile;
use csbp::vocabulary::robot::Generation;

fn sensor_chain() -> EmulatedChain {
    let mut chain = EmulatedChain::new(&[]);
    chain.add_sensors(&[
        SensorSpec { kind: SensorKind::RightFoot, id: 111 },
        SensorSpec { kind: SensorKind::LeftFoot, id: 112 },
        SensorSpec { kind: SensorKind::Imu, id: 200 },
    ]);
    chain
}

fn line(chain: &mut EmulatedChain, bytes: &[u8]) -> Vec<u8> {
    let mut replies = Vec::new();
    chain.handle(bytes, &mut replies);
    replies
}

#[test]
fn a_foot_module_answers_its_ten_bytes_from_address_26_byte_exact() {
    let mut chain = sensor_chain();
    // Cells 1200, 800, 300, 0 mN; centre 127 along, 200 across.
    let reading = FootReading { cells_mn: [1200, 800, 300, 0], centre: Some((127, 200)) };
    chain.set_foot_reading(111, reading).unwrap();
    let read = [0xFF, 0xFF, 0x6F, 0x04, 0x02, 0x1A, 0x0A, 0x66];
    let answer = [0xFF, 0xFF, 0x6F, 0x0C, 0x00, 0xB0, 0x04, 0x20, 0x03, 0x2C, 0x01, 0x00, 0x00, 0x7F, 0xC8, 0x39];
    assert_eq!(line(&mut chain, &read), answer);
    // The unloaded left foot: zero cells, no centre (255, 255).
    let read_left = [0xFF, 0xFF, 0x70, 0x04, 0x02, 0x1A, 0x0A, 0x65];
    let unloaded = [0xFF, 0xFF, 0x70, 0x0C, 0x00, 0, 0, 0, 0, 0, 0, 0, 0, 0xFF, 0xFF, 0x85];
    assert_eq!(line(&mut chain, &read_left), unloaded);
    // Through the bus as the engine reads it.
    let mut bytes = [0u8; foot_pressure::READ_LENGTH];
    chain.read(111, foot_pressure::FIRST_ADDRESS, &mut bytes).unwrap();
    assert_eq!(FootReading::decode(&bytes), reading);
}

#[test]
fn the_imu_answers_gyro_accelerometer_and_voltage_from_address_38_byte_exact() {
    let mut chain = sensor_chain();
    // Gyro Z 512, Y 544, X 480; accelerometer X 512, Y 512, Z 640; 12.3 V.
    let reading = ImuReading { gyro: [480, 544, 512], acceleration: [512, 512, 640], voltage: 123 };
    chain.set_imu_reading(200, reading).unwrap();
    let read = [0xFF, 0xFF, 0xC8, 0x04, 0x02, 0x26, 0x0D, 0xFE];
    let answer = [
        0xFF, 0xFF, 0xC8, 0x0F, 0x00, 0x00, 0x02, 0x20, 0x02, 0xE0, 0x01, 0x00, 0x02, 0x00, 0x02, 0x80, 0x02, 0x7B,
        0x22,
    ];
    assert_eq!(line(&mut chain, &read), answer);
    // PING, and the model number the SDK's ping reads (address 0, 2 bytes).
    assert_eq!(line(&mut chain, &[0xFF, 0xFF, 0xC8, 0x02, 0x01, 0x34]), [0xFF, 0xFF, 0xC8, 0x02, 0x00, 0x35]);
    let model = chain.read_u16(111, 0).unwrap();
    assert_eq!(model, SensorKind::RightFoot.model_number());
    // Physical units through the documented scale: 1 g upright, 100 °/s of pitch rate.
    let upright = ImuReading::from_physical(
        BodyVector { x: 0.0, y: 100f64.to_radians(), z: 0.0 },
        BodyVector { x: 0.0, y: 0.0, z: imu::GRAVITY },
        120,
    );
    chain.set_imu_reading(200, upright).unwrap();
    let mut bytes = [0u8; imu::READ_LENGTH];
    chain.read(200, imu::FIRST_ADDRESS, &mut bytes).unwrap();
    assert_eq!(
        ImuReading::decode(&bytes),
        ImuReading { gyro: [512, 544, 512], acceleration: [512, 512, 640], voltage: 120 }
    );
}

#[test]
fn sensor_devices_take_writes_to_their_settings_only_and_fail_like_servos() {
    let mut chain = sensor_chain();
    // Status return level may be written; a cell may not.
    chain.write(111, 16, &[1]).unwrap();
    assert!(matches!(chain.write(200, 38, &[0, 2]), Err(BusError::ServoError { id: 200, .. })));
    // The hooks refuse a device of the wrong kind or none.
    assert!(chain.set_foot_reading(200, FootReading::default()).is_err());
    assert!(chain.set_imu_reading(112, ImuReading::default()).is_err());
    // Silent and damaged answers, as injected.
    chain.set_failed(112, Some(FaultMode::NoAnswer)).unwrap();
    assert_eq!(chain.ping(112), Err(BusError::NoAnswer { id: 112 }));
    chain.set_failed(200, Some(FaultMode::CorruptChecksum)).unwrap();
    let mut bytes = [0u8; imu::READ_LENGTH];
    assert_eq!(chain.read(200, imu::FIRST_ADDRESS, &mut bytes), Err(BusError::Checksum { id: 200 }));
    chain.set_failed(112, None).unwrap();
    assert_eq!(chain.ping(112), Ok(()));
}

#[test]
fn the_2009_profile_puts_both_foot_modules_on_the_bus_and_the_emulator_serves_them() {
    let profile = BodyProfile::shipped(Generation::Gen2009).unwrap();
    let ids: Vec<(SensorKind, u8)> = profile.sensor.iter().map(|s| (s.kind, s.id)).collect();
    assert_eq!(ids, [(SensorKind::RightFoot, 111), (SensorKind::LeftFoot, 112)]);
    let mut chain = EmulatedChain::from_profile(&profile);
    assert_eq!(chain.ping(111), Ok(()));
    assert_eq!(chain.ping(112), Ok(()));
    assert_eq!(chain.ping(200), Err(BusError::NoAnswer { id: 200 }));
}
