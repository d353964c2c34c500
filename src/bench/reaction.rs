//! `csbp bench reaction`: how fast a fall turns into the first stand-up servo command (R-EXT-3),
//! in real time, on the real core runtime (`Robot::spawn`).
//!
//! A thread acting as the real-time loop injects a fall (`Robot::body_event(Fallen)`) and waits
//! until the stand-up command (`BodyCommand::PlayStatic(StandUpFromProne)`) reaches the body
//! port; the time between the two is one sample. It then finishes the stand-up
//! (`MotionFinished`), waits until the robot walks again, pauses a random 0.1–0.6 ms (so the
//! planning thread is idle, as between real falls) and injects the next fall.
//!
//! The two paths, side by side:
//! * **event path** (`planning.fall_event = true`): the fall goes straight to the Role level,
//!   which starts StandUp at once;
//! * **polling chain** (`false`, the 2009 path): the walk motion ends Fallen, the behavior
//!   passes Fallen up, the role then starts StandUp.
//!
//! The scenarios are minimal ones of this file (walk / stand-up behaviors and motions, a role
//! that starts StandUp on Fallen or on the fall event), so only the paths are measured. The
//! target is p99 ≤ 1 ms for the event path. Baseline: the polling chain.

use std::sync::mpsc;
use std::time::{Duration, Instant};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::actors::levels::{Behavior, Motion, Role, Strategy};
use crate::actors::params::PlanningParams;
use crate::actors::robot::{Robot, RobotSetup};
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::clock::Clock;
use crate::log::EventLog;
use crate::vocabulary::body::{BodyCommand, BodyEvent, BodyPort, LyingPose, StaticMotion, WalkRequest};
use crate::vocabulary::ids::{BehaviorId, Level, MotionId, RoleId, ScenarioId, StrategyId};
use crate::vocabulary::robot::{Generation, RobotIdentity};
use crate::vocabulary::status::{Report, Status};
use crate::world::WorldModelHandles;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Falls measured per path (after 50 warm-up falls).
    #[arg(long, default_value_t = 1000)]
    pub falls: u32,
    /// Seed of the pauses between falls.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

#[derive(Debug, Clone, Serialize)]
pub struct PathStats {
    pub falls: u32,
    pub p50_us: f64,
    pub p99_us: f64,
    pub max_us: f64,
    pub mean_us: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct ReactionBench {
    pub event_path: PathStats,
    /// Baseline: the 2009 polling chain Motion → Behavior → Role.
    pub polling_chain: PathStats,
    pub target_p99_us: f64,
    pub event_path_meets_target: bool,
    /// polling-chain p50 / event-path p50.
    pub speedup_p50: f64,
}

const WARM_UP: u32 = 50;
const STAND_UP: StaticMotion = StaticMotion::StandUpFromProne;

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(args.falls >= 1, "--falls must be at least 1");
    let result = measure(args.falls, args.seed)?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&result)?);
    } else {
        for (name, stats) in [("event path", &result.event_path), ("polling chain", &result.polling_chain)] {
            println!(
                "{name:14} p50 {:8.1} µs   p99 {:8.1} µs   max {:8.1} µs   mean {:8.1} µs   ({} falls)",
                stats.p50_us, stats.p99_us, stats.max_us, stats.mean_us, stats.falls
            );
        }
        println!(
            "target p99 <= {:.0} µs on the event path: {}",
            result.target_p99_us,
            if result.event_path_meets_target { "met" } else { "NOT met" }
        );
    }
    Ok(())
}

pub fn measure(falls: u32, seed: u64) -> anyhow::Result<ReactionBench> {
    let event = stats(measure_path(true, falls, seed)?);
    let polling = stats(measure_path(false, falls, seed)?);
    Ok(ReactionBench {
        target_p99_us: 1000.0,
        event_path_meets_target: event.p99_us <= 1000.0,
        speedup_p50: polling.p50_us / event.p50_us.max(1e-9),
        event_path: event,
        polling_chain: polling,
    })
}

fn stats(mut samples: Vec<f64>) -> PathStats {
    samples.sort_by(f64::total_cmp);
    let at = |q: f64| {
        let index = ((samples.len() as f64 - 1.0) * q).round() as usize;
        samples.get(index).copied().unwrap_or(0.0)
    };
    PathStats {
        falls: samples.len() as u32,
        p50_us: at(0.5),
        p99_us: at(0.99),
        max_us: samples.last().copied().unwrap_or(0.0),
        mean_us: samples.iter().sum::<f64>() / samples.len().max(1) as f64,
    }
}

/// What the body port saw, with when.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Seen {
    StandUp,
    Walk,
}

struct BenchBody(mpsc::Sender<(Instant, Seen)>);

impl BodyPort for BenchBody {
    fn command(&mut self, command: BodyCommand) {
        let seen = match command {
            BodyCommand::PlayStatic(STAND_UP) => Seen::StandUp,
            BodyCommand::Walk(_) => Seen::Walk,
            _ => return,
        };
        // The receiver only goes away when the measurement is over.
        let _ = self.0.send((Instant::now(), seen));
    }
}

