//! The three paths of the actor runtime, each in a scripted situation.

use crate::common;

use std::sync::{Arc, Mutex};

use common::{advance, identity, run_paused, TestRobot};
use csbp::actors::levels::{Behavior, Motion, Role, Strategy};
use csbp::actors::params::PlanningParams;
use csbp::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use csbp::clock::Clock;
use csbp::log::{EventKind, EventLog};
use csbp::vocabulary::body::{BodyEvent, LyingPose, WalkRequest};
use csbp::vocabulary::ids::{BehaviorId, IdSet, MotionId, RoleId, StrategyId};
use csbp::vocabulary::status::{Report, Status};

type Journal = Arc<Mutex<Vec<String>>>;

fn note(journal: &Journal, line: String) {
    journal.lock().map(|mut j| j.push(line)).unwrap_or(());
}

fn lines(journal: &Journal) -> Vec<String> {
    journal.lock().map(|j| j.clone()).unwrap_or_default()
}

/// A behavior that journals its start, its stop, its end, and what it hears from below.
struct Probe {
    id: BehaviorId,
    journal: Journal,
    walk: bool,
}

impl Scenario<Behavior> for Probe {
    fn id(&self) -> BehaviorId {
        self.id
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        match trigger {
            Trigger::Started => {
                note(&self.journal, format!("start {:?}", self.id));
                if self.walk {
                    ctx.motion().switch(Box::new(Walking::new(self.journal.clone(), 0.1)));
                }
                Progress::Running
            }
            // R-ARCH-6: a behavior that receives Fallen from the motion level stops with Fallen.
            Trigger::Below(update) if update.report.status == Status::Fallen => {
                note(&self.journal, format!("{:?} heard Fallen", self.id));
                Progress::Done(Report::new(Status::Fallen))
            }
            _ => Progress::Running,
        }
    }
    fn stop(&mut self, _ctx: &mut Ctx<Behavior>) {
        note(&self.journal, format!("stop {:?}", self.id));
    }
}

/// A walk that journals starts and adopted speed changes, and ends Fallen when the body falls.
struct Walking {
    journal: Journal,
    request: WalkRequest,
}

impl Walking {
    fn new(journal: Journal, forward: f64) -> Self {
        Walking { journal, request: WalkRequest { forward, ..WalkRequest::default() } }
    }
}

impl Scenario<Motion> for Walking {
    fn id(&self) -> MotionId {
        MotionId::Walk
    }
    fn react(&mut self, trigger: Trigger, _ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                note(&self.journal, "start Walk".into());
                Progress::Running
            }
            Trigger::Body(BodyEvent::Fallen(_)) => Progress::Done(Report::new(Status::Fallen)),
            _ => Progress::Running,
        }
    }
    fn adopt(&mut self, newer: Box<dyn Scenario<Motion>>, _ctx: &mut Ctx<Motion>) -> Progress {
        if let Ok(newer) = newer.into_any().downcast::<Walking>() {
            self.request = newer.request;
            note(&self.journal, format!("walk speed {}", self.request.forward));
        }
        Progress::Running
    }
}

/// A role that runs the behaviors it is told, journalling statuses and ids from below.
struct Script {
    steps: Vec<BehaviorId>,
    journal: Journal,
    walk: bool,
    seen_ids: Arc<Mutex<Vec<IdSet>>>,
}

impl Scenario<Role> for Script {
    fn id(&self) -> RoleId {
        RoleId::Striker
    }
    fn tick_period(&self) -> Option<std::time::Duration> {
        Some(std::time::Duration::from_secs(1))
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Role>) -> Progress {
        match trigger {
            Trigger::Started | Trigger::Tick if !self.steps.is_empty() => {
                let id = self.steps.remove(0);
                ctx.behavior().switch(Box::new(Probe { id, journal: self.journal.clone(), walk: self.walk }));
            }
            Trigger::Below(update) if update.report.status.is_terminal() => {
                note(&self.journal, format!("role heard {:?} from {}", update.report.status, update.id));
            }
            Trigger::Ids => {
                if let Ok(mut seen) = self.seen_ids.lock() {
                    seen.push(ctx.ids());
                }
            }
            _ => {}
        }
        Progress::Running
    }
}

