//! `csbp bench rt`: lateness of the real-time loop against its deadlines.
//!
//! At 100 Hz and at 200 Hz, idle and with two background threads spinning, for `--seconds`
//! each, in one run:
//! * the **floor**: a bare loop on the same core with the same policy and the same sleep and
//!   spin (the adaptive wake-up margin of [`crate::hw::realtime::wake`]) and no work — the best
//!   this machine allows; the same bare loop with the fixed `spin_us` margin, for comparison;
//! * the pinned SCHED_FIFO loop of [`crate::hw::realtime`] (one engine cycle of a walking 2009
//!   robot on the emulated chain per tick), and its p99 over the floor's;
//! * as the other baseline, a tokio interval on an ordinary thread doing the same work.
//!
//! Lateness = time from the deadline to the start of the cycle. The CPU time the loops spend
//! spinning is reported as a share of their wall time.
//!
//! The four loops of one rate and load take turns: each run is cut into [`SLICES`] slices,
//! the loops run one slice each in an order that rotates from slice to slice, and each loop's
//! slices are pooled. A virtual machine's own bursts of lateness (its host busy for a second or
//! two) then fall on all four alike instead of on whichever loop happened to run then, which
//! made the real-time / floor ratio of one run swing from 1 to 245 between two runs.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use serde::Serialize;

use crate::config::default_layers;
use crate::hw::bus::emulated::EmulatedChain;
use crate::hw::config::HardwareConfig;
use crate::hw::engine::MotionEngine;
use crate::hw::motion::{BodyLayout, MotionLibrary};
use crate::hw::realtime::thread::prepare_current_thread;
use crate::hw::realtime::timing::{now_ns, LatenessRecord};
use crate::hw::realtime::wake::WakeMargin;
use crate::hw::realtime::{EmulatedHardware, RealtimeBody, RealtimeOptions};
use crate::hw::servo::profile::BodyProfile;
use crate::vocabulary::body::{BodyCommand, BodyPort, StaticMotion, WalkRequest};
use crate::vocabulary::robot::Generation;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Seconds of each loop's run (2 rates × idle/load × 4 loops: the floor, the fixed-spin
    /// floor, the real-time loop and the tokio interval, taking turns in slices).
    #[arg(long, default_value_t = 5.0)]
    pub seconds: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct Lateness {
    pub cycles: u64,
    pub p50_us: u32,
    pub p99_us: u32,
    pub max_us: u32,
}

