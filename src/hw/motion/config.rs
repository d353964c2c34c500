//! `[hardware.motion]`: where the motion files are and the raise-arms test (R-BEH-3).

use serde::{Deserialize, Serialize};

use crate::config::Validation;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionConfig {
    /// Directory of the motion files, `<directory>/<profile>/<motion>.toml`.
    pub directory: String,
    /// The shoulder servos the raise-arms test reads back (body-profile names).
    pub left_arm_test_servo: String,
    pub right_arm_test_servo: String,
    /// An arm counts as having reached the raise-arms target within this many degrees.
    pub arm_reached_tolerance_deg: f64,
    /// Torque limit (share of the maximum) that `ShoulderStiffness(0)` means; 1 is full torque.
    pub shoulder_minimum_torque: f64,
}

impl MotionConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.rule("motion.directory", !self.directory.is_empty(), "a directory path");
        v.rule("motion.left_arm_test_servo", !self.left_arm_test_servo.is_empty(), "a servo name");
        v.rule("motion.right_arm_test_servo", !self.right_arm_test_servo.is_empty(), "a servo name");
        v.range("motion.arm_reached_tolerance_deg", self.arm_reached_tolerance_deg, 0.5, 45.0);
        v.range("motion.shoulder_minimum_torque", self.shoulder_minimum_torque, 0.0, 1.0);
    }
}
