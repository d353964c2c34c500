//! What the simulated world reads back from a robot's emulated servos each body cycle, shared
//! by the in-process hardware layer (`sim::engine_body`, the engine in the world) and the
//! world's side of a robot process (`process::remote_body`, the engine in the robot process):
//!
//! * the servos' present positions and loads, in body-profile order;
//! * the feet, from the forward kinematics of the leg servos' present positions (what the world
//!   moves the body by), the head angles from the head servos, the legs' mean load;
//! * the floor's hold on the arms: a blocked arm-test servo cannot move forwards more than
//!   [`ARM_BLOCK_MARGIN`] from where it was when the floor caught it.

use super::hardware::{FootPoint, HardwareState, IntendedOdometry, SensorReadings};
use crate::hw::bus::emulated::EmulatedChain;
use crate::hw::config::HardwareConfig;
use crate::hw::engine::{MotionEngine, ServoReport};
use crate::hw::motion::{BodyLayout, Offsets};
use crate::hw::servo::control_table::address;
use crate::hw::servo::model::decode_load;
use crate::hw::walk::FootPose;
use crate::vocabulary::body::{Side, StaticMotion};

/// How far (radians) a blocked arm may still move forwards from where the floor stopped it.
pub const ARM_BLOCK_MARGIN: f64 = 0.05;

/// A servo position before the first read: the centre of the range.
const CENTRE: u16 = 512;

/// The read-back servo state of one simulated body.
pub struct ServoReadback {
    layout: BodyLayout,
    positions: Vec<u16>,
    /// |present load| per servo (0..=1023), 0 where no servo answered this cycle.
    loads: Vec<u32>,
    head: (Option<usize>, Option<usize>),
    /// The arm-test servos (left, right) the floor blocks.
    arms: (usize, usize),
    legs: Vec<usize>,
    arms_blocked: (bool, bool),
    /// The servos' mounting errors (a robot with offsets, R-MOT-2); zero otherwise.
    mounting: Offsets,
}

impl ServoReadback {
    /// For a body of `layout`, whose arm-test servos are named in `config.motion`.
    pub fn new(layout: BodyLayout, config: &HardwareConfig) -> Result<ServoReadback, String> {
        let find = |name: &str| {
            layout.index_of(name).ok_or_else(|| format!("body profile {}: no servo `{name}`", layout.profile))
        };
        let arms = (find(&config.motion.left_arm_test_servo)?, find(&config.motion.right_arm_test_servo)?);
        let head = (layout.index_of("head_pan"), layout.index_of("head_tilt"));
        let legs = (0..layout.len()).filter(|&i| layout.is_leg(i)).collect();
        let mounting = Offsets::zero(&layout);
        Ok(ServoReadback {
            positions: vec![CENTRE; layout.len()],
            loads: vec![0; layout.len()],
            layout,
            head,
            arms,
            legs,
            arms_blocked: (false, false),
            mounting,
        })
    }

    /// The servos are mounted with the errors `offsets` correct: a present position means the
    /// angle the robot's engine meant by it.
    pub fn mount_with(&mut self, offsets: Offsets) {
        self.mounting = offsets;
    }

    pub fn layout(&self) -> &BodyLayout {
        &self.layout
    }

    /// Writes the world's sensor readings into a chain: the foot modules and the IMU it has,
    /// and the ankle pitch servos' external load.
    pub fn feel(&self, chain: &mut EmulatedChain, readings: &SensorReadings) {
        use crate::hw::sensors::foot_pressure::{LEFT_FOOT_ID, RIGHT_FOOT_ID};
        // A body without a device has nothing to read it (the hooks refuse unknown ids).
        let _ = chain.set_foot_reading(LEFT_FOOT_ID, readings.left_foot);
        let _ = chain.set_foot_reading(RIGHT_FOOT_ID, readings.right_foot);
        let _ = chain.set_imu_reading(crate::hw::sensors::imu::IMU_ID, readings.imu);
        for (name, load) in
            [("left_ankle_pitch", readings.ankle_loads[0]), ("right_ankle_pitch", readings.ankle_loads[1])]
        {
            if let Some(&id) = self.layout.index_of(name).and_then(|index| self.layout.ids.get(index)) {
                // The servo holds against the external load: its present load is the opposite.
                let _ = chain.set_external_load(id, -load);
            }
        }
    }

    /// The present positions of the last read, in profile order.
    pub fn positions(&self) -> &[u16] {
        &self.positions
    }

    /// Reads what the engine read this cycle (its report, profile order). Servos beyond the
    /// report keep their last position and count no load.
    pub fn read_report(&mut self, servos: &[ServoReport]) {
        self.loads.fill(0);
        for (index, servo) in servos.iter().enumerate() {
            self.record(index, servo.present.position, servo.present.load.unsigned_abs());
        }
    }

    /// Reads the emulated servos themselves. A servo missing from the chain keeps its last
    /// position and counts no load.
    pub fn read_chain(&mut self, chain: &EmulatedChain) {
        self.loads.fill(0);
        for index in 0..self.layout.ids.len() {
            let Some(servo) = self.layout.ids.get(index).and_then(|&id| chain.servo(id)) else { continue };
            let load = decode_load(servo.word(address::PRESENT_LOAD)).unsigned_abs();
            self.record(index, servo.present_position(), load);
        }
    }

    fn record(&mut self, index: usize, position: u16, load: u32) {
        if let Some(slot) = self.positions.get_mut(index) {
            *slot = position;
        }
        if let Some(slot) = self.loads.get_mut(index) {
            *slot = load;
        }
    }

