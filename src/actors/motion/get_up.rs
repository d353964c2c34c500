//! Get-up (R-BEH-3, seed §4.1.3): play a stand-up motion, then check with the foot sensors that
//! the robot stands. Its id is PlayStatic(StandUpFromProne / StandUpFromSupine).
//!
//! | trigger | reaction |
//! |---|---|
//! | started | send `PlayStatic(motion)` |
//! | body `Standing` | remember the feet carry the robot |
//! | body `Fallen` before the motion ended | the robot is (still / again) down: forget `Standing` |
//! | body `MotionFinished(motion)`, feet standing | Done(Success, TargetReached) |
//! | `Standing` after the motion (the body's foot check) | Done(Success, TargetReached) |
//! | `Fallen` after the motion (the check failed) | Done(Failure) |
//! | neither within `standing_check_timeout_s` after the motion, or no `MotionFinished` by `static_motion_timeout_s` | Done(Failure) |

use std::time::Duration;

use super::timeout::Waiting;
use crate::actors::levels::Motion;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::body::{BodyCommand, BodyEvent, StaticMotion};
use crate::vocabulary::ids::MotionId;
use crate::vocabulary::status::{Detail, Report, Status};

pub struct GetUp {
    motion: StaticMotion,
    standing: bool,
    finished: bool,
    waiting: Waiting,
}

impl GetUp {
    /// `motion`: StandUpFromProne or StandUpFromSupine.
    pub fn new(motion: StaticMotion) -> Self {
        GetUp { motion, standing: false, finished: false, waiting: Waiting::NEW }
    }

    fn progress(&self, ctx: &Ctx<Motion>) -> Progress {
        match (self.finished, self.standing) {
            (true, true) => Progress::Done(Report::with(Status::Success, Detail::TargetReached)),
            _ if self.waiting.expired(ctx.now()) => Progress::Done(Report::new(Status::Failure)),
            _ => Progress::Running,
        }
    }
}

impl Scenario<Motion> for GetUp {
    fn id(&self) -> MotionId {
        MotionId::PlayStatic(self.motion)
    }

    fn tick_period(&self) -> Option<Duration> {
        self.waiting.tick_period()
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                let params = &ctx.params().motion;
                self.waiting.start(ctx.now(), params.static_motion_timeout_s, params);
                ctx.body().port().command(BodyCommand::PlayStatic(self.motion));
                Progress::Running
            }
            Trigger::Body(BodyEvent::Standing) => {
                self.standing = true;
                self.progress(ctx)
            }
            Trigger::Body(BodyEvent::Fallen(_)) if self.finished => Progress::Done(Report::new(Status::Failure)),
            Trigger::Body(BodyEvent::Fallen(_)) => {
                self.standing = false;
                self.progress(ctx)
            }
            Trigger::Body(BodyEvent::MotionFinished(m)) if m == self.motion => {
                self.finished = true;
                if !self.standing {
                    self.waiting.extend(ctx.now(), ctx.params().motion.standing_check_timeout_s);
                }
                self.progress(ctx)
            }
            Trigger::Tick => self.progress(ctx),
            _ => Progress::Running,
        }
    }
}
