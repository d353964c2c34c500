//! ControlledFall (R-MOT-5): fall in a controlled way to protect the hardware. The walk engine
//! does this by itself on a detected fall; this scenario asks for it explicitly.
//!
//! | trigger | reaction |
//! |---|---|
//! | started | send `ControlledFall` |
//! | body `Fallen` (lying) | Done(Fallen) |
//! | tick after `controlled_fall_timeout_s` | Done(Failure) — the body never reported lying |

use std::time::Duration;

use super::timeout::{tick, Deadline};
use crate::actors::levels::Motion;
use crate::actors::paths::identification::MotionId;
use crate::actors::paths::status::{Report, Status};
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::hw::body::{BodyCommand, BodyEvent};

pub struct ControlledFall {
    deadline: Deadline,
    tick_s: f64,
}

impl ControlledFall {
    pub fn new() -> Self {
        ControlledFall { deadline: Deadline::NONE, tick_s: 0.25 }
    }
}

impl Default for ControlledFall {
    fn default() -> Self {
        Self::new()
    }
}

impl Scenario<Motion> for ControlledFall {
    fn id(&self) -> MotionId {
        MotionId::ControlledFall
    }

    fn tick_period(&self) -> Option<Duration> {
        tick(self.tick_s)
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                let params = &ctx.params().motion;
                self.tick_s = params.timeout_tick_s;
                self.deadline = Deadline::after(ctx.now(), params.controlled_fall_timeout_s);
                ctx.body().port().command(BodyCommand::ControlledFall);
                Progress::Running
            }
            Trigger::Body(BodyEvent::Fallen(_)) => Progress::Done(Report::new(Status::Fallen)),
            Trigger::Tick if self.deadline.expired(ctx.now()) => Progress::Done(Report::new(Status::Failure)),
            _ => Progress::Running,
        }
    }
}
