//! Configuration: TOML files in `configs/`, validated when loaded.
//!
//! A robot's configuration is three layers merged key by key, later over earlier:
//!
//! 1. the defaults shipped in `configs/defaults/*.toml` (compiled into the binary, so every
//!    tunable has a named, documented value);
//! 2. the team file `configs/<team>/team.toml`;
//! 3. the robot file `configs/<team>/robot<N>.toml`.
//!
//! Unknown keys are rejected, not ignored. Every error names the file, the key and what was
//! expected (see [`ConfigError`]).

pub mod error;
pub mod layers;

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

pub use error::{ConfigError, Validation};
pub use layers::Layers;

use crate::actors::captain::CaptainParams;
use crate::actors::params::PlanningParams;
use crate::actors::playability::PlayabilityParams;
use crate::hw::config::HardwareConfig;
use crate::net::config::NetworkConfig;

/// The two robot generations the software expresses by configuration (spec §1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(try_from = "u16", into = "u16")]
pub enum Generation {
    /// 18 servos, 80° camera at 8 fps, no localisation.
    Gen2008,
    /// 21 servos, ~180° camera at 12 fps, self-localisation.
    Gen2009,
}

impl TryFrom<u16> for Generation {
    type Error = String;
    fn try_from(year: u16) -> Result<Self, String> {
        match year {
            2008 => Ok(Generation::Gen2008),
            2009 => Ok(Generation::Gen2009),
            other => Err(format!("generation {other} is not a known profile, expected 2008 or 2009")),
        }
    }
}

impl From<Generation> for u16 {
    fn from(g: Generation) -> u16 {
        match g {
            Generation::Gen2008 => 2008,
            Generation::Gen2009 => 2009,
        }
    }
}

/// Who a robot is: what every level may know about itself.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct RobotIdentity {
    /// Robot number within the team, 1..=11 (the GameController's player number).
    pub number: u8,
    /// The GameController team number.
    pub team_number: u8,
    pub generation: Generation,
    /// Marked as goalkeeper before kick-off (R-ROLE-4).
    pub goal_keeper: bool,
}

/// `[robot]` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSection {
    pub number: u8,
    pub generation: Generation,
    pub goal_keeper: bool,
}

/// The strategies a team can play, and the baselines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StrategyChoice {
    StrikerTwoWings,
    StrikerWingSupporter,
    /// Baseline: everybody chases the ball and kicks towards the goal; no roles, no packets.
    Naive,
    /// Baseline: robots hold defensive spots and kick when the ball comes close.
    Static,
    /// R-STR-9: the offensive ↔ defensive variant (seed §3.2.4).
    OffensiveDefensive,
    /// The reference opponent: roles by estimated time to reach the ball (not the thesis).
    TimeToBall,
}

/// Field-player colour, as the GameController numbers it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TeamColour {
    Blue,
    Red,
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

/// The defaults compiled into the binary, with the path they are known by in errors.
pub const DEFAULTS: [(&str, &str); 4] = [
    ("configs/defaults/planning.toml", include_str!("../../configs/defaults/planning.toml")),
    ("configs/defaults/hardware.toml", include_str!("../../configs/defaults/hardware.toml")),
    ("configs/defaults/network.toml", include_str!("../../configs/defaults/network.toml")),
    ("configs/defaults/captain.toml", include_str!("../../configs/defaults/captain.toml")),
];

/// The defaults layer alone.
pub fn default_layers() -> Result<Layers, ConfigError> {
    let mut layers = Layers::new();
    for (name, text) in DEFAULTS {
        layers.add_text(Path::new(name), text)?;
        // The asset directory's `defaults/<file>` is merged over the built-in one.
        if let Some(file) = crate::assets::in_asset_directory(Path::new(name)) {
            layers.add_file(&file)?;
        }
    }
    Ok(layers)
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
    let mut v = Validation::default();
    config.network.validate(&mut v);
    layers.check("network", v)?;
    let mut v = Validation::default();
    config.captain.validate(&mut v);
    layers.check("captain", v)?;
    let mut v = Validation::default();
    config.playability.validate(&mut v);
    layers.check("playability", v)?;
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
