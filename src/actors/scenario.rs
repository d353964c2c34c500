//! Scenarios (R-ARCH-1): programs that run until their task is done and then end with a status.
//!
//! A scenario implements [`Scenario`] for its level; the level runs it inside a
//! [`ScenarioActor`], one actix actor per running scenario. The scenario reacts to
//! [`Trigger`]s — its start, its own tick, the status and ids of the level below, changes of the
//! world model, body events — and answers each with [`Progress`]: keep running, or done with a
//! final [`Report`].

use std::any::Any;
use std::cell::{RefCell, RefMut};
use std::rc::Rc;
use std::time::Duration;

use actix::{Actor, ActorContext, Addr, AsyncContext, Context, Handler, Message, SpawnHandle};
use rand_chacha::ChaCha8Rng;

use super::level::{Finished, IdChanged, Interim, LevelActor};
use super::levels::{Behavior, LevelKind, Motion, Role, Strategy};
use super::params::PlanningParams;
use crate::clock::{Clock, Timestamp};
use crate::log::EventLog;
use crate::vocabulary::body::{BodyEvent, LyingPose};
use crate::vocabulary::ids::IdSet;
use crate::vocabulary::robot::RobotIdentity;
use crate::vocabulary::status::{Detail, Report, StatusUpdate};
use crate::world::{WorldModel, WorldView};

/// What a scenario reacts to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Trigger {
    /// The scenario has just been started by its level.
    Started,
    /// Its own periodic tick ([`Scenario::tick_period`]).
    Tick,
    /// The level below reported a status.
    Below(StatusUpdate),
    /// An id of a lower level of this robot changed ([`Ctx::ids`] has the new set).
    Ids,
    /// A new camera frame is in the world model.
    Percepts,
    /// A teammate's state changed (new packet, lost, back).
    Teammates,
    /// The game state changed.
    Game,
    /// Motion level only: the body reported an event.
    Body(BodyEvent),
    /// R-EXT-3: the fall event, delivered straight from the real-time loop to the Role level.
    Fall(LyingPose),
}

/// A scenario's answer to a trigger.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Progress {
    Running,
    Done(Report),
}

/// Lets a level hand a same-id switch's new parameters to the running scenario.
pub trait AsAny: Any {
    fn into_any(self: Box<Self>) -> Box<dyn Any>;
}

impl<T: Any> AsAny for T {
    fn into_any(self: Box<Self>) -> Box<dyn Any> {
        self
    }
}

/// A scenario of level `L`.
pub trait Scenario<L: LevelKind>: AsAny + Send {
    /// The id it shows on the identification path. It may change while the scenario runs
    /// (transparent scenarios show their current sub-scenario, R-ARCH-2).
    fn id(&self) -> L::Id;

    /// How often it wants [`Trigger::Tick`]; None for a purely event-driven scenario.
    fn tick_period(&self) -> Option<Duration> {
        None
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<L>) -> Progress;

    /// Called when the level switches it off before it ended (it is interruptible, R-ARCH-9).
    fn stop(&mut self, _ctx: &mut Ctx<L>) {}

    /// A switch to a scenario with this one's id: the running one keeps running (R-ARCH-7)
    /// and may take over the newer one's parameters (a new walk speed, a new target).
    fn adopt(&mut self, _newer: Box<dyn Scenario<L>>, _ctx: &mut Ctx<L>) -> Progress {
        Progress::Running
    }
}

/// What all levels of one robot share.
pub struct RobotShared {
    pub identity: RobotIdentity,
    pub clock: Clock,
    pub world: WorldView,
    pub params: Rc<PlanningParams>,
    pub rng: RefCell<ChaCha8Rng>,
    pub log: EventLog,
}

/// A scenario's view of its robot: read the world model, see the ids below, command the level
/// below (and nothing else).
pub struct Ctx<L: LevelKind> {
    pub(crate) shared: Rc<RobotShared>,
    pub(crate) downlink: L::Downlink,
    pub(crate) ids: Rc<RefCell<IdSet>>,
    pub(crate) level: Addr<LevelActor<L>>,
    pub(crate) generation: u64,
}

