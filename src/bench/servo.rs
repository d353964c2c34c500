//! `csbp bench servo`: the cost of one bus cycle of the 2009 body (21 servos).
//!
//! * CPU: µs to encode and to decode one SYNC_WRITE of goal position + moving speed for all 21
//!   servos, and one full read cycle — 21 READs of 6 bytes from address 36 (present position,
//!   speed, load) and their 21 status packets. Protocol 1.0 AX/RX servos have no SYNC_READ or
//!   BULK_READ, so one READ per servo is the only way. Baseline: the same packets built and
//!   parsed the naive way, a `Vec` per packet.
//! * Wire: bus time per cycle at the configured baud rate from the byte counts (10 bits per byte,
//!   8N1) plus the servos' return delay per answer, and the highest loop rate the bus allows —
//!   with the full read cycle every cycle, and with reads spread round-robin. Baseline: the
//!   factory return delay (500 µs).
//! * Sensors: the bus time the sensor devices add per cycle (one READ each: 10 bytes from each
//!   foot module, 13 from the IMU), beside the cycle without them: 2009 (two foot modules) and
//!   2010 (plus the IMU).

use std::hint::black_box;
use std::time::Instant;

use crate::hw::bus::emulated::EmulatedChain;
use crate::hw::bus::{GoalCommand, ServoBus, ServoState};
use crate::hw::config::HardwareConfig;
use crate::hw::dynamixel::decoder::DecodeEvent;
use crate::hw::dynamixel::instruction::{encode_sync_write, sync_entries};
use crate::hw::dynamixel::status::encode_status;
use crate::hw::dynamixel::{checksum, Decoder, ErrorBits, Instruction, PacketBuffer};
use crate::hw::servo::control_table::address;
use crate::hw::servo::BodyProfile;
use crate::vocabulary::robot::Generation;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Repetitions of each measured operation.
    #[arg(long, default_value_t = 200_000)]
    pub iterations: u32,
}

/// Bytes of one READ request (`FF FF id 04 02 addr len chk`).
const READ_REQUEST_BYTES: usize = 8;
/// Bytes of a status packet carrying 6 bytes.
const READ_REPLY_BYTES: usize = 6 + 6;
/// Factory return delay (250 × 2 µs).
const FACTORY_RETURN_DELAY_US: f64 = 500.0;

/// µs per call of `work`, over `iterations` calls.
fn time_us(iterations: u32, mut work: impl FnMut(u32)) -> f64 {
    for i in 0..iterations.min(1000) {
        work(i);
    }
    let started = Instant::now();
    for i in 0..iterations {
        work(i);
    }
    started.elapsed().as_secs_f64() * 1e6 / f64::from(iterations.max(1))
}

/// The wire time of one cycle.
#[derive(Debug, Clone, Copy)]
struct Wire {
    sync_write_us: f64,
    read_us: f64,
}

impl Wire {
    fn new(baud: u32, return_delay_us: f64, sync_write_bytes: usize) -> Wire {
        let byte_us = 10.0 * 1e6 / f64::from(baud);
        Wire {
            sync_write_us: sync_write_bytes as f64 * byte_us,
            read_us: (READ_REQUEST_BYTES + READ_REPLY_BYTES) as f64 * byte_us + return_delay_us,
        }
    }
    fn cycle_us(&self, reads: usize) -> f64 {
        self.sync_write_us + reads as f64 * self.read_us
    }
    fn max_rate_hz(&self, reads: usize) -> f64 {
        1e6 / self.cycle_us(reads)
    }
    /// How many READs fit in a cycle at `hz` after the SYNC_WRITE.
    fn reads_that_fit(&self, hz: f64) -> usize {
        ((1e6 / hz - self.sync_write_us) / self.read_us).floor().max(0.0) as usize
    }
}

fn naive_encode(id: u8, instruction: u8, parameters: &[u8]) -> Vec<u8> {
    let mut packet = vec![0xFF, 0xFF, id, (parameters.len() + 2) as u8, instruction];
    packet.extend_from_slice(parameters);
    let sum = checksum(&packet[2..]);
    packet.push(sum);
    packet
}

