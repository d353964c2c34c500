//! One emulated Dynamixel servo: its control table, its motion towards the goal, and the
//! physics and faults the simulator imposes.
//!
//! Motion per [`EmulatedServo::step`]: with torque on, the position moves towards the goal
//! position at the moving speed, capped by the model's no-load speed (moving speed 0 = that
//! cap), and stops at a block. Load model:
//!
//! | situation                                   | present load                 | error bit |
//! |---------------------------------------------|------------------------------|-----------|
//! | torque off                                  | 0                            | —         |
//! | free, |external| ≤ torque limit             | −external (holding against it) | —       |
//! | pushing against a block                     | torque limit, towards the goal | —       |
//! | |external| > torque limit (back-driven)     | torque limit, against the load | overload |

use std::time::Duration;

use serde::{Deserialize, Serialize};

use crate::hw::dynamixel::ErrorBits;
use crate::hw::servo::control_table::{address, factory_table, register_covering, TABLE_LENGTH};
use crate::hw::servo::model::{
    encode_load, round_half_away, speed_units_to_steps_per_second, ServoModel, POSITION_MAX, TORQUE_MAX,
};

/// An injected fault.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum FaultMode {
    /// The servo is silent (cable off, dead): it neither answers nor executes anything.
    NoAnswer,
    /// The overload bit is set in every status; alarm shutdown takes torque off.
    Overload,
    /// Temperature above its limit: the overheating bit is set; alarm shutdown takes torque off.
    Overheating,
    /// Supply voltage below the limit: the input-voltage bit is set.
    InputVoltage,
    /// Every status packet it sends carries a wrong checksum.
    CorruptChecksum,
}

/// Which side of a block position the joint is on; it cannot cross to the other.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum BlockSide {
    Below,
    Above,
}

#[derive(Debug, Clone)]
pub struct EmulatedServo {
    model: ServoModel,
    /// The model's no-load speed, position steps per second (fixed per model).
    max_speed: f64,
    table: [u8; TABLE_LENGTH],
    /// Exact position in steps (the table holds it rounded).
    position: f64,
    /// Velocity of the last step, steps per second.
    velocity: f64,
    registered: Option<([u8; TABLE_LENGTH], u8, u8)>,
    block: Option<(f64, BlockSide)>,
    /// Signed fraction of the maximum torque, positive towards 1023.
    external_load: f64,
    fault: Option<FaultMode>,
    /// The overload bit from being back-driven.
    overloaded: bool,
    /// The last step of this length (seconds) changed nothing, and nothing was changed since:
    /// the next step of the same length would change nothing either (a servo at rest).
    settled_for: Option<f64>,
}

/// Why a write was refused.
pub(crate) type WriteResult = Result<(), ErrorBits>;

/// Whether two control tables hold the same bytes: eight bytes at a time, inline (the servo
/// compares its table before and after every write and every step; a library `memcmp` call
/// per comparison cost more than the comparison).
fn same_table(a: &[u8; TABLE_LENGTH], b: &[u8; TABLE_LENGTH]) -> bool {
    let words = |table: &[u8; TABLE_LENGTH]| {
        let mut chunks = table.chunks_exact(8);
        let mut folded = [0u64; TABLE_LENGTH.div_ceil(8)];
        for (slot, chunk) in folded.iter_mut().zip(chunks.by_ref()) {
            let mut word = [0u8; 8];
            word.copy_from_slice(chunk);
            *slot = u64::from_le_bytes(word);
        }
        let remainder = chunks.remainder();
        if let Some(last) = folded.last_mut().filter(|_| !remainder.is_empty()) {
            let mut word = [0u8; 8];
            word[..remainder.len()].copy_from_slice(remainder);
            *last = u64::from_le_bytes(word);
        }
        folded
    };
    let (a, b) = (words(a), words(b));
    a.iter().zip(&b).fold(0u64, |difference, (x, y)| difference | (x ^ y)) == 0
}

impl EmulatedServo {
    pub fn new(model: ServoModel, id: u8) -> Self {
        let table = factory_table(model, id);
        Self {
            model,
            max_speed: model.no_load_steps_per_second(),
            table,
            position: 512.0,
            velocity: 0.0,
            registered: None,
            block: None,
            external_load: 0.0,
            fault: None,
            overloaded: false,
            settled_for: None,
        }
    }

