//! `csbp bench sim-world`: six walking bodies (3 v 3) through the real hardware layer, with
//! perception and the simulated network but no planning. Reports virtual seconds per wall
//! second, ticks per second and peak memory (VmHWM).

use std::time::Instant;

use crate::clock::Clock;
use crate::sim::config::SimConfig;
use crate::sim::headless::Headless;
use crate::vocabulary::robot::Generation;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Virtual seconds to simulate.
    #[arg(long, default_value_t = 300.0)]
    pub seconds: f64,
    /// Body cycle rate (Hz) instead of `physics.body_cycle_hz`.
    #[arg(long)]
    pub body_hz: Option<u32>,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

/// Peak resident memory of this process (kB), from /proc/self/status.
pub fn peak_memory_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let overrides = match args.body_hz {
        Some(hz) => format!("[physics]\nbody_cycle_hz = {hz}\n"),
        None => String::new(),
    };
    let config = SimConfig::with_overrides(&overrides)?;
    let hz = config.physics.body_cycle_hz;
    let mut headless = Headless::walking(config, args.seed, Generation::Gen2009, Clock::start())
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let started = Instant::now();
    headless.run_for(args.seconds);
    let wall = started.elapsed().as_secs_f64();
    let result = headless.world.result();
    let speed = result.sim_seconds / wall;
    let ticks_per_second = result.ticks as f64 / wall;
    let body_cycle_us = wall * 1e6 / (result.ticks as f64 * headless.world.robots.len() as f64);
    let peak = peak_memory_kb();
    if args.json {
        let json = serde_json::json!({
            "benchmark": "sim-world",
            "robots": headless.world.robots.len(),
            "body_cycle_hz": hz,
            "virtual_seconds": result.sim_seconds,
            "wall_seconds": wall,
            "virtual_seconds_per_wall_second": speed,
            "ticks_per_second": ticks_per_second,
            "wall_us_per_robot_tick": body_cycle_us,
            "packets_delivered": result.network.delivered,
            "peak_memory_kb": peak,
            "log_hash": result.log_hash,
            "baseline": "real time = 1.0; the full-stack match must run >= 300x (bench match)",
        });
        println!("{json}");
    } else {
        println!(
            "sim-world: {:.0} virtual s in {wall:.3} wall s = {speed:.0}x real time; {ticks_per_second:.0} ticks/s; \
             {body_cycle_us:.2} us per robot tick at {hz} Hz; peak memory {} kB (baseline: real time = 1x)",
            result.sim_seconds,
            peak.map_or("?".to_string(), |p| p.to_string())
        );
    }
    Ok(())
}
