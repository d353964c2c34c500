//! The sensor drivers: every engine cycle one READ per device (the 2009 bus has no BULK_READ),
//! decoded, judged ([`super::health`]) and turned into the engine's [`BodyInputs`]:
//!
//! * `feet` only while both foot modules answer (a stuck cell is left out, the other cells
//!   stand for it); otherwise None, and the engine falls back to the ankle servos' load;
//! * `tilt` only while the IMU answers, from [`super::tilt::TiltEstimator`].
//!
//! Nothing here allocates: the buffers are on the stack.

use super::config::SensorConfig;
use super::foot_pressure::{self, FootReading};
use super::health::{DeviceHealth, StuckCells};
use super::imu::{self, ImuReading};
use super::spec::{SensorKind, SensorSpec};
use super::tilt::TiltEstimator;
use crate::hw::bus::ServoBus;
use crate::hw::walk::{BodyInputs, FeetPressure, FootPressure};
use crate::vocabulary::body::SensorFaultReport;

#[derive(Debug, Clone, Copy)]
struct FootDriver {
    id: u8,
    health: DeviceHealth,
    stuck: StuckCells,
    reading: FootReading,
}

#[derive(Debug, Clone, Copy)]
struct ImuDriver {
    id: u8,
    health: DeviceHealth,
    tilt: TiltEstimator,
    reading: ImuReading,
}

/// The drivers of one body's sensor devices.
#[derive(Debug, Clone)]
pub struct SensorDrivers {
    config: SensorConfig,
    left: Option<FootDriver>,
    right: Option<FootDriver>,
    imu: Option<ImuDriver>,
}

impl SensorDrivers {
    /// Drivers for the devices a body profile declares.
    pub fn new(sensors: &[SensorSpec], config: &SensorConfig) -> Self {
        let foot = |kind: SensorKind| {
            sensors.iter().find(|s| s.kind == kind).map(|s| FootDriver {
                id: s.id,
                health: DeviceHealth::default(),
                stuck: StuckCells::default(),
                reading: FootReading::default(),
            })
        };
        let imu = sensors.iter().find(|s| s.kind == SensorKind::Imu).map(|s| ImuDriver {
            id: s.id,
            health: DeviceHealth::default(),
            tilt: TiltEstimator::default(),
            reading: ImuReading::default(),
        });
        SensorDrivers {
            config: config.clone(),
            left: foot(SensorKind::LeftFoot),
            right: foot(SensorKind::RightFoot),
            imu,
        }
    }

    /// The body has foot pressure modules.
    pub fn has_feet(&self) -> bool {
        self.left.is_some() && self.right.is_some()
    }

    /// The body has an IMU.
    pub fn has_imu(&self) -> bool {
        self.imu.is_some()
    }

    /// Both foot modules answer now.
    pub fn feet_answering(&self) -> bool {
        [self.left, self.right].into_iter().all(|f| f.is_some_and(|f| f.health.answering()))
    }

    /// Some device has a fault now (silent, damaged, a stuck cell).
    pub fn faulty(&self) -> bool {
        let feet = [self.left, self.right].into_iter().flatten().any(|f| f.health.fault().is_some());
        feet || self.imu.is_some_and(|i| i.health.fault().is_some())
    }

    /// The last reading of a foot module (left or right), as decoded.
    pub fn foot_reading(&self, kind: SensorKind) -> Option<FootReading> {
        match kind {
            SensorKind::LeftFoot => self.left.map(|f| f.reading),
            SensorKind::RightFoot => self.right.map(|f| f.reading),
            SensorKind::Imu => None,
        }
    }

    /// One cycle's reads; every fault that starts now is passed to `raise`.
    pub fn read(&mut self, bus: &mut dyn ServoBus, dt: f64, mut raise: impl FnMut(SensorFaultReport)) -> BodyInputs {
        let config = &self.config;
        let mut feet = [None, None];
        for (slot, driver) in feet.iter_mut().zip([&mut self.left, &mut self.right]) {
            let Some(driver) = driver else { continue };
            let mut bytes = [0u8; foot_pressure::READ_LENGTH];
            let outcome = bus.read(driver.id, foot_pressure::FIRST_ADDRESS, &mut bytes);
            if outcome.is_ok() {
                driver.reading = FootReading::decode(&bytes);
            }
            if let Some(kind) = driver.health.observe(config, outcome) {
                raise(SensorFaultReport { device_id: driver.id, kind });
            }
            if outcome.is_ok() {
                if let Some(cell) = driver.stuck.observe(config, driver.reading.cells_mn, dt) {
                    if let Some(kind) = driver.health.stuck(cell as u8 + 1) {
                        raise(SensorFaultReport { device_id: driver.id, kind });
                    }
                }
            }
            if driver.health.answering() {
                *slot = Some(driver.reading.pressure(driver.stuck.stuck()));
            }
        }
        let feet = match feet {
            [Some(left), Some(right)] => Some(FeetPressure { left, right }),
            _ => None,
        };
        let tilt = match &mut self.imu {
            Some(driver) => {
                let mut bytes = [0u8; imu::READ_LENGTH];
                let outcome = bus.read(driver.id, imu::FIRST_ADDRESS, &mut bytes);
                if outcome.is_ok() {
                    driver.reading = ImuReading::decode(&bytes);
                }
                if let Some(kind) = driver.health.observe(config, outcome) {
                    raise(SensorFaultReport { device_id: driver.id, kind });
                }
                match (outcome, driver.health.answering()) {
                    (Ok(()), true) => Some(driver.tilt.update(&driver.reading, dt, config.tilt_filter_s)),
                    (_, true) => None,
                    (_, false) => {
                        driver.tilt.reset();
                        None
                    }
                }
            }
            None => None,
        };
        BodyInputs { feet, tilt }
    }
}

/// Feet pressure from the ankle pitch servos' load, for a body without (working) foot modules
/// (the 2008 foot-servo test, seed §4.1.3): a load share of `loaded_share` stands for
/// `loaded_newtons` on the foot; a positive load is weight on the toes.
pub fn feet_from_ankle_loads(loads: [i32; 2], loaded_share: f64, loaded_newtons: f64, torque_max: f64) -> FeetPressure {
    let foot = |load: i32| {
        let share = f64::from(load.unsigned_abs().min(u32::from(u16::MAX)) as u16) / torque_max.max(1.0);
        let newtons = if loaded_share > 0.0 { share / loaded_share * loaded_newtons } else { 0.0 };
        if load >= 0 {
            FootPressure { front: newtons, back: 0.0 }
        } else {
            FootPressure { front: 0.0, back: newtons }
        }
    };
    FeetPressure { left: foot(loads[0]), right: foot(loads[1]) }
}
