//! Kicks (R-MOT-8): the static kick (a static motion, up to 6 m, preferred in games) and the
//! dynamic kick (a walk modification using the swing phase: faster, but short).
//!
//! StaticKick is PlayStatic(KickLeft / KickRight): it cannot be interrupted.
//!
//! DynamicKick:
//!
//! | trigger | reaction |
//! |---|---|
//! | started | send `DynamicKick(side)` (the walk engine kicks in its next swing of that foot) |
//! | body `DynamicKickFinished(side)` | Done(Success, Kicked) |
//! | body `Fallen` | Done(Fallen) |
//! | tick after `dynamic_kick_timeout_s` | Done(Failure) |

use std::time::Duration;

use super::play_static::PlayStatic;
use super::timeout::{tick, Deadline};
use crate::actors::levels::Motion;
use crate::actors::paths::identification::MotionId;
use crate::actors::paths::status::{Detail, Report, Status};
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::hw::body::{BodyCommand, BodyEvent, Side, StaticMotion};

/// The static kick with one foot.
pub struct StaticKick(PlayStatic);

impl StaticKick {
    pub fn new(side: Side) -> Self {
        StaticKick(PlayStatic::new(Self::motion(side)))
    }
    /// The static motion of a kick with `side`'s foot.
    pub fn motion(side: Side) -> StaticMotion {
        match side {
            Side::Left => StaticMotion::KickLeft,
            Side::Right => StaticMotion::KickRight,
        }
    }
}

impl Scenario<Motion> for StaticKick {
    fn id(&self) -> MotionId {
        self.0.id()
    }
    fn tick_period(&self) -> Option<Duration> {
        self.0.tick_period()
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match self.0.react(trigger, ctx) {
            Progress::Done(Report { status: Status::Success, .. }) => {
                Progress::Done(Report::with(Status::Success, Detail::Kicked))
            }
            other => other,
        }
    }
}

/// The dynamic kick with one foot.
pub struct DynamicKick {
    side: Side,
    deadline: Deadline,
    tick_s: f64,
}

impl DynamicKick {
    pub fn new(side: Side) -> Self {
        DynamicKick { side, deadline: Deadline::NONE, tick_s: 0.25 }
    }
}

impl Scenario<Motion> for DynamicKick {
    fn id(&self) -> MotionId {
        MotionId::DynamicKick(self.side)
    }

    fn tick_period(&self) -> Option<Duration> {
        tick(self.tick_s)
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                let params = &ctx.params().motion;
                self.tick_s = params.timeout_tick_s;
                self.deadline = Deadline::after(ctx.now(), params.dynamic_kick_timeout_s);
                ctx.body().port().command(BodyCommand::DynamicKick(self.side));
                Progress::Running
            }
            Trigger::Body(BodyEvent::DynamicKickFinished(side)) if side == self.side => {
                Progress::Done(Report::with(Status::Success, Detail::Kicked))
            }
            Trigger::Body(BodyEvent::Fallen(_)) => Progress::Done(Report::new(Status::Fallen)),
            Trigger::Tick if self.deadline.expired(ctx.now()) => Progress::Done(Report::new(Status::Failure)),
            _ => Progress::Running,
        }
    }
}