/// A loop's lateness and what its spinning cost.
#[derive(Debug, Clone, Serialize)]
pub struct SpinningLoop {
    pub lateness: Lateness,
    /// CPU time spent spinning / wall time of the loop, percent.
    pub spin_cpu_percent: f64,
    /// The wake-up margin at the end of the run, µs.
    pub final_margin_us: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct Run {
    pub rate_hz: u32,
    /// "idle" or "two spinning threads".
    pub load: &'static str,
    /// The bare loop (no work), same core, policy, sleep and adaptive spin: the machine's floor.
    pub floor: SpinningLoop,
    /// The bare loop with the fixed `spin_us` margin (no learning).
    pub floor_fixed_spin: SpinningLoop,
    pub realtime: SpinningLoop,
    /// real-time p99 / floor p99 (each counted as at least 1 µs); target ≤ 1.2.
    pub p99_ratio_realtime_over_floor: f64,
    /// Baseline: tokio interval, same work.
    pub tokio_interval: Lateness,
    /// tokio p99 / real-time p99 (real-time p99 counted as at least 1 µs).
    pub p99_ratio_tokio_over_realtime: f64,
}

#[derive(Debug, Serialize)]
pub struct RtBench {
    pub seconds_per_run: f64,
    pub realtime_thread_pinned_core: Option<usize>,
    pub realtime_thread_fifo: bool,
    pub realtime_thread_memory_locked: bool,
    pub spin_us: u32,
    pub spin_budget_percent: f64,
    /// The largest real-time / floor p99 ratio of the runs.
    pub worst_p99_ratio_realtime_over_floor: f64,
    pub runs: Vec<Run>,
    pub target_p99_under_load_us: u32,
    pub worst_realtime_p99_under_load_us: u32,
    pub meets_target: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(args.seconds > 0.0 && args.seconds.is_finite(), "--seconds must be positive");
    let result = measure(args.seconds)?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&result)?);
    } else {
        println!(
            "real-time thread: core {:?}, SCHED_FIFO {}, memory locked {}; spin {} µs + learned, budget {} % of the period",
            result.realtime_thread_pinned_core,
            result.realtime_thread_fifo,
            result.realtime_thread_memory_locked,
            result.spin_us,
            result.spin_budget_percent
        );
        println!(
            "rate  load                  floor p50/p99 (spin %)  fixed-spin floor p99  real-time p50/p99/max (spin %)  \
             rt/floor p99  tokio p50/p99/max  tokio/rt p99"
        );
        for r in &result.runs {
            println!(
                "{:>3}   {:<21} {:>5} {:>5} ({:>4.1})     {:>8}              {:>5} {:>5} {:>6} ({:>4.1})         {:>6.2}       \
                 {:>5} {:>5} {:>6}   {:>8.1}",
                r.rate_hz,
                r.load,
                r.floor.lateness.p50_us,
                r.floor.lateness.p99_us,
                r.floor.spin_cpu_percent,
                r.floor_fixed_spin.lateness.p99_us,
                r.realtime.lateness.p50_us,
                r.realtime.lateness.p99_us,
                r.realtime.lateness.max_us,
                r.realtime.spin_cpu_percent,
                r.p99_ratio_realtime_over_floor,
                r.tokio_interval.p50_us,
                r.tokio_interval.p99_us,
                r.tokio_interval.max_us,
                r.p99_ratio_tokio_over_realtime
            );
        }
        println!(
            "baseline: the floor (bare loop, same core, policy, sleep and spin); worst real-time / floor p99 {:.2} \
             (target ≤ 1.2)",
            result.worst_p99_ratio_realtime_over_floor
        );
        println!(
            "target p99 under load ≤ {} µs: worst {} µs ({})",
            result.target_p99_under_load_us,
            result.worst_realtime_p99_under_load_us,
            if result.meets_target { "met" } else { "missed" }
        );
    }
    Ok(())
}

/// A walking 2009 robot on an emulated chain.
fn walking_engine(hardware: &HardwareConfig) -> anyhow::Result<(MotionEngine, EmulatedChain)> {
    let profile = BodyProfile::shipped(Generation::Gen2009)?;
    let layout = BodyLayout::from_profile(&profile);
    let library = MotionLibrary::shipped(&layout)?;
    let engine = MotionEngine::new(&profile, hardware, library, None)?;
    let mut chain = EmulatedChain::for_body(&profile);
    chain.set_feet_standing(14.0);
    Ok((engine, chain))
}

const WALK: WalkRequest = WalkRequest { forward: 0.1, sideways: 0.02, rotation: 0.1, inertia: 0.2 };

fn summary(record: &LatenessRecord) -> Lateness {
    let (p50_us, p99_us, max_us) = record.percentiles();
    Lateness { cycles: record.count, p50_us, p99_us, max_us }
}

/// Two threads spinning until the flag drops.
fn spinners(stop: &Arc<AtomicBool>) -> Vec<std::thread::JoinHandle<u64>> {
    (0..2)
        .map(|_| {
            let stop = Arc::clone(stop);
            std::thread::spawn(move || {
                let mut counter = 0u64;
                while !stop.load(Ordering::Relaxed) {
                    counter = std::hint::black_box(counter.wrapping_add(1));
                }
                counter
            })
        })
        .collect()
}

/// Slices each loop's run is cut into (see the module's text).
pub const SLICES: usize = 5;

/// One loop's slices pooled: lateness samples, time spun, time looped, the last margin.
#[derive(Debug, Default)]
struct Pooled {
    lateness: LatenessRecord,
    spun_ns: u64,
    loop_ns: u64,
    margin_ns: u64,
}

