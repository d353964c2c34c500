//! An in-process chain of emulated servos that speaks the same protocol 1.0 bytes as real ones.
//!
//! * [`EmulatedChain::handle`] takes instruction bytes (any split) and appends the status
//!   bytes the servos send — the serial emulator (`csbp servo-emulator`) serves exactly this;
//! * [`ServoBus`] is implemented in process through the same bytes (encode → handle → decode);
//! * time only advances through [`EmulatedChain::step`]: the simulator owns the clock;
//! * physics and faults: [`EmulatedChain::set_blocked`], [`EmulatedChain::set_external_load`],
//!   [`EmulatedChain::set_failed`], [`EmulatedChain::set_present_position`];
//! * sensor devices (foot pressure modules, IMU; [`super::emulated_sensor`]): added with
//!   [`EmulatedChain::add_sensors`] or [`EmulatedChain::for_body`], their readings set with
//!   [`EmulatedChain::set_foot_reading`] and [`EmulatedChain::set_imu_reading`], silenced or
//!   corrupted with [`EmulatedChain::set_failed`] like a servo.
//!
//! Servo-side rules (protocol notes §2): broadcast instructions are executed and never
//! answered; the status return level of each servo decides what it answers; a damaged
//! instruction addressed to a servo is answered with the checksum bit; an unknown or
//! malformed instruction with the instruction bit.
//!
//! One file on purpose: every device-side rule of protocol 1.0 (broadcast, status return level,
//! bulk and sync instructions, resynchronisation, the order servos and sensor devices answer in)
//! in one place, read against the protocol notes; the devices themselves are in
//! `emulated_servo.rs` and `emulated_sensor.rs`.

use std::time::Duration;

use crate::hw::dynamixel::decoder::DecodeEvent;
use crate::hw::dynamixel::instruction::sync_entries;
use crate::hw::dynamixel::status::encode_status;
use crate::hw::dynamixel::{Decoder, ErrorBits, Instruction, InstructionError, PacketBuffer, BROADCAST_ID};
use crate::hw::servo::control_table::address;
use crate::hw::servo::model::ServoModel;
use crate::hw::servo::BodyProfile;

use super::emulated_sensor::EmulatedSensor;
use super::emulated_servo::{EmulatedServo, FaultMode};
use super::transaction::{status_from, BusStatistics, Link, Transactor};
use super::{BusError, ServoBus, ServoState};
use crate::hw::sensors::{FootReading, ImuReading, SensorSpec};

/// Most reads one read cycle sends at once (the engine's most servos).
const CYCLE_READS: usize = 32;
/// A READ instruction packet: FF FF id 4 READ address length checksum.
const READ_PACKET: usize = 8;
/// Present position, speed and load: 6 bytes from address 36.
const READ_STATE_BYTES: usize = 6;

/// A hook named a servo that is not on the chain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("no emulated servo with id {0} on the chain")]
pub struct UnknownServo(pub u8);

/// No servo has this id (in [`IdIndex`]).
const NO_SERVO: u16 = u16::MAX;

/// Id → position in the servo list of the first servo with that id; rebuilt from the control
/// tables when not valid (after anything that may have written an id).
#[derive(Debug, Clone)]
struct IdIndex {
    slots: [u16; 256],
    valid: bool,
}

impl IdIndex {
    fn find<'a>(&mut self, list: &'a mut [EmulatedServo], id: u8) -> Option<&'a mut EmulatedServo> {
        if !self.valid {
            self.slots = [NO_SERVO; 256];
            // Backwards, so the first servo with an id wins, as in a search from the front.
            for (position, servo) in list.iter().enumerate().rev() {
                if let (Ok(position), Some(slot)) =
                    (u16::try_from(position), self.slots.get_mut(usize::from(servo.id())))
                {
                    *slot = position;
                }
            }
            self.valid = list.len() < usize::from(NO_SERVO);
        }
        if !self.valid {
            return list.iter_mut().find(|s| s.id() == id);
        }
        match self.slots.get(usize::from(id)).copied() {
            Some(position) if position != NO_SERVO => list.get_mut(usize::from(position)).filter(|s| s.id() == id),
            _ => None,
        }
    }
}

