//! What the simulator needs of a robot's hardware layer, as one small capability trait: the
//! motion engine commanding the emulated servo chain over the servo bus, cycle by cycle, and the
//! physics hooks the world imposes on the chain. `sim::engine_body` implements it with the real
//! `hw::engine::MotionEngine` and `hw::bus::emulated::EmulatedChain`.

use serde::{Deserialize, Serialize};

use crate::hw::sensors::{FootReading, ImuReading};
use crate::vocabulary::body::{BodyCommand, BodyEvent, Side, StaticMotion};

/// A sole centre in the body frame (metres: x forwards, y left, z up from the hips) and the
/// foot's yaw (radians), from the forward kinematics of the leg servos' present positions.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FootPoint {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub yaw: f64,
}

/// The displacement the walk intends in one cycle (body frame at the cycle start).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct IntendedOdometry {
    pub forward: f64,
    pub left: f64,
    pub turn: f64,
}

/// What the world's physics makes the robot's sensor devices read this cycle (written into
/// its emulated devices; see `sim::sensors`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SensorReadings {
    pub left_foot: FootReading,
    pub right_foot: FootReading,
    pub imu: ImuReading,
    /// External load on the ankle pitch servos (left, right), signed share of the maximum
    /// torque: positive is weight on the toes (the servo's present load shows it).
    pub ankle_loads: [f64; 2],
}

/// What the robot's own engine concluded from its sensors in one cycle: what its world model
/// gets (the in-process engine; a robot process makes these itself).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SensedBody {
    pub fallen: bool,
    /// Summed foot pressure (left, right), newtons.
    pub foot_pressure: [f64; 2],
    /// Some sensor device has a fault.
    pub sensor_fault: bool,
}

/// What the hardware did in one cycle, as read back from the servos.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct HardwareState {
    pub left_foot: FootPoint,
    pub right_foot: FootPoint,
    /// Head pan and tilt (radians, tilt positive down) from the head servos' present positions.
    pub head_pan: f64,
    pub head_tilt: f64,
    pub intended: IntendedOdometry,
    /// The static motion being played, if one.
    pub playing: Option<StaticMotion>,
    /// A dynamic kick in progress with this foot.
    pub dynamic_kick: Option<Side>,
    /// Mean |present load| share (0..1) of the leg servos.
    pub leg_load: f64,
    /// The engine's own conclusions, when the engine runs in the world's process.
    pub sensed: Option<SensedBody>,
}

/// The hardware layer of one simulated robot.
pub trait SimulatedHardware {
    /// A command from the Motion level (through the world's body port).
    fn command(&mut self, command: BodyCommand);

    /// What the sensor devices read from now on (the world's physics; the engine reads them
    /// over its bus in the next cycle).
    fn feel(&mut self, readings: &SensorReadings);

    /// One body cycle of `dt` seconds: the engine runs and commands the bus (its sensor devices
    /// included), the emulated servos move. Events are appended to `events`.
    fn cycle(&mut self, dt: f64, events: &mut Vec<BodyEvent>) -> HardwareState;

    /// The floor holds the arms: a blocked shoulder cannot move its arm forwards (prone robot).
    fn set_arms_blocked(&mut self, left: bool, right: bool);

    /// Power off (every servo limp and silent) or on again.
    fn set_powered(&mut self, powered: bool);

    /// A servo (or sensor device) stops answering on the bus.
    fn fail_servo(&mut self, servo_id: u8);

    /// A device's answers arrive damaged from now on (wrong checksum).
    fn corrupt_device(&mut self, device_id: u8);
}
