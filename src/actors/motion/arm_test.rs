//! The arm test of StandUp (R-BEH-3, seed §4.1.3): with the shoulders at minimal stiffness the
//! raise-arms motion drives both arms forwards; the floor blocks them when the robot lies on
//! its front. Its id is PlayStatic(RaiseArms); the result travels up the status path:
//!
//! | arms | report | meaning |
//! |---|---|---|
//! | both reached | Success, TargetReached | lying on the back or the side |
//! | both blocked | Success, ObstacleAhead | lying on the front (the floor is in front of the arms) |
//! | only one reached, or no result | Failure | inconclusive: repeat the test |
//!
//! Full shoulder stiffness is restored when the test ends or is switched off.

use std::time::Duration;

use super::timeout::Waiting;
use crate::actors::levels::Motion;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::body::{ArmTestResult, BodyCommand, BodyEvent, StaticMotion};
use crate::vocabulary::ids::MotionId;
use crate::vocabulary::status::{Detail, Report, Status};

pub struct ArmTest {
    result: Option<ArmTestResult>,
    finished: bool,
    /// Overall deadline, then (after the motion) the deadline for the result.
    waiting: Waiting,
}

impl ArmTest {
    pub fn new() -> Self {
        ArmTest { result: None, finished: false, waiting: Waiting::NEW }
    }

    /// The report of a test result.
    pub fn report(result: ArmTestResult) -> Report {
        match (result.left_reached, result.right_reached) {
            (true, true) => Report::with(Status::Success, Detail::TargetReached),
            (false, false) => Report::with(Status::Success, Detail::ObstacleAhead),
            _ => Report::new(Status::Failure),
        }
    }

    fn end(&self, report: Report, ctx: &mut Ctx<Motion>) -> Progress {
        ctx.body().port().command(BodyCommand::ShoulderStiffness(1.0));
        Progress::Done(report)
    }

    fn progress(&mut self, ctx: &mut Ctx<Motion>) -> Progress {
        match (self.finished, self.result) {
            (true, Some(result)) => self.end(Self::report(result), ctx),
            _ if self.waiting.expired(ctx.now()) => self.end(Report::new(Status::Failure), ctx),
            _ => Progress::Running,
        }
    }
}

impl Default for ArmTest {
    fn default() -> Self {
        Self::new()
    }
}

impl Scenario<Motion> for ArmTest {
    fn id(&self) -> MotionId {
        MotionId::PlayStatic(StaticMotion::RaiseArms)
    }

    fn tick_period(&self) -> Option<Duration> {
        self.waiting.tick_period()
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                let params = &ctx.params().motion;
                self.waiting.start(ctx.now(), params.static_motion_timeout_s, params);
                let stiffness = params.arm_test_shoulder_stiffness;
                ctx.body().port().command(BodyCommand::ShoulderStiffness(stiffness));
                ctx.body().port().command(BodyCommand::PlayStatic(StaticMotion::RaiseArms));
                Progress::Running
            }
            Trigger::Body(BodyEvent::ArmsTested(result)) => {
                self.result = Some(result);
                self.progress(ctx)
            }
            Trigger::Body(BodyEvent::MotionFinished(StaticMotion::RaiseArms)) => {
                self.finished = true;
                if self.result.is_none() {
                    self.waiting.extend(ctx.now(), ctx.params().motion.arm_test_result_timeout_s);
                }
                self.progress(ctx)
            }
            Trigger::Tick => self.progress(ctx),
            _ => Progress::Running,
        }
    }

    fn stop(&mut self, ctx: &mut Ctx<Motion>) {
        ctx.body().port().command(BodyCommand::ShoulderStiffness(1.0));
    }
}
