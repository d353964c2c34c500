//! One robot's planning stack: the four level actors wired by the three paths.

use std::cell::RefCell;
use std::rc::Rc;

use actix::{Addr, AsyncContext, Context, Recipient};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::level::{BodyEventMessage, LevelActor, Notify, SetUp, SubscribeIds};
use super::levels::behavior::MotionControl;
use super::levels::motion::BodyLink;
use super::levels::role::BehaviorControl;
use super::levels::strategy::RoleControl;
use super::levels::{Behavior, Motion, Role, Strategy};
use super::motion::PlayStatic;
use super::params::PlanningParams;
use super::paths::control::{OperatorHandle, SwitchHandle};
use super::scenario::{RobotShared, Trigger};
use crate::clock::Clock;
use crate::log::EventLog;
use crate::vocabulary::body::{BodyEvent, BodyPort, StaticMotion};
use crate::vocabulary::ids::IdUpdate;
use crate::vocabulary::robot::RobotIdentity;
use crate::vocabulary::status::StatusUpdate;
use crate::world::{WorldChange, WorldChanged, WorldView};

/// What a robot's stack is built from.
pub struct RobotSetup {
    pub identity: RobotIdentity,
    pub params: PlanningParams,
    pub clock: Clock,
    pub world: WorldView,
    pub body: Box<dyn BodyPort>,
    pub log: EventLog,
    /// Seed of the robot's own RNG.
    pub seed: u64,
}

/// A running robot stack (cheap to clone: the handles of its four levels).
#[derive(Clone)]
pub struct Robot {
    identity: RobotIdentity,
    motion: Addr<LevelActor<Motion>>,
    behavior: Addr<LevelActor<Behavior>>,
    role: Addr<LevelActor<Role>>,
    strategy: Addr<LevelActor<Strategy>>,
    operator: OperatorHandle,
    fall_event: bool,
}

impl Robot {
    /// Starts the four levels on the current arbiter.
    pub fn spawn(setup: RobotSetup) -> Robot {
        let fall_event = setup.params.fall_event;
        let idle_at_start = setup.params.motion.idle_at_start;
        let shared = Rc::new(RobotShared {
            identity: setup.identity,
            clock: setup.clock,
            world: setup.world,
            params: Rc::new(setup.params),
            rng: RefCell::new(ChaCha8Rng::seed_from_u64(setup.seed)),
            log: setup.log,
        });
        let motion_ctx = Context::<LevelActor<Motion>>::new();
        let behavior_ctx = Context::<LevelActor<Behavior>>::new();
        let role_ctx = Context::<LevelActor<Role>>::new();
        let strategy_ctx = Context::<LevelActor<Strategy>>::new();
        let (m, b, r, s) = (motion_ctx.address(), behavior_ctx.address(), role_ctx.address(), strategy_ctx.address());

        let up = |addr: &Addr<LevelActor<Behavior>>| Some(addr.clone().recipient::<StatusUpdate>());
        let motion = LevelActor::<Motion>::new(shared.clone(), BodyLink::new(setup.body), up(&b));
        let behavior = LevelActor::<Behavior>::new(
            shared.clone(),
            MotionControl { motion: SwitchHandle::new(m.clone()) },
            Some(r.clone().recipient()),
        );
        let role = LevelActor::<Role>::new(
            shared.clone(),
            BehaviorControl { behavior: SwitchHandle::new(b.clone()) },
            Some(s.clone().recipient()),
        );
        let strategy = LevelActor::<Strategy>::new(shared, RoleControl { role: SwitchHandle::new(r.clone()) }, None);

        // Identification path: every level's ids go to every higher level.
        m.do_send(SubscribeIds(b.clone().recipient()));
        m.do_send(SubscribeIds(r.clone().recipient()));
        m.do_send(SubscribeIds(s.clone().recipient()));
        b.do_send(SubscribeIds(r.clone().recipient()));
        b.do_send(SubscribeIds(s.clone().recipient()));
        r.do_send(SubscribeIds(s.clone().recipient()));

        // R-MOT-6: the first motion moves every servo once into the idle posture. Sent before
        // any level runs, so it is the Motion level's first scenario; the engine plays a static
        // motion to its end, so what the behaviors command next waits for it.
        if idle_at_start {
            SwitchHandle::new(m.clone()).switch(Box::new(PlayStatic::new(StaticMotion::Idle)));
        }

        motion_ctx.run(motion);
        behavior_ctx.run(behavior);
        role_ctx.run(role);
        strategy_ctx.run(strategy);

        Robot {
            identity: setup.identity,
            operator: OperatorHandle::new(SwitchHandle::new(s.clone())),
            motion: m,
            behavior: b,
            role: r,
            strategy: s,
            fall_event,
        }
    }

    pub fn identity(&self) -> RobotIdentity {
        self.identity
    }

    /// The operator's handle: the only way to switch this robot's strategy.
    pub fn operator(&self) -> OperatorHandle {
        self.operator.clone()
    }

    /// Taps every level's ids (for the network side and viewers).
    pub fn tap_ids(&self, tap: Recipient<IdUpdate>) {
        self.motion.do_send(SubscribeIds(tap.clone()));
        self.behavior.do_send(SubscribeIds(tap.clone()));
        self.role.do_send(SubscribeIds(tap.clone()));
        self.strategy.do_send(SubscribeIds(tap));
    }

    /// Receives the strategy level's status (R-EXT-2 alarms reach the operator this way).
    pub fn listen_to_strategy(&self, listener: Recipient<StatusUpdate>) {
        self.strategy.do_send(SetUp(listener));
    }

    /// A body event from the hardware. With the fall event on (R-EXT-3) a fall also goes
    /// straight to the Role level.
    pub fn body_event(&self, event: BodyEvent) {
        if let (true, BodyEvent::Fallen(pose)) = (self.fall_event, event) {
            self.role.do_send(Notify(Trigger::Fall(pose)));
        }
        // R-EXT-2: the role judges repeated servo faults.
        if let BodyEvent::ServoFault(_) = event {
            self.role.do_send(Notify(Trigger::Body(event)));
        }
        // A sensor device failed: the strategy raises the operator alarm (R-EXT-2's alarm).
        if let BodyEvent::SensorFault(_) = event {
            self.strategy.do_send(Notify(Trigger::Body(event)));
        }
        self.motion.do_send(BodyEventMessage(event));
    }

    /// A writer changed the world model: tell the levels that react to it.
    pub fn world_changed(&self, change: WorldChange) {
        match change {
            WorldChange::Percepts => self.behavior.do_send(Notify(Trigger::Percepts)),
            WorldChange::Teammates => {
                self.behavior.do_send(Notify(Trigger::Teammates));
                self.strategy.do_send(Notify(Trigger::Teammates));
            }
            WorldChange::Game => {
                self.behavior.do_send(Notify(Trigger::Game));
                self.role.do_send(Notify(Trigger::Game));
                self.strategy.do_send(Notify(Trigger::Game));
            }
        }
    }
}

impl WorldChanged for Robot {
    fn world_changed(&self, change: WorldChange) {
        Robot::world_changed(self, change)
    }
}
