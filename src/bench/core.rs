//! `csbp bench core`: the cost of the three paths and the speed of an idle hierarchy.
//!
//! * switch: the operator switches the strategy back and forth (stop + start of a scenario
//!   actor, with the level waiting for the stop);
//! * status hop: a behavior reports interim statuses in bursts; measured until the role's scenario
//!   has them all (scenario → level → level above → its scenario);
//! * id hop: a behavior changes its shown id; measured until the strategy's scenario has it, minus
//!   the cost of delivering the trigger that made it change;
//! * hierarchy: 6 synthetic robots, 4 levels each, scenarios ticking at their own rates, on the
//!   paused clock: virtual seconds per wall second.
//!
//! Baseline: one plain actix message to an actor that only counts it.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Instant;

use actix::{Actor, Context, Handler, Message};
use serde::Serialize;

use crate::actors::levels::{Behavior, Role, Strategy};
use crate::actors::robot::Robot;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::log::EventLog;
use crate::vocabulary::ids::{BehaviorId, RoleId, StrategyId};
use crate::vocabulary::status::{Detail, Status};
use crate::world::WorldChange;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Repetitions of each path measurement.
    #[arg(long, default_value_t = 20_000)]
    pub iterations: u64,
    /// Virtual seconds of the idle 6-robot hierarchy.
    #[arg(long, default_value_t = 600.0)]
    pub virtual_seconds: f64,
}

#[derive(Debug, Serialize)]
pub struct CoreBench {
    pub iterations: u64,
    pub switch_us: f64,
    pub status_hop_us: f64,
    pub id_hop_us: f64,
    pub baseline_actix_message_us: f64,
    pub hierarchy_robots: u8,
    pub hierarchy_virtual_seconds: f64,
    pub hierarchy_wall_seconds: f64,
    pub hierarchy_virtual_per_wall: f64,
    pub hierarchy_events: u64,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(args.iterations > 0, "--iterations must be at least 1");
    anyhow::ensure!(args.virtual_seconds > 0.0, "--virtual-seconds must be positive");
    let result = measure(args.iterations, args.virtual_seconds);
    if args.json {
        println!("{}", serde_json::to_string_pretty(&result)?);
    } else {
        println!("switch (stop + start)   {:8.2} µs", result.switch_us);
        println!("status hop              {:8.2} µs", result.status_hop_us);
        println!("id hop (to 2 levels)    {:8.2} µs", result.id_hop_us);
        println!("baseline actix message  {:8.2} µs", result.baseline_actix_message_us);
        println!(
            "idle hierarchy: {} robots, {:.0} virtual s in {:.3} wall s = {:.0}x real time ({} events)",
            result.hierarchy_robots,
            result.hierarchy_virtual_seconds,
            result.hierarchy_wall_seconds,
            result.hierarchy_virtual_per_wall,
            result.hierarchy_events
        );
    }
    Ok(())
}

pub fn measure(iterations: u64, virtual_seconds: f64) -> CoreBench {
    let switch_us = measure_switch(iterations);
    let status_hop_us = measure_hops(iterations, Hop::Status);
    let id_hop_us = measure_hops(iterations, Hop::Id);
    let baseline_actix_message_us = measure_baseline(iterations);
    let log = EventLog::hash_only();
    let started = Instant::now();
    super::hierarchy::run(6, 1, virtual_seconds, &log);
    let wall = started.elapsed().as_secs_f64();
    CoreBench {
        iterations,
        switch_us,
        status_hop_us,
        id_hop_us,
        baseline_actix_message_us,
        hierarchy_robots: 6,
        hierarchy_virtual_seconds: virtual_seconds,
        hierarchy_wall_seconds: wall,
        hierarchy_virtual_per_wall: virtual_seconds / wall.max(1e-9),
        hierarchy_events: log.len(),
    }
}

/// A strategy that only counts its starts.
struct Counted {
    id: StrategyId,
    starts: Arc<AtomicU64>,
}

impl Scenario<Strategy> for Counted {
    fn id(&self) -> StrategyId {
        self.id
    }
    fn react(&mut self, trigger: Trigger, _ctx: &mut Ctx<Strategy>) -> Progress {
        if trigger == Trigger::Started {
            self.starts.fetch_add(1, Ordering::Relaxed);
        }
        Progress::Running
    }
}

fn robot(log: &EventLog) -> Robot {
    let mut robots = super::hierarchy::spawn_bare(1, log, crate::clock::Clock::start());
    robots.remove(0)
}

async fn wait_for(counter: &AtomicU64, target: u64) {
    while counter.load(Ordering::Relaxed) < target {
        tokio::task::yield_now().await;
    }
}

fn measure_switch(iterations: u64) -> f64 {
    let system = crate::actor_system::real_time_system();
    system.block_on(async move {
        let log = EventLog::hash_only();
        let robot = robot(&log);
        let starts = Arc::new(AtomicU64::new(0));
        let ids =
            [StrategyId::StrikerTwoWings { goalkeeper: false }, StrategyId::StrikerWingSupporter { goalkeeper: false }];
        let started = Instant::now();
        for i in 0..iterations {
            let id = ids[(i % 2) as usize];
            robot.operator().switch_strategy(Box::new(Counted { id, starts: starts.clone() }));
        }
        wait_for(&starts, iterations).await;
        started.elapsed().as_secs_f64() * 1e6 / iterations as f64
    })
}

