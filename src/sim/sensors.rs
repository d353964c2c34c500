//! What a robot's sensor devices read in the simulated world: the foot pressure cells from the
//! load on each foot, the IMU from the body's tilt and its rate, the ankle pitch servos' load
//! (the foot-servo test) — with noise, bias and a configurable dead cell, from a seeded RNG of
//! the robot's own (the draws do not disturb the world's other draws).
//!
//! The readings go into the robot's emulated devices ([`super::hardware::SensorReadings`]);
//! the robot's engine reads them over the bus like on a real robot. The robot never sees the
//! posture they were made from.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::hardware::SensorReadings;
use crate::config::Validation;
use crate::hw::sensors::foot_pressure::{CELLS, LEFT_FOOT_ID, RIGHT_FOOT_ID};
use crate::hw::sensors::imu::GRAVITY;
use crate::hw::sensors::{BodyVector, FootReading, ImuReading};
use crate::hw::walk::Tilt;

/// `[sensors]` (configs/sim/sensors.toml).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimSensorConfig {
    pub cell_noise_n: f64,
    pub cell_bias_n: f64,
    pub gyro_noise_rad_s: f64,
    pub gyro_bias_rad_s: f64,
    pub acceleration_noise_m_s2: f64,
    pub imu_voltage: f64,
    pub ankle_load_full: f64,
    /// Foot module id of the dead cell (0: none).
    pub dead_cell_device: u8,
    /// The dead cell, 1–4.
    pub dead_cell: u8,
}

impl SimSensorConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("cell_noise_n", self.cell_noise_n, 0.0, 10.0);
        v.range("cell_bias_n", self.cell_bias_n, -10.0, 10.0);
        v.range("gyro_noise_rad_s", self.gyro_noise_rad_s, 0.0, 5.0);
        v.range("gyro_bias_rad_s", self.gyro_bias_rad_s, -5.0, 5.0);
        v.range("acceleration_noise_m_s2", self.acceleration_noise_m_s2, 0.0, 20.0);
        v.range("imu_voltage", self.imu_voltage, 0.0, 25.5);
        v.range("ankle_load_full", self.ankle_load_full, 0.0, 1.0);
        v.rule(
            "dead_cell_device",
            [0, RIGHT_FOOT_ID, LEFT_FOOT_ID].contains(&self.dead_cell_device),
            &format!("0 (none), {RIGHT_FOOT_ID} or {LEFT_FOOT_ID}, not {}", self.dead_cell_device),
        );
        v.range("dead_cell", self.dead_cell, 1, CELLS as u8);
    }
}

/// The physical state the readings are made from: the world's truth about the body.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyLoad {
    /// Force on each foot (left, right), newtons.
    pub feet: [f64; 2],
    /// Share of each foot's force on the toes (0..1).
    pub toes: f64,
    /// The body's tilt (pitch forwards, roll to the left), radians.
    pub tilt: Tilt,
    /// The robot's whole weight, newtons.
    pub weight: f64,
}

/// One robot's sensor model.
#[derive(Debug, Clone)]
pub struct SensorModel {
    config: SimSensorConfig,
    rng: ChaCha8Rng,
    previous_tilt: Option<Tilt>,
    /// Injected stuck cells: (device id, cell 1–4, the value it sticks at, mN).
    stuck: Vec<(u8, u8, Option<u16>)>,
}

impl SensorModel {
    pub fn new(config: SimSensorConfig, seed: u64) -> Self {
        SensorModel { config, rng: ChaCha8Rng::seed_from_u64(seed), previous_tilt: None, stuck: Vec::new() }
    }

    /// A cell of a foot module sticks at the value it reads next.
    pub fn stick(&mut self, device_id: u8, cell: u8) {
        if !self.stuck.iter().any(|&(d, c, _)| d == device_id && c == cell) {
            self.stuck.push((device_id, cell, None));
        }
    }

