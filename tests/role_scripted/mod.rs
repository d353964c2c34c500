//! Scripted behaviors for role and strategy tests: each behavior run follows a script of
//! (time, step) — show another id, or end with a report — so a test decides exactly when and
//! how every behavior ends. Plus a small team harness: robots sharing one paused clock, with
//! their ids relayed to each other as team packets would.
#![allow(dead_code)]

use std::cell::RefCell;
use std::collections::{BTreeMap, VecDeque};
use std::rc::Rc;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use actix::{Actor, Context, Handler};
use csbp::actors::levels::{Behavior, Strategy};
use csbp::actors::params::PlanningParams;
use csbp::actors::role::{role_for, BehaviorLibrary, BehaviorPlan, Library};
use csbp::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use csbp::clock::{Clock, Timestamp};
use csbp::log::{EventKind, EventLog};
use csbp::vocabulary::ids::{BehaviorId, IdSet, IdUpdate, RoleId, StrategyId};
use csbp::vocabulary::robot::RobotIdentity;
use csbp::vocabulary::status::{Report, Status};
use csbp::world::WorldChange;
use csbp::world::{BodySensors, GamePhase, GameState, TeammateState};

use crate::common::{advance, identity, TestRobot};

/// One step of a behavior run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Step {
    Show(BehaviorId),
    End(Report),
}

pub fn succeed() -> Step {
    Step::End(Report::new(Status::Success))
}
pub fn fail() -> Step {
    Step::End(Report::new(Status::Failure))
}
pub fn fall() -> Step {
    Step::End(Report::new(Status::Fallen))
}

/// The kind of a plan, as scripts name it.
pub fn kind(plan: &BehaviorPlan) -> &'static str {
    match plan {
        BehaviorPlan::FindBall => "FindBall",
        BehaviorPlan::SearchBall => "SearchBall",
        BehaviorPlan::StandUp => "StandUp",
        BehaviorPlan::ApproachBall => "ApproachBall",
        BehaviorPlan::Dribble { .. } => "Dribble",
        BehaviorPlan::Kick => "Kick",
        BehaviorPlan::SupportSide => "SupportSide",
        BehaviorPlan::SupportFront => "SupportFront",
        BehaviorPlan::GoToPosition { .. } => "GoToPosition",
        BehaviorPlan::DefendGoal => "DefendGoal",
        BehaviorPlan::Stand => "Stand",
        BehaviorPlan::ChaseBall => "ChaseBall",
        BehaviorPlan::HoldSpot { .. } => "HoldSpot",
    }
}

/// The id a plan shows when it starts.
pub fn first_id(plan: &BehaviorPlan) -> BehaviorId {
    match plan {
        BehaviorPlan::FindBall => BehaviorId::FindBall,
        BehaviorPlan::SearchBall => BehaviorId::SearchBall,
        BehaviorPlan::StandUp => BehaviorId::StandUp,
        BehaviorPlan::ApproachBall => BehaviorId::GoToBall,
        BehaviorPlan::Dribble { .. } => BehaviorId::Dribble,
        BehaviorPlan::Kick => BehaviorId::Kick,
        BehaviorPlan::SupportSide => BehaviorId::SupportLr,
        BehaviorPlan::SupportFront => BehaviorId::SupportFront,
        BehaviorPlan::GoToPosition { .. } => BehaviorId::GoToPosition,
        BehaviorPlan::DefendGoal => BehaviorId::DefendGoal,
        BehaviorPlan::Stand => BehaviorId::Stand,
        BehaviorPlan::ChaseBall => BehaviorId::ChaseBall,
        BehaviorPlan::HoldSpot { .. } => BehaviorId::HoldSpot,
    }
}

type Run = Vec<(f64, Step)>;

/// A behavior library whose runs follow scripts. A kind with no script left runs forever.
#[derive(Default)]
pub struct ScriptedLibrary {
    runs: Mutex<BTreeMap<&'static str, VecDeque<Run>>>,
    /// A run used for a kind whenever its queue is empty (instead of running forever).
    always: Mutex<BTreeMap<&'static str, Run>>,
    built: Mutex<Vec<BehaviorPlan>>,
}

