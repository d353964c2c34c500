//! A simulated robot's hardware layer: the real [`MotionEngine`] driving an [`EmulatedChain`]
//! over the `ServoBus` (the same protocol bytes as on a real bus), stepped by the world's body
//! cycle. The feet the world moves the body by come from the forward kinematics of the leg
//! servos' *present* positions; the head angles from the head servos' present positions.
//!
//! A robot with servo offsets (R-MOT-2) is simulated as the robot they calibrate: its servos
//! are mounted with the errors the offsets correct, so the engine writes goal positions with
//! the offsets added and the body takes the posture the motions describe.

use std::time::Duration;

use super::hardware::{HardwareState, IntendedOdometry, SensedBody, SensorReadings, SimulatedHardware};
use super::servo_readback::ServoReadback;
use crate::hw::bus::emulated::EmulatedChain;
use crate::hw::bus::emulated_servo::FaultMode;
use crate::hw::config::HardwareConfig;
use crate::hw::engine::{EngineMode, MotionEngine};
use crate::hw::motion::{BodyLayout, MotionLibrary, Offsets};
use crate::hw::servo::profile::BodyProfile;
use crate::vocabulary::body::{BodyCommand, BodyEvent, Side};
use crate::vocabulary::robot::Generation;

/// The engine and its emulated servos.
pub struct EngineBody {
    engine: MotionEngine,
    /// What the engine is built from: powering on again reboots it (a fresh engine).
    parts: (BodyProfile, HardwareConfig, MotionLibrary, Option<Offsets>),
    chain: EmulatedChain,
    /// Positions, loads, feet and head read back from the servos; the floor's hold on the arms.
    readback: ServoReadback,
    dynamic_kick: Option<Side>,
}

impl EngineBody {
    /// The shipped body profile, the default hardware config and the shipped motions of a
    /// generation.
    pub fn shipped(generation: Generation) -> Result<EngineBody, String> {
        Self::shipped_with_offsets(generation, None)
    }

    /// As [`EngineBody::shipped`], for a robot with servo offsets (its servos mounted with the
    /// errors the offsets correct).
    pub fn shipped_with_offsets(generation: Generation, offsets: Option<Offsets>) -> Result<EngineBody, String> {
        let profile = BodyProfile::shipped(generation).map_err(|e| e.to_string())?;
        let config: HardwareConfig =
            crate::config::default_layers().and_then(|layers| layers.section("hardware")).map_err(|e| e.to_string())?;
        let layout = BodyLayout::from_profile(&profile);
        let motions = MotionLibrary::shipped(&layout).map_err(|e| e.to_string())?;
        Self::new(&profile, &config, motions, offsets)
    }

    pub fn new(
        profile: &BodyProfile,
        config: &HardwareConfig,
        motions: MotionLibrary,
        offsets: Option<Offsets>,
    ) -> Result<EngineBody, String> {
        let parts = (profile.clone(), config.clone(), motions.clone(), offsets.clone());
        let engine = MotionEngine::new(profile, config, motions, offsets.clone()).map_err(|e| e.to_string())?;
        let mut readback = ServoReadback::new(engine.layout().clone(), config)?;
        if let Some(offsets) = offsets {
            readback.mount_with(offsets);
        }
        let chain = EmulatedChain::for_body(profile);
        Ok(EngineBody { engine, parts, chain, readback, dynamic_kick: None })
    }

    pub fn engine(&self) -> &MotionEngine {
        &self.engine
    }

    pub fn chain(&self) -> &EmulatedChain {
        &self.chain
    }
}

impl SimulatedHardware for EngineBody {
    fn command(&mut self, command: BodyCommand) {
        if let BodyCommand::DynamicKick(side) = command {
            self.dynamic_kick = Some(side);
        }
        self.engine.command(command);
    }

    fn feel(&mut self, readings: &SensorReadings) {
        self.readback.feel(&mut self.chain, readings);
    }

    fn cycle(&mut self, dt: f64, events: &mut Vec<BodyEvent>) -> HardwareState {
        // The servos move for dt towards the goals of the last cycle, then the engine reads its
        // sensors and the servos back and writes the next goals: one bus transaction.
        self.chain.step(Duration::from_secs_f64(dt.max(0.0)));
        let report = self.engine.cycle(dt, &mut self.chain);
        for event in report.events.iter() {
            if let BodyEvent::DynamicKickFinished(_) = event {
                self.dynamic_kick = None;
            }
            events.push(event);
        }
        self.readback.read_report(report.servos());
        let odometry = report.odometry;
        let feet = report.sensors.feet.unwrap_or_default();
        let sensed = SensedBody {
            fallen: report.fallen(),
            foot_pressure: [feet.left.total(), feet.right.total()],
            sensor_fault: report.sensors.fault,
        };
        let playing = match report.mode {
            EngineMode::Static(motion) => Some(motion),
            _ => None,
        };
        if !self.engine.is_walking() {
            self.dynamic_kick = None;
        }
        let intended = IntendedOdometry { forward: odometry.forward, left: odometry.left, turn: odometry.turn };
        let mut state = self.readback.state(&self.engine, intended, playing, self.dynamic_kick);
        state.sensed = Some(sensed);
        state
    }

    fn set_arms_blocked(&mut self, left: bool, right: bool) {
        self.readback.set_arms_blocked(&mut self.chain, left, right);
    }

    fn set_powered(&mut self, powered: bool) {
        let fault = (!powered).then_some(FaultMode::NoAnswer);
        for id in self.readback.layout().ids.clone() {
            let _ = self.chain.set_failed(id, fault);
        }
        let sensors: Vec<u8> = self.chain.sensors().map(|s| s.id()).collect();
        for id in sensors {
            let _ = self.chain.set_failed(id, fault);
        }
        if powered {
            // The robot boots: its software starts from scratch with the servos where they lie.
            let (profile, config, motions, offsets) = &self.parts;
            if let Ok(engine) = MotionEngine::new(profile, config, motions.clone(), offsets.clone()) {
                self.engine = engine;
                self.dynamic_kick = None;
            }
        }
    }

    fn fail_servo(&mut self, servo_id: u8) {
        // An id the body does not have is no servo to fail.
        let _ = self.chain.set_failed(servo_id, Some(FaultMode::NoAnswer));
    }

    fn corrupt_device(&mut self, device_id: u8) {
        let _ = self.chain.set_failed(device_id, Some(FaultMode::CorruptChecksum));
    }
}
