//! The protocol 1.0 control table of the AX-12 / RX-28 / RX-64 (the three share one layout):
//! addresses, sizes, access and the range of values a write may carry.

use super::model::ServoModel;

/// Addresses (protocol notes §2).
pub mod address {
    pub const MODEL_NUMBER: u8 = 0;
    pub const FIRMWARE_VERSION: u8 = 2;
    pub const ID: u8 = 3;
    pub const BAUD_RATE: u8 = 4;
    pub const RETURN_DELAY_TIME: u8 = 5;
    pub const CW_ANGLE_LIMIT: u8 = 6;
    pub const CCW_ANGLE_LIMIT: u8 = 8;
    pub const TEMPERATURE_LIMIT: u8 = 11;
    pub const LOW_VOLTAGE_LIMIT: u8 = 12;
    pub const HIGH_VOLTAGE_LIMIT: u8 = 13;
    pub const MAX_TORQUE: u8 = 14;
    pub const STATUS_RETURN_LEVEL: u8 = 16;
    pub const ALARM_LED: u8 = 17;
    pub const ALARM_SHUTDOWN: u8 = 18;
    pub const TORQUE_ENABLE: u8 = 24;
    pub const LED: u8 = 25;
    pub const CW_COMPLIANCE_MARGIN: u8 = 26;
    pub const CCW_COMPLIANCE_MARGIN: u8 = 27;
    pub const CW_COMPLIANCE_SLOPE: u8 = 28;
    pub const CCW_COMPLIANCE_SLOPE: u8 = 29;
    pub const GOAL_POSITION: u8 = 30;
    pub const MOVING_SPEED: u8 = 32;
    pub const TORQUE_LIMIT: u8 = 34;
    pub const PRESENT_POSITION: u8 = 36;
    pub const PRESENT_SPEED: u8 = 38;
    pub const PRESENT_LOAD: u8 = 40;
    pub const PRESENT_VOLTAGE: u8 = 42;
    pub const PRESENT_TEMPERATURE: u8 = 43;
    pub const REGISTERED: u8 = 44;
    pub const MOVING: u8 = 46;
    pub const LOCK: u8 = 47;
    pub const PUNCH: u8 = 48;
}

/// The table's length: addresses 0..TABLE_LENGTH exist.
pub const TABLE_LENGTH: usize = 50;

/// One register of the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Register {
    pub name: &'static str,
    pub address: u8,
    /// 1 or 2 bytes (little-endian).
    pub size: u8,
    pub writable: bool,
    /// In EEPROM (kept over power cycles) rather than RAM.
    pub eeprom: bool,
    /// The values a write may carry, inclusive.
    pub min: u16,
    pub max: u16,
}

const fn register(name: &'static str, address: u8, size: u8, writable: bool, min: u16, max: u16) -> Register {
    Register { name, address, size, writable, eeprom: address < 24, min, max }
}

/// Every register, by address.
pub const REGISTERS: [Register; 32] = [
    register("model number", address::MODEL_NUMBER, 2, false, 0, 0xFFFF),
    register("firmware version", address::FIRMWARE_VERSION, 1, false, 0, 0xFF),
    register("id", address::ID, 1, true, 0, 253),
    register("baud rate", address::BAUD_RATE, 1, true, 0, 254),
    register("return delay time", address::RETURN_DELAY_TIME, 1, true, 0, 254),
    register("cw angle limit", address::CW_ANGLE_LIMIT, 2, true, 0, 1023),
    register("ccw angle limit", address::CCW_ANGLE_LIMIT, 2, true, 0, 1023),
    register("temperature limit", address::TEMPERATURE_LIMIT, 1, true, 0, 150),
    register("low voltage limit", address::LOW_VOLTAGE_LIMIT, 1, true, 50, 250),
    register("high voltage limit", address::HIGH_VOLTAGE_LIMIT, 1, true, 50, 250),
    register("max torque", address::MAX_TORQUE, 2, true, 0, 1023),
    register("status return level", address::STATUS_RETURN_LEVEL, 1, true, 0, 2),
    register("alarm led", address::ALARM_LED, 1, true, 0, 127),
    register("alarm shutdown", address::ALARM_SHUTDOWN, 1, true, 0, 127),
    register("torque enable", address::TORQUE_ENABLE, 1, true, 0, 1),
    register("led", address::LED, 1, true, 0, 1),
    register("cw compliance margin", address::CW_COMPLIANCE_MARGIN, 1, true, 0, 254),
    register("ccw compliance margin", address::CCW_COMPLIANCE_MARGIN, 1, true, 0, 254),
    register("cw compliance slope", address::CW_COMPLIANCE_SLOPE, 1, true, 1, 254),
    register("ccw compliance slope", address::CCW_COMPLIANCE_SLOPE, 1, true, 1, 254),
    register("goal position", address::GOAL_POSITION, 2, true, 0, 1023),
    register("moving speed", address::MOVING_SPEED, 2, true, 0, 1023),
    register("torque limit", address::TORQUE_LIMIT, 2, true, 0, 1023),
    register("present position", address::PRESENT_POSITION, 2, false, 0, 1023),
    register("present speed", address::PRESENT_SPEED, 2, false, 0, 2047),
    register("present load", address::PRESENT_LOAD, 2, false, 0, 2047),
    register("present voltage", address::PRESENT_VOLTAGE, 1, false, 0, 255),
    register("present temperature", address::PRESENT_TEMPERATURE, 1, false, 0, 255),
    register("registered", address::REGISTERED, 1, false, 0, 1),
    register("moving", address::MOVING, 1, false, 0, 1),
    register("lock", address::LOCK, 1, true, 0, 1),
    register("punch", address::PUNCH, 2, true, 0, 1023),
];

