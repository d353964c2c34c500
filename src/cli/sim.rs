//! `csbp sim`: one simulated match in virtual time, both teams in this process.

use std::path::PathBuf;

use crate::arena::setup::{self, MatchOptions};
use crate::arena::{play, summary};

#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// Home team file (team.toml; its robot<N>.toml files beside it).
    #[arg(long, default_value = setup::DEFAULT_HOME)]
    pub home: PathBuf,
    /// Away team file.
    #[arg(long, default_value = setup::DEFAULT_AWAY)]
    pub away: PathBuf,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Total match length in seconds (default: the configured two halves).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Fault to inject, e.g. `kill:home:2@120`, `loss:0.3@0`, `partition:home:1,2|3@300-320`.
    #[arg(long = "fault")]
    pub faults: Vec<String>,
    /// Extra simulation parameter files (over configs/sim/*.toml).
    #[arg(long = "sim-config")]
    pub sim_configs: Vec<PathBuf>,
    /// Write the event log here.
    #[arg(long)]
    pub log: Option<PathBuf>,
    /// Print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Watch the match in the live viewer (a web page on 127.0.0.1; prints `viewer: <url>`):
    /// the match runs at the page's pace and takes its operator commands.
    #[arg(long)]
    pub viewer: bool,
    /// The viewer's port on 127.0.0.1 (0: any free port).
    #[arg(long, default_value_t = 8700, requires = "viewer")]
    pub port: u16,
}

impl Default for Args {
    fn default() -> Self {
        Args {
            home: setup::DEFAULT_HOME.into(),
            away: setup::DEFAULT_AWAY.into(),
            seed: 1,
            duration: None,
            faults: Vec::new(),
            sim_configs: Vec::new(),
            log: None,
            json: false,
            viewer: false,
            port: 8700,
        }
    }
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let options = MatchOptions {
        seed: args.seed,
        duration_s: args.duration,
        faults: args.faults.clone(),
        sim_files: args.sim_configs.clone(),
        log_file: args.log.clone(),
    };
    let match_setup = setup::build(&args.home, &args.away, &options)?;
    let outcome = if args.viewer {
        crate::arena::live::play_with_viewer(&match_setup, args.port)?
    } else {
        play::play(&match_setup)?
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&summary::MatchJson::of(&outcome))?);
    } else {
        print!("{}", summary::text(&outcome));
    }
    Ok(())
}
