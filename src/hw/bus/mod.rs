//! The servo bus: what one real-time cycle does with the servos, behind one trait with two
//! implementations — [`serial::SerialBus`] on a real port and [`emulated::EmulatedChain`] in
//! process. Both speak the same protocol 1.0 bytes through [`transaction::Transactor`].
//!
//! No call allocates: the caller provides the buffers, packets are built on the stack.

/// Implements [`ServoBus`] for a type with a `transact(&mut self, id, Instruction, out)`
/// method: every instruction is one transaction (the serial line, the emulated chain and the
/// world link differ only in how a transaction reaches the servos).
#[macro_export]
///
/// `servo_bus_via_transact!(Type, { fn … })` adds (overriding) methods to the impl.
macro_rules! servo_bus_via_transact {
    ($bus:ty) => {
        $crate::servo_bus_via_transact!($bus, {});
    };
    ($bus:ty, { $($extra:item)* }) => {
        impl $crate::hw::bus::ServoBus for $bus {
            $($extra)*

            fn ping(&mut self, id: u8) -> Result<(), $crate::hw::bus::BusError> {
                self.transact(id, $crate::hw::dynamixel::Instruction::Ping, &mut [])
            }

            fn read(&mut self, id: u8, address: u8, out: &mut [u8]) -> Result<(), $crate::hw::bus::BusError> {
                let length = u8::try_from(out.len())
                    .map_err(|_| $crate::hw::bus::BusError::Request { reason: "READ of more than 255 bytes" })?;
                self.transact(id, $crate::hw::dynamixel::Instruction::Read { address, length }, out)
            }

            fn write(&mut self, id: u8, address: u8, data: &[u8]) -> Result<(), $crate::hw::bus::BusError> {
                self.transact(id, $crate::hw::dynamixel::Instruction::Write { address, data }, &mut [])
            }

            fn reg_write(&mut self, id: u8, address: u8, data: &[u8]) -> Result<(), $crate::hw::bus::BusError> {
                self.transact(id, $crate::hw::dynamixel::Instruction::RegWrite { address, data }, &mut [])
            }

            fn action(&mut self, id: u8) -> Result<(), $crate::hw::bus::BusError> {
                self.transact(id, $crate::hw::dynamixel::Instruction::Action, &mut [])
            }

            fn reset(&mut self, id: u8) -> Result<(), $crate::hw::bus::BusError> {
                self.transact(id, $crate::hw::dynamixel::Instruction::Reset, &mut [])
            }

            fn sync_write_raw(
                &mut self,
                address: u8,
                data_length: u8,
                entries: &[u8],
            ) -> Result<(), $crate::hw::bus::BusError> {
                self.transact(
                    $crate::hw::dynamixel::BROADCAST_ID,
                    $crate::hw::dynamixel::Instruction::SyncWrite { address, data_length, entries },
                    &mut [],
                )
            }
        }
    };
}

pub mod config;
pub mod emulated;
pub mod emulated_sensor;
pub mod emulated_servo;
pub mod pty;
pub mod self_check;
pub mod serial;
pub mod transaction;

use serde::{Deserialize, Serialize};

use crate::hw::dynamixel::ErrorBits;
use crate::hw::servo::control_table::address;
use crate::hw::servo::model::decode_load;
use crate::vocabulary::body::{ServoFaultKind, ServoFaultReport};

pub use config::ServoBusConfig;

/// A failed bus transaction. `Copy` and allocation-free, so the real-time loop can keep and
/// report it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum BusError {
    #[error("servo {id}: no answer")]
    NoAnswer { id: u8 },
    #[error("servo {id}: status packet with a wrong checksum")]
    Checksum { id: u8 },
    #[error("servo {id}: error bits set: {errors}")]
    ServoError { id: u8, errors: ErrorBits },
    #[error("servo {id}: unexpected status packet: {reason}")]
    Malformed { id: u8, reason: &'static str },
    #[error("request cannot be sent: {reason}")]
    Request { reason: &'static str },
    #[error("serial line: {kind}")]
    Io { kind: std::io::ErrorKind },
}

impl BusError {
    /// The servo the error is about, if one.
    pub fn servo_id(&self) -> Option<u8> {
        match *self {
            BusError::NoAnswer { id }
            | BusError::Checksum { id }
            | BusError::ServoError { id, .. }
            | BusError::Malformed { id, .. } => Some(id),
            BusError::Request { .. } | BusError::Io { .. } => None,
        }
    }

    /// The fault as the body reports it upward (R-MOT-9).
    pub fn fault_report(&self) -> Option<ServoFaultReport> {
        let (servo_id, kind) = match *self {
            BusError::NoAnswer { id } => (id, ServoFaultKind::NoAnswer),
            BusError::Checksum { id } | BusError::Malformed { id, .. } => (id, ServoFaultKind::BadChecksum),
            BusError::ServoError { id, errors } => (id, errors.primary()?),
            BusError::Request { .. } | BusError::Io { .. } => return None,
        };
        Some(ServoFaultReport { servo_id, kind })
    }

    /// Worth another try (the line may have been disturbed), as opposed to an answer.
    pub fn is_transient(&self) -> bool {
        matches!(self, BusError::NoAnswer { .. } | BusError::Checksum { .. } | BusError::Malformed { .. })
    }
}

impl From<std::io::Error> for BusError {
    fn from(error: std::io::Error) -> Self {
        BusError::Io { kind: error.kind() }
    }
}

/// Goal position and moving speed of one servo, for the per-cycle SYNC_WRITE.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct GoalCommand {
    pub id: u8,
    /// 0..=1023.
    pub position: u16,
    /// 0..=1023 (0 = the model's maximum).
    pub speed: u16,
}