/// A strategy that starts one role and records the ids it sees.
struct Top {
    role: Option<Script>,
    seen_ids: Arc<Mutex<Vec<IdSet>>>,
}

impl Scenario<Strategy> for Top {
    fn id(&self) -> StrategyId {
        StrategyId::StrikerTwoWings { goalkeeper: false }
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Strategy>) -> Progress {
        match trigger {
            Trigger::Started => {
                if let Some(role) = self.role.take() {
                    ctx.roles().switch(Box::new(role));
                }
            }
            Trigger::Ids => {
                if let Ok(mut seen) = self.seen_ids.lock() {
                    seen.push(ctx.ids());
                }
            }
            _ => {}
        }
        Progress::Running
    }
}

struct Setup {
    robot: TestRobot,
    journal: Journal,
    role_ids: Arc<Mutex<Vec<IdSet>>>,
    strategy_ids: Arc<Mutex<Vec<IdSet>>>,
}

fn start(steps: Vec<BehaviorId>, walk: bool, fall_event: bool) -> Setup {
    let params = PlanningParams { fall_event, ..PlanningParams::default() };
    let robot = TestRobot::with(identity(1), params, EventLog::in_memory(), Clock::start(), 1);
    let journal = Journal::default();
    let role_ids = Arc::new(Mutex::new(Vec::new()));
    let strategy_ids = Arc::new(Mutex::new(Vec::new()));
    let role = Script { steps, journal: journal.clone(), walk, seen_ids: role_ids.clone() };
    robot.robot.operator().switch_strategy(Box::new(Top { role: Some(role), seen_ids: strategy_ids.clone() }));
    Setup { robot, journal, role_ids, strategy_ids }
}

#[test]
fn switching_stops_the_old_scenario_before_the_new_one_starts() {
    run_paused(|| async {
        let setup = start(vec![BehaviorId::FindBall, BehaviorId::SearchBall, BehaviorId::GoToBall], false, true);
        advance(3.5).await;
        assert_eq!(
            lines(&setup.journal),
            ["start FindBall", "stop FindBall", "start SearchBall", "stop SearchBall", "start GoToBall"]
        );
        // The event log agrees: every Stopped comes before the next Started on the level.
        let behavior_events: Vec<_> = setup
            .robot
            .log
            .events()
            .into_iter()
            .filter(|e| e.level == Some(csbp::vocabulary::ids::Level::Behavior))
            .filter_map(|e| match e.kind {
                EventKind::Started(id) => Some(format!("started {id}")),
                EventKind::Stopped(id) => Some(format!("stopped {id}")),
                _ => None,
            })
            .collect();
        assert_eq!(
            behavior_events,
            [
                "started behavior/FindBall",
                "stopped behavior/FindBall",
                "started behavior/SearchBall",
                "stopped behavior/SearchBall",
                "started behavior/GoToBall"
            ]
        );
    });
}

#[test]
fn fallen_from_motion_stops_the_behavior_with_fallen_and_reaches_the_role() {
    run_paused(|| async {
        // The 2009 path: the fall travels the status chain only (no fall event).
        let setup = start(vec![BehaviorId::GoToBall], true, false);
        advance(0.5).await;
        setup.robot.body_event(BodyEvent::Fallen(LyingPose::Prone));
        advance(0.5).await;
        let journal = lines(&setup.journal);
        assert_eq!(
            journal,
            ["start GoToBall", "start Walk", "GoToBall heard Fallen", "role heard Fallen from behavior/GoToBall"]
        );
        // The behavior level is now idle: its id is cleared at the role.
        let last = setup.role_ids.lock().map(|s| s.last().copied()).ok().flatten();
        assert_eq!(last.map(|ids| ids.behavior), Some(None));
    });
}