/// The register starting at `address`, if one does.
pub fn register_at(address: u8) -> Option<&'static Register> {
    REGISTERS.iter().find(|r| r.address == address)
}

/// Marks an address no register covers in [`COVERING`].
const UNCOVERED: u8 = u8::MAX;

/// For every table address, the position in [`REGISTERS`] of the register covering it (the
/// first one, as a search from the front finds it), computed at compile time: a WRITE checks
/// each register it touches, every cycle, for every servo.
const COVERING: [u8; TABLE_LENGTH] = {
    let mut covering = [UNCOVERED; TABLE_LENGTH];
    let mut index = REGISTERS.len();
    while index > 0 {
        index -= 1;
        let register = &REGISTERS[index];
        let mut byte = register.address as usize;
        while byte < register.address as usize + register.size as usize && byte < TABLE_LENGTH {
            covering[byte] = index as u8;
            byte += 1;
        }
    }
    covering
};

/// The register that covers `address` (its first or second byte).
pub fn register_covering(address: u8) -> Option<&'static Register> {
    match COVERING.get(usize::from(address)) {
        Some(&index) if index != UNCOVERED => REGISTERS.get(usize::from(index)),
        _ => None,
    }
}

/// The factory control table of a model with the given id (baud 1 = 1 Mbps, return delay
/// 250 = 500 µs, status return level 2, angle limits 0..1023, torque off, goal = centre,
/// 12.0 V, 32 °C).
pub fn factory_table(model: ServoModel, id: u8) -> [u8; TABLE_LENGTH] {
    let mut table = [0u8; TABLE_LENGTH];
    let mut set = |address: u8, size: u8, value: u16| {
        let bytes = value.to_le_bytes();
        for i in 0..usize::from(size) {
            if let (Some(slot), Some(byte)) = (table.get_mut(usize::from(address) + i), bytes.get(i)) {
                *slot = *byte;
            }
        }
    };
    set(address::MODEL_NUMBER, 2, model.model_number());
    set(address::FIRMWARE_VERSION, 1, 24);
    set(address::ID, 1, u16::from(id));
    set(address::BAUD_RATE, 1, 1);
    set(address::RETURN_DELAY_TIME, 1, 250);
    set(address::CW_ANGLE_LIMIT, 2, 0);
    set(address::CCW_ANGLE_LIMIT, 2, 1023);
    set(address::TEMPERATURE_LIMIT, 1, 80);
    set(address::LOW_VOLTAGE_LIMIT, 1, 60);
    set(address::HIGH_VOLTAGE_LIMIT, 1, if model == ServoModel::Rx64 { 190 } else { 160 });
    set(address::MAX_TORQUE, 2, 1023);
    set(address::STATUS_RETURN_LEVEL, 1, 2);
    set(address::ALARM_LED, 1, 0x24);
    set(address::ALARM_SHUTDOWN, 1, 0x24);
    set(address::CW_COMPLIANCE_MARGIN, 1, 1);
    set(address::CCW_COMPLIANCE_MARGIN, 1, 1);
    set(address::CW_COMPLIANCE_SLOPE, 1, 32);
    set(address::CCW_COMPLIANCE_SLOPE, 1, 32);
    set(address::GOAL_POSITION, 2, 512);
    set(address::TORQUE_LIMIT, 2, 1023);
    set(address::PRESENT_POSITION, 2, 512);
    set(address::PRESENT_VOLTAGE, 1, 120);
    set(address::PRESENT_TEMPERATURE, 1, 32);
    set(address::PUNCH, 2, 32);
    table
}

/// The baud rate of a baud-rate register value: 2 000 000 / (value + 1).
pub fn baud_of_register(value: u8) -> u32 {
    2_000_000 / (u32::from(value) + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn registers_do_not_overlap_and_fit_the_table() {
        for (i, a) in REGISTERS.iter().enumerate() {
            assert!(usize::from(a.address) + usize::from(a.size) <= TABLE_LENGTH, "{}", a.name);
            for b in REGISTERS.iter().skip(i + 1) {
                assert!(a.address + a.size <= b.address, "{} overlaps {}", a.name, b.name);
            }
        }
        assert_eq!(register_covering(31).map(|r| r.name), Some("goal position"));
        assert_eq!(register_covering(10), None);
        // The table agrees with a search of the register list at every address.
        for address in 0..=u8::MAX {
            let searched = REGISTERS.iter().find(|r| address >= r.address && address < r.address + r.size);
            assert_eq!(register_covering(address).map(|r| r.name), searched.map(|r| r.name), "address {address}");
        }
    }

    #[test]
    fn factory_table_holds_model_number_and_id() {
        let table = factory_table(ServoModel::Rx28, 7);
        assert_eq!(&table[0..2], &[28, 0]);
        assert_eq!(table[3], 7);
        assert_eq!(baud_of_register(table[4]), 1_000_000);
        assert_eq!(baud_of_register(34), 57_142);
    }
}