    pub fn model(&self) -> ServoModel {
        self.model
    }
    pub fn id(&self) -> u8 {
        self.byte(address::ID)
    }
    pub fn table(&self) -> &[u8; TABLE_LENGTH] {
        &self.table
    }
    pub fn fault(&self) -> Option<FaultMode> {
        self.fault
    }
    pub fn byte(&self, address: u8) -> u8 {
        self.table.get(usize::from(address)).copied().unwrap_or(0)
    }
    pub fn word(&self, address: u8) -> u16 {
        u16::from_le_bytes([self.byte(address), self.byte(address.saturating_add(1))])
    }
    fn set_byte(&mut self, address: u8, value: u8) {
        if let Some(slot) = self.table.get_mut(usize::from(address)) {
            *slot = value;
        }
    }
    fn set_word(&mut self, address: u8, value: u16) {
        let [low, high] = value.to_le_bytes();
        self.set_byte(address, low);
        self.set_byte(address.saturating_add(1), high);
    }

    pub fn present_position(&self) -> u16 {
        self.word(address::PRESENT_POSITION)
    }
    pub fn goal_position(&self) -> u16 {
        self.word(address::GOAL_POSITION)
    }
    pub fn torque_enabled(&self) -> bool {
        self.byte(address::TORQUE_ENABLE) != 0
    }
    pub fn status_return_level(&self) -> u8 {
        self.byte(address::STATUS_RETURN_LEVEL)
    }

    /// The persistent error bits (faults and physics) every status carries.
    pub fn persistent_errors(&self) -> ErrorBits {
        let mut bits = 0;
        match self.fault {
            Some(FaultMode::Overload) => bits |= ErrorBits::OVERLOAD,
            Some(FaultMode::Overheating) => bits |= ErrorBits::OVERHEATING,
            Some(FaultMode::InputVoltage) => bits |= ErrorBits::INPUT_VOLTAGE,
            Some(FaultMode::NoAnswer) | Some(FaultMode::CorruptChecksum) | None => {}
        }
        if self.overloaded {
            bits |= ErrorBits::OVERLOAD;
        }
        ErrorBits(bits)
    }

    pub(crate) fn set_fault(&mut self, fault: Option<FaultMode>) {
        self.settled_for = None;
        self.fault = fault;
        let (temperature, voltage) = match fault {
            Some(FaultMode::Overheating) => (self.byte(address::TEMPERATURE_LIMIT).saturating_add(5), 120),
            Some(FaultMode::InputVoltage) => (32, self.byte(address::LOW_VOLTAGE_LIMIT).saturating_sub(5)),
            _ => (32, 120),
        };
        self.set_byte(address::PRESENT_TEMPERATURE, temperature);
        self.set_byte(address::PRESENT_VOLTAGE, voltage);
        self.apply_alarm_shutdown();
    }

    pub(crate) fn set_block(&mut self, limit: Option<u16>) {
        self.settled_for = None;
        self.block = limit.map(|limit| {
            let limit = f64::from(limit.min(POSITION_MAX));
            (limit, if self.position <= limit { BlockSide::Below } else { BlockSide::Above })
        });
    }

    pub(crate) fn set_external_load(&mut self, load: f64) {
        self.settled_for = None;
        self.external_load = if load.is_finite() { load.clamp(-1.0, 1.0) } else { 0.0 };
    }

    /// Moves the joint by hand (torque off, like recording a motion) or places it.
    pub(crate) fn set_present_position(&mut self, position: u16) {
        self.settled_for = None;
        self.position = f64::from(position.min(POSITION_MAX));
        self.set_word(address::PRESENT_POSITION, position.min(POSITION_MAX));
    }

    pub(crate) fn set_angle_limits(&mut self, cw: u16, ccw: u16) {
        self.settled_for = None;
        self.set_word(address::CW_ANGLE_LIMIT, cw.min(POSITION_MAX));
        self.set_word(address::CCW_ANGLE_LIMIT, ccw.min(POSITION_MAX));
    }

    pub(crate) fn set_torque(&mut self, on: bool) {
        self.settled_for = None;
        self.set_byte(address::TORQUE_ENABLE, u8::from(on));
    }

    /// Alarm shutdown: a fault whose bit is in address 18 takes the torque off.
    fn apply_alarm_shutdown(&mut self) {
        if self.persistent_errors().0 & self.byte(address::ALARM_SHUTDOWN) != 0 {
            self.set_byte(address::TORQUE_ENABLE, 0);
        }
    }

