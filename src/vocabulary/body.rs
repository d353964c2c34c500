//! The boundary between the planning stack and a robot body.
//!
//! The Motion level is the only level that drives actuators (R-ARCH-4). It does so by sending
//! [`BodyCommand`]s through a [`BodyPort`]; the body answers with [`BodyEvent`]s. Behind the port
//! sits either the real-time actor on its pinned thread (real robot, real serial bus) or the
//! simulator's body stepping the same walk engine and motion player on virtual time.

use serde::{Deserialize, Serialize};

/// The static motions every body profile ships (R-MOT-1/6/8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum StaticMotion {
    Idle,
    RaiseArms,
    StandUpFromProne,
    StandUpFromSupine,
    KickLeft,
    KickRight,
    GoalkeeperDive,
}

impl StaticMotion {
    pub const ALL: [StaticMotion; 7] = [
        StaticMotion::Idle,
        StaticMotion::RaiseArms,
        StaticMotion::StandUpFromProne,
        StaticMotion::StandUpFromSupine,
        StaticMotion::KickLeft,
        StaticMotion::KickRight,
        StaticMotion::GoalkeeperDive,
    ];

    /// File stem of the motion file (`configs/motions/<profile>/<name>.toml`).
    pub fn file_name(self) -> &'static str {
        match self {
            StaticMotion::Idle => "idle",
            StaticMotion::RaiseArms => "raise_arms",
            StaticMotion::StandUpFromProne => "stand_up_from_prone",
            StaticMotion::StandUpFromSupine => "stand_up_from_supine",
            StaticMotion::KickLeft => "kick_left",
            StaticMotion::KickRight => "kick_right",
            StaticMotion::GoalkeeperDive => "goalkeeper_dive",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Side {
    Left,
    Right,
}

/// The walk request {f, s, r} plus inertia (R-MOT-4), *before* the central filter.
/// f and s in m/s (positive forwards / left), r in rad/s (positive counter-clockwise).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WalkRequest {
    pub forward: f64,
    pub sideways: f64,
    pub rotation: f64,
    /// Damping in [0, 1): 0 reacts at once, larger values keep more of the previous command.
    pub inertia: f64,
}

/// What the Motion level asks of the body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum BodyCommand {
    /// Start walking, or change the speed of a walk already running (never restarts it).
    Walk(WalkRequest),
    /// Bring the robot to a stable stand as fast as possible.
    StopWalk,
    /// Play a static motion to its end; it cannot be interrupted (R-MOT-1).
    PlayStatic(StaticMotion),
    /// Point the head (radians, clamped to the league's maximum head angle).
    Head { pan: f64, tilt: f64 },
    /// A dynamic kick: the walk's swing phase modified (R-MOT-8).
    DynamicKick(Side),
    /// Ortho-dribble: walking sideways with one foot in front of the other (R-MOT-8).
    OrthoDribble(Side),
    /// Shoulder stiffness for the stand-up arm test (0 = minimal, 1 = full).
    ShoulderStiffness(f64),
    /// Fall in a controlled way (R-MOT-5).
    ControlledFall,
}

/// How a fallen robot lies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum LyingPose {
    Prone,
    Supine,
    Side,
}

/// Which arms reached their target in the raise-arms test (R-BEH-3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ArmTestResult {
    pub left_reached: bool,
    pub right_reached: bool,
}

/// A servo fault as the bus reported it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ServoFaultReport {
    pub servo_id: u8,
    pub kind: ServoFaultKind,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ServoFaultKind {
    NoAnswer,
    BadChecksum,
    Overload,
    Overheating,
    InputVoltage,
    AngleLimit,
    Range,
    Instruction,
}

/// A sensor device's fault (foot pressure module, IMU), as the engine's drivers judged it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SensorFaultKind {
    /// The device stopped answering (or was never there).
    NoAnswer,
    /// Its answers arrive damaged.
    BadChecksum,
    /// One pressure cell (1–4) no longer changes while the others do.
    StuckCell { cell: u8 },
}

/// A sensor fault: which device (its bus id) and what.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct SensorFaultReport {
    pub device_id: u8,
    pub kind: SensorFaultKind,
}

/// What the body tells the Motion level.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum BodyEvent {
    /// The walk has settled to a stand after `StopWalk`.
    WalkStopped,
    /// A static motion, dynamic kick or ortho-dribble step sequence has ended.
    MotionFinished(StaticMotion),
    DynamicKickFinished(Side),
    /// The real-time loop detected a fall (foot pressure / gyro) and fell in a controlled way.
    Fallen(LyingPose),
    /// The result of a raise-arms motion: which arms reached their target.
    ArmsTested(ArmTestResult),
    /// Both feet carry the robot's weight again (foot-sensor check after a stand-up).
    Standing,
    ServoFault(ServoFaultReport),
    /// A sensor device failed; the engine degrades (to the ankle servos or the IMU alone).
    SensorFault(SensorFaultReport),
}

/// The Motion level's handle on the body.
pub trait BodyPort {
    fn command(&mut self, command: BodyCommand);
}

/// A body that does nothing: for planning tests that need no hardware.
#[derive(Debug, Default)]
pub struct NullBody {
    pub commands: Vec<BodyCommand>,
}

impl BodyPort for NullBody {
    fn command(&mut self, command: BodyCommand) {
        self.commands.push(command);
    }
}