fn naive_decode(bytes: &[u8]) -> Option<(u8, u8, Vec<u8>)> {
    let start = bytes.windows(2).position(|w| w == [0xFF, 0xFF])?;
    let frame = bytes.get(start..)?;
    let length = usize::from(*frame.get(3)?);
    let body = frame.get(2..3 + length)?;
    if checksum(body) != *frame.get(3 + length)? {
        return None;
    }
    Some((*frame.get(2)?, *frame.get(4)?, frame.get(5..3 + length)?.to_vec()))
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let profile = BodyProfile::shipped(Generation::Gen2009)?;
    let hardware: HardwareConfig = crate::config::default_layers()?.section("hardware")?;
    let ids: Vec<u8> = profile.ids().collect();
    let n = ids.len();
    let iterations = args.iterations.max(1);
    let goals: Vec<(u8, [u8; 4])> = ids.iter().map(|id| (*id, [0x00, 0x02, 0x2C, 0x01])).collect();
    let mut packet = PacketBuffer::new();

    // SYNC_WRITE encode / decode.
    let encode_sync = time_us(iterations, |i| {
        let mut entries = [(0u8, [0u8; 4]); 21];
        for (slot, (id, data)) in entries.iter_mut().zip(&goals) {
            *slot = (*id, [data[0], (i & 3) as u8, data[2], data[3]]);
        }
        let _ = encode_sync_write(address::GOAL_POSITION, black_box(&entries[..n.min(21)]), &mut packet);
        black_box(packet.as_bytes());
    });
    let _ = encode_sync_write(address::GOAL_POSITION, &goals, &mut packet);
    let sync_bytes = packet.as_bytes().to_vec();
    let mut decoder = Decoder::new();
    let decode_sync = time_us(iterations, |_| {
        decoder.feed(black_box(&sync_bytes));
        let mut sum = 0u32;
        while let Some(event) = decoder.next_event() {
            if let DecodeEvent::Frame(frame) = event {
                if let Ok(Instruction::SyncWrite { data_length, entries, .. }) = frame.as_instruction() {
                    for (id, data) in sync_entries(data_length, entries) {
                        sum += u32::from(id) + u32::from(u16::from_le_bytes([data[0], data[1]]));
                    }
                }
            }
        }
        black_box(sum);
    });

    // Read cycle: 21 READ requests, 21 status packets of 6 bytes.
    let mut requests = PacketBuffer::new();
    let encode_reads = time_us(iterations, |_| {
        for id in &ids {
            let _ = Instruction::Read { address: address::PRESENT_POSITION, length: 6 }.encode(*id, &mut requests);
            black_box(requests.as_bytes());
        }
    });
    let mut replies = Vec::new();
    for id in &ids {
        let _ = encode_status(*id, ErrorBits::NONE, &[0x00, 0x02, 0x10, 0x00, 0x20, 0x04], &mut packet);
        replies.extend_from_slice(packet.as_bytes());
    }
    let decode_reads = time_us(iterations, |_| {
        let mut states = [ServoState::default(); 21];
        let mut count = 0;
        for reply in black_box(&replies).chunks(READ_REPLY_BYTES) {
            decoder.feed(reply);
            while let Some(event) = decoder.next_event() {
                if let DecodeEvent::Frame(frame) = event {
                    if let (Ok(bytes), Some(slot)) = (<&[u8; 6]>::try_from(frame.parameters), states.get_mut(count)) {
                        *slot = ServoState::from_bytes(bytes);
                        count += 1;
                    }
                }
            }
        }
        black_box(states);
    });

    // Baselines: a Vec per packet.
    let naive_encode_sync = time_us(iterations, |i| {
        let mut parameters = vec![address::GOAL_POSITION, 4];
        for (id, data) in &goals {
            parameters.push(*id);
            parameters.extend_from_slice(&[data[0], (i & 3) as u8, data[2], data[3]]);
        }
        black_box(naive_encode(0xFE, 0x83, &parameters));
    });
    let naive_decode_reads = time_us(iterations, |_| {
        let mut states = Vec::new();
        for reply in black_box(&replies).chunks(READ_REPLY_BYTES) {
            if let Some((_, _, parameters)) = naive_decode(reply) {
                if let Ok(bytes) = <&[u8; 6]>::try_from(parameters.as_slice()) {
                    states.push(ServoState::from_bytes(bytes));
                }
            }
        }
        black_box(states);
    });

    // The whole cycle through the in-process emulated chain (same bytes, both sides).
    let mut chain = EmulatedChain::from_profile(&profile);
    let commands: Vec<GoalCommand> = ids.iter().map(|id| GoalCommand { id: *id, position: 520, speed: 100 }).collect();
    let chain_iterations = (iterations / 10).max(1);
    let emulated_cycle = time_us(chain_iterations, |_| {
        let _ = chain.sync_write_goals(&commands);
        for id in &ids {
            black_box(chain.read_state(*id).ok());
        }
    });

    let return_delay = f64::from(hardware.servo_bus.return_delay_us);
    let wire = Wire::new(hardware.baud_rate, return_delay, sync_bytes.len());
    // One READ per sensor device: request 8 bytes, answer 6 + the data.
    let byte_us = 10.0 * 1e6 / f64::from(hardware.baud_rate);
    let sensor_read_us = |data: usize| (READ_REQUEST_BYTES + 6 + data) as f64 * byte_us + return_delay;
    let feet_us = 2.0 * sensor_read_us(crate::hw::sensors::foot_pressure::READ_LENGTH);
    let imu_us = sensor_read_us(crate::hw::sensors::imu::READ_LENGTH);
    let cycle_2009 = wire.cycle_us(n) + feet_us;
    let cycle_2010 = cycle_2009 + imu_us;
    // The two foot reads through the in-process chain, as the engine's driver sends them.
    let mut foot_bytes = [0u8; crate::hw::sensors::foot_pressure::READ_LENGTH];
    let sensor_cycle = time_us(chain_iterations, |_| {
        for id in [111, 112] {
            black_box(chain.read(id, crate::hw::sensors::foot_pressure::FIRST_ADDRESS, &mut foot_bytes).ok());
        }
    });
    let factory = Wire::new(hardware.baud_rate, FACTORY_RETURN_DELAY_US, sync_bytes.len());
    let loop_rate = f64::from(hardware.loop_rate_hz);

    if args.json {
        let json = serde_json::json!({
            "benchmark": "servo",
            "servos": n,
            "iterations": iterations,
            "read_cycle": format!("{n} READs of 6 bytes from address 36 (present position, speed, load)"),
            "encode_sync_write_us": encode_sync,
            "decode_sync_write_us": decode_sync,
            "encode_read_cycle_us": encode_reads,
            "decode_read_cycle_us": decode_reads,
            "emulated_full_cycle_us": emulated_cycle,
            "baseline_vec_encode_sync_write_us": naive_encode_sync,
            "baseline_vec_decode_read_cycle_us": naive_decode_reads,
            "encode_speedup_vs_baseline": naive_encode_sync / encode_sync,
            "decode_speedup_vs_baseline": naive_decode_reads / decode_reads,
            "bus": {
                "baud": hardware.baud_rate,
                "bits_per_byte": 10,
                "return_delay_us": return_delay,
                "sync_write_bytes": sync_bytes.len(),
                "read_request_bytes": READ_REQUEST_BYTES,
                "read_reply_bytes": READ_REPLY_BYTES,
                "sync_write_us": wire.sync_write_us,
                "read_cycle_us": wire.cycle_us(n) - wire.sync_write_us,
                "cycle_us": wire.cycle_us(n),
                "max_loop_rate_hz": wire.max_rate_hz(n),
                "max_loop_rate_hz_one_read_per_cycle": wire.max_rate_hz(1),
                "reads_per_cycle_at_loop_rate": wire.reads_that_fit(loop_rate),
                "loop_rate_hz": loop_rate,
                "reads_per_cycle_at_200_hz": wire.reads_that_fit(200.0),
            },
            "sensors": {
                "foot_reads_us": feet_us,
                "imu_read_us": imu_us,
                "cycle_us_without_sensors": wire.cycle_us(n),
                "cycle_us_2009_feet": cycle_2009,
                "cycle_us_2010_feet_and_imu": cycle_2010,
                "max_loop_rate_hz_2009": 1e6 / cycle_2009,
                "max_loop_rate_hz_2010": 1e6 / cycle_2010,
                "emulated_foot_reads_us": sensor_cycle,
            },
            "baseline_factory_return_delay": {
                "return_delay_us": FACTORY_RETURN_DELAY_US,
                "cycle_us": factory.cycle_us(n),
                "max_loop_rate_hz": factory.max_rate_hz(n),
            },
        });
        println!("{json}");
    } else {
        println!("servo bus, {n} servos ({iterations} iterations)");
        println!("  encode SYNC_WRITE (goal+speed): {encode_sync:.3} µs   (baseline Vec: {naive_encode_sync:.3} µs)");
        println!("  decode SYNC_WRITE:              {decode_sync:.3} µs");
        println!("  encode {n} READs:               {encode_reads:.3} µs");
        println!("  decode {n} status packets:      {decode_reads:.3} µs   (baseline Vec: {naive_decode_reads:.3} µs)");
        println!("  emulated full cycle in process: {emulated_cycle:.3} µs");
        println!(
            "  wire at {} bps, return delay {return_delay} µs: SYNC_WRITE {} B = {:.0} µs, {n} READs = {:.0} µs, cycle {:.0} µs",
            hardware.baud_rate,
            sync_bytes.len(),
            wire.sync_write_us,
            wire.cycle_us(n) - wire.sync_write_us,
            wire.cycle_us(n)
        );
        println!(
            "  highest loop rate: {:.0} Hz with all {n} reads per cycle, {:.0} Hz with one; {} reads fit at {loop_rate} Hz, {} at 200 Hz",
            wire.max_rate_hz(n),
            wire.max_rate_hz(1),
            wire.reads_that_fit(loop_rate),
            wire.reads_that_fit(200.0)
        );
        println!(
            "  sensors: 2 foot READs +{feet_us:.0} µs, IMU READ +{imu_us:.0} µs; cycle {:.0} µs without (before) | {cycle_2009:.0} µs 2009 | {cycle_2010:.0} µs 2010; highest loop rate {:.0} | {:.0} | {:.0} Hz; in process {sensor_cycle:.3} µs for the foot reads",
            wire.cycle_us(n),
            wire.max_rate_hz(n),
            1e6 / cycle_2009,
            1e6 / cycle_2010
        );
        println!(
            "  baseline factory return delay 500 µs: cycle {:.0} µs, {:.0} Hz",
            factory.cycle_us(n),
            factory.max_rate_hz(n)
        );
    }
    Ok(())
}
