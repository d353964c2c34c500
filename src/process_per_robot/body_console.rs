//! A real robot's console: what its body does, one line each on stdout (`body: fallen Prone`),
//! for the operator beside the field and for the end-to-end tests on a pty, which read these
//! lines rather than timing anything.

use std::io::Write;

use crate::vocabulary::body::BodyEvent;

/// A line on stdout; a reader that has gone away is no error (the robot plays on).
pub(super) fn say(text: std::fmt::Arguments<'_>) {
    let mut out = std::io::stdout().lock();
    let _ = writeln!(out, "{text}");
    let _ = out.flush();
}

/// The body events an operator cares about: falls, the arm test, standing, motions ended,
/// servo and sensor faults (the walk's own events are left out).
pub(super) fn tell(event: &BodyEvent) {
    match event {
        BodyEvent::Fallen(pose) => say(format_args!("body: fallen {pose:?}")),
        BodyEvent::ArmsTested(result) => say(format_args!(
            "body: arm test: left {}, right {}",
            if result.left_reached { "reached" } else { "blocked" },
            if result.right_reached { "reached" } else { "blocked" }
        )),
        BodyEvent::Standing => say(format_args!("body: standing")),
        BodyEvent::MotionFinished(motion) => say(format_args!("body: finished {}", motion.file_name())),
        BodyEvent::ServoFault(fault) => say(format_args!("body: servo {} fault {:?}", fault.servo_id, fault.kind)),
        BodyEvent::SensorFault(fault) => {
            say(format_args!("body: sensor device {} fault {:?}", fault.device_id, fault.kind))
        }
        BodyEvent::WalkStopped | BodyEvent::DynamicKickFinished(_) => {}
    }
}
