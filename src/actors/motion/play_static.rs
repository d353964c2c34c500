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

use std::time::Duration;

use super::timeout::{tick, Deadline};
use crate::actors::levels::Motion;
use crate::actors::paths::identification::MotionId;
use crate::actors::paths::status::{Report, Status};
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::hw::body::{BodyCommand, BodyEvent, StaticMotion};

pub struct PlayStatic {
    motion: StaticMotion,
    deadline: Deadline,
    tick_s: f64,
}

impl PlayStatic {
    pub fn new(motion: StaticMotion) -> Self {
        PlayStatic { motion, deadline: Deadline::NONE, tick_s: 0.25 }
    }
}

impl Scenario<Motion> for PlayStatic {
    fn id(&self) -> MotionId {
        MotionId::PlayStatic(self.motion)
    }

    fn tick_period(&self) -> Option<Duration> {
        tick(self.tick_s)
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                let params = &ctx.params().motion;
                self.tick_s = params.timeout_tick_s;
                self.deadline = Deadline::after(ctx.now(), params.static_motion_timeout_s);
                ctx.body().port().command(BodyCommand::PlayStatic(self.motion));
                Progress::Running
            }
            Trigger::Body(BodyEvent::MotionFinished(m)) if m == self.motion => {
                Progress::Done(Report::new(Status::Success))
            }
            Trigger::Body(BodyEvent::Fallen(_)) => Progress::Done(Report::new(Status::Fallen)),
            Trigger::Tick if self.deadline.expired(ctx.now()) => Progress::Done(Report::new(Status::Failure)),
            _ => Progress::Running,
        }
    }
}