#[derive(Clone, Copy, PartialEq)]
enum Hop {
    /// Only the delivery of the trigger to the behavior (subtracted from the others).
    Delivery,
    Status,
    Id,
}

/// Behavior that, on every percept trigger, counts it (Delivery), reports an interim status
/// (Status) or changes its shown id (Id).
struct Emitter {
    hop: Hop,
    id: BehaviorId,
    seen: Arc<AtomicU64>,
}

impl Scenario<Behavior> for Emitter {
    fn id(&self) -> BehaviorId {
        self.id
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if trigger == Trigger::Percepts {
            match self.hop {
                Hop::Delivery => {
                    self.seen.fetch_add(1, Ordering::Relaxed);
                }
                Hop::Status => {
                    for _ in 0..STATUS_BURST {
                        ctx.report(Detail::None);
                    }
                }
                Hop::Id => {
                    self.id =
                        if self.id == BehaviorId::GoToBall { BehaviorId::GoBehindBall } else { BehaviorId::GoToBall };
                }
            }
        }
        Progress::Running
    }
}

/// Role that starts the emitter and counts the interim statuses that reach it.
struct Receiver {
    hop: Hop,
    seen: Arc<AtomicU64>,
}

impl Scenario<Role> for Receiver {
    fn id(&self) -> RoleId {
        RoleId::Striker
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Role>) -> Progress {
        match trigger {
            Trigger::Started => ctx.behavior().switch(Box::new(Emitter {
                hop: self.hop,
                id: BehaviorId::GoToBall,
                seen: self.seen.clone(),
            })),
            Trigger::Below(update) if self.hop == Hop::Status && update.report.status == Status::Active => {
                self.seen.fetch_add(1, Ordering::Relaxed);
            }
            _ => {}
        }
        Progress::Running
    }
}

/// Strategy that starts the receiver role and counts the behavior ids that reach it.
struct Top {
    hop: Hop,
    seen: Arc<AtomicU64>,
}

impl Scenario<Strategy> for Top {
    fn id(&self) -> StrategyId {
        StrategyId::Naive
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Strategy>) -> Progress {
        match trigger {
            Trigger::Started => ctx.roles().switch(Box::new(Receiver { hop: self.hop, seen: self.seen.clone() })),
            Trigger::Ids if self.hop == Hop::Id && ctx.ids().behavior.is_some() => {
                self.seen.fetch_add(1, Ordering::Relaxed);
            }
            _ => {}
        }
        Progress::Running
    }
}

/// Interim statuses a behavior reports per trigger: the trigger's own delivery is spread over
/// this many status hops.
const STATUS_BURST: u64 = 100;

/// Wall µs per iteration of `hop`, triggered by percept notifications (the best of three runs:
/// the machine may be busy with other work).
fn measure_chain(iterations: u64, hop: Hop) -> f64 {
    (0..3).map(|_| measure_chain_once(iterations, hop)).fold(f64::INFINITY, f64::min)
}

fn measure_chain_once(iterations: u64, hop: Hop) -> f64 {
    let system = crate::actor_system::real_time_system();
    system.block_on(async move {
        let log = EventLog::hash_only();
        let robot = robot(&log);
        let seen = Arc::new(AtomicU64::new(0));
        robot.operator().switch_strategy(Box::new(Top { hop, seen: seen.clone() }));
        // Let the stack start: strategy, role, behavior (its own start shows once).
        for _ in 0..100 {
            tokio::task::yield_now().await;
        }
        let base = seen.load(Ordering::Relaxed);
        let started = Instant::now();
        let triggers = if hop == Hop::Status { iterations.div_ceil(STATUS_BURST) } else { iterations };
        let per_trigger = if hop == Hop::Status { STATUS_BURST } else { 1 };
        for _ in 0..triggers {
            robot.world_changed(WorldChange::Percepts);
        }
        wait_for(&seen, base + triggers * per_trigger).await;
        started.elapsed().as_secs_f64() * 1e6 / (triggers * per_trigger) as f64
    })
}

fn measure_hops(iterations: u64, hop: Hop) -> f64 {
    match hop {
        // The trigger delivery is amortised over the burst.
        Hop::Status => measure_chain(iterations, Hop::Status),
        // One id change per trigger: subtract the trigger's delivery.
        _ => (measure_chain(iterations, hop) - measure_chain(iterations, Hop::Delivery)).max(0.0),
    }
}

struct Sink(u64);
impl Actor for Sink {
    type Context = Context<Self>;
}
#[derive(Message)]
#[rtype(result = "u64")]
struct Ping;
impl Handler<Ping> for Sink {
    type Result = u64;
    fn handle(&mut self, _: Ping, _: &mut Context<Self>) -> u64 {
        self.0 += 1;
        self.0
    }
}

fn measure_baseline(iterations: u64) -> f64 {
    let system = crate::actor_system::real_time_system();
    system.block_on(async move {
        let sink = Sink(0).start();
        let started = Instant::now();
        for _ in 0..iterations - 1 {
            sink.do_send(Ping);
        }
        let _ = sink.send(Ping).await;
        started.elapsed().as_secs_f64() * 1e6 / iterations as f64
    })
}
