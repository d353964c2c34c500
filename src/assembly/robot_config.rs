//! A robot's whole configuration: `[robot]`, `[team]` and every subsystem's section, loaded from
//! the three layers (defaults, team file, robot file) and validated section by section.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::actors::captain::CaptainParams;
use crate::actors::params::PlanningParams;
use crate::actors::playability::PlayabilityParams;
use crate::config::{default_layers, ConfigError, Layers, Validate, Validation};
use crate::hw::camera::CameraConfig;
use crate::hw::config::HardwareConfig;
use crate::localisation::LocalisationParams;
use crate::net::config::NetworkConfig;
use crate::vocabulary::robot::{Generation, RobotIdentity, StrategyChoice, TeamColour};

/// `[robot]` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSection {
    pub number: u8,
    pub generation: Generation,
    pub goal_keeper: bool,
}

/// `[team]` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TeamSection {
    pub name: String,
    /// GameController team number.
    pub number: u8,
    pub colour: TeamColour,
    pub strategy: StrategyChoice,
    /// Keep one robot as goalkeeper in its own subtree of the strategy (R-STR-8).
    pub goalkeeper_subtree: bool,
    /// Captain mode (R-EXT-1): the lowest alive robot id computes everybody's roles.
    pub captain: bool,
    /// Robot numbers of the team; robot N is configured in `robot<N>.toml` beside the team file.
    pub robots: Vec<u8>,
}

/// A robot's whole configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotConfig {
    pub robot: RobotSection,
    pub team: TeamSection,
    pub planning: PlanningParams,
    pub hardware: HardwareConfig,
    pub network: NetworkConfig,
    /// R-EXT-1: captain election and assignment (used when `team.captain` is on).
    pub captain: CaptainParams,
    /// R-EXT-2: when a role judges its robot unable to play.
    pub playability: PlayabilityParams,
    /// The camera (device, resolution, rate, exposure, white balance).
    pub camera: CameraConfig,
    /// Self-localisation (2009 profile).
    pub localisation: LocalisationParams,
}

impl RobotConfig {
    pub fn identity(&self) -> RobotIdentity {
        RobotIdentity {
            number: self.robot.number,
            team_number: self.team.number,
            generation: self.robot.generation,
            goal_keeper: self.robot.goal_keeper,
        }
    }
}

/// Loads `robot_file` over its directory's `team.toml` over the defaults.
pub fn load_robot(robot_file: &Path) -> Result<RobotConfig, ConfigError> {
    let team_file = robot_file.parent().unwrap_or(Path::new(".")).join("team.toml");
    let mut layers = default_layers()?;
    layers.add_file(&team_file)?;
    layers.add_file(robot_file)?;
    from_layers(&layers)
}

/// Deserialises and validates a merged configuration.
pub fn from_layers(layers: &Layers) -> Result<RobotConfig, ConfigError> {
    let config: RobotConfig = layers.section("")?;
    let mut v = Validation::default();
    v.range("number", config.robot.number, 1, 11);
    layers.check("robot", v)?;
    let mut v = Validation::default();
    v.rule("robots", !config.team.robots.is_empty(), "at least one robot number");
    v.rule("robots", config.team.robots.iter().all(|n| (1..=11).contains(n)), "robot numbers in 1 ..= 11");
    v.rule("robots", config.team.robots.contains(&config.robot.number), "a list that contains this robot's number");
    layers.check("team", v)?;
    let mut v = Validation::default();
    config.planning.validate(&mut v);
    layers.check("planning", v)?;
    let mut v = Validation::default();
    config.hardware.validate(&mut v);
    layers.check("hardware", v)?;
    if let Err(message) = super::robot_offsets::robot_offsets(&config) {
        let key = super::robot_offsets::OFFSETS_KEY;
        return Err(ConfigError::Invalid { file: layers.file_of(key), key: key.to_string(), message });
    }
    let mut v = Validation::default();
    config.network.validate(&mut v);
    layers.check("network", v)?;
    let mut v = Validation::default();
    config.captain.validate(&mut v);
    layers.check("captain", v)?;
    let mut v = Validation::default();
    config.playability.validate(&mut v);
    layers.check("playability", v)?;
    let mut v = Validation::default();
    config.camera.validate(&mut v);
    layers.check("camera", v)?;
    let mut v = Validation::default();
    config.localisation.validate(&mut v);
    layers.check("localisation", v)?;
    Ok(config)
}

/// A team: its robots' configurations, loaded from `team.toml` and the `robot<N>.toml` files
/// beside it.
#[derive(Debug, Clone)]
pub struct TeamConfig {
    pub team_file: PathBuf,
    /// The `[team]` section as the team file (over the defaults) gives it.
    pub section: TeamSection,
    pub robots: Vec<RobotConfig>,
}

impl TeamConfig {
    pub fn team(&self) -> &TeamSection {
        &self.section
    }
}

/// Loads a team from its `team.toml`.
pub fn load_team(team_file: &Path) -> Result<TeamConfig, ConfigError> {
    let mut base = default_layers()?;
    base.add_file(team_file)?;
    let team: TeamSection = base.section("team")?;
    let dir = team_file.parent().unwrap_or(Path::new("."));
    let mut robots = Vec::new();
    for number in team.robots.iter() {
        let mut layers = base.clone();
        layers.add_file(&dir.join(format!("robot{number}.toml")))?;
        robots.push(from_layers(&layers)?);
    }
    if robots.is_empty() {
        return Err(ConfigError::Invalid {
            file: team_file.to_path_buf(),
            key: "team.robots".into(),
            message: "at least one robot number".into(),
        });
    }
    Ok(TeamConfig { team_file: team_file.to_path_buf(), section: team, robots })
}
