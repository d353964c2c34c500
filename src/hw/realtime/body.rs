//! [`RealtimeBody`]: the motion engine on its own pinned thread, and the handle the Motion level
//! talks to.
//!
//! * commands go in through a bounded lock-free queue (rtrb): [`BodyPort::command`] never blocks;
//! * every cycle's [`CycleReport`] goes out through a triple buffer: [`RealtimeBody::state`]
//!   always sees the latest, the loop never waits for a reader;
//! * body events go out through a second rtrb queue, drained by an actix-side poller with
//!   [`RealtimeBody::drain_events`].
//!
//! The loop: wait for the absolute deadline (sleep, then spin the adaptive wake-up margin of
//! [`super::wake`]: `spin_us` plus how late the OS wakes the thread, within
//! `spin_budget_percent` of the period), take the
//! queued commands, run ONE engine cycle (one bus transaction: the sensor devices, the goals,
//! the servos), publish. It allocates nothing, takes no lock and sends no actix message.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::Duration;

use crate::hw::bus::emulated::EmulatedChain;
use crate::hw::bus::ServoBus;
use crate::hw::config::HardwareConfig;
use crate::hw::engine::{CycleReport, MotionEngine};
use crate::vocabulary::body::{BodyCommand, BodyEvent, BodyPort};

use super::thread::{current_core, prepare_current_thread, ThreadSetup};
use super::timing::{now_ns, LatenessRecord};
use super::wake::WakeMargin;

/// What the real-time thread drives: a servo bus with the body's sensor devices on it, and
/// (for an emulated chain run in real time) the servos' physics.
pub trait BodyHardware: Send + 'static {
    fn bus(&mut self) -> &mut dyn ServoBus;
    /// Called after each cycle with the cycle's period (emulated servos move on).
    fn advance(&mut self, _dt: Duration) {}
}

/// A real bus (the serial line); the sensor devices are on it.
pub struct BusHardware<B: ServoBus + Send + 'static>(pub B);

impl<B: ServoBus + Send + 'static> BodyHardware for BusHardware<B> {
    fn bus(&mut self) -> &mut dyn ServoBus {
        &mut self.0
    }
}

/// The emulated chain in real time (its sensor devices read what their hooks set).
pub struct EmulatedHardware {
    pub chain: EmulatedChain,
}

impl BodyHardware for EmulatedHardware {
    fn bus(&mut self) -> &mut dyn ServoBus {
        &mut self.chain
    }
    fn advance(&mut self, dt: Duration) {
        self.chain.step(dt);
    }
}

/// Counters of the loop, readable while it runs.
#[derive(Debug, Default)]
struct Counters {
    cycles: AtomicU64,
    max_lateness_ns: AtomicU64,
    overruns: AtomicU64,
    dropped_events: AtomicU64,
}

/// What the loop reports when it ends.
#[derive(Debug, Clone, Default)]
pub struct RealtimeStats {
    pub setup: ThreadSetup,
    pub cycles: u64,
    /// Deadlines missed by more than a whole period (the loop then re-anchors).
    pub overruns: u64,
    pub dropped_events: u64,
    /// Lateness against each deadline, µs (the first `record_lateness` cycles).
    pub lateness: LatenessRecord,
    /// CPU time spent spinning before deadlines, and the wall time of the loop (ns).
    pub spun_ns: u64,
    pub loop_ns: u64,
    /// The wake-up margin at the end (ns).
    pub final_margin_ns: u64,
    /// The core the thread ran on at the end, as the OS says (`sched_getcpu`).
    pub observed_core: Option<usize>,
}

/// How to run the loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RealtimeOptions {
    pub rate_hz: u32,
    pub core: i32,
    pub fifo_priority: i32,
    pub spin_us: u32,
    pub spin_budget_percent: f64,
    pub command_queue: usize,
    pub event_queue: usize,
    pub shutdown_timeout_s: f64,
    /// Lateness samples kept for [`RealtimeStats::lateness`].
    pub record_lateness: usize,
}

impl RealtimeOptions {
    /// From `[hardware]` / `[hardware.realtime]`.
    pub fn from_config(config: &HardwareConfig) -> Self {
        let rt = &config.realtime;
        RealtimeOptions {
            rate_hz: config.loop_rate_hz,
            core: rt.core,
            fifo_priority: rt.fifo_priority,
            spin_us: rt.spin_us,
            spin_budget_percent: rt.spin_budget_percent,
            command_queue: rt.command_queue as usize,
            event_queue: rt.event_queue as usize,
            shutdown_timeout_s: rt.shutdown_timeout_s,
            record_lateness: 0,
        }
    }
}

/// The handle on a body driven by the real-time thread.
pub struct RealtimeBody {
    commands: rtrb::Producer<BodyCommand>,
    events: rtrb::Consumer<BodyEvent>,
    state: triple_buffer::Output<CycleReport>,
    stop: Arc<AtomicBool>,
    counters: Arc<Counters>,
    thread: Option<JoinHandle<RealtimeStats>>,
    dropped_commands: u64,
}