/// What a device on the line does with an instruction: a servo or a sensor device.
trait Device {
    fn id(&self) -> u8;
    fn fault(&self) -> Option<FaultMode>;
    fn status_return_level(&self) -> u8;
    fn persistent_errors(&self) -> ErrorBits;
    fn read(&self, address: u8, length: u8) -> Result<&[u8], ErrorBits>;
    fn write(&mut self, address: u8, data: &[u8]) -> Result<(), ErrorBits>;
    fn reg_write(&mut self, address: u8, data: &[u8]) -> Result<(), ErrorBits>;
    fn action(&mut self) -> Result<(), ErrorBits>;
    fn reset(&mut self);
}

impl Device for EmulatedServo {
    fn id(&self) -> u8 {
        EmulatedServo::id(self)
    }
    fn fault(&self) -> Option<FaultMode> {
        EmulatedServo::fault(self)
    }
    fn status_return_level(&self) -> u8 {
        EmulatedServo::status_return_level(self)
    }
    fn persistent_errors(&self) -> ErrorBits {
        EmulatedServo::persistent_errors(self)
    }
    fn read(&self, address: u8, length: u8) -> Result<&[u8], ErrorBits> {
        EmulatedServo::read(self, address, length)
    }
    fn write(&mut self, address: u8, data: &[u8]) -> Result<(), ErrorBits> {
        EmulatedServo::write(self, address, data)
    }
    fn reg_write(&mut self, address: u8, data: &[u8]) -> Result<(), ErrorBits> {
        EmulatedServo::reg_write(self, address, data)
    }
    fn action(&mut self) -> Result<(), ErrorBits> {
        EmulatedServo::action(self)
    }
    fn reset(&mut self) {
        EmulatedServo::reset(self)
    }
}

impl Device for EmulatedSensor {
    fn id(&self) -> u8 {
        EmulatedSensor::id(self)
    }
    fn fault(&self) -> Option<FaultMode> {
        EmulatedSensor::fault(self)
    }
    fn status_return_level(&self) -> u8 {
        EmulatedSensor::status_return_level(self)
    }
    fn persistent_errors(&self) -> ErrorBits {
        EmulatedSensor::persistent_errors(self)
    }
    fn read(&self, address: u8, length: u8) -> Result<&[u8], ErrorBits> {
        EmulatedSensor::read(self, address, length)
    }
    fn write(&mut self, address: u8, data: &[u8]) -> Result<(), ErrorBits> {
        EmulatedSensor::write(self, address, data)
    }
    // A sensor device has no registered write.
    fn reg_write(&mut self, _address: u8, _data: &[u8]) -> Result<(), ErrorBits> {
        Err(ErrorBits(ErrorBits::INSTRUCTION))
    }
    fn action(&mut self) -> Result<(), ErrorBits> {
        Err(ErrorBits(ErrorBits::INSTRUCTION))
    }
    fn reset(&mut self) {
        EmulatedSensor::reset(self)
    }
}

/// The devices of the chain (the servo side of the line): servos, then sensor devices.
#[derive(Debug, Clone)]
struct Servos {
    list: Vec<EmulatedServo>,
    sensors: Vec<EmulatedSensor>,
    ids: IdIndex,
    /// The status packet being answered (reused: no 259-byte buffer per instruction).
    packet: PacketBuffer,
}

impl Servos {
    fn new(list: Vec<EmulatedServo>) -> Self {
        Self {
            list,
            sensors: Vec::new(),
            ids: IdIndex { slots: [NO_SERVO; 256], valid: false },
            packet: PacketBuffer::new(),
        }
    }

    fn find(&mut self, id: u8) -> Option<&mut EmulatedServo> {
        self.ids.find(&mut self.list, id)
    }