    /// Mean |present load| share (0..1) of the leg servos.
    pub fn leg_load(&self) -> f64 {
        if self.legs.is_empty() {
            return 0.0;
        }
        let mut sum = 0.0;
        for &leg in &self.legs {
            sum += self.loads.get(leg).map_or(0.0, |&load| f64::from(load) / 1023.0);
        }
        sum / self.legs.len() as f64
    }

    fn angle(&self, index: Option<usize>) -> f64 {
        index.map_or(0.0, |i| {
            self.layout.angle_of(i, self.positions.get(i).copied().unwrap_or(CENTRE), self.mounting.of(i))
        })
    }

    /// Head pan and tilt (radians) from the head servos' present positions.
    pub fn head(&self) -> (f64, f64) {
        (self.angle(self.head.0), self.angle(self.head.1))
    }

    /// The soles in the body frame, from the forward kinematics (of `kinematics`' legs) of the
    /// leg servos' present positions.
    pub fn feet(&self, kinematics: &MotionEngine) -> (FootPoint, FootPoint) {
        let (left, right) = kinematics.feet_from_positions(&self.positions);
        let foot = |pose: FootPose, side: Side| {
            let p = pose.position + kinematics.hip_origin(side);
            FootPoint { x: p.x, y: p.y, z: p.z, yaw: pose.yaw() }
        };
        (foot(left, Side::Left), foot(right, Side::Right))
    }

    /// The hardware state of this cycle: what was read back, with what the engine intends.
    pub fn state(
        &self,
        kinematics: &MotionEngine,
        intended: IntendedOdometry,
        playing: Option<StaticMotion>,
        dynamic_kick: Option<Side>,
    ) -> HardwareState {
        let (left_foot, right_foot) = self.feet(kinematics);
        let (head_pan, head_tilt) = self.head();
        HardwareState {
            left_foot,
            right_foot,
            head_pan,
            head_tilt,
            intended,
            playing,
            dynamic_kick,
            leg_load: self.leg_load(),
            sensed: None,
        }
    }

    /// The floor holds the arms (or lets them go): a newly blocked arm-test servo may move
    /// forwards only [`ARM_BLOCK_MARGIN`] from its present position; a released one is free.
    pub fn set_arms_blocked(&mut self, chain: &mut EmulatedChain, left: bool, right: bool) {
        if left != self.arms_blocked.0 {
            self.block_arm(chain, self.arms.0, left);
        }
        if right != self.arms_blocked.1 {
            self.block_arm(chain, self.arms.1, right);
        }
        self.arms_blocked = (left, right);
    }

    fn block_arm(&self, chain: &mut EmulatedChain, index: usize, blocked: bool) {
        let id = self.layout.ids.get(index).copied().unwrap_or(0);
        let limit = blocked.then(|| {
            let offset = self.mounting.of(index);
            let now = self.layout.angle_of(index, self.positions.get(index).copied().unwrap_or(CENTRE), offset);
            self.layout.position_of(index, now + ARM_BLOCK_MARGIN, offset)
        });
        // The arm-test servos exist in the layout (checked in `new`); the chain is built from
        // the same profile.
        let _ = chain.set_blocked(id, limit);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::bus::ServoBus;
    use crate::hw::servo::profile::BodyProfile;
    use crate::vocabulary::robot::Generation;

    fn readback() -> (ServoReadback, EmulatedChain) {
        let profile = BodyProfile::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
        let config: HardwareConfig = crate::config::default_layers()
            .and_then(|layers| layers.section("hardware"))
            .unwrap_or_else(|e| panic!("{e}"));
        let readback =
            ServoReadback::new(BodyLayout::from_profile(&profile), &config).unwrap_or_else(|e| panic!("{e}"));
        (readback, EmulatedChain::new(&profile.chain()))
    }

    #[test]
    fn reads_the_chain_and_an_unloaded_standing_body_has_no_leg_load() {
        let (mut readback, chain) = readback();
        readback.read_chain(&chain);
        let ids = readback.layout().ids.clone();
        for (index, &id) in ids.iter().enumerate() {
            let present = chain.servo(id).map(|s| s.present_position());
            assert_eq!(present, readback.positions().get(index).copied(), "servo {id}");
        }
        assert_eq!(readback.leg_load(), 0.0);
    }

    #[test]
    fn a_blocked_arm_stops_a_margin_ahead_and_is_free_again_when_released() {
        let (mut readback, mut chain) = readback();
        readback.read_chain(&chain);
        let index = readback.arms.0;
        let id = readback.layout().ids[index];
        let start = readback.layout().angle_of(index, readback.positions()[index], 0.0);
        // Forwards: the arm raised (as the arm test does).
        let goal = readback.layout().position_of(index, start + 0.8, 0.0);
        let drive = |chain: &mut EmulatedChain| {
            chain.write(id, address::TORQUE_ENABLE, &[1]).unwrap_or_else(|e| panic!("{e}"));
            chain.write_u16(id, address::GOAL_POSITION, goal).unwrap_or_else(|e| panic!("{e}"));
            for _ in 0..200 {
                chain.step(std::time::Duration::from_millis(10));
            }
        };
        readback.set_arms_blocked(&mut chain, true, true);
        drive(&mut chain);
        readback.read_chain(&chain);
        let blocked = readback.layout().angle_of(index, readback.positions()[index], 0.0);
        assert!((blocked - start).abs() <= ARM_BLOCK_MARGIN + 0.01, "blocked arm moved from {start} to {blocked}");
        readback.set_arms_blocked(&mut chain, false, false);
        drive(&mut chain);
        readback.read_chain(&chain);
        let free = readback.layout().angle_of(index, readback.positions()[index], 0.0);
        assert!(free - start > 0.5, "a released arm must reach forwards: {start} → {free}");
    }
}
