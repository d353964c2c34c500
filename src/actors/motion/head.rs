//! Head (R-MOT-7): move the head alone while the body stands (the 2008 keeper's case). While
//! walking, behaviors point the head directly through `MotionControl::head`, which moves it
//! independently of the walk.
//!
//! | trigger | reaction |
//! |---|---|
//! | started / adopt(new target) | send `Head { pan, tilt }` |
//! | tick: read-back angles within `head_tolerance_rad` | Done(Success) |
//! | tick after `head_timeout_s` | Done(Failure) — the head did not get there (clamped, blocked) |
//! | body `Fallen` | Done(Fallen) |

use std::time::Duration;

use super::timeout::{tick, Deadline};
use crate::actors::levels::Motion;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::body::{BodyCommand, BodyEvent};
use crate::vocabulary::ids::MotionId;
use crate::vocabulary::status::{Report, Status};

pub struct Head {
    pan: f64,
    tilt: f64,
    deadline: Deadline,
    tick_s: f64,
}

impl Head {
    /// Pan and tilt in radians.
    pub fn new(pan: f64, tilt: f64) -> Self {
        Head { pan, tilt, deadline: Deadline::NONE, tick_s: 0.05 }
    }

    fn command(&mut self, ctx: &mut Ctx<Motion>) {
        self.deadline = Deadline::after(ctx.now(), ctx.params().motion.head_timeout_s);
        ctx.body().port().command(BodyCommand::Head { pan: self.pan, tilt: self.tilt });
    }

    fn arrived(&self, ctx: &Ctx<Motion>) -> bool {
        let tolerance = ctx.params().motion.head_tolerance_rad;
        let sensors = ctx.world().sensors;
        (sensors.head_pan - self.pan).abs() <= tolerance && (sensors.head_tilt - self.tilt).abs() <= tolerance
    }
}

impl Scenario<Motion> for Head {
    fn id(&self) -> MotionId {
        MotionId::Head
    }

    fn tick_period(&self) -> Option<Duration> {
        tick(self.tick_s)
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                self.tick_s = (ctx.params().motion.timeout_tick_s / 5.0).max(0.01);
                self.command(ctx);
                Progress::Running
            }
            Trigger::Body(BodyEvent::Fallen(_)) => Progress::Done(Report::new(Status::Fallen)),
            Trigger::Tick if self.arrived(ctx) => Progress::Done(Report::new(Status::Success)),
            Trigger::Tick if self.deadline.expired(ctx.now()) => Progress::Done(Report::new(Status::Failure)),
            _ => Progress::Running,
        }
    }

    fn adopt(&mut self, newer: Box<dyn Scenario<Motion>>, ctx: &mut Ctx<Motion>) -> Progress {
        if let Ok(newer) = newer.into_any().downcast::<Head>() {
            self.pan = newer.pan;
            self.tilt = newer.tilt;
            self.command(ctx);
        }
        Progress::Running
    }
}
