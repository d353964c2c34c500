//! PlayStatic(motion) (R-MOT-1/6/8): play one static motion to its end.
//!
//! A static motion cannot be interrupted or jumped within: when the level switches this
//! scenario off, nothing is sent — the motion engine plays the motion to its end anyway.
//!
//! | trigger | reaction |
//! |---|---|
//! | started | send `PlayStatic(motion)` |
//! | body `MotionFinished(motion)` | Done(Success) |
//! | body `Fallen` | Done(Fallen) |
//! | tick after `static_motion_timeout_s` | Done(Failure) — the body never finished it |

use super::one_shot::{OneShot, OneShotMotion};
use super::params::MotionParams;
use crate::vocabulary::body::{BodyCommand, BodyEvent, StaticMotion};
use crate::vocabulary::ids::MotionId;
use crate::vocabulary::status::{Report, Status};

/// The PlayStatic scenario.
pub type PlayStatic = OneShot<Static>;

/// PlayStatic's descriptor: which static motion.
pub struct Static(pub StaticMotion);

impl PlayStatic {
    pub fn new(motion: StaticMotion) -> Self {
        OneShot::of(Static(motion))
    }
}

impl OneShotMotion for Static {
    fn id(&self) -> MotionId {
        MotionId::PlayStatic(self.0)
    }
    fn command(&self) -> BodyCommand {
        BodyCommand::PlayStatic(self.0)
    }
    fn timeout_s(&self, params: &MotionParams) -> f64 {
        params.static_motion_timeout_s
    }
    fn ending(&self, event: &BodyEvent) -> Option<Report> {
        match event {
            BodyEvent::MotionFinished(motion) if *motion == self.0 => Some(Report::new(Status::Success)),
            BodyEvent::Fallen(_) => Some(Report::new(Status::Fallen)),
            _ => None,
        }
    }
}