    /// One decoded frame from the line: an instruction executed, or a damaged one answered.
    fn receive(&mut self, event: DecodeEvent<'_>, replies: &mut Vec<u8>) {
        match event {
            DecodeEvent::Frame(frame) => self.execute(frame.id, frame.as_instruction(), replies),
            DecodeEvent::BadChecksum { id, .. } => self.damaged(id, replies),
        }
    }

    /// Whether an instruction may change a servo's id (then the [`IdIndex`] is rebuilt).
    fn may_change_ids(parsed: &Result<Instruction<'_>, InstructionError>) -> bool {
        let covers_id = |address: u8, length: usize| {
            usize::from(address) <= usize::from(address::ID) && usize::from(address) + length > usize::from(address::ID)
        };
        match parsed {
            Ok(Instruction::Ping) | Ok(Instruction::Read { .. }) | Err(_) => false,
            Ok(Instruction::SyncWrite { address, data_length, .. }) => covers_id(*address, usize::from(*data_length)),
            Ok(Instruction::Write { address, data }) => covers_id(*address, data.len()),
            Ok(Instruction::RegWrite { .. }) | Ok(Instruction::Action) | Ok(Instruction::Reset) => true,
        }
    }

    /// Executes one instruction frame and appends the answers to `replies`.
    fn execute(&mut self, id: u8, parsed: Result<Instruction<'_>, InstructionError>, replies: &mut Vec<u8>) {
        let changes_ids = Self::may_change_ids(&parsed);
        self.execute_instruction(id, parsed, replies);
        if changes_ids {
            self.ids.valid = false;
        }
    }

    fn execute_instruction(
        &mut self,
        id: u8,
        parsed: Result<Instruction<'_>, InstructionError>,
        replies: &mut Vec<u8>,
    ) {
        match parsed {
            Ok(Instruction::SyncWrite { address, data_length, entries }) => {
                for (target, data) in sync_entries(data_length, entries) {
                    if let Some(servo) = self.find(target).filter(|s| s.fault() != Some(FaultMode::NoAnswer)) {
                        // Errors of a SYNC_WRITE have nobody to be told to: the write is dropped.
                        let _refused = servo.write(address, data);
                    }
                }
            }
            parsed if id == BROADCAST_ID => {
                for servo in self.list.iter_mut().filter(|s| s.fault() != Some(FaultMode::NoAnswer)) {
                    let _unanswered = apply(servo, &parsed);
                }
                for sensor in self.sensors.iter_mut().filter(|s| s.fault() != Some(FaultMode::NoAnswer)) {
                    let _unanswered = apply(sensor, &parsed);
                }
            }
            parsed => {
                let Self { list, sensors, ids, packet } = self;
                if let Some(servo) = ids.find(list, id) {
                    answer(servo, &parsed, packet, replies);
                } else if let Some(sensor) = sensors.iter_mut().find(|s| s.id() == id) {
                    answer(sensor, &parsed, packet, replies);
                }
            }
        }
    }

    /// A damaged instruction for `id`: the servo answers with the checksum bit.
    fn damaged(&mut self, id: u8, replies: &mut Vec<u8>) {
        if let Some(servo) = self.find(id) {
            damaged_answer(servo, id, replies);
        } else if let Some(sensor) = self.sensors.iter_mut().find(|s| s.id() == id) {
            damaged_answer(sensor, id, replies);
        }
    }
}

/// A device's answer to a damaged instruction: the checksum bit.
fn damaged_answer<D: Device>(device: &mut D, id: u8, replies: &mut Vec<u8>) {
    if device.fault() == Some(FaultMode::NoAnswer) || device.status_return_level() == 0 {
        return;
    }
    let errors = ErrorBits(ErrorBits::CHECKSUM | device.persistent_errors().0);
    let mut packet = PacketBuffer::new();
    if encode_status(id, errors, &[], &mut packet).is_ok() {
        push_reply(&packet, device.fault() == Some(FaultMode::CorruptChecksum), replies);
    }
}

