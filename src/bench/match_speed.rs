//! `csbp bench match`: a full 20-minute 3v3 match on the full stack for both teams.
//! Baseline: real time (1 virtual second per wall second); requirement ≥ 300×.

use serde::Serialize;

use crate::simulated_match::match_args::MatchArgs;
use crate::simulated_match::play;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[arg(long)]
    pub json: bool,
    /// The match played (default: the main job's teams, seed 1, the configured halves).
    #[command(flatten)]
    pub game: MatchArgs,
}

#[derive(Debug, Serialize)]
pub struct MatchBench {
    pub sim_seconds: f64,
    pub wall_seconds: f64,
    pub virtual_per_wall: f64,
    /// The baseline: real time.
    pub baseline_virtual_per_wall: f64,
    pub requirement_virtual_per_wall: f64,
    pub peak_memory_mib: f64,
    pub events: u64,
    pub score: (u8, u8),
}

/// Peak resident memory of this process (VmHWM), MiB.
pub fn peak_memory_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1).and_then(|kb| kb.parse::<f64>().ok()))
        })
        .map_or(0.0, |kb| kb / 1024.0)
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let match_setup = args.game.build(None)?;
    let outcome = play::play(&match_setup)?;
    let result = MatchBench {
        sim_seconds: outcome.result.sim_seconds,
        wall_seconds: outcome.wall_seconds,
        virtual_per_wall: outcome.result.sim_seconds / outcome.wall_seconds.max(1e-9),
        baseline_virtual_per_wall: 1.0,
        requirement_virtual_per_wall: 300.0,
        peak_memory_mib: peak_memory_mib(),
        events: outcome.result.log_events,
        score: outcome.result.score,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&result)?);
    } else {
        println!(
            "{:.0} virtual s in {:.2} wall s = {:.0}x real time (requirement 300x), peak memory {:.0} MiB",
            result.sim_seconds, result.wall_seconds, result.virtual_per_wall, result.peak_memory_mib
        );
    }
    Ok(())
}
