//! ControlledFall (R-MOT-5): fall in a controlled way to protect the hardware. The walk engine
//! does this by itself on a detected fall; this scenario asks for it explicitly.
//!
//! | trigger | reaction |
//! |---|---|
//! | started | send `ControlledFall` |
//! | body `Fallen` (lying) | Done(Fallen) |
//! | tick after `controlled_fall_timeout_s` | Done(Failure) — the body never reported lying |

use super::one_shot::{OneShot, OneShotMotion};
use super::params::MotionParams;
use crate::vocabulary::body::{BodyCommand, BodyEvent};
use crate::vocabulary::ids::MotionId;
use crate::vocabulary::status::{Report, Status};

/// The ControlledFall scenario.
pub type ControlledFall = OneShot<FallSafely>;

/// ControlledFall's descriptor.
pub struct FallSafely;

impl ControlledFall {
    pub fn new() -> Self {
        OneShot::of(FallSafely)
    }
}

impl Default for ControlledFall {
    fn default() -> Self {
        Self::new()
    }
}

impl OneShotMotion for FallSafely {
    fn id(&self) -> MotionId {
        MotionId::ControlledFall
    }
    fn command(&self) -> BodyCommand {
        BodyCommand::ControlledFall
    }
    fn timeout_s(&self, params: &MotionParams) -> f64 {
        params.controlled_fall_timeout_s
    }
    fn ending(&self, event: &BodyEvent) -> Option<Report> {
        matches!(event, BodyEvent::Fallen(_)).then(|| Report::new(Status::Fallen))
    }
}