/// An instruction addressed to one servo: executed, and answered as its level says.
fn answer<D: Device>(
    servo: &mut D,
    parsed: &Result<Instruction<'_>, InstructionError>,
    packet: &mut PacketBuffer,
    replies: &mut Vec<u8>,
) {
    if servo.fault() == Some(FaultMode::NoAnswer) {
        return;
    }
    // The level in force when the instruction arrived decides (a WRITE of the level
    // itself is answered under the old one).
    let level = servo.status_return_level();
    let (errors, data) = apply(servo, parsed);
    let answers = match parsed {
        Ok(Instruction::Ping) => true,
        Ok(Instruction::Read { .. }) => level >= 1,
        _ => level >= 2,
    };
    if !answers {
        return;
    }
    let errors = ErrorBits(errors.0 | servo.persistent_errors().0);
    let parameters = match data {
        Some((address, length)) => servo.read(address, length).unwrap_or(&[]),
        None => &[],
    };
    // The id answers after the instruction: a RESET or a WRITE of the id changes it.
    if encode_status(servo.id(), errors, parameters, packet).is_ok() {
        push_reply(packet, servo.fault() == Some(FaultMode::CorruptChecksum), replies);
    }
}

/// Executes an instruction on one servo: the error bits it causes and, for READ, what to send.
fn apply<D: Device>(
    servo: &mut D,
    parsed: &Result<Instruction<'_>, InstructionError>,
) -> (ErrorBits, Option<(u8, u8)>) {
    let outcome = match parsed {
        Ok(Instruction::Ping) => Ok(()),
        Ok(Instruction::Read { address, length }) => match servo.read(*address, *length) {
            Ok(_) => return (ErrorBits::NONE, Some((*address, *length))),
            Err(bits) => Err(bits),
        },
        Ok(Instruction::Write { address, data }) => servo.write(*address, data),
        Ok(Instruction::RegWrite { address, data }) => servo.reg_write(*address, data),
        Ok(Instruction::Action) => servo.action(),
        Ok(Instruction::Reset) => {
            servo.reset();
            Ok(())
        }
        // Handled by the chain; one servo alone never gets it.
        Ok(Instruction::SyncWrite { .. }) => Ok(()),
        Err(_) => Err(ErrorBits(ErrorBits::INSTRUCTION)),
    };
    (outcome.err().unwrap_or(ErrorBits::NONE), None)
}

fn push_reply(packet: &PacketBuffer, corrupt: bool, replies: &mut Vec<u8>) {
    let start = replies.len();
    replies.extend_from_slice(packet.as_bytes());
    if corrupt {
        if let Some(last) = replies.get_mut(start + packet.as_bytes().len().saturating_sub(1)) {
            *last = !*last;
        }
    }
}

/// The emulated chain.
#[derive(Debug)]
pub struct EmulatedChain {
    servos: Servos,
    /// Servo side: instruction bytes may arrive split across `handle` calls.
    decoder: Decoder,
    /// Client side of the in-process [`ServoBus`].
    client: Transactor,
    /// Answers not yet read by the in-process client (capacity kept: no allocation per call).
    pending: Vec<u8>,
    read_offset: usize,
    read_line: ReadLine,
}

/// The READ packets of the last read cycle, back to back: the engine reads the same servos
/// every cycle, so the bytes are encoded again only when the ids change.
#[derive(Debug)]
struct ReadLine {
    ids: [u8; CYCLE_READS],
    count: usize,
    bytes: [u8; CYCLE_READS * READ_PACKET],
}

impl ReadLine {
    fn new() -> Self {
        Self { ids: [0; CYCLE_READS], count: 0, bytes: [0; CYCLE_READS * READ_PACKET] }
    }

