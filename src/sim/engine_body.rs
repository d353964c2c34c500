//! A simulated robot's hardware layer: the real [`MotionEngine`] driving an [`EmulatedChain`]
//! over the `ServoBus` (the same protocol bytes as on a real bus), stepped by the world's body
//! cycle. The feet the world moves the body by come from the forward kinematics of the leg
//! servos' *present* positions; the head angles from the head servos' present positions.

use std::time::Duration;

use super::hardware::{BodyHardware, FootPoint, HardwareState, IntendedOdometry};
use crate::config::Generation;
use crate::hw::body::{BodyCommand, BodyEvent, Side};
use crate::hw::bus::emulated::EmulatedChain;
use crate::hw::bus::emulated_servo::FaultMode;
use crate::hw::config::HardwareConfig;
use crate::hw::engine::{EngineMode, MotionEngine};
use crate::hw::motion::{BodyLayout, MotionLibrary};
use crate::hw::servo::profile::BodyProfile;
use crate::hw::walk::fall::BodyInputs;

/// How far (radians) a blocked arm may still move forwards from where the floor stopped it.
const ARM_BLOCK_MARGIN: f64 = 0.05;

/// The engine and its emulated servos.
pub struct EngineBody {
    engine: MotionEngine,
    /// What the engine is built from: powering on again reboots it (a fresh engine).
    parts: (BodyProfile, HardwareConfig, MotionLibrary),
    chain: EmulatedChain,
    layout: BodyLayout,
    positions: Vec<u16>,
    head: (Option<usize>, Option<usize>),
    arms: (usize, usize),
    legs: Vec<usize>,
    dynamic_kick: Option<Side>,
    arms_blocked: (bool, bool),
}

impl EngineBody {
    /// The shipped body profile, the default hardware config and the shipped motions of a
    /// generation.
    pub fn shipped(generation: Generation) -> Result<EngineBody, String> {
        let profile = BodyProfile::shipped(generation).map_err(|e| e.to_string())?;
        let config: HardwareConfig =
            crate::config::default_layers().and_then(|layers| layers.section("hardware")).map_err(|e| e.to_string())?;
        let layout = BodyLayout::from_profile(&profile);
        let motions = MotionLibrary::shipped(&layout).map_err(|e| e.to_string())?;
        Self::new(&profile, &config, motions)
    }

    pub fn new(profile: &BodyProfile, config: &HardwareConfig, motions: MotionLibrary) -> Result<EngineBody, String> {
        let parts = (profile.clone(), config.clone(), motions.clone());
        let engine = MotionEngine::new(profile, config, motions, None).map_err(|e| e.to_string())?;
        let layout = engine.layout().clone();
        let find = |name: &str| {
            layout.index_of(name).ok_or_else(|| format!("body profile {}: no servo `{name}`", layout.profile))
        };
        let arms = (find(&config.motion.left_arm_test_servo)?, find(&config.motion.right_arm_test_servo)?);
        let head = (layout.index_of("head_pan"), layout.index_of("head_tilt"));
        let legs = (0..layout.len()).filter(|&i| layout.is_leg(i)).collect();
        let chain = EmulatedChain::new(&profile.chain());
        Ok(EngineBody {
            positions: vec![512; layout.len()],
            engine,
            parts,
            chain,
            layout,
            head,
            arms,
            legs,
            dynamic_kick: None,
            arms_blocked: (false, false),
        })
    }

    pub fn engine(&self) -> &MotionEngine {
        &self.engine
    }

    pub fn chain(&self) -> &EmulatedChain {
        &self.chain
    }

    fn angle(&self, index: Option<usize>) -> f64 {
        index.map_or(0.0, |i| self.layout.angle_of(i, self.positions.get(i).copied().unwrap_or(512), 0.0))
    }

    fn block_arm(&mut self, index: usize, blocked: bool) {
        let id = self.layout.ids.get(index).copied().unwrap_or(0);
        let limit = blocked.then(|| {
            let now = self.layout.angle_of(index, self.positions.get(index).copied().unwrap_or(512), 0.0);
            self.layout.position_of(index, now + ARM_BLOCK_MARGIN, 0.0)
        });
        // The arm-test servos exist (checked in `new`).
        let _ = self.chain.set_blocked(id, limit);
    }
}

impl BodyHardware for EngineBody {
    fn command(&mut self, command: BodyCommand) {
        if let BodyCommand::DynamicKick(side) = command {
            self.dynamic_kick = Some(side);
        }
        self.engine.command(command);
    }

    fn cycle(&mut self, dt: f64, inputs: &BodyInputs, events: &mut Vec<BodyEvent>) -> HardwareState {
        // The servos move for dt towards the goals of the last cycle, then the engine reads them
        // back and writes the next goals: one bus transaction.
        self.chain.step(Duration::from_secs_f64(dt.max(0.0)));
        let report = self.engine.cycle(dt, &mut self.chain, inputs);
        for event in report.events.iter() {
            if let BodyEvent::DynamicKickFinished(_) = event {
                self.dynamic_kick = None;
            }
            events.push(event);
        }
        for (slot, servo) in self.positions.iter_mut().zip(report.servos()) {
            *slot = servo.present.position;
        }
        let mut leg_load = 0.0;
        for &leg in &self.legs {
            leg_load += report.servos().get(leg).map_or(0.0, |s| f64::from(s.present.load.unsigned_abs()) / 1023.0);
        }
        let leg_load = if self.legs.is_empty() { 0.0 } else { leg_load / self.legs.len() as f64 };
        let odometry = report.odometry;
        let playing = match report.mode {
            EngineMode::Static(motion) => Some(motion),
            _ => None,
        };
        if !self.engine.is_walking() {
            self.dynamic_kick = None;
        }
        let (left, right) = self.engine.feet_from_positions(&self.positions);
        let foot = |pose: crate::hw::walk::FootPose, side: Side| {
            let p = pose.position + self.engine.hip_origin(side);
            FootPoint { x: p.x, y: p.y, z: p.z, yaw: pose.yaw() }
        };
        HardwareState {
            left_foot: foot(left, Side::Left),
            right_foot: foot(right, Side::Right),
            head_pan: self.angle(self.head.0),
            head_tilt: self.angle(self.head.1),
            intended: IntendedOdometry { forward: odometry.forward, left: odometry.left, turn: odometry.turn },
            playing,
            dynamic_kick: self.dynamic_kick,
            leg_load,
        }
    }

    fn set_arms_blocked(&mut self, left: bool, right: bool) {
        if left != self.arms_blocked.0 {
            self.block_arm(self.arms.0, left);
        }
        if right != self.arms_blocked.1 {
            self.block_arm(self.arms.1, right);
        }
        self.arms_blocked = (left, right);
    }

    fn set_powered(&mut self, powered: bool) {
        let fault = (!powered).then_some(FaultMode::NoAnswer);
        for id in self.layout.ids.clone() {
            let _ = self.chain.set_failed(id, fault);
        }
        if powered {
            // The robot boots: its software starts from scratch with the servos where they lie.
            let (profile, config, motions) = &self.parts;
            if let Ok(engine) = MotionEngine::new(profile, config, motions.clone(), None) {
                self.engine = engine;
                self.dynamic_kick = None;
            }
        }
    }

    fn fail_servo(&mut self, servo_id: u8) {
        // An id the body does not have is no servo to fail.
        let _ = self.chain.set_failed(servo_id, Some(FaultMode::NoAnswer));
    }
}
