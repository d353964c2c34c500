//! Stand (R-MOT-4 "stop"): bring the robot to a stable stand as fast as possible — the walk's
//! parameters go to their stop values and the gait settles.
//!
//! | trigger | reaction |
//! |---|---|
//! | started | send `StopWalk` |
//! | body `WalkStopped` | Done(Success) |
//! | body `Fallen` | Done(Fallen) |
//! | tick after `stop_walk_timeout_s` (a body that was not walking may stay silent) | Done(Success) |

use std::time::Duration;

use super::timeout::{tick, Deadline};
use crate::actors::levels::Motion;
use crate::actors::paths::identification::MotionId;
use crate::actors::paths::status::{Report, Status};
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::hw::body::{BodyCommand, BodyEvent};

pub struct Stand {
    deadline: Deadline,
    tick_s: f64,
}

impl Stand {
    pub fn new() -> Self {
        Stand { deadline: Deadline::NONE, tick_s: 0.25 }
    }
}

impl Default for Stand {
    fn default() -> Self {
        Self::new()
    }
}

impl Scenario<Motion> for Stand {
    fn id(&self) -> MotionId {
        MotionId::Stand
    }

    fn tick_period(&self) -> Option<Duration> {
        tick(self.tick_s)
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                let params = &ctx.params().motion;
                self.tick_s = params.timeout_tick_s;
                self.deadline = Deadline::after(ctx.now(), params.stop_walk_timeout_s);
                ctx.body().port().command(BodyCommand::StopWalk);
                Progress::Running
            }
            Trigger::Body(BodyEvent::WalkStopped) => Progress::Done(Report::new(Status::Success)),
            Trigger::Body(BodyEvent::Fallen(_)) => Progress::Done(Report::new(Status::Fallen)),
            Trigger::Tick if self.deadline.expired(ctx.now()) => Progress::Done(Report::new(Status::Success)),
            _ => Progress::Running,
        }
    }
}
