//! Building a [`MatchSetup`] from the command line's files and options.

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::Context as _;

use super::play::MatchSetup;
use crate::assembly::robot_config::{load_team, TeamConfig};
use crate::sim::config::SimConfig;
use crate::sim::faults::FaultSpec;
use crate::sim::perception_mode::PerceptionMode;
use crate::vocabulary::robot::TeamColour;

/// The default home team of the main job.
pub const DEFAULT_HOME: &str = "configs/two_wings/team.toml";
/// The default away team of the main job.
pub const DEFAULT_AWAY: &str = "configs/wing_supporter/team.toml";

/// A configuration path as given, or, when it is relative and not found, the asset
/// directory's copy; a path found in neither is read from the files built into the binary
/// (see [`crate::assets`]), so `csbp` finds the shipped `configs/` when started elsewhere.
pub fn resolve(path: &Path) -> PathBuf {
    crate::assets::resolve(path)
}

/// Loads both teams; an away team with the home team's colour plays in the other colour.
pub fn teams(home: &Path, away: &Path) -> anyhow::Result<(TeamConfig, TeamConfig)> {
    let home = load_team(&resolve(home))?;
    let mut away = load_team(&resolve(away))?;
    anyhow::ensure!(
        home.team().number != away.team().number,
        "{} and {}: both teams have GameController number {}; give one another `team.number`",
        home.team_file.display(),
        away.team_file.display(),
        home.team().number
    );
    if home.team().colour == away.team().colour {
        let other = match home.team().colour {
            TeamColour::Blue => TeamColour::Red,
            TeamColour::Red => TeamColour::Blue,
        };
        tracing::info!(team = %away.team().name, "away team plays in the other colour");
        away.section.colour = other;
        for robot in &mut away.robots {
            robot.team.colour = other;
        }
    }
    Ok((home, away))
}

/// Options that shape a match.
#[derive(Debug, Clone, Default)]
pub struct MatchOptions {
    pub seed: u64,
    /// Total match length in seconds (two halves of half this); None: the configured halves.
    pub duration_s: Option<f64>,
    pub faults: Vec<String>,
    pub sim_files: Vec<PathBuf>,
    pub log_file: Option<PathBuf>,
    /// `--perception`: overrides `perception.mode` of the simulation files.
    pub perception: Option<PerceptionMode>,
}

pub fn build(home: &Path, away: &Path, options: &MatchOptions) -> anyhow::Result<MatchSetup> {
    let (home, away) = teams(home, away)?;
    let files: Vec<PathBuf> = options.sim_files.iter().map(|f| resolve(f)).collect();
    let file_refs: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    let mut sim = SimConfig::load(&file_refs)?;
    if let Some(duration) = options.duration_s {
        anyhow::ensure!(duration.is_finite() && duration >= 10.0, "--duration {duration}: at least 10 seconds");
        sim.referee.half_duration_s = duration / 2.0;
    }
    if let Some(mode) = options.perception {
        sim.perception.mode = mode;
    }
    let faults = options
        .faults
        .iter()
        .map(|spec| FaultSpec::parse(spec).map_err(|e| anyhow::anyhow!("--fault {spec}: {e}")))
        .collect::<anyhow::Result<Vec<_>>>()?;
    if let Some(log) = &options.log_file {
        if let Some(dir) = log.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create the folder", dir.display()))?;
        }
    }
    Ok(MatchSetup {
        home,
        away,
        sim,
        seed: options.seed,
        faults,
        limit: None::<Duration>,
        log_file: options.log_file.clone(),
        keep_events: false,
        vision_file: None,
    })
}
