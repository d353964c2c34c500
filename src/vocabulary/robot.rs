//! Who a robot is: its generation, its identity in the team, its team's colour and strategy.

use serde::{Deserialize, Serialize};

/// The two robot generations the software expresses by configuration (spec §1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(try_from = "u16", into = "u16")]
pub enum Generation {
    /// 18 servos, 80° camera at 8 fps, no localisation.
    Gen2008,
    /// 21 servos, ~180° camera at 12 fps, self-localisation.
    Gen2009,
    /// The 2009 body with the gyroscope the thesis plans (R-EXT-4): an IMU on the servo bus.
    /// Everything else plays as 2009.
    Gen2010,
}

impl Generation {
    /// The generation whose body, motions, walk and camera this one has: 2010 plays as 2009.
    pub fn body(self) -> Generation {
        match self {
            Generation::Gen2008 => Generation::Gen2008,
            Generation::Gen2009 | Generation::Gen2010 => Generation::Gen2009,
        }
    }
}

impl TryFrom<u16> for Generation {
    type Error = String;
    fn try_from(year: u16) -> Result<Self, String> {
        match year {
            2008 => Ok(Generation::Gen2008),
            2009 => Ok(Generation::Gen2009),
            2010 => Ok(Generation::Gen2010),
            other => Err(format!("generation {other} is not a known profile, expected 2008, 2009 or 2010")),
        }
    }
}

impl From<Generation> for u16 {
    fn from(g: Generation) -> u16 {
        match g {
            Generation::Gen2008 => 2008,
            Generation::Gen2009 => 2009,
            Generation::Gen2010 => 2010,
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