impl ScriptedLibrary {
    pub fn new() -> Arc<Self> {
        Arc::new(Self::default())
    }
    /// The next run of `kind` follows `steps` (seconds after its start).
    pub fn then(&self, kind: &'static str, steps: &[(f64, Step)]) -> &Self {
        self.runs.lock().expect("script lock").entry(kind).or_default().push_back(steps.to_vec());
        self
    }
    /// Every run of `kind` without a queued script follows `steps`.
    pub fn always(&self, kind: &'static str, steps: &[(f64, Step)]) -> &Self {
        self.always.lock().expect("script lock").insert(kind, steps.to_vec());
        self
    }
    /// Every plan built so far, in order (a same-id switch builds one that is not started).
    pub fn built(&self) -> Vec<BehaviorPlan> {
        self.built.lock().expect("built lock").clone()
    }
    pub fn built_kinds(&self) -> Vec<&'static str> {
        self.built().iter().map(kind).collect()
    }
    pub fn library(self: &Arc<Self>) -> Library {
        self.clone()
    }
}

impl BehaviorLibrary for ScriptedLibrary {
    fn build(&self, plan: BehaviorPlan) -> Box<dyn Scenario<Behavior>> {
        self.built.lock().expect("built lock").push(plan);
        let queued = self.runs.lock().expect("script lock").get_mut(kind(&plan)).and_then(VecDeque::pop_front);
        let steps =
            queued.or_else(|| self.always.lock().expect("script lock").get(kind(&plan)).cloned()).unwrap_or_default();
        Box::new(ScriptedBehavior { id: first_id(&plan), steps: steps.into(), started: Timestamp::ZERO })
    }
}

struct ScriptedBehavior {
    id: BehaviorId,
    steps: VecDeque<(f64, Step)>,
    started: Timestamp,
}

impl ScriptedBehavior {
    fn due(&mut self, now: Timestamp) -> Progress {
        let elapsed = now.since(self.started).as_secs_f64();
        while let Some((at, step)) = self.steps.front().copied() {
            if at > elapsed + 1e-9 {
                break;
            }
            self.steps.pop_front();
            match step {
                Step::Show(id) => self.id = id,
                Step::End(report) => return Progress::Done(report),
            }
        }
        Progress::Running
    }
}

impl Scenario<Behavior> for ScriptedBehavior {
    fn id(&self) -> BehaviorId {
        self.id
    }
    fn tick_period(&self) -> Option<Duration> {
        Some(Duration::from_millis(50))
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if trigger == Trigger::Started {
            self.started = ctx.now();
        }
        self.due(ctx.now())
    }
}

/// A test strategy that just runs one role (switching it again on a newer `Assign`).
pub struct Assign(pub RoleId, pub Library);

impl Scenario<Strategy> for Assign {
    fn id(&self) -> StrategyId {
        StrategyId::Stopped
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Strategy>) -> Progress {
        if trigger == Trigger::Started {
            ctx.roles().switch(role_for(self.0, &self.1));
        }
        Progress::Running
    }
    fn adopt(&mut self, newer: Box<dyn Scenario<Strategy>>, ctx: &mut Ctx<Strategy>) -> Progress {
        if let Ok(newer) = newer.into_any().downcast::<Assign>() {
            ctx.roles().switch(role_for(newer.0, &newer.1));
        }
        Progress::Running
    }
}

/// Collects a robot's running ids.
struct IdTap(Rc<RefCell<IdSet>>);

impl Actor for IdTap {
    type Context = Context<Self>;
}

impl Handler<IdUpdate> for IdTap {
    type Result = ();
    fn handle(&mut self, msg: IdUpdate, _: &mut Context<Self>) {
        self.0.borrow_mut().set(msg.level, msg.id);
    }
}

/// Robots on one clock and one log, their ids relayed to each other every `packet_s`.
pub struct Team {
    pub robots: Vec<TestRobot>,
    pub ids: Vec<Rc<RefCell<IdSet>>>,
    pub libraries: Vec<Arc<ScriptedLibrary>>,
    pub log: EventLog,
    pub clock: Clock,
    pub packet_s: f64,
}

impl Team {
    /// Must be called inside `run_paused`.
    pub fn new(identities: &[RobotIdentity]) -> Team {
        Self::with_params(identities, PlanningParams::default())
    }

