//! The world's side of a robot body whose motion engine runs in another process
//! (`csbp robot --world`): the servo chain stays in the world (the robot's bus reaches it
//! over the link), the engine's intentions arrive as [`EngineStatus`] messages.
//!
//! [`RemoteBody`] implements the simulator's [`SimulatedHardware`] like `sim::engine_body` does,
//! but its cycle only moves the emulated servos and reads them back ([`ServoReadback`], shared
//! with `sim::engine_body`): feet from the forward kinematics of the leg servos' present
//! positions, head angles from the head servos. The bus transactions themselves are served
//! between ticks by the world server ([`RemoteSlot::serve_bus`]).
//!
//! The engine's events (falls, motions finished, arm tests) are raised in the robot process and
//! stay there. The one the world's physics needs — a stand-up motion ended, which is when the
//! world's stand-up model stands the robot up or counts the attempt failed — the body derives
//! from the statuses: the motion the status said was playing is no longer playing.

use std::cell::RefCell;
use std::net::SocketAddr;
use std::rc::Rc;
use std::time::Duration;

use super::link::{EngineStatus, RobotKey};
use crate::hw::bus::emulated::EmulatedChain;
use crate::hw::bus::emulated_servo::FaultMode;
use crate::hw::config::HardwareConfig;
use crate::hw::engine::MotionEngine;
use crate::hw::motion::{BodyLayout, MotionLibrary};
use crate::hw::servo::profile::BodyProfile;
use crate::sim::hardware::{HardwareState, IntendedOdometry, SensorReadings, SimulatedHardware};
use crate::sim::servo_readback::ServoReadback;
use crate::vocabulary::body::{BodyCommand, BodyEvent, StaticMotion};
use crate::vocabulary::robot::Generation;

/// What the world server and the body share about one remote robot.
pub struct RemoteSlot {
    pub key: RobotKey,
    pub chain: EmulatedChain,
    /// The robot's control socket (after its Hello).
    pub address: Option<SocketAddr>,
    /// The robot has said Hello at least once.
    pub welcomed: bool,
    pub engine: EngineStatus,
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
    readback: ServoReadback,
    /// The static motion the engine status said was playing at the last body cycle.
    playing: Option<StaticMotion>,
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
        let readback = ServoReadback::new(kinematics.layout().clone(), &config)?;
        let slot = Rc::new(RefCell::new(RemoteSlot {
            key,
            chain: EmulatedChain::for_body(&profile),
            address: None,
            welcomed: false,
            engine: EngineStatus::default(),
            bus_requests: 0,
        }));
        Ok((RemoteBody { slot: slot.clone(), kinematics, readback, playing: None }, slot))
    }
}

/// The motion that ended between two statuses: the one playing before, if it is not playing
/// now. (A robot's engine never plays a stand-up motion twice without a pause: after one it
/// checks its feet for `hardware.fall.standing_check_s`, seconds of statuses without it.)
fn ended(before: Option<StaticMotion>, now: Option<StaticMotion>) -> Option<StaticMotion> {
    before.filter(|&motion| now != Some(motion))
}

impl SimulatedHardware for RemoteBody {
    fn command(&mut self, _command: BodyCommand) {
        // The robot's Motion level commands its own engine in its own process; nothing is
        // queued into the world's body port of a remote robot.
    }

    fn feel(&mut self, readings: &SensorReadings) {
        // The robot's engine reads them over the tunnelled bus, from the world's chain.
        self.readback.feel(&mut self.slot.borrow_mut().chain, readings);
    }

    fn cycle(&mut self, dt: f64, events: &mut Vec<BodyEvent>) -> HardwareState {
        // The servos move for dt towards the goals the robot's engine wrote.
        let mut slot = self.slot.borrow_mut();
        slot.chain.step(Duration::from_secs_f64(dt.max(0.0)));
        self.readback.read_chain(&slot.chain);
        let engine = slot.engine;
        drop(slot);
        // The world's stand-up model ends a stand-up attempt on MotionFinished: the status
        // stands in for the engine's event, which stays in the robot process.
        if let Some(motion) = ended(self.playing, engine.playing) {
            events.push(BodyEvent::MotionFinished(motion));
        }
        self.playing = engine.playing;
        let intended = IntendedOdometry { forward: engine.forward, left: engine.left, turn: engine.turn };
        self.readback.state(&self.kinematics, intended, engine.playing, engine.dynamic_kick)
    }

    fn set_arms_blocked(&mut self, left: bool, right: bool) {
        self.readback.set_arms_blocked(&mut self.slot.borrow_mut().chain, left, right);
    }

    fn set_powered(&mut self, powered: bool) {
        // Power off: every servo limp and silent on the bus. The robot process keeps running
        // (a real robot's controller has its own supply) and sees its servos stop answering.
        let fault = (!powered).then_some(FaultMode::NoAnswer);
        let mut slot = self.slot.borrow_mut();
        for &id in &self.readback.layout().ids {
            let _ = slot.chain.set_failed(id, fault);
        }
        let sensors: Vec<u8> = slot.chain.sensors().map(|s| s.id()).collect();
        for id in sensors {
            let _ = slot.chain.set_failed(id, fault);
        }
    }

    fn corrupt_device(&mut self, device_id: u8) {
        let _ = self.slot.borrow_mut().chain.set_failed(device_id, Some(FaultMode::CorruptChecksum));
    }

    fn fail_servo(&mut self, servo_id: u8) {
        // An id the body does not have is no servo to fail.
        let _ = self.slot.borrow_mut().chain.set_failed(servo_id, Some(FaultMode::NoAnswer));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_motion_ends_when_the_status_stops_showing_it() {
        use StaticMotion::{RaiseArms, StandUpFromProne};
        // match table: (playing before, playing now) → the motion that ended.
        let cases = [
            (None, None, None),
            (None, Some(StandUpFromProne), None),
            (Some(StandUpFromProne), Some(StandUpFromProne), None),
            (Some(StandUpFromProne), None, Some(StandUpFromProne)),
            (Some(RaiseArms), Some(StandUpFromProne), Some(RaiseArms)),
        ];
        for (before, now, expected) in cases {
            assert_eq!(ended(before, now), expected, "{before:?} → {now:?}");
        }
    }
}
