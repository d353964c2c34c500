//! The start-up self-check of a robot's bus: every device the body profile declares (servos and
//! sensor devices) is pinged and its identity and health read — model number, firmware
//! version, supply voltage and, for servos, temperature — before the real-time loop starts.
//!
//! A robot without a leg servo cannot walk and one without a foot sensor cannot tell that it
//! fell: either stops the start ([`SelfCheck::verdict`]). Anything else missing or odd (an arm
//! servo silent, a wrong model, error bits such as overheating) is a warning the robot starts
//! with, since the body degrades around it (R-MOT-9).
//!
//! The check speaks only [`ServoBus`], so it runs the same against a serial line and an
//! in-process [`super::emulated::EmulatedChain`].
//!
//! One file on purpose: the check, its table and its verdict are read together; a third of the
//! file is its tests against an in-process chain.

use std::fmt::Write as _;

use super::{BusError, ServoBus};
use crate::hw::dynamixel::ErrorBits;
use crate::hw::sensors::SensorKind;
use crate::hw::servo::control_table::address;
use crate::hw::servo::model::ServoModel;
use crate::hw::servo::profile::{BodyProfile, Limb};

/// What a device on the bus is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DeviceKind {
    Servo {
        model: ServoModel,
        limb: Limb,
    },
    /// A foot pressure module or the IMU sub-controller.
    Sensor(SensorKind),
}

/// Where the IMU keeps its supply voltage (0.1 V units; protocol notes §3). Servos keep theirs
/// at [`address::PRESENT_VOLTAGE`]; a foot module has none.
pub const IMU_VOLTAGE: u8 = 50;

/// One device the profile declares.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExpectedDevice {
    pub id: u8,
    pub name: String,
    pub kind: DeviceKind,
}

impl ExpectedDevice {
    /// Without it the robot must not start: a leg servo (no walk, no stand-up) or a foot
    /// sensor (no fall detection, no standing check).
    pub fn required(&self) -> bool {
        match self.kind {
            DeviceKind::Servo { limb, .. } => limb.is_leg(),
            DeviceKind::Sensor(kind) => kind.is_foot(),
        }
    }

    /// What the device is, for a person: "RX-64 servo of the left leg".
    pub fn what(&self) -> String {
        match self.kind {
            DeviceKind::Servo { model, limb } => format!("{} servo of the {}", model.name(), limb_words(limb)),
            DeviceKind::Sensor(kind) if kind.is_foot() => format!("{} module", kind.name()),
            DeviceKind::Sensor(kind) => kind.name().into(),
        }
    }

    /// The model number the profile expects at address 0.
    fn expected_model_number(&self) -> u16 {
        match self.kind {
            DeviceKind::Servo { model, .. } => model.model_number(),
            DeviceKind::Sensor(kind) => kind.model_number(),
        }
    }

    /// A model number's name for the table.
    fn model_name(&self, number: u16) -> String {
        match self.kind {
            DeviceKind::Servo { .. } => {
                ServoModel::from_model_number(number).map(|m| m.name().to_string()).unwrap_or(number.to_string())
            }
            DeviceKind::Sensor(kind) if number == kind.model_number() => {
                if kind.is_foot() { "foot" } else { "IMU" }.into()
            }
            DeviceKind::Sensor(_) => number.to_string(),
        }
    }
}

fn limb_words(limb: Limb) -> &'static str {
    match limb {
        Limb::Head => "head",
        Limb::Torso => "torso",
        Limb::LeftArm => "left arm",
        Limb::RightArm => "right arm",
        Limb::LeftLeg => "left leg",
        Limb::RightLeg => "right leg",
    }
}

/// Every servo of the profile, in bus order.
pub fn profile_servos(profile: &BodyProfile) -> Vec<ExpectedDevice> {
    profile
        .servo
        .iter()
        .map(|s| ExpectedDevice {
            id: s.id,
            name: s.name.clone(),
            kind: DeviceKind::Servo { model: s.model, limb: s.limb },
        })
        .collect()
}

/// Every device the profile declares: its servos in bus order, then its sensor devices.
pub fn expected_devices(profile: &BodyProfile) -> Vec<ExpectedDevice> {
    let mut devices = profile_servos(profile);
    devices.extend(profile.sensor.iter().map(|sensor| {
        ExpectedDevice {
            id: sensor.id,
            name: match sensor.kind {
                SensorKind::RightFoot => "right_foot_pressure",
                SensorKind::LeftFoot => "left_foot_pressure",
                SensorKind::Imu => "imu",
            }
            .into(),
            kind: DeviceKind::Sensor(sensor.kind),
        }
    }));
    devices
}

