//! `[planning.motion]`: the named parameters of the Motion-level scenarios (R-MOT-*).
//! Each is documented in `configs/defaults/planning.toml`.

use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionParams {
    /// Stand: how long to wait for `WalkStopped` before counting the robot as standing anyway
    /// (a body that was not walking may not report it), seconds.
    pub stop_walk_timeout_s: f64,
    /// PlayStatic: a static motion that has not reported `MotionFinished` after this long has
    /// failed (the body never answered), seconds.
    pub static_motion_timeout_s: f64,
    /// Head: the head counts as arrived when both read-back angles are within this of the
    /// target, radians.
    pub head_tolerance_rad: f64,
    /// Head: give up waiting for the head after this long, seconds.
    pub head_timeout_s: f64,
    /// Arm test (R-BEH-3): the shoulder stiffness during the test (0 = minimal, 1 = full).
    pub arm_test_shoulder_stiffness: f64,
    /// Arm test: wait this long for the `ArmsTested` result after `RaiseArms` has finished, seconds.
    pub arm_test_result_timeout_s: f64,
    /// Get-up: after the stand-up motion the feet must report `Standing` within this long, seconds.
    pub standing_check_timeout_s: f64,
    /// Dynamic kick: it has failed if `DynamicKickFinished` has not come after this long, seconds.
    pub dynamic_kick_timeout_s: f64,
    /// Controlled fall: it has failed if the body has not reported lying after this long, seconds.
    pub controlled_fall_timeout_s: f64,
    /// Tick period of the motion scenarios that wait with a timeout, seconds.
    pub timeout_tick_s: f64,
    /// R-MOT-6: the Motion level's first scenario is the idle motion (every servo moved once
    /// into the straight posture) before any behavior commands the body.
    pub idle_at_start: bool,
}

impl Validate for MotionParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.stop_walk_timeout_s, 0.1, 30.0);
        crate::check_range!(v, self.static_motion_timeout_s, 0.5, 60.0);
        crate::check_range!(v, self.head_tolerance_rad, 0.001, 0.5);
        crate::check_range!(v, self.head_timeout_s, 0.05, 10.0);
        crate::check_range!(v, self.arm_test_shoulder_stiffness, 0.0, 1.0);
        crate::check_range!(v, self.arm_test_result_timeout_s, 0.05, 10.0);
        crate::check_range!(v, self.standing_check_timeout_s, 0.05, 10.0);
        crate::check_range!(v, self.dynamic_kick_timeout_s, 0.1, 10.0);
        crate::check_range!(v, self.controlled_fall_timeout_s, 0.1, 10.0);
        crate::check_range!(v, self.timeout_tick_s, 0.01, 2.0);
    }
}

impl Default for MotionParams {
    /// The values of the compiled-in `configs/defaults/planning.toml`.
    fn default() -> Self {
        crate::actors::behavior::params::compiled_default("planning.motion")
    }
}