    /// Bytes `address .. address + length`, with the present values up to date.
    pub(crate) fn read(&self, address: u8, length: u8) -> Result<&[u8], ErrorBits> {
        let start = usize::from(address);
        let end = start + usize::from(length);
        if length == 0 || end > TABLE_LENGTH {
            return Err(ErrorBits(ErrorBits::RANGE));
        }
        self.table.get(start..end).ok_or(ErrorBits(ErrorBits::RANGE))
    }

    /// Checks a write: every byte lands in a writable register, every value is in its range,
    /// a goal position lies within the angle limits — all read from the table as it would be
    /// after the write, without building that table.
    fn check_write(&self, address: u8, data: &[u8]) -> WriteResult {
        let start = usize::from(address);
        let end = start + data.len();
        if data.is_empty() || end > TABLE_LENGTH {
            return Err(ErrorBits(ErrorBits::RANGE));
        }
        // A byte of the table after the write.
        let after = |index: usize| match index.checked_sub(start).and_then(|offset| data.get(offset)) {
            Some(&byte) => byte,
            None => self.table.get(index).copied().unwrap_or(0),
        };
        let word = |index: usize| u16::from_le_bytes([after(index), after(index + 1)]);
        let mut touched = start;
        while touched < end {
            let Some(register) = u8::try_from(touched).ok().and_then(register_covering) else {
                return Err(ErrorBits(ErrorBits::RANGE));
            };
            if !register.writable {
                return Err(ErrorBits(ErrorBits::RANGE));
            }
            let at = usize::from(register.address);
            let value = match register.size {
                2 => word(at),
                _ => u16::from(after(at)),
            };
            if value < register.min || value > register.max {
                return Err(ErrorBits(ErrorBits::RANGE));
            }
            touched = at + usize::from(register.size);
        }
        let goal_written = start < usize::from(address::GOAL_POSITION) + 2 && end > usize::from(address::GOAL_POSITION);
        if goal_written {
            let goal = word(usize::from(address::GOAL_POSITION));
            let cw = word(usize::from(address::CW_ANGLE_LIMIT));
            let ccw = word(usize::from(address::CCW_ANGLE_LIMIT));
            if goal < cw || goal > ccw {
                return Err(ErrorBits(ErrorBits::ANGLE_LIMIT));
            }
        }
        Ok(())
    }

    /// The table with `data` written from `address` (checked by [`Self::check_write`]).
    fn written(&self, address: u8, data: &[u8]) -> [u8; TABLE_LENGTH] {
        let mut next = self.table;
        let start = usize::from(address);
        if let Some(target) = next.get_mut(start..start + data.len()) {
            target.copy_from_slice(data);
        }
        next
    }

    /// WRITE: applied whole or not at all. Writing the goal position turns torque on.
    pub(crate) fn write(&mut self, address: u8, data: &[u8]) -> WriteResult {
        self.check_write(address, data)?;
        let before = self.table;
        let start = usize::from(address);
        if let Some(target) = self.table.get_mut(start..start + data.len()) {
            target.copy_from_slice(data);
        }
        self.after_commit(address, data.len());
        // A write changes only the table; the same values again (the per-cycle goals of a
        // servo at rest) leave it settled.
        if !same_table(&self.table, &before) {
            self.settled_for = None;
        }
        Ok(())
    }

    fn commit(&mut self, next: [u8; TABLE_LENGTH], address: u8, length: usize) {
        self.table = next;
        self.after_commit(address, length);
    }

    /// What a committed write of `length` bytes from `address` causes.
    fn after_commit(&mut self, address: u8, length: usize) {
        let end = usize::from(address) + length;
        let goal_written =
            usize::from(address) < usize::from(address::GOAL_POSITION) + 2 && end > usize::from(address::GOAL_POSITION);
        if goal_written {
            self.set_byte(address::TORQUE_ENABLE, 1);
        }
        self.apply_alarm_shutdown();
    }

    /// REG_WRITE: checked now, applied on ACTION.
    pub(crate) fn reg_write(&mut self, address: u8, data: &[u8]) -> WriteResult {
        self.settled_for = None;
        self.check_write(address, data)?;
        let next = self.written(address, data);
        self.registered = Some((next, address, data.len() as u8));
        self.set_byte(address::REGISTERED, 1);
        Ok(())
    }