    /// The line that reads the state of `ids` (at most [`CYCLE_READS`]), one READ each.
    fn for_ids(&mut self, ids: &[u8]) -> &[u8] {
        let count = ids.len().min(CYCLE_READS);
        let ids = ids.get(..count).unwrap_or(&[]);
        if self.ids.get(..self.count) != Some(ids) {
            let mut packet = PacketBuffer::new();
            let read = Instruction::Read { address: address::PRESENT_POSITION, length: READ_STATE_BYTES as u8 };
            for (&id, slot) in ids.iter().zip(self.bytes.chunks_exact_mut(READ_PACKET)) {
                if read.encode(id, &mut packet).is_ok() && packet.as_bytes().len() == READ_PACKET {
                    slot.copy_from_slice(packet.as_bytes());
                }
            }
            if let Some(target) = self.ids.get_mut(..count) {
                target.copy_from_slice(ids);
            }
            self.count = count;
        }
        self.bytes.get(..count * READ_PACKET).unwrap_or(&[])
    }
}

impl EmulatedChain {
    /// A chain of servos at the given ids, factory-set (1 Mbps, status return level 2, torque
    /// off, at the centre position 512).
    pub fn new(servos: &[(u8, ServoModel)]) -> Self {
        let list = servos.iter().map(|(id, model)| EmulatedServo::new(*model, *id)).collect();
        Self {
            servos: Servos::new(list),
            decoder: Decoder::new(),
            client: Transactor::new(0, 2),
            pending: Vec::with_capacity(4096),
            read_offset: 0,
            read_line: ReadLine::new(),
        }
    }

    /// The servos of a body profile and its sensor devices, all factory-set (the servos at
    /// the centre position 512).
    pub fn for_body(profile: &BodyProfile) -> Self {
        let mut chain = Self::new(&profile.chain());
        chain.add_sensors(&profile.sensor);
        chain
    }

    /// Adds sensor devices (foot pressure modules, IMU) to the chain, factory-set at their ids.
    pub fn add_sensors(&mut self, sensors: &[SensorSpec]) {
        for spec in sensors {
            self.servos.sensors.push(EmulatedSensor::new(spec.kind, spec.id));
        }
    }

    /// The chain of a body profile with its sensor devices, each servo's angle limits set to
    /// its joint range and its goal and present position at the centre of that range.
    pub fn from_profile(profile: &BodyProfile) -> Self {
        let mut chain = Self::for_body(profile);
        for spec in &profile.servo {
            if let Some(servo) = chain.servos.find(spec.id) {
                let centre = spec.min_position / 2 + spec.max_position / 2;
                servo.set_angle_limits(spec.min_position, spec.max_position);
                servo.set_present_position(centre);
                let _in_range = servo.write(address::GOAL_POSITION, &centre.to_le_bytes());
                servo.set_torque(false);
            }
        }
        chain
    }

    /// The status return level the in-process client assumes (the servos' own level is in
    /// their control tables; set both alike).
    pub fn set_client_status_return_level(&mut self, level: u8) {
        self.client = Transactor::new(0, level);
    }

    /// Bytes in from the line; the servos' answers are appended to `replies`.
    pub fn handle(&mut self, input: &[u8], replies: &mut Vec<u8>) {
        let servos = &mut self.servos;
        self.decoder.decode(input, |event| servos.receive(event, replies));
    }

    /// Advances every servo by `dt`.
    pub fn step(&mut self, dt: Duration) {
        for servo in &mut self.servos.list {
            servo.step(dt);
        }
    }

    /// The servo at `id`.
    pub fn servo(&self, id: u8) -> Option<&EmulatedServo> {
        self.servos.list.iter().find(|s| s.id() == id)
    }

    /// Every servo, in the order given at creation.
    pub fn servos(&self) -> impl Iterator<Item = &EmulatedServo> {
        self.servos.list.iter()
    }

    fn servo_mut(&mut self, id: u8) -> Result<&mut EmulatedServo, UnknownServo> {
        self.servos.find(id).ok_or(UnknownServo(id))
    }