impl RealtimeBody {
    /// Starts the real-time thread running `engine` on `hardware`.
    pub fn spawn<H: BodyHardware>(
        engine: MotionEngine,
        hardware: H,
        options: RealtimeOptions,
    ) -> std::io::Result<RealtimeBody> {
        let (commands, command_rx) = rtrb::RingBuffer::new(options.command_queue.max(1));
        let (event_tx, events) = rtrb::RingBuffer::new(options.event_queue.max(1));
        let (state_in, state) = triple_buffer::triple_buffer(engine.last_report());
        let stop = Arc::new(AtomicBool::new(false));
        let counters = Arc::new(Counters::default());
        let thread = {
            let stop = Arc::clone(&stop);
            let counters = Arc::clone(&counters);
            std::thread::Builder::new().name("csbp-realtime".into()).spawn(move || {
                let mut looped = Loop { engine, hardware, command_rx, event_tx, state_in, stop, counters, options };
                looped.run()
            })?
        };
        Ok(RealtimeBody { commands, events, state, stop, counters, thread: Some(thread), dropped_commands: 0 })
    }

    /// Hands every body event that arrived to `f`.
    pub fn drain_events(&mut self, mut f: impl FnMut(BodyEvent)) {
        while let Ok(event) = self.events.pop() {
            f(event);
        }
    }

    /// The latest cycle report.
    pub fn state(&mut self) -> &CycleReport {
        self.state.read()
    }

    /// Cycles run so far.
    pub fn cycles(&self) -> u64 {
        self.counters.cycles.load(Ordering::Relaxed)
    }

    /// The largest lateness so far, µs.
    pub fn max_lateness_us(&self) -> u64 {
        self.counters.max_lateness_ns.load(Ordering::Relaxed) / 1_000
    }

    /// Commands refused because the queue was full.
    pub fn dropped_commands(&self) -> u64 {
        self.dropped_commands
    }

    /// Stops the walk, lets it settle (bounded), ends the thread and returns its statistics.
    pub fn shutdown(mut self) -> RealtimeStats {
        self.finish()
    }

    fn finish(&mut self) -> RealtimeStats {
        self.stop.store(true, Ordering::Release);
        match self.thread.take().map(JoinHandle::join) {
            Some(Ok(stats)) => stats,
            Some(Err(_)) => {
                tracing::error!("real-time thread ended abnormally");
                RealtimeStats::default()
            }
            None => RealtimeStats::default(),
        }
    }
}

impl BodyPort for RealtimeBody {
    fn command(&mut self, command: BodyCommand) {
        if self.commands.push(command).is_err() {
            self.dropped_commands += 1;
            tracing::warn!(?command, dropped = self.dropped_commands, "real-time command queue full; command dropped");
        }
    }
}

impl Drop for RealtimeBody {
    fn drop(&mut self) {
        if self.thread.is_some() {
            let _stats = self.finish();
        }
    }
}

/// The real-time thread's state.
struct Loop<H: BodyHardware> {
    engine: MotionEngine,
    hardware: H,
    command_rx: rtrb::Consumer<BodyCommand>,
    event_tx: rtrb::Producer<BodyEvent>,
    state_in: triple_buffer::Input<CycleReport>,
    stop: Arc<AtomicBool>,
    counters: Arc<Counters>,
    options: RealtimeOptions,
}

impl<H: BodyHardware> Loop<H> {
    fn run(&mut self) -> RealtimeStats {
        let setup = prepare_current_thread(self.options.core, self.options.fifo_priority);
        let mut stats = RealtimeStats {
            setup,
            lateness: LatenessRecord::with_capacity(self.options.record_lateness),
            ..RealtimeStats::default()
        };
        let period_ns = 1_000_000_000 / u64::from(self.options.rate_hz.max(1));
        let dt = Duration::from_nanos(period_ns);
        let mut margin = WakeMargin::new(period_ns, self.options.spin_us, self.options.spin_budget_percent);
        let started = now_ns();
        let mut deadline = started + period_ns;
        let mut stopping_since: Option<u64> = None;
        loop {
            margin.wait(deadline);
            let lateness = now_ns().saturating_sub(deadline);
            stats.lateness.record(lateness);
            self.counters.max_lateness_ns.fetch_max(lateness, Ordering::Relaxed);
            while let Ok(command) = self.command_rx.pop() {
                self.engine.command(command);
            }
            if self.stop.load(Ordering::Acquire) {
                // Clean shutdown: stop the walk and let it settle, for a bounded time.
                let since = *stopping_since.get_or_insert_with(|| {
                    self.engine.command(BodyCommand::StopWalk);
                    deadline
                });
                let waited = deadline.saturating_sub(since) as f64 / 1e9;
                if !self.engine.is_walking() || waited >= self.options.shutdown_timeout_s {
                    break;
                }
            }
            let report = *self.engine.cycle(dt.as_secs_f64(), self.hardware.bus());
            self.hardware.advance(dt);
            for event in report.events.iter() {
                if self.event_tx.push(event).is_err() {
                    stats.dropped_events += 1;
                    self.counters.dropped_events.fetch_add(1, Ordering::Relaxed);
                }
            }
            self.state_in.write(report);
            stats.cycles += 1;
            self.counters.cycles.fetch_add(1, Ordering::Relaxed);
            deadline += period_ns;
            let now = now_ns();
            if now > deadline + period_ns {
                // More than a period behind: re-anchor instead of bursting to catch up.
                stats.overruns += 1;
                self.counters.overruns.fetch_add(1, Ordering::Relaxed);
                deadline = now + period_ns;
            }
        }
        stats.spun_ns = margin.spun_total_ns;
        stats.loop_ns = now_ns().saturating_sub(started);
        stats.final_margin_ns = margin.margin_ns();
        stats.observed_core = current_core();
        stats
    }
}