    /// ACTION: applies the registered write; without one it is an instruction error.
    pub(crate) fn action(&mut self) -> WriteResult {
        self.settled_for = None;
        let Some((next, address, length)) = self.registered.take() else {
            return Err(ErrorBits(ErrorBits::INSTRUCTION));
        };
        // The registered table was checked when registered; only the written bytes change
        // (the present values may have moved since).
        let mut merged = self.table;
        let start = usize::from(address);
        let end = start + usize::from(length);
        if let (Some(target), Some(source)) = (merged.get_mut(start..end), next.get(start..end)) {
            target.copy_from_slice(source);
        }
        self.set_byte(address::REGISTERED, 0);
        merged[usize::from(address::REGISTERED)] = 0;
        self.commit(merged, address, usize::from(length));
        Ok(())
    }

    /// RESET: factory table (id 1), position kept.
    pub(crate) fn reset(&mut self) {
        self.settled_for = None;
        self.table = factory_table(self.model, 1);
        self.set_word(address::GOAL_POSITION, self.position.round() as u16);
        self.registered = None;
        let fault = self.fault;
        self.set_fault(fault);
        self.refresh_present();
    }

    /// Advances the physics by `dt`.
    pub fn step(&mut self, dt: Duration) {
        let seconds = dt.as_secs_f64();
        if seconds <= 0.0 || self.settled_for == Some(seconds) {
            return;
        }
        let table = self.table;
        let before = (self.position.to_bits(), self.velocity.to_bits(), self.overloaded);
        self.advance(seconds);
        let after = (self.position.to_bits(), self.velocity.to_bits(), self.overloaded);
        self.settled_for = (before == after && same_table(&table, &self.table)).then_some(seconds);
    }

    /// The physics of one step of `seconds` (> 0).
    fn advance(&mut self, seconds: f64) {
        let torque_limit = f64::from(self.word(address::TORQUE_LIMIT).min(self.word(address::MAX_TORQUE)));
        let limit_fraction = torque_limit / f64::from(TORQUE_MAX);
        let max_speed = self.max_speed;
        let start = self.position;
        let mut load = 0.0;
        self.overloaded = false;
        let back_driven = self.external_load.abs() > limit_fraction || !self.torque_enabled();
        if back_driven {
            // The joint yields to the external load, faster the more it exceeds the motor.
            let excess = if self.torque_enabled() {
                self.external_load.abs() - limit_fraction
            } else {
                self.external_load.abs()
            };
            let speed = max_speed * excess.clamp(0.0, 1.0);
            self.position += self.external_load.signum() * speed * seconds;
            if self.torque_enabled() {
                self.overloaded = self.external_load != 0.0;
                load = -self.external_load.signum() * torque_limit;
            }
        } else {
            let goal = f64::from(self.goal_position());
            let commanded = f64::from(self.word(address::MOVING_SPEED));
            let speed =
                if commanded == 0.0 { max_speed } else { speed_units_to_steps_per_second(commanded).min(max_speed) };
            let step = speed * seconds;
            let error = goal - self.position;
            self.position += error.clamp(-step, step);
            load = -self.external_load * f64::from(TORQUE_MAX);
        }
        if let Some((limit, side)) = self.block {
            let pushed = match side {
                BlockSide::Below if self.position > limit => Some(1.0),
                BlockSide::Above if self.position < limit => Some(-1.0),
                _ => None,
            };
            if let Some(direction) = pushed {
                self.position = limit;
                if self.torque_enabled() && !self.overloaded {
                    load = direction * torque_limit;
                }
            }
        }
        self.position = self.position.clamp(0.0, f64::from(POSITION_MAX));
        self.velocity = (self.position - start) / seconds;
        self.set_word(address::PRESENT_LOAD, encode_load(round_half_away(load) as i32));
        self.refresh_present();
        self.apply_alarm_shutdown();
    }

    fn refresh_present(&mut self) {
        let position = round_half_away(self.position) as u16;
        self.set_word(address::PRESENT_POSITION, position);
        let units = crate::hw::servo::model::steps_per_second_to_speed_units(self.velocity);
        self.set_word(address::PRESENT_SPEED, encode_load(round_half_away(units) as i32));
        let moving = self.velocity.abs() > 1e-9 || (self.torque_enabled() && position != self.goal_position());
        self.set_byte(address::MOVING, u8::from(moving));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_are_the_same_only_when_every_byte_is() {
        let table = [7u8; TABLE_LENGTH];
        assert!(same_table(&table, &table));
        for index in 0..TABLE_LENGTH {
            let mut other = table;
            other[index] ^= 0x10;
            assert!(!same_table(&table, &other), "byte {index}");
        }
    }
}