    /// The joint is blocked (by the floor, say): from the side it is on now it cannot pass
    /// `limit`. `None` frees it.
    pub fn set_blocked(&mut self, id: u8, limit: Option<u16>) -> Result<(), UnknownServo> {
        self.servo_mut(id)?.set_block(limit);
        Ok(())
    }

    /// An external torque on the joint, as a signed fraction of the model's maximum torque
    /// (positive towards position 1023), clamped to −1..=1.
    pub fn set_external_load(&mut self, id: u8, load: f64) -> Result<(), UnknownServo> {
        self.servo_mut(id)?.set_external_load(load);
        Ok(())
    }

    /// Injects a fault into a servo or a sensor device; `None` repairs it.
    pub fn set_failed(&mut self, id: u8, fault: Option<FaultMode>) -> Result<(), UnknownServo> {
        if let Some(sensor) = self.sensor_mut(id) {
            sensor.set_fault(fault);
            return Ok(());
        }
        self.servo_mut(id)?.set_fault(fault);
        Ok(())
    }

    /// The sensor device at `id`.
    pub fn sensor(&self, id: u8) -> Option<&EmulatedSensor> {
        self.servos.sensors.iter().find(|s| s.id() == id)
    }

    /// Every sensor device, in the order added.
    pub fn sensors(&self) -> impl Iterator<Item = &EmulatedSensor> {
        self.servos.sensors.iter()
    }

    fn sensor_mut(&mut self, id: u8) -> Option<&mut EmulatedSensor> {
        self.servos.sensors.iter_mut().find(|s| s.id() == id)
    }

    /// What the foot module at `id` measures from now on: its four cells (mN) and centre of
    /// pressure. An id that is no foot module on the chain is an error.
    pub fn set_foot_reading(&mut self, id: u8, reading: FootReading) -> Result<(), UnknownServo> {
        let sensor = self.sensor_mut(id).filter(|s| s.kind().is_foot()).ok_or(UnknownServo(id))?;
        sensor.set_foot(reading);
        Ok(())
    }

    /// Both foot modules (ids 111 and 112, if on the chain) measure `newtons` per foot, evenly
    /// over their four cells, centred: a robot standing still (tests, benches, the emulator).
    pub fn set_feet_standing(&mut self, newtons: f64) {
        let cell = (newtons.max(0.0) * 250.0).round().min(f64::from(u16::MAX)) as u16;
        let centre = (cell > 0).then_some((127, 127));
        let reading = FootReading { cells_mn: [cell; 4], centre };
        for id in [crate::hw::sensors::foot_pressure::RIGHT_FOOT_ID, crate::hw::sensors::foot_pressure::LEFT_FOOT_ID] {
            let _ = self.set_foot_reading(id, reading);
        }
    }

    /// What the IMU at `id` measures from now on: angular rate (rad/s) and specific force
    /// (m/s²) in the body frame, and the supply voltage (0.1 V); see [`ImuReading::from_physical`].
    pub fn set_imu_reading(&mut self, id: u8, reading: ImuReading) -> Result<(), UnknownServo> {
        let sensor =
            self.sensor_mut(id).filter(|s| s.kind() == crate::hw::sensors::SensorKind::Imu).ok_or(UnknownServo(id))?;
        sensor.set_imu(reading);
        Ok(())
    }

    /// Puts the joint at `position` (a hand moving a limp limb, or a start pose).
    pub fn set_present_position(&mut self, id: u8, position: u16) -> Result<(), UnknownServo> {
        self.servo_mut(id)?.set_present_position(position);
        Ok(())
    }

    /// Counters of the in-process client.
    pub fn statistics(&self) -> BusStatistics {
        self.client.statistics()
    }

