//! `csbp bench reaction`: how fast a fall turns into the first stand-up servo command (R-EXT-3),
//! in real time, on the real core runtime (`Robot::spawn`).
//!
//! A thread acting as the real-time loop injects a fall (`Robot::body_event(Fallen)`) and waits
//! until the stand-up command (`BodyCommand::PlayStatic(StandUpFromProne)`) reaches the body
//! port; the time between the two is one sample. It then finishes the stand-up
//! (`MotionFinished`), waits until the robot walks again, pauses a random 0.1–0.6 ms (so the
//! planning thread is idle, as between real falls) and injects the next fall.
//!
//! The two paths, side by side, with the same scenarios ticking at the same periods:
//! * **event path** (`planning.fall_event = true`, R-EXT-3): the fall goes straight to the Role
//!   level, which starts StandUp at once; no scenario polls for the fall;
//! * **polling chain** (`false`, the 2009 path of the thesis): the fallen status climbs the
//!   levels at their tick periods — the walk motion sees the body's fall and ends Fallen at its
//!   next tick, the behavior passes Fallen up at its next tick, the role starts StandUp at its
//!   next tick. All levels tick at the same period (the thesis runs every level's thread at the
//!   same rate), by default the real-time loop's period (`hardware.loop_rate_hz`).
//!
//! The scenarios are minimal ones of this file (walk / stand-up behaviors and motions, a role
//! that starts StandUp on Fallen or on the fall event), so only the paths are measured.
//! Targets: event path p99 ≤ 1 ms and ≤ 0.5 × the polling chain's p99. Baseline: the polling
//! chain.
//!
//! One file on purpose: the event path and the polling chain are measured by the same harness, so
//! the two numbers stay comparable.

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
    /// Tick period of every level's scenarios, ms (default: the real-time loop's period,
    /// 1000 / `hardware.loop_rate_hz`).
    #[arg(long)]
    pub level_tick_ms: Option<f64>,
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
    /// Every level's tick period, ms.
    pub level_tick_ms: f64,
    pub target_p99_us: f64,
    pub event_path_meets_target: bool,
    /// event-path p99 / polling-chain p99; target ≤ 0.5.
    pub p99_ratio_event_over_polling: f64,
    /// polling-chain p50 / event-path p50.
    pub speedup_p50: f64,
}

const WARM_UP: u32 = 50;
const STAND_UP: StaticMotion = StaticMotion::StandUpFromProne;

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(args.falls >= 1, "--falls must be at least 1");
    let tick = match args.level_tick_ms {
        Some(ms) => {
            anyhow::ensure!(ms.is_finite() && (0.1..=1000.0).contains(&ms), "--level-tick-ms must be 0.1 ..= 1000");
            Duration::from_secs_f64(ms / 1000.0)
        }
        None => default_tick()?,
    };
    let result = measure_at(args.falls, args.seed, tick)?;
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
            "levels tick every {:.1} ms; event p99 / polling p99 = {:.3} (target ≤ 0.5); \
             target p99 <= {:.0} µs on the event path: {}",
            result.level_tick_ms,
            result.p99_ratio_event_over_polling,
            result.target_p99_us,
            if result.event_path_meets_target { "met" } else { "NOT met" }
        );
    }
    Ok(())
}

/// The levels' default tick period: the real-time loop's period (`hardware.loop_rate_hz`).
pub fn default_tick() -> anyhow::Result<Duration> {
    let hardware: crate::hw::config::HardwareConfig = crate::config::default_layers()?.section("hardware")?;
    Ok(Duration::from_nanos(1_000_000_000 / u64::from(hardware.loop_rate_hz.max(1))))
}

/// Both paths with the levels ticking at [`default_tick`].
pub fn measure(falls: u32, seed: u64) -> anyhow::Result<ReactionBench> {
    measure_at(falls, seed, default_tick()?)
}