impl Pooled {
    fn add(&mut self, slice: Pooled) {
        self.lateness.absorb(&slice.lateness);
        self.spun_ns += slice.spun_ns;
        self.loop_ns += slice.loop_ns;
        self.margin_ns = slice.margin_ns;
    }

    fn spinning(&self) -> SpinningLoop {
        SpinningLoop {
            lateness: summary(&self.lateness),
            spin_cpu_percent: 100.0 * self.spun_ns as f64 / self.loop_ns.max(1) as f64,
            final_margin_us: self.margin_ns as f64 / 1e3,
        }
    }
}

/// The four loops compared in one run, in the order of [`Run`]'s fields.
#[derive(Debug, Clone, Copy)]
enum Contender {
    Floor,
    FloorFixedSpin,
    Realtime,
    Tokio,
}

const CONTENDERS: [Contender; 4] = [Contender::Floor, Contender::FloorFixedSpin, Contender::Realtime, Contender::Tokio];

fn measure(seconds: f64) -> anyhow::Result<RtBench> {
    let hardware: HardwareConfig = default_layers()?.section("hardware")?;
    let mut runs = Vec::new();
    let mut setup = None;
    let slice_seconds = seconds / SLICES as f64;
    for rate_hz in [100u32, 200] {
        for loaded in [false, true] {
            let stop = Arc::new(AtomicBool::new(false));
            let load = if loaded { spinners(&stop) } else { Vec::new() };
            let mut options = RealtimeOptions::from_config(&hardware);
            options.rate_hz = rate_hz;
            let mut pooled: [Pooled; 4] = Default::default();
            for slice in 0..SLICES {
                for turn in 0..CONTENDERS.len() {
                    let index = (slice + turn) % CONTENDERS.len();
                    let Some(&contender) = CONTENDERS.get(index) else {
                        continue;
                    };
                    let measured = match contender {
                        Contender::Floor => floor_run(&options, slice_seconds, true)?,
                        Contender::FloorFixedSpin => floor_run(&options, slice_seconds, false)?,
                        Contender::Realtime => {
                            let (measured, thread_setup) = realtime_run(&hardware, rate_hz, slice_seconds)?;
                            setup = Some(thread_setup);
                            measured
                        }
                        Contender::Tokio => tokio_run(&hardware, rate_hz, slice_seconds)?,
                    };
                    if let Some(pool) = pooled.get_mut(index) {
                        pool.add(measured);
                    }
                }
            }
            stop.store(true, Ordering::Relaxed);
            for spinner in load {
                let _spun = spinner.join();
            }
            let [floor, floor_fixed_spin, realtime, tokio_interval] = pooled.map(|pool| pool.spinning());
            let tokio_interval = tokio_interval.lateness;
            let ratio = f64::from(tokio_interval.p99_us) / f64::from(realtime.lateness.p99_us.max(1));
            let over_floor = f64::from(realtime.lateness.p99_us.max(1)) / f64::from(floor.lateness.p99_us.max(1));
            runs.push(Run {
                rate_hz,
                load: if loaded { "two spinning threads" } else { "idle" },
                floor,
                floor_fixed_spin,
                realtime,
                p99_ratio_realtime_over_floor: over_floor,
                tokio_interval,
                p99_ratio_tokio_over_realtime: ratio,
            });
        }
    }
    let worst = runs.iter().filter(|r| r.load != "idle").map(|r| r.realtime.lateness.p99_us).max().unwrap_or(0);
    let worst_ratio = runs.iter().map(|r| r.p99_ratio_realtime_over_floor).fold(0.0, f64::max);
    let setup = setup.unwrap_or_default();
    Ok(RtBench {
        seconds_per_run: seconds,
        realtime_thread_pinned_core: setup.core,
        realtime_thread_fifo: setup.fifo,
        realtime_thread_memory_locked: setup.memory_locked,
        spin_us: hardware.realtime.spin_us,
        spin_budget_percent: hardware.realtime.spin_budget_percent,
        worst_p99_ratio_realtime_over_floor: worst_ratio,
        runs,
        target_p99_under_load_us: 50,
        worst_realtime_p99_under_load_us: worst,
        meets_target: worst <= 50,
    })
}

