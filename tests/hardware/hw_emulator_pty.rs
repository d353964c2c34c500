//! csbp's own serial driver (`SerialBus`, serialport crate) drives `csbp servo-emulator` through
//! the pseudo-terminal it creates: ping, read model numbers, SYNC_WRITE goals, read the positions
//! back after the move, error bits and a missing servo as typed errors, SIGTERM stops it.

use crate::emulator_process;

use std::time::{Duration, Instant};

use csbp::hw::bus::serial::SerialBus;
use csbp::hw::bus::{BusError, GoalCommand, ServoBus, ServoBusConfig};
use csbp::hw::config::HardwareConfig;
use csbp::hw::servo::control_table::address;
use csbp::hw::servo::BodyProfile;
use csbp::vocabulary::robot::Generation;

fn hardware() -> HardwareConfig {
    let layers = csbp::config::default_layers().unwrap_or_else(|e| panic!("defaults: {e}"));
    layers.section("hardware").unwrap_or_else(|e| panic!("hardware defaults: {e}"))
}

fn open(path: &str, config: &ServoBusConfig) -> SerialBus {
    SerialBus::open(path, hardware().baud_rate, config).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn serial_bus_drives_the_emulator_over_a_pty() {
    let emulator = emulator_process::EmulatorProcess::start("2009");
    let config = hardware().servo_bus;
    let mut bus = open(&emulator.path, &config);
    let profile = BodyProfile::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));

    for spec in &profile.servo {
        assert_eq!(bus.ping(spec.id), Ok(()), "ping {}", spec.name);
        assert_eq!(bus.read_u16(spec.id, address::MODEL_NUMBER), Ok(spec.model.model_number()), "{}", spec.name);
    }
    assert_eq!(bus.ping(100), Err(BusError::NoAnswer { id: 100 }));

    // Goals for the whole body in one SYNC_WRITE: each joint 40 steps above its centre.
    let goals: Vec<GoalCommand> = profile
        .servo
        .iter()
        .map(|s| GoalCommand { id: s.id, position: s.min_position / 2 + s.max_position / 2 + 40, speed: 300 })
        .collect();
    assert_eq!(bus.sync_write_goals(&goals), Ok(()));
    let deadline = Instant::now() + Duration::from_secs(5);
    let reached = loop {
        let states: Vec<_> = goals.iter().map(|g| bus.read_state(g.id)).collect();
        let done = states.iter().zip(&goals).all(|(s, g)| matches!(s, Ok(state) if state.position == g.position));
        if done || Instant::now() > deadline {
            break states;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    for (state, goal) in reached.iter().zip(&goals) {
        assert_eq!(state.map(|s| s.position), Ok(goal.position), "servo {}", goal.id);
    }

    // Write and read back; a refused write is a typed error with the bits decoded.
    assert_eq!(bus.write_u16(1, address::TORQUE_LIMIT, 512), Ok(()));
    assert_eq!(bus.read_u16(1, address::TORQUE_LIMIT), Ok(512));
    let refused = bus.write_u16(1, address::GOAL_POSITION, 4000);
    assert!(matches!(refused, Err(BusError::ServoError { id: 1, errors }) if errors.range()), "{refused:?}");
    let statistics = bus.statistics();
    assert!(statistics.no_answers >= 1 && statistics.bytes_received > 0, "{statistics:?}");

    // The emulator stops cleanly on SIGTERM.
    drop(bus);
    let status = emulator.stop();
    assert!(status.success(), "emulator exit: {status:?}");
}

#[test]
fn serial_bus_retries_are_bounded_and_apply_settings_reaches_every_servo() {
    let emulator = emulator_process::EmulatorProcess::start("2008");
    let mut config = hardware().servo_bus;
    config.retries = 3;
    config.response_timeout_us = 2_000;
    config.status_return_level = 1;
    config.return_delay_us = 40;
    let mut bus = open(&emulator.path, &config);
    let profile = BodyProfile::shipped(Generation::Gen2008).unwrap_or_else(|e| panic!("{e}"));
    let ids: Vec<u8> = profile.ids().collect();
    assert_eq!(bus.apply_settings(&ids), Ok(()));
    for id in &ids {
        let mut bytes = [0u8; 1];
        assert_eq!(bus.read(*id, address::STATUS_RETURN_LEVEL, &mut bytes), Ok(()));
        assert_eq!(bytes, [1], "servo {id} set to status return level 1");
        assert_eq!(bus.read(*id, address::RETURN_DELAY_TIME, &mut bytes), Ok(()));
        assert_eq!(bytes, [20], "servo {id}: 40 µs = 20 units");
    }
    // Level 1: a WRITE is not answered, so none is awaited; the value is there all the same.
    assert_eq!(bus.write(3, address::LED, &[1]), Ok(()));
    let mut led = [0u8];
    assert_eq!(bus.read(3, address::LED, &mut led), Ok(()));
    assert_eq!(led, [1]);
    let before = bus.statistics();
    assert_eq!(bus.ping(200), Err(BusError::NoAnswer { id: 200 }));
    let after = bus.statistics();
    assert_eq!(after.transactions - before.transactions, 4, "one try and three retries");
    assert_eq!(after.retries - before.retries, 3);
    let status = emulator.stop();
    assert!(status.success(), "emulator exit: {status:?}");
}

#[test]
fn the_emulator_serves_a_given_device_without_echo() {
    // Our own pty: the emulator opens its slave as `--device`, we talk on the master side.
    let mut line = csbp::hw::bus::pty::Pty::open().unwrap_or_else(|e| panic!("pty: {e}"));
    let device = line.path().to_string();
    let emulator = emulator_process::EmulatorProcess::start_with(&["--profile", "2008", "--device", &device]);
    assert_eq!(emulator.path, device);
    let ping = [0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB];
    let expected = [0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC];
    let mut answer = Vec::new();
    let deadline = Instant::now() + Duration::from_secs(5);
    // The emulator may still be opening the device: ping until the answer comes.
    while answer.len() < expected.len() && Instant::now() < deadline {
        if answer.is_empty() {
            line.write_all(&ping).unwrap_or_else(|e| panic!("write: {e}"));
        }
        let mut buffer = [0u8; 64];
        let count = line.read_timeout(&mut buffer, Duration::from_millis(100)).unwrap_or(0);
        answer.extend_from_slice(&buffer[..count]);
    }
    // Only status packets (one per ping sent), never the instruction echoed back.
    assert!(
        !answer.is_empty() && answer.chunks(expected.len()).all(|c| c == expected),
        "expected only {expected:02X?}, got {answer:02X?}"
    );
    let status = emulator.stop();
    assert!(status.success(), "emulator exit: {status:?}");
}