/// Both paths with every level ticking every `tick`.
pub fn measure_at(falls: u32, seed: u64, tick: Duration) -> anyhow::Result<ReactionBench> {
    let event = stats(measure_path(true, falls, seed, tick)?);
    let polling = stats(measure_path(false, falls, seed, tick)?);
    Ok(ReactionBench {
        level_tick_ms: tick.as_secs_f64() * 1000.0,
        target_p99_us: 1000.0,
        event_path_meets_target: event.p99_us <= 1000.0,
        p99_ratio_event_over_polling: event.p99_us / polling.p99_us.max(1e-9),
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
fn measure_path(fall_event: bool, falls: u32, seed: u64, tick: Duration) -> anyhow::Result<Vec<f64>> {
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
        robot.operator().switch_strategy(Box::new(BenchStrategy(Levels { fall_event, tick })));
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

/// What every bench scenario knows: which path is measured and the levels' tick period.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Levels {
    fall_event: bool,
    tick: Duration,
}

impl Levels {
    /// Polling chain only: the fallen condition seen now is acted on at the next tick.
    fn polls(&self) -> bool {
        !self.fall_event
    }
}

/// Motion: the walk; on the polling chain it ends Fallen at its first tick after the body
/// reported a fall.
struct BenchWalk {
    levels: Levels,
    fallen: bool,
}

impl Scenario<Motion> for BenchWalk {
    fn id(&self) -> MotionId {
        MotionId::Walk
    }
    fn tick_period(&self) -> Option<Duration> {
        Some(self.levels.tick)
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                ctx.body().port().command(BodyCommand::Walk(WalkRequest { forward: 0.1, ..WalkRequest::default() }));
                Progress::Running
            }
            Trigger::Body(BodyEvent::Fallen(_)) if self.levels.polls() => {
                self.fallen = true;
                Progress::Running
            }
            Trigger::Tick if self.fallen => Progress::Done(Report::new(Status::Fallen)),
            _ => Progress::Running,
        }
    }
}

/// Motion: the stand-up motion; Success when it has been played.
struct BenchStandUpMotion(Levels);

impl Scenario<Motion> for BenchStandUpMotion {
    fn id(&self) -> MotionId {
        MotionId::PlayStatic(STAND_UP)
    }
    fn tick_period(&self) -> Option<Duration> {
        Some(self.0.tick)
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

/// Behavior: walks; on the polling chain it passes Fallen up at its first tick after its
/// motion ended Fallen.
struct BenchWalkBehavior {
    levels: Levels,
    fallen: bool,
}

impl Scenario<Behavior> for BenchWalkBehavior {
    fn id(&self) -> BehaviorId {
        BehaviorId::GoToBall
    }
    fn tick_period(&self) -> Option<Duration> {
        Some(self.levels.tick)
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        match trigger {
            Trigger::Started => {
                ctx.motion().switch(Box::new(BenchWalk { levels: self.levels, fallen: false }));
                Progress::Running
            }
            Trigger::Below(update) if update.report.status == Status::Fallen => {
                self.fallen = true;
                Progress::Running
            }
            Trigger::Tick if self.fallen => Progress::Done(Report::new(Status::Fallen)),
            _ => Progress::Running,
        }
    }
}

/// Behavior: StandUp — plays the stand-up motion, Success when it has been played.
struct BenchStandUp(Levels);

impl Scenario<Behavior> for BenchStandUp {
    fn id(&self) -> BehaviorId {
        BehaviorId::StandUp
    }
    fn tick_period(&self) -> Option<Duration> {
        Some(self.0.tick)
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        match trigger {
            Trigger::Started => {
                ctx.motion().switch(Box::new(BenchStandUpMotion(self.0)));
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

/// Role: walks; on the fall event (at once) or on Fallen from its behavior (at its next tick)
/// it starts StandUp, after it walks again.
struct BenchRole {
    levels: Levels,
    standing_up: bool,
    fallen: bool,
}

impl BenchRole {
    fn stand_up(&mut self, ctx: &mut Ctx<Role>) {
        self.fallen = false;
        if !self.standing_up {
            self.standing_up = true;
            ctx.behavior().switch(Box::new(BenchStandUp(self.levels)));
        }
    }
}

impl Scenario<Role> for BenchRole {
    fn id(&self) -> RoleId {
        RoleId::Striker
    }
    fn tick_period(&self) -> Option<Duration> {
        Some(self.levels.tick)
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Role>) -> Progress {
        match trigger {
            Trigger::Started => {
                ctx.behavior().switch(Box::new(BenchWalkBehavior { levels: self.levels, fallen: false }))
            }
            Trigger::Fall(_) => self.stand_up(ctx),
            Trigger::Tick if self.fallen => self.stand_up(ctx),
            Trigger::Below(update) if update.from == Level::Behavior => match (update.id, update.report.status) {
                (ScenarioId::Behavior(BehaviorId::StandUp), Status::Success) => {
                    self.standing_up = false;
                    ctx.behavior().switch(Box::new(BenchWalkBehavior { levels: self.levels, fallen: false }));
                }
                (_, Status::Fallen) => self.fallen = true,
                _ => {}
            },
            _ => {}
        }
        Progress::Running
    }
}

/// Strategy: runs the bench role.
struct BenchStrategy(Levels);

impl Scenario<Strategy> for BenchStrategy {
    fn id(&self) -> StrategyId {
        StrategyId::Naive
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Strategy>) -> Progress {
        if trigger == Trigger::Started {
            ctx.roles().switch(Box::new(BenchRole { levels: self.0, standing_up: false, fallen: false }));
        }
        Progress::Running
    }
}
