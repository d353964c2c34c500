//! The command-line arguments that pick a simulated match, shared by `csbp sim`, `csbp tournament`
//! and `csbp bench match`.

use std::path::PathBuf;

use super::play::MatchSetup;
use super::setup::{self, MatchOptions};
use crate::sim::perception_mode::PerceptionMode;

#[derive(Debug, Clone, clap::Args)]
pub struct MatchArgs {
    /// Home team file (team.toml; its robot<N>.toml files beside it).
    #[arg(long, default_value = setup::DEFAULT_HOME)]
    pub home: PathBuf,
    /// Away team file.
    #[arg(long, default_value = setup::DEFAULT_AWAY)]
    pub away: PathBuf,
    /// The match seed (in a tournament: of the first game; game k plays with seed + k).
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
    /// How the robots perceive: `model` (analytic percepts) or `rendered` (each robot's vision
    /// on rendered camera frames). Default: `perception.mode` of the simulation files (model).
    #[arg(long)]
    pub perception: Option<PerceptionMode>,
}

impl Default for MatchArgs {
    fn default() -> Self {
        MatchArgs {
            home: setup::DEFAULT_HOME.into(),
            away: setup::DEFAULT_AWAY.into(),
            seed: 1,
            duration: None,
            faults: Vec::new(),
            sim_configs: Vec::new(),
            perception: None,
        }
    }
}

impl MatchArgs {
    /// Load both teams and the simulation parameters; `log_file` receives the event log.
    pub fn build(&self, log_file: Option<PathBuf>) -> anyhow::Result<MatchSetup> {
        let options = MatchOptions {
            seed: self.seed,
            duration_s: self.duration,
            faults: self.faults.clone(),
            sim_files: self.sim_configs.clone(),
            log_file,
            perception: self.perception,
        };
        setup::build(&self.home, &self.away, &options)
    }
}