/// Present position, speed and load of one servo (addresses 36..42, one READ of 6 bytes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct ServoState {
    /// 0..=1023.
    pub position: u16,
    /// Signed speed units (≈0.111 rpm), positive counter-clockwise (towards 1023).
    pub speed: i32,
    /// Signed load, ±1023 = ±100 % of the maximum torque.
    pub load: i32,
}

impl ServoState {
    /// Decodes the 6 bytes read from address 36.
    pub fn from_bytes(bytes: &[u8; 6]) -> Self {
        let word = |i: usize| u16::from_le_bytes([bytes[i], bytes[i + 1]]);
        ServoState { position: word(0), speed: decode_load(word(2)), load: decode_load(word(4)) }
    }
}

/// The most goals one SYNC_WRITE of position + speed can carry: (4 + 1)·N + 4 ≤ 255.
pub const MAX_GOALS_PER_PACKET: usize = 50;

/// A servo bus. Every method is one protocol transaction (plus bounded retries for a serial
/// line); faults come back as [`BusError`], never as a panic.
pub trait ServoBus {
    /// PING; `Ok` when the servo answered.
    fn ping(&mut self, id: u8) -> Result<(), BusError>;

    /// READ of `out.len()` bytes from `address`. On [`BusError::ServoError`] the data the servo
    /// sent is in `out` all the same.
    fn read(&mut self, id: u8, address: u8, out: &mut [u8]) -> Result<(), BusError>;

    /// WRITE of `data` from `address` on. To the broadcast id no answer is awaited.
    fn write(&mut self, id: u8, address: u8, data: &[u8]) -> Result<(), BusError>;

    /// REG_WRITE: registered, executed by [`ServoBus::action`].
    fn reg_write(&mut self, id: u8, address: u8, data: &[u8]) -> Result<(), BusError>;

    /// ACTION (usually to the broadcast id 0xFE).
    fn action(&mut self, id: u8) -> Result<(), BusError>;

    /// RESET to factory settings (the servo's id becomes 1).
    fn reset(&mut self, id: u8) -> Result<(), BusError>;

    /// SYNC_WRITE: `entries` holds N × (id, `data_length` bytes). No answer.
    fn sync_write_raw(&mut self, address: u8, data_length: u8, entries: &[u8]) -> Result<(), BusError>;

    /// SYNC_WRITE of `N` bytes from `address` to each (id, data) entry, built on the stack.
    fn sync_write<const N: usize>(&mut self, address: u8, entries: &[(u8, [u8; N])]) -> Result<(), BusError>
    where
        Self: Sized,
    {
        // Parameters: address, L, then N × (id, L bytes); at most 253 in one packet.
        let stride = N + 1;
        let total = entries.len() * stride;
        if N == 0 || total + 2 > 253 {
            return Err(BusError::Request { reason: "SYNC_WRITE too long for one packet" });
        }
        let mut flat = [0u8; 251];
        for (slot, (id, data)) in flat.chunks_exact_mut(stride).zip(entries) {
            if let Some((first, rest)) = slot.split_first_mut() {
                *first = *id;
                rest.copy_from_slice(data);
            }
        }
        self.sync_write_raw(address, N as u8, flat.get(..total).unwrap_or(&[]))
    }

    /// Goal position + moving speed of every servo in one SYNC_WRITE (the per-cycle command).
    fn sync_write_goals(&mut self, goals: &[GoalCommand]) -> Result<(), BusError> {
        if goals.len() > MAX_GOALS_PER_PACKET {
            return Err(BusError::Request { reason: "more than 50 goals in one SYNC_WRITE" });
        }
        let mut flat = [0u8; MAX_GOALS_PER_PACKET * 5];
        for (slot, goal) in flat.chunks_exact_mut(5).zip(goals) {
            let [p0, p1] = goal.position.to_le_bytes();
            let [s0, s1] = goal.speed.to_le_bytes();
            slot.copy_from_slice(&[goal.id, p0, p1, s0, s1]);
        }
        self.sync_write_raw(address::GOAL_POSITION, 4, flat.get(..goals.len() * 5).unwrap_or(&[]))
    }

    /// Present position, speed and load: one READ of 6 bytes from address 36.
    fn read_state(&mut self, id: u8) -> Result<ServoState, BusError> {
        let mut bytes = [0u8; 6];
        self.read(id, address::PRESENT_POSITION, &mut bytes)?;
        Ok(ServoState::from_bytes(&bytes))
    }

    /// The read cycle: [`ServoBus::read_state`] of every servo in `ids`, in order, each
    /// result in the slot of `out` at the same position (extra slots are left alone). A bus
    /// that can answer the whole cycle at once (the in-process chain) overrides this; the
    /// results are those of the reads one by one.
    fn read_states(&mut self, ids: &[u8], out: &mut [Result<ServoState, BusError>]) {
        for (&id, slot) in ids.iter().zip(out.iter_mut()) {
            *slot = self.read_state(id);
        }
    }

    /// A two-byte register.
    fn read_u16(&mut self, id: u8, address: u8) -> Result<u16, BusError> {
        let mut bytes = [0u8; 2];
        self.read(id, address, &mut bytes)?;
        Ok(u16::from_le_bytes(bytes))
    }

    /// Writes a two-byte register.
    fn write_u16(&mut self, id: u8, address: u8, value: u16) -> Result<(), BusError> {
        self.write(id, address, &value.to_le_bytes())
    }
}