/// How a device answered.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DeviceStatus {
    Ok,
    /// No answer to PING (after the bus's retries).
    Missing,
    /// It answers, with another model number than the profile's.
    WrongModel {
        found: u16,
    },
    /// It answers with error bits set (overheating, input voltage, …).
    Errors(ErrorBits),
    /// It answers PING, but a READ failed.
    Unreadable(BusError),
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DeviceRow {
    pub device: ExpectedDevice,
    pub model: Option<u16>,
    pub firmware: Option<u8>,
    /// 0.1 V units.
    pub voltage: Option<u8>,
    /// °C (servos only).
    pub temperature: Option<u8>,
    pub status: DeviceStatus,
}

impl DeviceRow {
    /// The device does not stop the start.
    pub fn acceptable(&self) -> bool {
        !self.device.required() || !matches!(self.status, DeviceStatus::Missing | DeviceStatus::Unreadable(_))
    }

    fn status_text(&self) -> String {
        let severity = if self.acceptable() { "warning" } else { "FAILED" };
        match self.status {
            DeviceStatus::Ok => "ok".into(),
            DeviceStatus::Missing => format!("{severity}: no answer"),
            DeviceStatus::WrongModel { found } => format!(
                "warning: model {found} ({}), the profile says {}",
                self.device.model_name(found),
                self.device.model_name(self.device.expected_model_number())
            ),
            DeviceStatus::Errors(bits) => format!("warning: {bits}"),
            DeviceStatus::Unreadable(error) => format!("{severity}: {error}"),
        }
    }
}

/// The check's result: one row per device, in the order checked.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SelfCheck {
    pub rows: Vec<DeviceRow>,
}

/// The start is refused: the first device that must be there and is not.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("self-check failed: {count} required device(s) missing; first: id {id} ({name}, {what}): {reason}")]
pub struct SelfCheckFailed {
    pub id: u8,
    pub name: String,
    pub what: String,
    pub reason: String,
    pub count: usize,
}

impl SelfCheck {
    /// Pings and reads every device in `devices`, in order.
    pub fn run(bus: &mut dyn ServoBus, devices: &[ExpectedDevice]) -> SelfCheck {
        SelfCheck { rows: devices.iter().map(|device| check_device(bus, device)).collect() }
    }

    /// Every required device answered: the robot may start.
    pub fn may_start(&self) -> bool {
        self.rows.iter().all(DeviceRow::acceptable)
    }

    /// `Ok` when the robot may start, else the first required device missing.
    pub fn verdict(&self) -> Result<(), SelfCheckFailed> {
        let failed: Vec<&DeviceRow> = self.rows.iter().filter(|row| !row.acceptable()).collect();
        match failed.first() {
            None => Ok(()),
            Some(row) => Err(SelfCheckFailed {
                id: row.device.id,
                name: row.device.name.clone(),
                what: row.device.what(),
                reason: match row.status {
                    DeviceStatus::Unreadable(error) => error.to_string(),
                    _ => "no answer".into(),
                },
                count: failed.len(),
            }),
        }
    }

    /// The ids that answered (the real-time loop's settings go to these).
    pub fn present_ids(&self) -> Vec<u8> {
        self.rows.iter().filter(|row| row.status != DeviceStatus::Missing).map(|row| row.device.id).collect()
    }

    /// Rows with anything but `ok`.
    pub fn warnings(&self) -> usize {
        self.rows.iter().filter(|row| row.acceptable() && row.status != DeviceStatus::Ok).count()
    }

    /// The table for the console: id, name, model, firmware, voltage, temperature, status.
    pub fn table(&self) -> String {
        let mut text = String::new();
        let _ = writeln!(
            text,
            "{:>3}  {:<22} {:<6} {:>8} {:>8} {:>6}  status",
            "id", "name", "model", "firmware", "voltage", "temp"
        );
        for row in &self.rows {
            let model = row.model.map(|number| row.device.model_name(number)).unwrap_or("-".into());
            let firmware = row.firmware.map(|f| f.to_string()).unwrap_or("-".into());
            let voltage = row.voltage.map(|v| format!("{:.1} V", f64::from(v) / 10.0)).unwrap_or("-".into());
            let temperature = row.temperature.map(|t| format!("{t} °C")).unwrap_or("-".into());
            let _ = writeln!(
                text,
                "{:>3}  {:<22} {:<6} {:>8} {:>8} {:>6}  {}",
                row.device.id,
                row.device.name,
                model,
                firmware,
                voltage,
                temperature,
                row.status_text()
            );
        }
        let answered = self.rows.iter().filter(|row| row.status != DeviceStatus::Missing).count();
        let _ = write!(
            text,
            "{answered} of {} devices answered, {} warning(s): {}",
            self.rows.len(),
            self.warnings(),
            if self.may_start() { "the robot may start" } else { "the robot must not start" }
        );
        text
    }
}

