//! The shape shared by the Motion-level scenarios that send one body command and wait for the
//! body event that ends it, with a deadline (Stand, PlayStatic, DynamicKick, ControlledFall).
//!
//! | trigger | reaction |
//! |---|---|
//! | started | arm the deadline (`timeout_s`), send `command` |
//! | a body event the motion names in `ending` | Done(that report) |
//! | tick after the deadline | Done(`on_timeout`) |
//! | anything else | keep running |
//!
//! Each motion is a small descriptor implementing [`OneShotMotion`]; [`OneShot`] is the
//! scenario that runs it.

use std::time::Duration;

use super::params::MotionParams;
use super::timeout::Waiting;
use crate::actors::levels::Motion;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::body::{BodyCommand, BodyEvent};
use crate::vocabulary::ids::MotionId;
use crate::vocabulary::status::{Report, Status};

/// What one one-command motion sends, how long it may take and which body events end it.
pub trait OneShotMotion: Send + 'static {
    fn id(&self) -> MotionId;
    /// The command sent when the scenario starts.
    fn command(&self) -> BodyCommand;
    /// The deadline after the start, from the motion parameters, seconds.
    fn timeout_s(&self, params: &MotionParams) -> f64;
    /// The report a body event ends the motion with; None: not an ending event.
    fn ending(&self, event: &BodyEvent) -> Option<Report>;
    /// The status when the deadline passes without an ending event.
    fn on_timeout(&self) -> Status {
        Status::Failure
    }
}

/// The scenario running a [`OneShotMotion`].
pub struct OneShot<M> {
    motion: M,
    waiting: Waiting,
}

impl<M: OneShotMotion> OneShot<M> {
    pub fn of(motion: M) -> Self {
        OneShot { motion, waiting: Waiting::NEW }
    }
}

impl<M: OneShotMotion> Scenario<Motion> for OneShot<M> {
    fn id(&self) -> MotionId {
        self.motion.id()
    }

    fn tick_period(&self) -> Option<Duration> {
        self.waiting.tick_period()
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                let params = &ctx.params().motion;
                self.waiting.start(ctx.now(), self.motion.timeout_s(params), params);
                ctx.body().port().command(self.motion.command());
                Progress::Running
            }
            Trigger::Body(event) => match self.motion.ending(&event) {
                Some(report) => Progress::Done(report),
                None => Progress::Running,
            },
            Trigger::Tick if self.waiting.expired(ctx.now()) => Progress::Done(Report::new(self.motion.on_timeout())),
            _ => Progress::Running,
        }
    }
}
