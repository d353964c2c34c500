//! StandUp (R-BEH-3, seed §4.1.3, fig. 4.6): the robot lies in an unknown pose. Move to the
//! idle position; test the arms with the shoulders at minimal stiffness; play the stand-up
//! motion that matches the pose (a wrong one endangers the head and camera); check the feet;
//! repeat until standing. It ends ONLY with Success: the software cannot abort it, and a fall
//! reported by the motion level just restarts it.
//!
//! Every failed attempt (a stand-up motion that left the robot down) is reported upward at once
//! as [`Detail::StandUpFailed`] with status Active (R-EXT-2), while StandUp carries on: the role
//! counts the failures in a row and may judge the robot unable to play.
//!
//! | step | motion result | next step |
//! |---|---|---|
//! | start | not fallen and both feet loaded | Done(Success) |
//! | start | otherwise | idle position |
//! | idle position | ended (any status) | arm test |
//! | arm test | both arms reached (Success, TargetReached) | stand up from supine (back or side) |
//! | arm test | both arms blocked (Success, ObstacleAhead) | stand up from prone |
//! | arm test | one arm only / no result / fell | arm test again |
//! | stand up | feet report standing (Success) | Done(Success) |
//! | stand up | not standing (Failure, Fallen) | report StandUpFailed, arm test again |
//! | idle position / arm test about to start | not fallen and both feet loaded | Done(Success) |
//!
//! After a failed stand-up the robot is tested again, since a failed attempt may have left it
//! lying otherwise; the idle position is not played again: every stand-up motion ends in the
//! idle posture (its last keyframe is the idle position, checked for the shipped motions by
//! `tests/simulation/sim_standup.rs`), so the servos already hold it. This saves one idle motion (1.5 s on
//! the 2009 robot) per failed attempt of the about 10 s an attempt takes.

use super::helpers::drive::motion_status;
use crate::actors::levels::{Behavior, Motion};
use crate::actors::motion::{ArmTest, GetUp, PlayStatic};
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::body::StaticMotion;
use crate::vocabulary::ids::{BehaviorId, MotionId, ScenarioId};
use crate::vocabulary::status::{Detail, Report, Status};
use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Step {
    Idle,
    ArmTest,
    GetUp(StaticMotion),
}

impl Step {
    fn motion_id(self) -> MotionId {
        match self {
            Step::Idle => MotionId::PlayStatic(StaticMotion::Idle),
            Step::ArmTest => MotionId::PlayStatic(StaticMotion::RaiseArms),
            Step::GetUp(motion) => MotionId::PlayStatic(motion),
        }
    }

    fn scenario(self) -> Box<dyn Scenario<Motion>> {
        match self {
            Step::Idle => Box::new(PlayStatic::new(StaticMotion::Idle)),
            Step::ArmTest => Box::new(ArmTest::new()),
            Step::GetUp(motion) => Box::new(GetUp::new(motion)),
        }
    }

    /// The decision table above.
    fn next(self, report: Report) -> Option<Step> {
        match (self, report.status, report.detail) {
            (Step::Idle, _, _) => Some(Step::ArmTest),
            (Step::ArmTest, Status::Success, Detail::TargetReached) => {
                Some(Step::GetUp(StaticMotion::StandUpFromSupine))
            }
            (Step::ArmTest, Status::Success, Detail::ObstacleAhead) => {
                Some(Step::GetUp(StaticMotion::StandUpFromProne))
            }
            (Step::ArmTest, _, _) => Some(Step::ArmTest),
            (Step::GetUp(_), Status::Success, _) => None,
            (Step::GetUp(_), _, _) => Some(Step::ArmTest),
        }
    }
}

pub struct StandUp {
    step: Step,
    /// Stand-up motions played so far.
    attempts: u32,
    /// Stand-up motions that left the robot down (each reported as StandUpFailed, R-EXT-2).
    failures: u32,
}

impl StandUp {
    pub fn new() -> Self {
        StandUp { step: Step::Idle, attempts: 0, failures: 0 }
    }

    pub fn attempts(&self) -> u32 {
        self.attempts
    }

    pub fn failures(&self) -> u32 {
        self.failures
    }

    fn enter(&mut self, step: Step, ctx: &Ctx<Behavior>) {
        if matches!(step, Step::GetUp(_)) {
            self.attempts += 1;
        }
        self.step = step;
        ctx.motion().switch(step.scenario());
    }

    fn standing(ctx: &Ctx<Behavior>) -> bool {
        let threshold = ctx.params().behavior.stand_up.standing_pressure_n;
        let sensors = ctx.world().sensors;
        !sensors.fallen && sensors.foot_pressure.iter().all(|&p| p >= threshold) && threshold > 0.0
    }
}

impl Default for StandUp {
    fn default() -> Self {
        Self::new()
    }
}

impl Scenario<Behavior> for StandUp {
    fn id(&self) -> BehaviorId {
        BehaviorId::StandUp
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        match trigger {
            Trigger::Started => {
                if Self::standing(ctx) {
                    return Progress::Done(Report::new(Status::Success));
                }
                self.enter(Step::Idle, ctx);
                Progress::Running
            }
            _ => match motion_status(&trigger) {
                Some((ScenarioId::Motion(id), report))
                    if id == self.step.motion_id() && report.status.is_terminal() =>
                {
                    match self.step.next(report) {
                        // Never test the arms of a robot already on its feet (a wrong stand-up
                        // motion would follow).
                        Some(Step::Idle | Step::ArmTest) if Self::standing(ctx) => {
                            Progress::Done(Report::new(Status::Success))
                        }
                        Some(step) => {
                            if matches!(self.step, Step::GetUp(_)) {
                                // The attempt failed: the role hears of it now (R-EXT-2).
                                self.failures += 1;
                                ctx.report(Detail::StandUpFailed);
                            }
                            self.enter(step, ctx);
                            Progress::Running
                        }
                        None => Progress::Done(Report::new(Status::Success)),
                    }
                }
                _ => Progress::Running,
            },
        }
    }
}

/// `[planning.behavior.stand_up]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StandUpParams {
    pub standing_pressure_n: f64,
}

impl Validate for StandUpParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.standing_pressure_n, 0.0, 100.0);
    }
}
