//! The engine every role runs on: a state machine over behaviors, driven by behavior status
//! (seed §3.2.3, R-ROLE-*).
//!
//! A role is a [`RoleTable`] — pure decision functions from (behavior that ended, its status,
//! the situation) to the next behavior — run by a [`RoleMachine`], which does what all roles
//! share:
//!
//! | trigger | what the machine does |
//! |---|---|
//! | Started | StandUp if the robot is down or already standing up (a role switch never interrupts StandUp, R-STR-4), else the table's first behavior |
//! | Fall event (R-EXT-3) | StandUp at once, unless it already runs |
//! | a behavior of the current plan ended Fallen | StandUp |
//! | StandUp ended | the table's first behavior again (StandUp only ends with Success) |
//! | a behavior of the current plan ended otherwise | the table's next behavior |
//! | a status of a behavior it already switched away from | ignored |
//! | game state changed | the table may re-plan (never while standing up) |
//! | behaviors ending again and again with no time passing | loop guard: Stand until the next tick, then start over (R-ARCH-9) |
//!
//! With a [`JudgeHandle`] (R-EXT-2) the machine also tells the judge what it sees — FindBall
//! failed / succeeded, a stand-up attempt failed (StandUp's `StandUpFailed` detail, status
//! Active) / StandUp succeeded, the own camera saw the ball, a servo fault
//! (`Trigger::Body`) — and reports the judge's changed verdict upward (`Ctx::report`:
//! [`crate::vocabulary::status::Detail::Unplayable`] / `PlayableAgain`).
//!
//! A role never ends by itself: it repeats until the strategy switches it (seed §4.1).

use std::time::Duration;

use super::params::RoleParams;
use super::plan::{BehaviorPlan, Library};
use crate::actors::levels::Role;
use crate::actors::playability::{JudgeHandle, Observation};
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::clock::Timestamp;
use crate::vocabulary::body::BodyEvent;
use crate::vocabulary::ids::{BehaviorId, Level, RoleId, ScenarioId};
use crate::vocabulary::robot::RobotIdentity;
use crate::vocabulary::status::{Detail, Report, Status};
use crate::world::{FieldPosition, GameState, Pose, WorldModel};

/// What a role's decisions may look at: a snapshot of the world model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Situation {
    pub me: RobotIdentity,
    pub game: GameState,
    pub own_pose: Option<Pose>,
    /// Distance to the opponent goal: from the own pose, else from a sighting of that goal.
    pub goal_distance_m: Option<f64>,
    /// The best known ball position in the field frame: the own sighting, else the freshest
    /// one a teammate shares.
    pub ball: Option<FieldPosition>,
}

impl Situation {
    pub fn read(world: &WorldModel, params: &RoleParams) -> Situation {
        let own_pose = world.own_pose();
        let sighted_goal = world
            .percepts
            .goals
            .iter()
            .find(|goal| goal.colour == world.game.opponent_goal)
            .map(|goal| goal.sighting.body.distance());
        let goal_distance_m = own_pose.map(|pose| pose.position.distance(params.opponent_goal())).or(sighted_goal);
        let shared_ball = world
            .alive_teammates()
            .filter_map(|mate| mate.ball.map(|ball| (mate.ball_age_ms, mate.robot, ball)))
            .min_by_key(|(age, robot, _)| (*age, std::cmp::Reverse(*robot)))
            .map(|(_, _, ball)| ball);
        Situation {
            me: world.me,
            game: world.game,
            own_pose,
            goal_distance_m,
            ball: world.own_ball.field.or(shared_ball),
        }
    }
}

/// A role's decision table.
pub trait RoleTable: Send + 'static {
    fn id(&self) -> RoleId;
    /// Where the cycle starts, and starts again after StandUp.
    fn first(&mut self, situation: &Situation, params: &RoleParams) -> BehaviorPlan;
    /// The behavior after `ended` finished with `report` (never Fallen: the machine handles it).
    fn next(&mut self, ended: BehaviorPlan, report: Report, situation: &Situation, params: &RoleParams)
        -> BehaviorPlan;
    /// The game state changed while `current` runs: a new behavior, or None to carry on.
    fn game_changed(
        &mut self,
        _current: BehaviorPlan,
        _situation: &Situation,
        _params: &RoleParams,
    ) -> Option<BehaviorPlan> {
        None
    }
}

/// Runs a [`RoleTable`] as a Role-level scenario.
pub struct RoleMachine<T: RoleTable> {
    table: T,
    library: Library,
    current: Option<BehaviorPlan>,
    /// Loop guard: when the last behavior ended, and how many ended at that same instant.
    last_end: Option<Timestamp>,
    ends_at_last_instant: u32,
    paused: bool,
    tick: Duration,
    judge: Option<JudgeHandle>,
}

impl<T: RoleTable> RoleMachine<T> {
    pub fn new(table: T, library: Library) -> Self {
        RoleMachine {
            table,
            library,
            current: None,
            last_end: None,
            ends_at_last_instant: 0,
            paused: false,
            tick: Duration::from_secs(1),
            judge: None,
        }
    }

    /// The machine feeds `judge` (R-EXT-2) and reports its verdicts upward.
    pub fn with_judge(mut self, judge: Option<JudgeHandle>) -> Self {
        self.judge = judge;
        self
    }

