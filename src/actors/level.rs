//! A level (R-ARCH-3): an actor with exactly one active scenario at a time.
//!
//! The level
//! * starts and stops its scenarios on [`Switch`] (control path, R-ARCH-5): the old scenario has
//!   stopped before the new one starts; a switch to the running id keeps it (R-ARCH-7);
//! * sets its status to Active when a scenario starts and passes every status of its scenario
//!   up one level (status path, R-ARCH-6);
//! * shows the running scenario's id to every higher level and to the id taps (network,
//!   viewers) while it runs, and clears it when it stops (identification path, R-ARCH-7);
//! * forwards to its scenario what the scenario reacts to: the level below's status and ids,
//!   world-model changes, body events.

use std::cell::RefCell;
use std::rc::Rc;

use actix::{Actor, ActorFutureExt, Addr, AsyncContext, Context, Handler, Message, Recipient, WrapFuture};

use super::levels::{LevelKind, Motion};
use super::paths::control::Switch;
use super::scenario::{Adopt, Ctx, Deliver, RobotShared, Scenario, ScenarioActor, StopScenario, Trigger};
use crate::log::EventKind;
use crate::vocabulary::body::{BodyCommand, BodyEvent};
use crate::vocabulary::ids::{IdSet, IdUpdate, ScenarioId};
use crate::vocabulary::status::{Detail, Report, Status, StatusUpdate};

struct Running<L: LevelKind> {
    id: L::Id,
    generation: u64,
    actor: Addr<ScenarioActor<L>>,
}

/// The actor of level `L`.
pub struct LevelActor<L: LevelKind> {
    shared: Rc<RobotShared>,
    downlink: L::Downlink,
    /// The ids of the lower levels, as the id path delivered them.
    ids_below: Rc<RefCell<IdSet>>,
    /// The level above (status path); for the strategy, the operator if it listens.
    up: Option<Recipient<StatusUpdate>>,
    /// Every higher level, and the id taps.
    id_subscribers: Vec<Recipient<IdUpdate>>,
    running: Option<Running<L>>,
    generation: u64,
    status: Status,
}

impl<L: LevelKind> LevelActor<L> {
    pub(crate) fn new(shared: Rc<RobotShared>, downlink: L::Downlink, up: Option<Recipient<StatusUpdate>>) -> Self {
        LevelActor {
            shared,
            downlink,
            ids_below: Rc::new(RefCell::new(IdSet::default())),
            up,
            id_subscribers: Vec::new(),
            running: None,
            generation: 0,
            status: Status::Success,
        }
    }

    fn log(&self, kind: EventKind) {
        self.shared.log.record(self.shared.clock.now(), self.shared.identity, L::LEVEL, kind);
    }

    fn publish_id(&self, id: Option<ScenarioId>) {
        self.log(EventKind::Id(id));
        let update = IdUpdate { level: L::LEVEL, id };
        for subscriber in &self.id_subscribers {
            subscriber.do_send(update);
        }
    }

    fn report(&mut self, id: ScenarioId, report: Report) {
        self.status = report.status;
        self.log(EventKind::Status(id, report));
        if let Some(up) = &self.up {
            up.do_send(StatusUpdate { from: L::LEVEL, id, report });
        }
    }

    fn start(&mut self, scenario: Box<dyn Scenario<L>>, ctx: &mut Context<Self>) {
        self.generation += 1;
        let generation = self.generation;
        let id = scenario.id();
        let scenario_ctx = Ctx::<L> {
            shared: self.shared.clone(),
            downlink: self.downlink.clone(),
            ids: self.ids_below.clone(),
            level: ctx.address(),
            generation,
        };
        self.log(EventKind::Started(id.into()));
        // Status Active and the id are visible before the scenario's first reaction.
        self.report(id.into(), Report::new(Status::Active));
        self.publish_id(Some(id.into()));
        let actor = ScenarioActor::new(scenario, scenario_ctx, ctx.address(), generation).start();
        self.running = Some(Running { id, generation, actor });
    }

    fn deliver(&self, trigger: Trigger) {
        if let Some(running) = &self.running {
            running.actor.do_send(Deliver(trigger));
        }
    }
}

impl<L: LevelKind> Actor for LevelActor<L> {
    type Context = Context<Self>;
}

impl<L: LevelKind> Handler<Switch<L>> for LevelActor<L> {
    type Result = ();

    fn handle(&mut self, msg: Switch<L>, ctx: &mut Context<Self>) {
        if let (Some(running), Some(new)) = (&self.running, &msg.scenario) {
            if running.id == new.id() {
                // Same id: keep the running scenario (R-ARCH-7).
                if let Some(new) = msg.scenario {
                    running.actor.do_send(Adopt(new));
                }
                return;
            }
        }
        self.log(EventKind::Switch(msg.scenario.as_ref().map(|s| s.id().into())));
        match self.running.take() {
            Some(old) => {
                self.log(EventKind::Stopped(old.id.into()));
                self.publish_id(None);
                // Wait for the old scenario to stop before the new one starts: `wait` holds
                // back this level's other messages meanwhile.
                ctx.wait(old.actor.send(StopScenario).into_actor(self).map(move |_, level, ctx| {
                    if let Some(new) = msg.scenario {
                        level.start(new, ctx);
                    }
                }));
            }
            None => {
                if let Some(new) = msg.scenario {
                    self.start(new, ctx);
                }
            }
        }
    }
}