/// The bare loop: the real-time thread's setup, sleep and spin, and nothing else. `adaptive`
/// false: the margin stays at `spin_us` (a budget of exactly that).
fn floor_run(options: &RealtimeOptions, seconds: f64, adaptive: bool) -> anyhow::Result<Pooled> {
    let options = *options;
    let period_ns = 1_000_000_000 / u64::from(options.rate_hz.max(1));
    let cycles = (seconds * f64::from(options.rate_hz)) as usize;
    let thread = std::thread::Builder::new().name("csbp-rt-floor".into()).spawn(move || {
        let _setup = prepare_current_thread(options.core, options.fifo_priority);
        let budget = if adaptive {
            options.spin_budget_percent
        } else {
            // The fixed margin as a share of the period: the margin can never grow.
            (f64::from(options.spin_us) * 1e3 / period_ns as f64 * 100.0).min(100.0)
        };
        let mut margin = WakeMargin::new(period_ns, options.spin_us, budget);
        let mut record = LatenessRecord::with_capacity(cycles + 1);
        let started = now_ns();
        let mut deadline = started + period_ns;
        for _ in 0..cycles {
            margin.wait(deadline);
            record.record(now_ns().saturating_sub(deadline));
            deadline += period_ns;
            let now = now_ns();
            if now > deadline + period_ns {
                deadline = now + period_ns;
            }
        }
        Pooled {
            lateness: record,
            spun_ns: margin.spun_total_ns,
            loop_ns: now_ns().saturating_sub(started),
            margin_ns: margin.margin_ns(),
        }
    })?;
    thread.join().map_err(|_| anyhow::anyhow!("the floor loop thread panicked"))
}

fn realtime_run(
    hardware: &HardwareConfig,
    rate_hz: u32,
    seconds: f64,
) -> anyhow::Result<(Pooled, crate::hw::realtime::thread::ThreadSetup)> {
    let (engine, chain) = walking_engine(hardware)?;
    let mut options = RealtimeOptions::from_config(hardware);
    options.rate_hz = rate_hz;
    options.record_lateness = (seconds * f64::from(rate_hz)) as usize + 1_000;
    options.shutdown_timeout_s = 0.0;
    let mut body = RealtimeBody::spawn(engine, EmulatedHardware { chain }, options)?;
    body.command(BodyCommand::PlayStatic(StaticMotion::Idle));
    body.command(BodyCommand::Walk(WALK));
    std::thread::sleep(Duration::from_secs_f64(seconds));
    let stats = body.shutdown();
    let measured = Pooled {
        lateness: stats.lateness,
        spun_ns: stats.spun_ns,
        loop_ns: stats.loop_ns,
        margin_ns: stats.final_margin_ns,
    };
    Ok((measured, stats.setup))
}

/// The tokio interval doing the same work (it does not spin).
fn tokio_run(hardware: &HardwareConfig, rate_hz: u32, seconds: f64) -> anyhow::Result<Pooled> {
    let (mut engine, mut chain) = walking_engine(hardware)?;
    let period = Duration::from_nanos(1_000_000_000 / u64::from(rate_hz));
    let cycles = (seconds * f64::from(rate_hz)) as u64;
    let runtime = tokio::runtime::Builder::new_current_thread().enable_time().build()?;
    let mut record = LatenessRecord::with_capacity(cycles as usize + 1);
    engine.command(BodyCommand::PlayStatic(StaticMotion::Idle));
    engine.command(BodyCommand::Walk(WALK));
    runtime.block_on(async {
        let start = tokio::time::Instant::now() + period;
        let mut interval = tokio::time::interval_at(start, period);
        for _ in 0..cycles {
            let deadline = interval.tick().await;
            let lateness = tokio::time::Instant::now().saturating_duration_since(deadline);
            record.record(lateness.as_nanos() as u64);
            let _report = engine.cycle(period.as_secs_f64(), &mut chain);
            chain.step(period);
        }
    });
    Ok(Pooled { lateness: record, ..Pooled::default() })
}
