//! Fall detection (R-MOT-5): from the foot pressure sensors, plus the tilt of a gyro when the
//! body has one (R-EXT-4).
//!
//! * with a tilt reading: the body leaning beyond `tilt_limit` is a fall, and the direction of the
//!   lean says how the robot will lie;
//! * from the feet: both feet carrying less than `foot_loaded_n` for `unloaded_time_s` is a fall;
//!   how the robot will lie is guessed from where the weight was last (toes: prone, heels:
//!   supine). The stand-up behavior checks the guess with the raise-arms test anyway (R-BEH-3).

use serde::{Deserialize, Serialize};

use crate::config::Validation;
use crate::vocabulary::body::LyingPose;
use crate::world::hypot::hypot;

/// `[hardware.fall]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FallConfig {
    /// A foot carries weight above this force (newtons).
    pub foot_loaded_n: f64,
    /// Both feet unloaded for this long (seconds) is a fall.
    pub unloaded_time_s: f64,
    /// Use the tilt reading when the body provides one.
    pub use_tilt: bool,
    /// Body tilt (radians) beyond which the robot is falling.
    pub tilt_limit: f64,
    /// Duration of the controlled fall (seconds) before Fallen is reported.
    pub controlled_fall_s: f64,
    /// Torque limit (share of the maximum) of every servo during the controlled fall.
    pub fall_torque: f64,
    /// After a stand-up motion, the time both feet have to carry weight in (seconds).
    pub standing_check_s: f64,
    /// Without foot sensors (2008): the ankle servos' |load| share that means "carrying weight".
    pub ankle_load_standing: f64,
}

impl FallConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("fall.foot_loaded_n", self.foot_loaded_n, 0.1, 100.0);
        v.range("fall.unloaded_time_s", self.unloaded_time_s, 0.0, 2.0);
        v.range("fall.tilt_limit", self.tilt_limit, 0.1, 1.5);
        v.range("fall.controlled_fall_s", self.controlled_fall_s, 0.0, 3.0);
        v.range("fall.fall_torque", self.fall_torque, 0.0, 1.0);
        v.range("fall.standing_check_s", self.standing_check_s, 0.0, 10.0);
        v.range("fall.ankle_load_standing", self.ankle_load_standing, 0.0, 1.0);
    }
}

/// One foot's pressure sensors (newtons), toes and heel.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FootPressure {
    pub front: f64,
    pub back: f64,
}

impl FootPressure {
    pub fn total(&self) -> f64 {
        let finite = |x: f64| if x.is_finite() { x.max(0.0) } else { 0.0 };
        finite(self.front) + finite(self.back)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FeetPressure {
    pub left: FootPressure,
    pub right: FootPressure,
}

/// Body tilt from a gyro / inclinometer, radians: pitch positive leaning forwards, roll positive
/// leaning to the left.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Tilt {
    pub pitch: f64,
    pub roll: f64,
}

/// The body's own sensors in one cycle, from the robot or the simulator.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct BodyInputs {
    /// None: the body has no foot sensors.
    pub feet: Option<FeetPressure>,
    /// None: the body has no gyro.
    pub tilt: Option<Tilt>,
}

impl BodyInputs {
    /// Both feet carry weight (None without foot sensors).
    pub fn both_feet_loaded(&self, fall: &FallConfig) -> Option<bool> {
        self.feet.map(|f| f.left.total() >= fall.foot_loaded_n && f.right.total() >= fall.foot_loaded_n)
    }
}

/// How a tilt says the robot lies.
pub fn pose_of_tilt(tilt: Tilt) -> LyingPose {
    if tilt.roll.abs() > tilt.pitch.abs() {
        LyingPose::Side
    } else if tilt.pitch > 0.0 {
        LyingPose::Prone
    } else {
        LyingPose::Supine
    }
}

/// The fall detector's memory.
#[derive(Debug, Clone, Default)]
pub struct FallDetector {
    unloaded_for: f64,
    /// Share of the weight on the toes when the feet last carried weight.
    toes_share: f64,
}

impl FallDetector {
    pub fn new() -> Self {
        FallDetector { unloaded_for: 0.0, toes_share: 0.5 }
    }

    pub fn reset(&mut self) {
        self.unloaded_for = 0.0;
    }

    /// How the robot would lie if it fell now, from where its weight last was.
    pub fn guess(&self) -> LyingPose {
        if self.toes_share >= 0.5 {
            LyingPose::Prone
        } else {
            LyingPose::Supine
        }
    }

    /// One cycle: Some(pose) when the robot is falling.
    pub fn observe(&mut self, config: &FallConfig, inputs: &BodyInputs, dt: f64) -> Option<LyingPose> {
        if config.use_tilt {
            if let Some(tilt) = inputs.tilt {
                if hypot(tilt.pitch, tilt.roll) > config.tilt_limit {
                    return Some(pose_of_tilt(tilt));
                }
            }
        }
        let feet = inputs.feet?;
        let total = feet.left.total() + feet.right.total();
        let loaded = feet.left.total() >= config.foot_loaded_n || feet.right.total() >= config.foot_loaded_n;
        if loaded {
            self.unloaded_for = 0.0;
            if total > 0.0 {
                let front = feet.left.front.max(0.0) + feet.right.front.max(0.0);
                self.toes_share = (front / total).clamp(0.0, 1.0);
            }
            return None;
        }
        self.unloaded_for += dt.max(0.0);
        if self.unloaded_for >= config.unloaded_time_s {
            self.unloaded_for = 0.0;
            return Some(self.guess());
        }
        None
    }
}