    fn normal(&mut self) -> f64 {
        rand::Rng::sample::<f64, _>(&mut self.rng, rand_distr::StandardNormal)
    }

    fn foot(&mut self, device_id: u8, force: f64, toes: f64) -> FootReading {
        let half = |share: f64| force.max(0.0) * share / 2.0;
        let truth = [half(toes), half(toes), half(1.0 - toes), half(1.0 - toes)];
        let mut cells_mn = [0u16; CELLS];
        // Every draw is made, whatever the cell's state (a fixed draw order).
        for (slot, newtons) in cells_mn.iter_mut().zip(truth) {
            let noise = self.config.cell_noise_n * self.normal();
            let read = (newtons + self.config.cell_bias_n + noise).max(0.0);
            *slot = (read * 1000.0).round().min(f64::from(u16::MAX)) as u16;
        }
        if self.config.dead_cell_device == device_id {
            if let Some(slot) = cells_mn.get_mut(usize::from(self.config.dead_cell.saturating_sub(1))) {
                *slot = 0;
            }
        }
        for (device, cell, value) in self.stuck.iter_mut() {
            if *device != device_id {
                continue;
            }
            if let Some(slot) = cells_mn.get_mut(usize::from(cell.saturating_sub(1))) {
                *slot = *value.get_or_insert(*slot);
            }
        }
        let total: f64 = cells_mn.iter().map(|&c| f64::from(c)).sum();
        let centre = (total > 100.0).then(|| {
            let front = f64::from(cells_mn[0]) + f64::from(cells_mn[1]);
            ((front / total * 254.0).round() as u8, 127)
        });
        FootReading { cells_mn, centre }
    }

    /// This cycle's readings for a body under `load`, `dt` seconds after the last.
    pub fn read(&mut self, load: &BodyLoad, dt: f64) -> SensorReadings {
        let left = self.foot(LEFT_FOOT_ID, load.feet[0], load.toes);
        let right = self.foot(RIGHT_FOOT_ID, load.feet[1], load.toes);
        let tilt = load.tilt;
        let previous = self.previous_tilt.replace(tilt).unwrap_or(tilt);
        let rate = |now: f64, before: f64| if dt > 0.0 { (now - before) / dt } else { 0.0 };
        let c = self.config.clone();
        // Rates right-handed about the body axes: pitching forwards is +Y, rolling left is −X.
        let gyro = BodyVector {
            x: -rate(tilt.roll, previous.roll) + c.gyro_bias_rad_s + c.gyro_noise_rad_s * self.normal(),
            y: rate(tilt.pitch, previous.pitch) + c.gyro_bias_rad_s + c.gyro_noise_rad_s * self.normal(),
            z: c.gyro_bias_rad_s + c.gyro_noise_rad_s * self.normal(),
        };
        // At rest the accelerometer reads gravity's reaction: world up in the body frame.
        let force = BodyVector {
            x: -GRAVITY * tilt.pitch.sin() * tilt.roll.cos() + c.acceleration_noise_m_s2 * self.normal(),
            y: -GRAVITY * tilt.roll.sin() + c.acceleration_noise_m_s2 * self.normal(),
            z: GRAVITY * tilt.pitch.cos() * tilt.roll.cos() + c.acceleration_noise_m_s2 * self.normal(),
        };
        let voltage = (c.imu_voltage * 10.0).round().clamp(0.0, 255.0) as u8;
        let weight = load.weight.max(1e-9);
        // The ankle holds the foot's share of the weight against the toes (+) or the heel (−).
        let sign = if load.toes >= 0.5 { 1.0 } else { -1.0 };
        let ankle = |force: f64| sign * c.ankle_load_full * (force / weight).clamp(0.0, 1.0);
        SensorReadings {
            left_foot: left,
            right_foot: right,
            imu: ImuReading::from_physical(gyro, force, voltage),
            ankle_loads: [ankle(load.feet[0]), ankle(load.feet[1])],
        }
    }
}
