//! Shared test harness: a robot stack on tokio's paused clock with a recording body and direct
//! access to the world-model writers.
#![allow(dead_code)]

pub mod matches;
pub mod render_views;

use std::cell::RefCell;
use std::future::Future;
use std::rc::Rc;
use std::time::Duration;

use csbp::actors::params::PlanningParams;
use csbp::actors::robot::{Robot, RobotSetup};
use csbp::clock::Clock;
use csbp::log::EventLog;
use csbp::vocabulary::body::{BodyCommand, BodyEvent, BodyPort};
use csbp::vocabulary::robot::{Generation, RobotIdentity};
use csbp::world::WorldChange;
use csbp::world::WorldModelHandles;

/// Runs `make()` to completion inside an actix System whose tokio clock is paused (virtual
/// time: sleeping advances the clock instantly when nothing else is ready).
pub fn run_paused<F, Fut>(make: F) -> Fut::Output
where
    F: FnOnce() -> Fut,
    Fut: Future,
{
    let system = actix_rt::System::with_tokio_rt(|| {
        tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .start_paused(true)
            .build()
            .expect("a current-thread tokio runtime builds")
    });
    system.block_on(make())
}

/// Lets virtual time pass.
pub async fn advance(seconds: f64) {
    tokio::time::sleep(Duration::from_secs_f64(seconds)).await;
}

/// A body that records every command.
#[derive(Clone, Default)]
pub struct RecordingBody(pub Rc<RefCell<Vec<BodyCommand>>>);

impl BodyPort for RecordingBody {
    fn command(&mut self, command: BodyCommand) {
        self.0.borrow_mut().push(command);
    }
}

/// A robot stack with a recording body, its world writers and its event log.
pub struct TestRobot {
    pub robot: Robot,
    pub world: WorldModelHandles,
    pub body: RecordingBody,
    pub log: EventLog,
    pub clock: Clock,
}

pub fn identity(number: u8) -> RobotIdentity {
    RobotIdentity { number, team_number: 1, generation: Generation::Gen2009, goal_keeper: false }
}

impl TestRobot {
    /// Must be called inside `run_paused`.
    pub fn new(identity: RobotIdentity) -> Self {
        // A scenario test drives its levels from a standing robot; the idle motion a whole robot
        // plays first (R-MOT-6) is tested on matches and robot processes.
        let mut params = PlanningParams::default();
        params.motion.idle_at_start = false;
        Self::with(identity, params, EventLog::in_memory(), Clock::start(), 7)
    }

    pub fn with(identity: RobotIdentity, params: PlanningParams, log: EventLog, clock: Clock, seed: u64) -> Self {
        let world = WorldModelHandles::new(identity);
        let body = RecordingBody::default();
        let robot = Robot::spawn(RobotSetup {
            identity,
            params,
            clock,
            world: world.view.clone(),
            body: Box::new(body.clone()),
            log: log.clone(),
            seed,
        });
        TestRobot { robot, world, body, log, clock }
    }

    pub fn body_commands(&self) -> Vec<BodyCommand> {
        self.body.0.borrow().clone()
    }

    pub fn body_event(&self, event: BodyEvent) {
        self.robot.body_event(event);
    }

    pub fn changed(&self, change: WorldChange) {
        self.robot.world_changed(change);
    }
}
