//! The world's side of a robot body whose motion engine runs in another process
//! (`csbp robot --world`): the servo chain stays in the world (the robot's bus reaches it
//! over the link), the engine's intentions arrive as [`EngineStatus`] messages.
//!
//! [`RemoteBody`] implements the simulator's [`BodyHardware`] like `sim::engine_body` does,
//! but its cycle only moves the emulated servos and reads them back: feet from the forward
//! kinematics of the leg servos' present positions, head angles from the head servos. The
//! bus transactions themselves are served between ticks by the world server
//! ([`RemoteSlot::serve_bus`]).

use std::cell::RefCell;
use std::net::SocketAddr;
use std::rc::Rc;
use std::time::Duration;

use super::link::{EngineStatus, RobotKey};
use crate::config::Generation;
use crate::hw::body::{BodyCommand, BodyEvent, Side};
use crate::hw::bus::emulated::EmulatedChain;
use crate::hw::bus::emulated_servo::FaultMode;
use crate::hw::config::HardwareConfig;
use crate::hw::engine::MotionEngine;
use crate::hw::motion::{BodyLayout, MotionLibrary};
use crate::hw::servo::control_table::address;
use crate::hw::servo::model::decode_load;
use crate::hw::servo::profile::BodyProfile;
use crate::hw::walk::fall::BodyInputs;
use crate::sim::hardware::{BodyHardware, FootPoint, HardwareState, IntendedOdometry};

/// How far (radians) a blocked arm may still move forwards from where the floor stopped it
/// (as in `sim::engine_body`).
const ARM_BLOCK_MARGIN: f64 = 0.05;

/// What the world server and the body share about one remote robot.
pub struct RemoteSlot {
    pub key: RobotKey,
    pub chain: EmulatedChain,
    /// The robot's control socket (after its Hello).
    pub address: Option<SocketAddr>,
    /// The robot has said Hello at least once.
    pub welcomed: bool,
    pub engine: EngineStatus,
    /// The raw sensors of the last body cycle, sent with the processed ones.
    pub inputs: BodyInputs,
    /// Bus datagrams served.
    pub bus_requests: u64,
}

impl RemoteSlot {
    /// Bytes from the robot's bus in, the servos' answers out (empty when none answered).
    pub fn serve_bus(&mut self, bytes: &[u8]) -> Vec<u8> {
        self.bus_requests += 1;
        let mut replies = Vec::new();
        self.chain.handle(bytes, &mut replies);
        replies
    }
}

/// A shared handle on a slot.
pub type SharedSlot = Rc<RefCell<RemoteSlot>>;

/// The body of a remote robot in the world.
pub struct RemoteBody {
    slot: SharedSlot,
    /// Used for its kinematics only (the robot's own engine runs in the robot process).
    kinematics: MotionEngine,
    layout: BodyLayout,
    positions: Vec<u16>,
    head: (Option<usize>, Option<usize>),
    arms: (usize, usize),
    legs: Vec<usize>,
    arms_blocked: (bool, bool),
}

impl RemoteBody {
    /// The body of a robot of `generation` (shipped profile, default hardware config) and the
    /// slot the server serves its bus from.
    pub fn shipped(key: RobotKey, generation: Generation) -> Result<(RemoteBody, SharedSlot), String> {
        let profile = BodyProfile::shipped(generation).map_err(|e| e.to_string())?;
        let config: HardwareConfig =
            crate::config::default_layers().and_then(|layers| layers.section("hardware")).map_err(|e| e.to_string())?;
        let layout = BodyLayout::from_profile(&profile);
        let motions = MotionLibrary::shipped(&layout).map_err(|e| e.to_string())?;
        let kinematics = MotionEngine::new(&profile, &config, motions, None).map_err(|e| e.to_string())?;
        let layout = kinematics.layout().clone();
        let find = |name: &str| {
            layout.index_of(name).ok_or_else(|| format!("body profile {}: no servo `{name}`", layout.profile))
        };
        let arms = (find(&config.motion.left_arm_test_servo)?, find(&config.motion.right_arm_test_servo)?);
        let head = (layout.index_of("head_pan"), layout.index_of("head_tilt"));
        let legs = (0..layout.len()).filter(|&i| layout.is_leg(i)).collect();
        let slot = Rc::new(RefCell::new(RemoteSlot {
            key,
            chain: EmulatedChain::new(&profile.chain()),
            address: None,
            welcomed: false,
            engine: EngineStatus::default(),
            inputs: BodyInputs::default(),
            bus_requests: 0,
        }));
        let body = RemoteBody {
            slot: slot.clone(),
            kinematics,
            positions: vec![512; layout.len()],
            layout,
            head,
            arms,
            legs,
            arms_blocked: (false, false),
        };
        Ok((body, slot))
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
        // The arm-test servos exist (checked in `shipped`).
        let _ = self.slot.borrow_mut().chain.set_blocked(id, limit);
    }
}

impl BodyHardware for RemoteBody {
    fn command(&mut self, _command: BodyCommand) {
        // The robot's Motion level commands its own engine in its own process; nothing is
        // queued into the world's body port of a remote robot.
    }

    fn cycle(&mut self, dt: f64, inputs: &BodyInputs, _events: &mut Vec<BodyEvent>) -> HardwareState {
        // The servos move for dt towards the goals the robot's engine wrote; the engine's own
        // events (falls, motions finished, faults) are raised in the robot process.
        let mut slot = self.slot.borrow_mut();
        slot.chain.step(Duration::from_secs_f64(dt.max(0.0)));
        slot.inputs = *inputs;
        let mut loads = vec![0i32; self.layout.len()];
        for (index, &id) in self.layout.ids.iter().enumerate() {
            if let Some(servo) = slot.chain.servo(id) {
                if let Some(position) = self.positions.get_mut(index) {
                    *position = servo.present_position();
                }
                if let Some(load) = loads.get_mut(index) {
                    *load = decode_load(servo.word(address::PRESENT_LOAD));
                }
            }
        }
        let engine = slot.engine;
        drop(slot);
        let leg_load = if self.legs.is_empty() {
            0.0
        } else {
            let sum: f64 =
                self.legs.iter().map(|&leg| loads.get(leg).map_or(0.0, |l| f64::from(l.unsigned_abs()) / 1023.0)).sum();
            sum / self.legs.len() as f64
        };
        let (left, right) = self.kinematics.feet_from_positions(&self.positions);
        let foot = |pose: crate::hw::walk::FootPose, side: Side| {
            let p = pose.position + self.kinematics.hip_origin(side);
            FootPoint { x: p.x, y: p.y, z: p.z, yaw: pose.yaw() }
        };
        HardwareState {
            left_foot: foot(left, Side::Left),
            right_foot: foot(right, Side::Right),
            head_pan: self.angle(self.head.0),
            head_tilt: self.angle(self.head.1),
            intended: IntendedOdometry { forward: engine.forward, left: engine.left, turn: engine.turn },
            playing: engine.playing,
            dynamic_kick: engine.dynamic_kick,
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
        // Power off: every servo limp and silent on the bus. The robot process keeps running
        // (a real robot's controller has its own supply) and sees its servos stop answering.
        let fault = (!powered).then_some(FaultMode::NoAnswer);
        let mut slot = self.slot.borrow_mut();
        for &id in &self.layout.ids {
            let _ = slot.chain.set_failed(id, fault);
        }
    }

    fn fail_servo(&mut self, servo_id: u8) {
        // An id the body does not have is no servo to fail.
        let _ = self.slot.borrow_mut().chain.set_failed(servo_id, Some(FaultMode::NoAnswer));
    }
}