/// How often a device that does not answer is pinged before it counts as missing.
const PING_ATTEMPTS: usize = 3;

/// PING, then model and firmware (one READ of 3 bytes from address 0), then a servo's voltage
/// and temperature (one READ of 2 bytes from address 42) or the IMU's voltage.
fn check_device(bus: &mut dyn ServoBus, device: &ExpectedDevice) -> DeviceRow {
    let mut row = DeviceRow {
        device: device.clone(),
        model: None,
        firmware: None,
        voltage: None,
        temperature: None,
        status: DeviceStatus::Ok,
    };
    let mut errors = ErrorBits::NONE;
    // Error bits are the device's news, not a failed read: the data came all the same.
    let mut note = |result: Result<(), BusError>| match result {
        Ok(()) => Ok(()),
        Err(BusError::ServoError { errors: bits, .. }) => {
            errors = ErrorBits(errors.0 | bits.0);
            Ok(())
        }
        Err(error) => Err(error),
    };
    // A single lost answer (a busy line, a late reply) must not stop a start: a device counts as
    // silent only when it stays silent through every attempt.
    let mut pinged = note(bus.ping(device.id));
    for _ in 1..PING_ATTEMPTS {
        if !matches!(pinged, Err(BusError::NoAnswer { .. })) {
            break;
        }
        pinged = note(bus.ping(device.id));
    }
    if let Err(error) = pinged {
        row.status = match error {
            BusError::NoAnswer { .. } => DeviceStatus::Missing,
            other => DeviceStatus::Unreadable(other),
        };
        return row;
    }
    let mut identity = [0u8; 3];
    if let Err(error) = note(bus.read(device.id, address::MODEL_NUMBER, &mut identity)) {
        row.status = DeviceStatus::Unreadable(error);
        return row;
    }
    let [low, high, firmware] = identity;
    let model = u16::from_le_bytes([low, high]);
    row.model = Some(model);
    row.firmware = Some(firmware);
    let health = match device.kind {
        DeviceKind::Servo { .. } => {
            let mut bytes = [0u8; 2];
            note(bus.read(device.id, address::PRESENT_VOLTAGE, &mut bytes)).map(|()| (Some(bytes[0]), Some(bytes[1])))
        }
        DeviceKind::Sensor(SensorKind::Imu) => {
            let mut byte = [0u8; 1];
            note(bus.read(device.id, IMU_VOLTAGE, &mut byte)).map(|()| (Some(byte[0]), None))
        }
        DeviceKind::Sensor(_) => Ok((None, None)),
    };
    match health {
        Ok((voltage, temperature)) => {
            row.voltage = voltage;
            row.temperature = temperature;
        }
        Err(error) => {
            row.status = DeviceStatus::Unreadable(error);
            return row;
        }
    }
    row.status = match device.expected_model_number() {
        expected if model != expected => DeviceStatus::WrongModel { found: model },
        _ if !errors.is_empty() => DeviceStatus::Errors(errors),
        _ => DeviceStatus::Ok,
    };
    row
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::bus::emulated::EmulatedChain;
    use crate::hw::bus::emulated_servo::FaultMode;
    use crate::vocabulary::robot::Generation;

    fn body() -> (BodyProfile, EmulatedChain) {
        let profile = BodyProfile::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
        let chain = EmulatedChain::from_profile(&profile);
        (profile, chain)
    }

    #[test]
    fn a_complete_body_passes_with_a_row_per_servo_read_from_its_table() {
        let (profile, mut chain) = body();
        let check = SelfCheck::run(&mut chain, &profile_servos(&profile));
        assert_eq!(check.rows.len(), profile.servo.len());
        assert!(check.may_start(), "{}", check.table());
        assert_eq!(check.verdict(), Ok(()));
        for (row, spec) in check.rows.iter().zip(&profile.servo) {
            let servo = chain.servo(spec.id).unwrap_or_else(|| panic!("servo {}", spec.id));
            assert_eq!(row.status, DeviceStatus::Ok, "{}", spec.name);
            assert_eq!(row.model, Some(spec.model.model_number()));
            assert_eq!(row.firmware, Some(servo.byte(address::FIRMWARE_VERSION)));
            assert_eq!(row.voltage, Some(servo.byte(address::PRESENT_VOLTAGE)));
            assert_eq!(row.temperature, Some(servo.byte(address::PRESENT_TEMPERATURE)));
        }
        let table = check.table();
        assert!(table.contains("left_upper_knee") && table.contains("RX-64"), "{table}");
        assert!(table.contains("the robot may start"), "{table}");
    }

    #[test]
    fn a_silent_leg_servo_stops_the_start_naming_its_id_and_limb() {
        let (profile, mut chain) = body();
        let Some(knee) = profile.servo.iter().find(|s| s.name == "left_upper_knee") else { panic!("no knee") };
        chain.set_failed(knee.id, Some(FaultMode::NoAnswer)).unwrap_or_else(|e| panic!("{e}"));
        let check = SelfCheck::run(&mut chain, &profile_servos(&profile));
        assert!(!check.may_start());
        let failed = check.verdict().err().unwrap_or_else(|| panic!("the check passed"));
        assert_eq!(failed.id, knee.id);
        let message = failed.to_string();
        assert!(message.contains(&format!("id {}", knee.id)) && message.contains("left leg"), "{message}");
        assert!(check.table().contains("FAILED: no answer"), "{}", check.table());
        assert!(!check.present_ids().contains(&knee.id));
    }

    #[test]
    fn the_foot_modules_are_checked_and_a_silent_one_stops_the_start() {
        let (profile, mut chain) = body();
        let devices = expected_devices(&profile);
        assert_eq!(devices.len(), profile.servo.len() + 2);
        let complete = SelfCheck::run(&mut chain, &devices);
        assert!(complete.may_start(), "{}", complete.table());
        let row = |check: &SelfCheck, id: u8| {
            check.rows.iter().find(|r| r.device.id == id).cloned().unwrap_or_else(|| panic!("row {id}"))
        };
        let left = row(&complete, 112);
        assert_eq!((left.status, left.model), (DeviceStatus::Ok, Some(SensorKind::LeftFoot.model_number())));
        chain.set_failed(112, Some(FaultMode::NoAnswer)).unwrap_or_else(|e| panic!("{e}"));
        let check = SelfCheck::run(&mut chain, &devices);
        let failed = check.verdict().err().unwrap_or_else(|| panic!("the check passed"));
        assert_eq!(failed.id, 112);
        assert!(failed.to_string().contains("id 112 (left_foot_pressure, left foot pressure module)"), "{failed}");
    }

    #[test]
    fn the_imu_of_the_2010_body_reports_its_voltage_and_a_silent_one_is_a_warning() {
        let profile = BodyProfile::shipped(Generation::Gen2010).unwrap_or_else(|e| panic!("{e}"));
        let mut chain = EmulatedChain::from_profile(&profile);
        let devices = expected_devices(&profile);
        let check = SelfCheck::run(&mut chain, &devices);
        let imu = check.rows.iter().find(|r| r.device.kind == DeviceKind::Sensor(SensorKind::Imu));
        let imu = imu.unwrap_or_else(|| panic!("no IMU row in\n{}", check.table()));
        assert_eq!((imu.status, imu.voltage), (DeviceStatus::Ok, Some(120)), "{}", check.table());
        chain.set_failed(imu.device.id, Some(FaultMode::NoAnswer)).unwrap_or_else(|e| panic!("{e}"));
        let silent = SelfCheck::run(&mut chain, &devices);
        assert!(silent.may_start(), "{}", silent.table());
        assert_eq!(silent.warnings(), 1, "{}", silent.table());
    }

    #[test]
    fn a_silent_arm_servo_or_an_overheating_one_is_a_warning_the_robot_starts_with() {
        let (profile, mut chain) = body();
        let Some(arm) = profile.servo.iter().find(|s| s.limb == Limb::LeftArm) else { panic!("no arm") };
        let Some(leg) = profile.servo.iter().find(|s| s.limb == Limb::RightLeg) else { panic!("no leg") };
        chain.set_failed(arm.id, Some(FaultMode::NoAnswer)).unwrap_or_else(|e| panic!("{e}"));
        chain.set_failed(leg.id, Some(FaultMode::Overheating)).unwrap_or_else(|e| panic!("{e}"));
        let check = SelfCheck::run(&mut chain, &profile_servos(&profile));
        assert!(check.may_start(), "{}", check.table());
        assert_eq!(check.warnings(), 2, "{}", check.table());
        let row = |id: u8| check.rows.iter().find(|r| r.device.id == id).unwrap_or_else(|| panic!("row {id}"));
        assert_eq!(row(arm.id).status, DeviceStatus::Missing);
        assert!(matches!(row(leg.id).status, DeviceStatus::Errors(bits) if bits.overheating()));
        assert!(check.table().contains("warning: no answer"), "{}", check.table());
    }

    #[test]
    fn a_servo_of_another_model_is_reported() {
        let (mut profile, mut chain) = body();
        let Some(first) = profile.servo.first_mut() else { panic!("no servo") };
        first.model = ServoModel::Ax12;
        let check = SelfCheck::run(&mut chain, &profile_servos(&profile));
        assert_eq!(check.rows.first().map(|r| r.status), Some(DeviceStatus::WrongModel { found: 28 }));
        assert!(check.table().contains("model 28 (RX-28), the profile says AX-12"), "{}", check.table());
    }
}