#[test]
fn ids_are_visible_at_every_higher_level_while_running_and_cleared_on_stop() {
    run_paused(|| async {
        let setup = start(vec![BehaviorId::GoToBall], true, true);
        advance(0.5).await;
        let strategy_now = setup.strategy_ids.lock().map(|s| s.last().copied()).ok().flatten();
        let ids = strategy_now.unwrap_or_default();
        assert_eq!(ids.motion, Some(MotionId::Walk));
        assert_eq!(ids.behavior, Some(BehaviorId::GoToBall));
        assert_eq!(ids.role, Some(RoleId::Striker));
        let role_now = setup.role_ids.lock().map(|s| s.last().copied()).ok().flatten().unwrap_or_default();
        assert_eq!((role_now.motion, role_now.behavior), (Some(MotionId::Walk), Some(BehaviorId::GoToBall)));
        // The walk ends (the robot falls): its id is cleared at the behavior's, role's and
        // strategy's view.
        setup.robot.body_event(BodyEvent::Fallen(LyingPose::Supine));
        advance(0.5).await;
        let ids = setup.strategy_ids.lock().map(|s| s.last().copied()).ok().flatten().unwrap_or_default();
        assert_eq!((ids.motion, ids.behavior, ids.role), (None, None, Some(RoleId::Striker)));
    });
}

#[test]
fn a_same_id_switch_keeps_the_running_scenario() {
    run_paused(|| async {
        let robot = TestRobot::new(identity(1));
        let journal = Journal::default();

        /// A behavior that asks for the walk three times with new speeds.
        struct Walker {
            journal: Journal,
            asked: u32,
        }
        impl Scenario<Behavior> for Walker {
            fn id(&self) -> BehaviorId {
                BehaviorId::GoToPosition
            }
            fn tick_period(&self) -> Option<std::time::Duration> {
                Some(std::time::Duration::from_millis(100))
            }
            fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
                if matches!(trigger, Trigger::Started | Trigger::Tick) && self.asked < 3 {
                    self.asked += 1;
                    ctx.motion().switch(Box::new(Walking::new(self.journal.clone(), f64::from(self.asked) / 10.0)));
                }
                Progress::Running
            }
        }
        struct OneRole(Option<Walker>);
        impl Scenario<Role> for OneRole {
            fn id(&self) -> RoleId {
                RoleId::Wing
            }
            fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Role>) -> Progress {
                if let (Trigger::Started, Some(w)) = (trigger, self.0.take()) {
                    ctx.behavior().switch(Box::new(w));
                }
                Progress::Running
            }
        }
        struct OneStrategy(Option<OneRole>);
        impl Scenario<Strategy> for OneStrategy {
            fn id(&self) -> StrategyId {
                StrategyId::Naive
            }
            fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Strategy>) -> Progress {
                if let (Trigger::Started, Some(r)) = (trigger, self.0.take()) {
                    ctx.roles().switch(Box::new(r));
                }
                Progress::Running
            }
        }
        robot
            .robot
            .operator()
            .switch_strategy(Box::new(OneStrategy(Some(OneRole(Some(Walker { journal: journal.clone(), asked: 0 }))))));
        advance(1.0).await;
        assert_eq!(lines(&journal), ["start Walk", "walk speed 0.2", "walk speed 0.3"]);
        let walk_starts =
            robot.log.events().iter().filter(|e| e.kind == EventKind::Started(MotionId::Walk.into())).count();
        assert_eq!(walk_starts, 1, "the walk was started once and never restarted");
    });
}

#[test]
fn a_level_is_active_as_soon_as_its_scenario_starts() {
    run_paused(|| async {
        let setup = start(vec![BehaviorId::FindBall], false, true);
        advance(0.1).await;
        let events = setup.robot.log.events();
        let started = events.iter().position(|e| e.kind == EventKind::Started(BehaviorId::FindBall.into()));
        let active = events
            .iter()
            .position(|e| e.kind == EventKind::Status(BehaviorId::FindBall.into(), Report::new(Status::Active)));
        assert!(started.is_some() && active == started.map(|i| i + 1), "Active right after the start: {events:?}");
    });
}