    /// The read cycle at once, the same bytes as one READ after the other: every READ packet
    /// goes on the line back to back, the servos execute them in order (each answer lands
    /// after the previous one), then each answer is decoded as its own transaction would
    /// decode it. A READ changes no servo, so the results are those of the reads one by one;
    /// where the client would not await an answer (status return level 0, the broadcast id)
    /// the reads go one by one.
    fn read_cycle(&mut self, ids: &[u8], out: &mut [Result<ServoState, BusError>]) {
        let count = ids.len().min(out.len());
        let one_by_one = count > CYCLE_READS
            || self.client.status_return_level() < 1
            || ids.iter().take(count).any(|&id| id == BROADCAST_ID);
        if one_by_one {
            for (&id, slot) in ids.iter().zip(out.iter_mut()) {
                *slot = self.read_state(id);
            }
            return;
        }
        let line = self.read_line.for_ids(ids.get(..count).unwrap_or(&[]));
        self.pending.clear();
        self.read_offset = 0;
        let mut ends = [0usize; CYCLE_READS];
        let mut frames = 0;
        let (servos, pending) = (&mut self.servos, &mut self.pending);
        self.decoder.decode(line, |event| {
            servos.receive(event, pending);
            if let Some(end) = ends.get_mut(frames) {
                *end = pending.len();
            }
            frames += 1;
        });
        if frames != count {
            // Bytes left in the servos' decoder from outside a transaction took part: READs
            // change nothing, so the reads one by one give the answers as they would have been.
            for (&id, slot) in ids.iter().zip(out.iter_mut()) {
                *slot = self.read_state(id);
            }
            return;
        }
        let mut start = 0;
        for ((&id, slot), &end) in ids.iter().zip(out.iter_mut()).zip(ends.iter()).take(count) {
            let answer = self.pending.get(start..end).unwrap_or(&[]);
            let mut bytes = [0u8; READ_STATE_BYTES];
            let outcome = status_from(answer, id, &mut bytes);
            self.client.count_exchange(READ_PACKET, answer.len(), &outcome);
            *slot = outcome.map(|()| ServoState::from_bytes(&bytes));
            start = end;
        }
        self.read_offset = self.pending.len();
    }

    fn transact(&mut self, id: u8, instruction: Instruction<'_>, out: &mut [u8]) -> Result<(), BusError> {
        let mut link = LoopLink {
            servos: &mut self.servos,
            decoder: &mut self.decoder,
            pending: &mut self.pending,
            read_offset: &mut self.read_offset,
        };
        self.client.transact(&mut link, id, instruction, out)
    }
}

/// The in-process line: what the client sends is handled at once, the answers wait in
/// `pending` until the client reads them.
struct LoopLink<'a> {
    servos: &'a mut Servos,
    decoder: &'a mut Decoder,
    pending: &'a mut Vec<u8>,
    read_offset: &'a mut usize,
}

impl Link for LoopLink<'_> {
    fn discard_input(&mut self) -> Result<(), BusError> {
        self.pending.clear();
        *self.read_offset = 0;
        Ok(())
    }

    fn send(&mut self, bytes: &[u8]) -> Result<(), BusError> {
        let (servos, pending) = (&mut *self.servos, &mut *self.pending);
        self.decoder.decode(bytes, |event| servos.receive(event, pending));
        Ok(())
    }

    fn start_response(&mut self) {}

    fn receive(&mut self, buffer: &mut [u8]) -> Result<usize, BusError> {
        let available = self.pending.get(*self.read_offset..).unwrap_or(&[]);
        let count = available.len().min(buffer.len());
        if let (Some(target), Some(source)) = (buffer.get_mut(..count), available.get(..count)) {
            target.copy_from_slice(source);
        }
        *self.read_offset += count;
        Ok(count)
    }

    fn take_received(&mut self) -> Option<&[u8]> {
        let start = (*self.read_offset).min(self.pending.len());
        *self.read_offset = self.pending.len();
        self.pending.get(start..)
    }
}

crate::servo_bus_via_transact!(EmulatedChain, {
    fn read_states(&mut self, ids: &[u8], out: &mut [Result<ServoState, BusError>]) {
        self.read_cycle(ids, out);
    }
});