impl<L: LevelKind> Ctx<L> {
    pub fn me(&self) -> RobotIdentity {
        self.shared.identity
    }
    pub fn now(&self) -> Timestamp {
        self.shared.clock.now()
    }
    /// A snapshot of the robot's world model as it is now. Scenarios read copies, never a
    /// borrow: nothing a scenario holds can collide with a writer (a missed `drop` of a borrow
    /// would be a runtime panic).
    pub fn world(&self) -> WorldModel {
        self.shared.world.read().clone()
    }
    /// The ids running on the lower levels of this robot.
    pub fn ids(&self) -> IdSet {
        *self.ids.borrow()
    }
    pub fn params(&self) -> &PlanningParams {
        &self.shared.params
    }
    /// This robot's seeded random number generator.
    pub fn rng(&self) -> RefMut<'_, ChaCha8Rng> {
        self.shared.rng.borrow_mut()
    }
    pub fn log(&self) -> &EventLog {
        &self.shared.log
    }
    /// Reports a status detail upward while the scenario keeps running (status Active), e.g. a
    /// role's judgement that its robot cannot play (R-EXT-2).
    pub fn report(&self, detail: Detail) {
        self.level.do_send(Interim { generation: self.generation, detail });
    }

    /// What this level commands: the body, or the level below.
    pub fn below(&self) -> &L::Downlink {
        &self.downlink
    }
}

impl Ctx<Motion> {
    pub fn body(&self) -> &super::levels::motion::BodyLink {
        &self.downlink
    }
}
impl Ctx<Behavior> {
    pub fn motion(&self) -> &super::levels::behavior::MotionControl {
        &self.downlink
    }
}
impl Ctx<Role> {
    pub fn behavior(&self) -> &super::levels::role::BehaviorControl {
        &self.downlink
    }
}
impl Ctx<Strategy> {
    pub fn roles(&self) -> &super::levels::strategy::RoleControl {
        &self.downlink
    }
}

/// A running scenario: one actor per scenario run.
pub struct ScenarioActor<L: LevelKind> {
    scenario: Box<dyn Scenario<L>>,
    ctx: Ctx<L>,
    level: Addr<LevelActor<L>>,
    generation: u64,
    shown_id: L::Id,
    done: bool,
    ticker: Option<SpawnHandle>,
}

impl<L: LevelKind> ScenarioActor<L> {
    pub(crate) fn new(
        scenario: Box<dyn Scenario<L>>,
        ctx: Ctx<L>,
        level: Addr<LevelActor<L>>,
        generation: u64,
    ) -> Self {
        let shown_id = scenario.id();
        ScenarioActor { scenario, ctx, level, generation, shown_id, done: false, ticker: None }
    }

    fn react(&mut self, trigger: Trigger, actor_ctx: &mut Context<Self>) {
        if self.done {
            return;
        }
        let progress = self.scenario.react(trigger, &mut self.ctx);
        self.after(progress, actor_ctx);
    }

    fn after(&mut self, progress: Progress, actor_ctx: &mut Context<Self>) {
        let id = self.scenario.id();
        if id != self.shown_id {
            self.shown_id = id;
            self.level.do_send(IdChanged { generation: self.generation, id });
        }
        if let Progress::Done(report) = progress {
            self.done = true;
            self.level.do_send(Finished { generation: self.generation, report });
            actor_ctx.stop();
        }
    }
}

impl<L: LevelKind> Actor for ScenarioActor<L> {
    type Context = Context<Self>;

    fn started(&mut self, actor_ctx: &mut Context<Self>) {
        self.react(Trigger::Started, actor_ctx);
        if self.done {
            return;
        }
        if let Some(period) = self.scenario.tick_period() {
            self.ticker = Some(actor_ctx.run_interval(period, |act, c| act.react(Trigger::Tick, c)));
        }
    }
}

/// A trigger for the running scenario.
pub(crate) struct Deliver(pub Trigger);

impl Message for Deliver {
    type Result = ();
}

impl<L: LevelKind> Handler<Deliver> for ScenarioActor<L> {
    type Result = ();
    fn handle(&mut self, msg: Deliver, ctx: &mut Context<Self>) {
        self.react(msg.0, ctx);
    }
}

/// The level stops the scenario (a switch); answered once it has stopped.
pub(crate) struct StopScenario;

impl Message for StopScenario {
    type Result = ();
}

impl<L: LevelKind> Handler<StopScenario> for ScenarioActor<L> {
    type Result = ();
    fn handle(&mut self, _: StopScenario, ctx: &mut Context<Self>) {
        if !self.done {
            self.done = true;
            self.scenario.stop(&mut self.ctx);
        }
        ctx.stop();
    }
}

/// A same-id switch: hand the newer scenario to the running one.
pub(crate) struct Adopt<L: LevelKind>(pub Box<dyn Scenario<L>>);

impl<L: LevelKind> Message for Adopt<L> {
    type Result = ();
}

impl<L: LevelKind> Handler<Adopt<L>> for ScenarioActor<L> {
    type Result = ();
    fn handle(&mut self, msg: Adopt<L>, ctx: &mut Context<Self>) {
        if self.done {
            return;
        }
        let progress = self.scenario.adopt(msg.0, &mut self.ctx);
        self.after(progress, ctx);
    }
}