    pub fn with_params(identities: &[RobotIdentity], params: PlanningParams) -> Team {
        let log = EventLog::in_memory();
        let clock = Clock::start();
        let mut team =
            Team { robots: Vec::new(), ids: Vec::new(), libraries: Vec::new(), log: log.clone(), clock, packet_s: 0.2 };
        for (index, identity) in identities.iter().enumerate() {
            let robot = TestRobot::with(*identity, params.clone(), log.clone(), clock, 11 + index as u64);
            let ids = Rc::new(RefCell::new(IdSet::default()));
            robot.robot.tap_ids(IdTap(ids.clone()).start().recipient());
            team.robots.push(robot);
            team.ids.push(ids);
            team.libraries.push(ScriptedLibrary::new());
        }
        team
    }

    /// Field players numbered 1..=n.
    pub fn of(n: u8) -> Team {
        Team::new(&(1..=n).map(identity).collect::<Vec<_>>())
    }

    pub fn library(&self, index: usize) -> Library {
        self.libraries[index].library()
    }

    pub fn game(&self, index: usize, game: GameState) {
        self.robots[index].world.game_state.set(game);
        self.robots[index].changed(WorldChange::Game);
    }

    /// Every robot's game state goes to `phase` (not penalised).
    pub fn phase(&self, phase: GamePhase) {
        for index in 0..self.robots.len() {
            self.game(index, GameState { phase, penalised: false, ..GameState::default() });
        }
    }

    pub fn penalise(&self, index: usize, penalised: bool) {
        let game = GameState { penalised, ..self.robots[index].world.view.read().game };
        self.game(index, game);
    }

    pub fn set_fallen(&self, index: usize, fallen: bool) {
        let sensors = BodySensors { fallen, ..self.robots[index].world.view.read().sensors };
        self.robots[index].world.perception.sensors(sensors);
    }

    pub fn role(&self, index: usize) -> Option<RoleId> {
        self.ids[index].borrow().role
    }
    pub fn roles(&self) -> Vec<Option<RoleId>> {
        (0..self.robots.len()).map(|i| self.role(i)).collect()
    }
    pub fn behavior(&self, index: usize) -> Option<BehaviorId> {
        self.ids[index].borrow().behavior
    }

    /// One round of team packets: every robot hears every other one.
    pub fn relay(&self) {
        let now = self.clock.now();
        for (to, receiver) in self.robots.iter().enumerate() {
            for (from, sender) in self.robots.iter().enumerate() {
                if from == to {
                    continue;
                }
                let (fallen, penalised) = {
                    let world = sender.world.view.read();
                    (world.sensors.fallen, world.game.penalised)
                };
                receiver.world.network.teammate(TeammateState {
                    robot: sender.robot.identity().number,
                    ids: *self.ids[from].borrow(),
                    pose: None,
                    ball: None,
                    ball_age_ms: 0,
                    fallen,
                    sensor_fault: false,
                    penalised,
                    benched: false,
                    heard_at: now,
                    lost: false,
                });
            }
            receiver.changed(WorldChange::Teammates);
        }
    }

    /// Lets `seconds` of virtual time pass, relaying packets every `packet_s`.
    pub async fn run(&self, seconds: f64) {
        let steps = (seconds / self.packet_s).round() as usize;
        for _ in 0..steps {
            advance(self.packet_s).await;
            self.relay();
        }
    }

    /// Runs until `done` holds (checked after every packet round) or `limit_s` passes; returns
    /// the virtual seconds it took, or None.
    pub async fn run_until(&self, limit_s: f64, done: impl Fn(&Team) -> bool) -> Option<f64> {
        let start = self.clock.now();
        while self.clock.now().since(start).as_secs_f64() < limit_s {
            advance(self.packet_s).await;
            self.relay();
            if done(self) {
                return Some(self.clock.now().since(start).as_secs_f64());
            }
        }
        None
    }

    /// The roles robot `number` was switched to, in order (from the event log).
    pub fn role_starts(&self, number: u8) -> Vec<RoleId> {
        self.log
            .events()
            .into_iter()
            .filter(|e| e.robot == number)
            .filter_map(|e| match e.kind {
                EventKind::Started(csbp::vocabulary::ids::ScenarioId::Role(role)) => Some(role),
                _ => None,
            })
            .collect()
    }

    /// The behaviors robot `number` started, in order (from the event log).
    pub fn behavior_starts(&self, number: u8) -> Vec<BehaviorId> {
        self.log
            .events()
            .into_iter()
            .filter(|e| e.robot == number)
            .filter_map(|e| match e.kind {
                EventKind::Started(csbp::vocabulary::ids::ScenarioId::Behavior(b)) => Some(b),
                _ => None,
            })
            .collect()
    }
}