/// µs per fall of one path.
fn measure_path(fall_event: bool, falls: u32, seed: u64) -> anyhow::Result<Vec<f64>> {
    let system = crate::actor_system::real_time_system();
    system.block_on(async move {
        let identity = RobotIdentity { number: 1, team_number: 1, generation: Generation::Gen2009, goal_keeper: false };
        let world = WorldModelHandles::new(identity);
        let (to_loop, from_body) = mpsc::channel();
        let params = PlanningParams { fall_event, ..PlanningParams::default() };
        let robot = Robot::spawn(RobotSetup {
            identity,
            params,
            clock: Clock::start(),
            world: world.view.clone(),
            body: Box::new(BenchBody(to_loop)),
            log: EventLog::hash_only(),
            seed,
        });
        robot.operator().switch_strategy(Box::new(BenchStrategy));
        let (done, result) = tokio::sync::oneshot::channel();
        let realtime = std::thread::spawn(move || {
            let outcome = realtime_loop(&robot, &from_body, falls, seed);
            let _ = done.send(outcome);
        });
        let outcome = result.await.map_err(|_| anyhow::anyhow!("the real-time thread ended without a result"))?;
        realtime.join().map_err(|_| anyhow::anyhow!("the real-time thread panicked"))?;
        drop(world);
        outcome
    })
}

/// The thread acting as the real-time loop.
fn realtime_loop(
    robot: &Robot,
    body: &mpsc::Receiver<(Instant, Seen)>,
    falls: u32,
    seed: u64,
) -> anyhow::Result<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let wait = |what: Seen| -> anyhow::Result<Instant> {
        loop {
            let (at, seen) = body
                .recv_timeout(Duration::from_secs(5))
                .map_err(|_| anyhow::anyhow!("no {what:?} command reached the body within 5 s"))?;
            if seen == what {
                return Ok(at);
            }
        }
    };
    wait(Seen::Walk)?;
    let mut samples = Vec::with_capacity(falls as usize);
    for fall in 0..falls + WARM_UP {
        std::thread::sleep(Duration::from_micros(rng.gen_range(100..600)));
        let injected = Instant::now();
        robot.body_event(BodyEvent::Fallen(LyingPose::Prone));
        let commanded = wait(Seen::StandUp)?;
        if fall >= WARM_UP {
            samples.push(commanded.saturating_duration_since(injected).as_secs_f64() * 1e6);
        }
        robot.body_event(BodyEvent::MotionFinished(STAND_UP));
        wait(Seen::Walk)?;
    }
    Ok(samples)
}

/// Motion: the walk; ends Fallen when the body reports a fall.
struct BenchWalk;

impl Scenario<Motion> for BenchWalk {
    fn id(&self) -> MotionId {
        MotionId::Walk
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                ctx.body().port().command(BodyCommand::Walk(WalkRequest { forward: 0.1, ..WalkRequest::default() }));
                Progress::Running
            }
            Trigger::Body(BodyEvent::Fallen(_)) => Progress::Done(Report::new(Status::Fallen)),
            _ => Progress::Running,
        }
    }
}

/// Motion: the stand-up motion; Success when it has been played.
struct BenchStandUpMotion;

impl Scenario<Motion> for BenchStandUpMotion {
    fn id(&self) -> MotionId {
        MotionId::PlayStatic(STAND_UP)
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                ctx.body().port().command(BodyCommand::PlayStatic(STAND_UP));
                Progress::Running
            }
            Trigger::Body(BodyEvent::MotionFinished(STAND_UP)) => Progress::Done(Report::new(Status::Success)),
            _ => Progress::Running,
        }
    }
}

/// Behavior: walks; passes Fallen up (the polling chain).
struct BenchWalkBehavior;

impl Scenario<Behavior> for BenchWalkBehavior {
    fn id(&self) -> BehaviorId {
        BehaviorId::GoToBall
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        match trigger {
            Trigger::Started => {
                ctx.motion().switch(Box::new(BenchWalk));
                Progress::Running
            }
            Trigger::Below(update) if update.report.status == Status::Fallen => {
                Progress::Done(Report::new(Status::Fallen))
            }
            _ => Progress::Running,
        }
    }
}

/// Behavior: StandUp — plays the stand-up motion, Success when it has been played.
struct BenchStandUp;

impl Scenario<Behavior> for BenchStandUp {
    fn id(&self) -> BehaviorId {
        BehaviorId::StandUp
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        match trigger {
            Trigger::Started => {
                ctx.motion().switch(Box::new(BenchStandUpMotion));
                Progress::Running
            }
            Trigger::Below(update)
                if update.id == ScenarioId::Motion(MotionId::PlayStatic(STAND_UP))
                    && update.report.status == Status::Success =>
            {
                Progress::Done(Report::new(Status::Success))
            }
            _ => Progress::Running,
        }
    }
}

/// Role: walks; on the fall event or on Fallen from its behavior it starts StandUp, after it
/// walks again.
struct BenchRole {
    standing_up: bool,
}

impl BenchRole {
    fn stand_up(&mut self, ctx: &mut Ctx<Role>) {
        if !self.standing_up {
            self.standing_up = true;
            ctx.behavior().switch(Box::new(BenchStandUp));
        }
    }
}

impl Scenario<Role> for BenchRole {
    fn id(&self) -> RoleId {
        RoleId::Striker
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Role>) -> Progress {
        match trigger {
            Trigger::Started => ctx.behavior().switch(Box::new(BenchWalkBehavior)),
            Trigger::Fall(_) => self.stand_up(ctx),
            Trigger::Below(update) if update.from == Level::Behavior => match (update.id, update.report.status) {
                (ScenarioId::Behavior(BehaviorId::StandUp), Status::Success) => {
                    self.standing_up = false;
                    ctx.behavior().switch(Box::new(BenchWalkBehavior));
                }
                (_, Status::Fallen) => self.stand_up(ctx),
                _ => {}
            },
            _ => {}
        }
        Progress::Running
    }
}

/// Strategy: runs the bench role.
struct BenchStrategy;

impl Scenario<Strategy> for BenchStrategy {
    fn id(&self) -> StrategyId {
        StrategyId::Naive
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Strategy>) -> Progress {
        if trigger == Trigger::Started {
            ctx.roles().switch(Box::new(BenchRole { standing_up: false }));
        }
        Progress::Running
    }
}
