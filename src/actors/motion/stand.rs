//! Stand (R-MOT-4 "stop"): bring the robot to a stable stand as fast as possible — the walk's
//! parameters go to their stop values and the gait settles.
//!
//! | trigger | reaction |
//! |---|---|
//! | started | send `StopWalk` |
//! | body `WalkStopped` | Done(Success) |
//! | body `Fallen` | Done(Fallen) |
//! | tick after `stop_walk_timeout_s` (a body that was not walking may stay silent) | Done(Success) |

use super::one_shot::{OneShot, OneShotMotion};
use super::params::MotionParams;
use crate::vocabulary::body::{BodyCommand, BodyEvent};
use crate::vocabulary::ids::MotionId;
use crate::vocabulary::status::{Report, Status};

/// The Stand scenario.
pub type Stand = OneShot<StopWalk>;

/// Stand's descriptor: stop the walk.
pub struct StopWalk;

impl Stand {
    pub fn new() -> Self {
        OneShot::of(StopWalk)
    }
}

impl Default for Stand {
    fn default() -> Self {
        Self::new()
    }
}

impl OneShotMotion for StopWalk {
    fn id(&self) -> MotionId {
        MotionId::Stand
    }
    fn command(&self) -> BodyCommand {
        BodyCommand::StopWalk
    }
    fn timeout_s(&self, params: &MotionParams) -> f64 {
        params.stop_walk_timeout_s
    }
    fn ending(&self, event: &BodyEvent) -> Option<Report> {
        match event {
            BodyEvent::WalkStopped => Some(Report::new(Status::Success)),
            BodyEvent::Fallen(_) => Some(Report::new(Status::Fallen)),
            _ => None,
        }
    }
    fn on_timeout(&self) -> Status {
        Status::Success
    }
}
