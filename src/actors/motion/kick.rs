//! Kicks (R-MOT-8): the static kick (a static motion, up to 6 m, preferred in games) and the
//! dynamic kick (a walk modification using the swing phase: faster, but short).
//!
//! StaticKick plays KickLeft / KickRight like PlayStatic (it cannot be interrupted):
//!
//! | trigger | reaction |
//! |---|---|
//! | started | send `PlayStatic(KickLeft / KickRight)` |
//! | body `MotionFinished` of that kick | Done(Success, Kicked) |
//! | body `Fallen` | Done(Fallen) |
//! | tick after `static_motion_timeout_s` | Done(Failure) |
//!
//! DynamicKick:
//!
//! | trigger | reaction |
//! |---|---|
//! | started | send `DynamicKick(side)` (the walk engine kicks in its next swing of that foot) |
//! | body `DynamicKickFinished(side)` | Done(Success, Kicked) |
//! | body `Fallen` | Done(Fallen) |
//! | tick after `dynamic_kick_timeout_s` | Done(Failure) |

use super::one_shot::{OneShot, OneShotMotion};
use super::params::MotionParams;
use crate::vocabulary::body::{BodyCommand, BodyEvent, Side, StaticMotion};
use crate::vocabulary::ids::MotionId;
use crate::vocabulary::status::{Detail, Report, Status};

/// The static kick with one foot.
pub type StaticKick = OneShot<KickMotion>;
/// The dynamic kick with one foot.
pub type DynamicKick = OneShot<WalkKick>;

/// StaticKick's descriptor: the kicking foot.
pub struct KickMotion(pub Side);
/// DynamicKick's descriptor: the kicking foot.
pub struct WalkKick(pub Side);

impl StaticKick {
    pub fn new(side: Side) -> Self {
        OneShot::of(KickMotion(side))
    }
    /// The static motion of a kick with `side`'s foot.
    pub fn motion(side: Side) -> StaticMotion {
        match side {
            Side::Left => StaticMotion::KickLeft,
            Side::Right => StaticMotion::KickRight,
        }
    }
}

impl DynamicKick {
    pub fn new(side: Side) -> Self {
        OneShot::of(WalkKick(side))
    }
}

impl OneShotMotion for KickMotion {
    fn id(&self) -> MotionId {
        MotionId::PlayStatic(StaticKick::motion(self.0))
    }
    fn command(&self) -> BodyCommand {
        BodyCommand::PlayStatic(StaticKick::motion(self.0))
    }
    fn timeout_s(&self, params: &MotionParams) -> f64 {
        params.static_motion_timeout_s
    }
    fn ending(&self, event: &BodyEvent) -> Option<Report> {
        match event {
            BodyEvent::MotionFinished(motion) if *motion == StaticKick::motion(self.0) => {
                Some(Report::with(Status::Success, Detail::Kicked))
            }
            BodyEvent::Fallen(_) => Some(Report::new(Status::Fallen)),
            _ => None,
        }
    }
}

impl OneShotMotion for WalkKick {
    fn id(&self) -> MotionId {
        MotionId::DynamicKick(self.0)
    }
    fn command(&self) -> BodyCommand {
        BodyCommand::DynamicKick(self.0)
    }
    fn timeout_s(&self, params: &MotionParams) -> f64 {
        params.dynamic_kick_timeout_s
    }
    fn ending(&self, event: &BodyEvent) -> Option<Report> {
        match event {
            BodyEvent::DynamicKickFinished(side) if *side == self.0 => {
                Some(Report::with(Status::Success, Detail::Kicked))
            }
            BodyEvent::Fallen(_) => Some(Report::new(Status::Fallen)),
            _ => None,
        }
    }
}