    fn tell(&self, observation: Observation, ctx: &Ctx<Role>) {
        if let Some(detail) = self.judge.as_ref().and_then(|judge| judge.observe(observation, ctx.now())) {
            ctx.report(detail);
        }
    }

    /// Time passing and the own camera's latest sighting, every tick.
    fn judge_tick(&self, ctx: &Ctx<Role>) {
        let Some(judge) = &self.judge else { return };
        let (now, seen_at) = (ctx.now(), ctx.world().own_ball.seen_at);
        for detail in [judge.sighting(seen_at, now), judge.tick(now)].into_iter().flatten() {
            ctx.report(detail);
        }
    }

    /// StandUp starts (again).
    fn stand_up(&mut self, ctx: &mut Ctx<Role>) {
        self.switch(BehaviorPlan::StandUp, ctx);
    }

    /// The behavior the role currently runs.
    pub fn current(&self) -> Option<BehaviorPlan> {
        self.current
    }

    fn switch(&mut self, plan: BehaviorPlan, ctx: &mut Ctx<Role>) {
        self.current = Some(plan);
        ctx.behavior().switch(self.library.build(plan));
    }

    fn standing_up(&self) -> bool {
        self.current == Some(BehaviorPlan::StandUp)
    }

    fn situation(ctx: &Ctx<Role>) -> Situation {
        Situation::read(&ctx.world(), &ctx.params().role)
    }

    fn start_over(&mut self, ctx: &mut Ctx<Role>) {
        let running_stand_up = ctx.ids().behavior == Some(BehaviorId::StandUp);
        let down = running_stand_up || ctx.world().sensors.fallen;
        if down && !running_stand_up {
            return self.stand_up(ctx);
        }
        let plan =
            if down { BehaviorPlan::StandUp } else { self.table.first(&Self::situation(ctx), &ctx.params().role) };
        self.switch(plan, ctx);
    }

    fn ended(&mut self, ended: BehaviorPlan, report: Report, ctx: &mut Ctx<Role>) {
        let now = ctx.now();
        if self.last_end == Some(now) {
            self.ends_at_last_instant += 1;
        } else {
            self.last_end = Some(now);
            self.ends_at_last_instant = 1;
        }
        match (ended, report.status) {
            (BehaviorPlan::FindBall, Status::Success) => self.tell(Observation::FindBallSucceeded, ctx),
            (BehaviorPlan::FindBall, Status::Failure) => self.tell(Observation::FindBallFailed, ctx),
            (BehaviorPlan::StandUp, Status::Success) => self.tell(Observation::StoodUp, ctx),
            _ => {}
        }
        let params = &ctx.params().role;
        let next = match (report.status, ended) {
            (Status::Fallen, _) => BehaviorPlan::StandUp,
            (Status::Success, BehaviorPlan::StandUp) => self.table.first(&Self::situation(ctx), params),
            // StandUp ends only with Success (R-BEH-3); anything else: try again.
            (_, BehaviorPlan::StandUp) => BehaviorPlan::StandUp,
            _ => self.table.next(ended, report, &Self::situation(ctx), params),
        };
        if next != BehaviorPlan::StandUp && self.ends_at_last_instant >= params.loop_guard_ends {
            self.paused = true;
            self.switch(BehaviorPlan::Stand, ctx);
            return;
        }
        match next {
            BehaviorPlan::StandUp => self.stand_up(ctx),
            _ => self.switch(next, ctx),
        }
    }
}

impl<T: RoleTable> Scenario<Role> for RoleMachine<T> {
    fn id(&self) -> RoleId {
        self.table.id()
    }

    fn tick_period(&self) -> Option<Duration> {
        Some(self.tick)
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Role>) -> Progress {
        if trigger == Trigger::Tick {
            self.judge_tick(ctx);
        }
        match trigger {
            Trigger::Started => {
                self.tick = Duration::from_secs_f64(ctx.params().role.tick_s);
                self.start_over(ctx);
            }
            Trigger::Fall(_) => {
                self.paused = false;
                if !self.standing_up() {
                    self.stand_up(ctx);
                }
            }
            Trigger::Body(BodyEvent::ServoFault(_)) => self.tell(Observation::ServoError, ctx),
            Trigger::Below(update) => {
                let (Level::Behavior, ScenarioId::Behavior(id)) = (update.from, update.id) else {
                    return Progress::Running;
                };
                let Some(current) = self.current.filter(|plan| plan.shows(id)) else {
                    return Progress::Running; // a behavior already switched away from
                };
                match update.report.status {
                    Status::Active if update.report.detail == Detail::StandUpFailed => {
                        self.tell(Observation::StandUpFailed, ctx)
                    }
                    Status::Active => {}
                    Status::Fallen => {
                        self.paused = false;
                        self.ended(current, update.report, ctx);
                    }
                    _ if self.paused => {}
                    _ => self.ended(current, update.report, ctx),
                }
            }
            Trigger::Game => {
                if let (Some(current), false, false) = (self.current, self.standing_up(), self.paused) {
                    let plan = self.table.game_changed(current, &Self::situation(ctx), &ctx.params().role);
                    if let Some(plan) = plan.filter(|plan| *plan != current) {
                        self.switch(plan, ctx);
                    }
                }
            }
            Trigger::Tick if self.paused => {
                self.paused = false;
                self.ends_at_last_instant = 0;
                self.start_over(ctx);
            }
            _ => {}
        }
        Progress::Running
    }
}
