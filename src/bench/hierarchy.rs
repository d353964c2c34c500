//! A synthetic planning hierarchy: four levels of scenarios ticking at their own rates and
//! switching the level below at random (seeded) moments. Used by `csbp bench core` and by the
//! core tests (speed of virtual time, determinism of the event log).

use std::time::Duration;

use rand::Rng;

use crate::actors::levels::{Behavior, Motion, Role, Strategy};
use crate::actors::robot::{Robot, RobotSetup};
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::clock::Clock;
use crate::log::EventLog;
use crate::vocabulary::body::{BodyCommand, NullBody, WalkRequest};
use crate::vocabulary::ids::{BehaviorId, MotionId, RoleId, StrategyId};
use crate::vocabulary::robot::{Generation, RobotIdentity};
use crate::vocabulary::status::{Report, Status};
use crate::world::WorldModelHandles;

/// Tick periods of the synthetic scenarios per level (motion, behavior, role, strategy).
pub const PERIODS_MS: [u64; 4] = [10, 83, 200, 500];

/// Motion: walks, sending the body a command every cycle.
pub struct ProbeMotion {
    pub request: WalkRequest,
}

impl Scenario<Motion> for ProbeMotion {
    fn id(&self) -> MotionId {
        MotionId::Walk
    }
    fn tick_period(&self) -> Option<Duration> {
        Some(Duration::from_millis(PERIODS_MS[0]))
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        if matches!(trigger, Trigger::Started | Trigger::Tick) {
            ctx.body().port().command(BodyCommand::Walk(self.request));
        }
        Progress::Running
    }
    fn adopt(&mut self, newer: Box<dyn Scenario<Motion>>, _ctx: &mut Ctx<Motion>) -> Progress {
        if let Ok(newer) = newer.into_any().downcast::<ProbeMotion>() {
            self.request = newer.request;
        }
        Progress::Running
    }
}

/// Behavior: changes the walk request (a same-id switch) and sometimes ends.
pub struct ProbeBehavior {
    pub id: BehaviorId,
}

impl Scenario<Behavior> for ProbeBehavior {
    fn id(&self) -> BehaviorId {
        self.id
    }
    fn tick_period(&self) -> Option<Duration> {
        Some(Duration::from_millis(PERIODS_MS[1]))
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        match trigger {
            Trigger::Started | Trigger::Tick => {
                let (forward, done) = {
                    let mut rng = ctx.rng();
                    (rng.gen_range(-0.2..0.2), rng.gen_bool(0.02))
                };
                let request = WalkRequest { forward, sideways: 0.0, rotation: 0.1, inertia: 0.5 };
                ctx.motion().switch(Box::new(ProbeMotion { request }));
                if done {
                    return Progress::Done(Report::new(Status::Success));
                }
                Progress::Running
            }
            Trigger::Below(update) if update.report.status == Status::Fallen => {
                Progress::Done(Report::new(Status::Fallen))
            }
            _ => Progress::Running,
        }
    }
}

/// Role: cycles over behaviors, driven by their status.
pub struct ProbeRole {
    pub id: RoleId,
}

const BEHAVIORS: [BehaviorId; 4] =
    [BehaviorId::FindBall, BehaviorId::GoToBall, BehaviorId::SearchBall, BehaviorId::SupportLr];

impl Scenario<Role> for ProbeRole {
    fn id(&self) -> RoleId {
        self.id
    }
    fn tick_period(&self) -> Option<Duration> {
        Some(Duration::from_millis(PERIODS_MS[2]))
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Role>) -> Progress {
        let next = match trigger {
            Trigger::Started => true,
            Trigger::Below(update) => update.report.status.is_terminal(),
            Trigger::Tick => ctx.rng().gen_bool(0.05),
            _ => false,
        };
        if next {
            let pick = ctx.rng().gen_range(0..BEHAVIORS.len());
            ctx.behavior().switch(Box::new(ProbeBehavior { id: BEHAVIORS[pick] }));
        }
        Progress::Running
    }
}

/// Strategy: re-assigns the role at random moments.
pub struct ProbeStrategy;

const ROLES: [RoleId; 3] = [RoleId::Striker, RoleId::Wing, RoleId::Supporter];

impl Scenario<Strategy> for ProbeStrategy {
    fn id(&self) -> StrategyId {
        StrategyId::StrikerTwoWings { goalkeeper: false }
    }
    fn tick_period(&self) -> Option<Duration> {
        Some(Duration::from_millis(PERIODS_MS[3]))
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Strategy>) -> Progress {
        let switch = match trigger {
            Trigger::Started => true,
            Trigger::Tick => ctx.rng().gen_bool(0.1),
            _ => false,
        };
        if switch {
            let pick = ctx.rng().gen_range(0..ROLES.len());
            ctx.roles().switch(Box::new(ProbeRole { id: ROLES[pick] }));
        }
        Progress::Running
    }
}

/// Spawns `robots` synthetic robot stacks on the current (paused) arbiter and starts their
/// strategies. Returns the robots (keep them alive while the hierarchy runs).
pub fn spawn(robots: u8, seed: u64, log: &EventLog, clock: Clock) -> Vec<Robot> {
    let robots = spawn_seeded(robots, seed, log, clock);
    for robot in &robots {
        robot.operator().switch_strategy(Box::new(ProbeStrategy));
    }
    robots
}

/// Spawns robot stacks with no strategy running.
pub fn spawn_bare(robots: u8, log: &EventLog, clock: Clock) -> Vec<Robot> {
    spawn_seeded(robots, 0, log, clock)
}

fn spawn_seeded(robots: u8, seed: u64, log: &EventLog, clock: Clock) -> Vec<Robot> {
    (1..=robots)
        .map(|number| {
            let identity = RobotIdentity {
                number: (number - 1) % 3 + 1,
                team_number: if number <= 3 { 1 } else { 2 },
                generation: Generation::Gen2009,
                goal_keeper: false,
            };
            let world = WorldModelHandles::new(identity);
            Robot::spawn(RobotSetup {
                identity,
                params: crate::actors::params::PlanningParams::default(),
                clock,
                world: world.view.clone(),
                body: Box::new(NullBody::default()),
                log: log.clone(),
                seed: seed ^ (u64::from(number) << 32),
            })
        })
        .collect()
}

/// Runs `spawn(robots, …)` for `virtual_seconds` of virtual time in a fresh actix system on a
/// paused clock, recording into `log`.
pub fn run(robots: u8, seed: u64, virtual_seconds: f64, log: &EventLog) {
    let system = crate::actor_system::paused_system();
    let log_in = log.clone();
    system.block_on(async move {
        let clock = Clock::start();
        let robots = spawn(robots, seed, &log_in, clock);
        tokio::time::sleep(Duration::from_secs_f64(virtual_seconds)).await;
        drop(robots);
    });
}
