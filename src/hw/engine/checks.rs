//! The checks after a static motion (R-BEH-3): the raise-arms test and the standing check
//! after a stand-up.

use super::*;

/// After a static motion: the check it is followed by.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Check {
    None,
    /// After a stand-up motion: both feet must carry weight within the configured time.
    Standing {
        elapsed: f64,
        pose: LyingPose,
    },
}

impl MotionEngine {
    /// The motion's last step has ended (positions just read back).
    pub(super) fn after_motion(&mut self, motion: StaticMotion) {
        self.report.events.push(BodyEvent::MotionFinished(motion));
        let lying = self.lying_before.take();
        self.mode = match lying {
            Some(pose) => EngineMode::Lying(pose),
            None => EngineMode::Ready,
        };
        self.fall.reset();
        match motion {
            StaticMotion::RaiseArms => {
                let result = self.arm_test();
                self.report.events.push(BodyEvent::ArmsTested(result));
                // Minimal stiffness only for the duration of the test (seed §4.1.3).
                self.set_shoulder_stiffness(1.0);
            }
            StaticMotion::StandUpFromProne | StaticMotion::StandUpFromSupine => {
                let pose = lying.unwrap_or(LyingPose::Prone);
                self.check = Check::Standing { elapsed: 0.0, pose };
                // Standing or not is decided by the check, not by the pose before the motion.
                self.mode = EngineMode::Lying(pose);
            }
            _ => {}
        }
        if let Some(command) = self.pending.take() {
            self.command(command);
        }
    }

    pub(super) fn arm_test(&self) -> ArmTestResult {
        let tolerance = self.config.motion.arm_reached_tolerance_deg.to_radians();
        let reached = |servo: usize| {
            let Some(motion) = self.motions.get(StaticMotion::RaiseArms) else { return false };
            let (Some(column), Some(last)) = (motion.column_of(servo), motion.steps.last()) else { return false };
            let Some(&target) = last.positions.get(column) else { return false };
            let present = self.layout.angle_of(
                servo,
                self.present_positions.get(servo).copied().unwrap_or(512),
                self.offsets.of(servo),
            );
            self.faults.get(servo).copied().flatten().is_none() && (present - target).abs() <= tolerance
        };
        ArmTestResult { left_reached: reached(self.arm_test_servos.0), right_reached: reached(self.arm_test_servos.1) }
    }

    pub(super) fn standing_check(&mut self, dt: f64, inputs: &BodyInputs) {
        let Check::Standing { elapsed, pose } = self.check else { return };
        if !matches!(self.mode, EngineMode::Lying(_)) {
            self.check = Check::None;
            return;
        }
        // The feet as sensed: the foot modules, or the ankle servos without them.
        let standing = inputs.both_feet_loaded(&self.config.fall).unwrap_or(false);
        if standing {
            self.check = Check::None;
            self.mode = EngineMode::Ready;
            self.fall.reset();
            self.report.events.push(BodyEvent::Standing);
        } else if elapsed + dt >= self.config.fall.standing_check_s {
            self.check = Check::None;
            self.report.events.push(BodyEvent::Fallen(pose));
        } else {
            self.check = Check::Standing { elapsed: elapsed + dt, pose };
        }
    }
}