/// The running scenario ended.
pub(crate) struct Finished {
    pub generation: u64,
    pub report: Report,
}

impl Message for Finished {
    type Result = ();
}

impl<L: LevelKind> Handler<Finished> for LevelActor<L> {
    type Result = ();
    fn handle(&mut self, msg: Finished, _: &mut Context<Self>) {
        let Some(running) = self.running.take_if(|r| r.generation == msg.generation) else {
            return; // a scenario that was already switched off
        };
        self.log(EventKind::Stopped(running.id.into()));
        self.publish_id(None);
        self.report(running.id.into(), msg.report);
    }
}

/// A running scenario reports a detail upward without ending (status stays Active).
pub(crate) struct Interim {
    pub generation: u64,
    pub detail: Detail,
}

impl Message for Interim {
    type Result = ();
}

impl<L: LevelKind> Handler<Interim> for LevelActor<L> {
    type Result = ();
    fn handle(&mut self, msg: Interim, _: &mut Context<Self>) {
        if let Some(running) = self.running.as_ref().filter(|r| r.generation == msg.generation) {
            let id = running.id.into();
            self.report(id, Report::with(Status::Active, msg.detail));
        }
    }
}

/// The running scenario shows a new id (a transparent scenario changed sub-scenario).
pub(crate) struct IdChanged<Id> {
    pub generation: u64,
    pub id: Id,
}

impl<Id: 'static> Message for IdChanged<Id> {
    type Result = ();
}

impl<L: LevelKind> Handler<IdChanged<L::Id>> for LevelActor<L> {
    type Result = ();
    fn handle(&mut self, msg: IdChanged<L::Id>, _: &mut Context<Self>) {
        let Some(running) = self.running.as_mut().filter(|r| r.generation == msg.generation) else {
            return;
        };
        running.id = msg.id;
        self.publish_id(Some(msg.id.into()));
    }
}

impl<L: LevelKind> Handler<StatusUpdate> for LevelActor<L> {
    type Result = ();
    fn handle(&mut self, msg: StatusUpdate, _: &mut Context<Self>) {
        self.deliver(Trigger::Below(msg));
    }
}

impl<L: LevelKind> Handler<IdUpdate> for LevelActor<L> {
    type Result = ();
    fn handle(&mut self, msg: IdUpdate, _: &mut Context<Self>) {
        self.ids_below.borrow_mut().set(msg.level, msg.id);
        self.deliver(Trigger::Ids);
    }
}

/// Subscribe to this level's ids (higher levels, the network, viewers).
pub(crate) struct SubscribeIds(pub Recipient<IdUpdate>);

impl Message for SubscribeIds {
    type Result = ();
}

impl<L: LevelKind> Handler<SubscribeIds> for LevelActor<L> {
    type Result = ();
    fn handle(&mut self, msg: SubscribeIds, _: &mut Context<Self>) {
        self.id_subscribers.push(msg.0);
    }
}

/// Set the recipient of this level's status (used for the operator on the strategy level).
pub(crate) struct SetUp(pub Recipient<StatusUpdate>);

impl Message for SetUp {
    type Result = ();
}

impl<L: LevelKind> Handler<SetUp> for LevelActor<L> {
    type Result = ();
    fn handle(&mut self, msg: SetUp, _: &mut Context<Self>) {
        self.up = Some(msg.0);
    }
}

/// A world-model change or a body event for the running scenario.
#[derive(Debug, Clone, Copy, PartialEq, Message)]
#[rtype(result = "()")]
pub struct Notify(pub Trigger);

impl<L: LevelKind> Handler<Notify> for LevelActor<L> {
    type Result = ();
    fn handle(&mut self, msg: Notify, _: &mut Context<Self>) {
        self.deliver(msg.0);
    }
}

/// Body event from the hardware (Motion level).
#[derive(Debug, Clone, Copy, PartialEq, Message)]
#[rtype(result = "()")]
pub struct BodyEventMessage(pub BodyEvent);

impl Handler<BodyEventMessage> for LevelActor<Motion> {
    type Result = ();
    fn handle(&mut self, msg: BodyEventMessage, _: &mut Context<Self>) {
        self.deliver(Trigger::Body(msg.0));
    }
}

/// Head pan/tilt from a behavior: the head moves independently of the walk (R-MOT-7) but
/// reaches the servos only through the Motion level (R-ARCH-4).
#[derive(Debug, Clone, Copy, PartialEq, Message)]
#[rtype(result = "()")]
pub struct HeadCommand {
    pub pan: f64,
    pub tilt: f64,
}

impl Handler<HeadCommand> for LevelActor<Motion> {
    type Result = ();
    fn handle(&mut self, msg: HeadCommand, _: &mut Context<Self>) {
        self.downlink.port().command(BodyCommand::Head { pan: msg.pan, tilt: msg.tilt });
    }
}
