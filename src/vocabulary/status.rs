//! Statuses: what the status path (R-ARCH-6, R-EXT-2) carries up one level.

use serde::{Deserialize, Serialize};

use super::ids::{Level, ScenarioId};

/// The basic statuses of a scenario and of a level.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Status {
    /// A scenario is running (set as soon as it starts).
    Active,
    Success,
    Failure,
    /// The robot fell; passed up from Motion through Behavior to Role.
    Fallen,
}

impl Status {
    pub fn is_terminal(self) -> bool {
        self != Status::Active
    }
}

/// Scenario-specific detail that travels with a status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum Detail {
    #[default]
    None,
    BallLost,
    BallTooFar,
    ObstacleAhead,
    Disoriented,
    Kicked,
    TargetReached,
    Interrupted,
    /// R-EXT-2: the role judges its robot unable to play.
    Unplayable(Unplayability),
    /// R-EXT-2: the condition that made the robot unplayable has cleared.
    PlayableAgain,
    /// R-EXT-2: one stand-up attempt failed and the robot is still down. StandUp reports it
    /// with status Active and carries on (it ends only with Success, R-BEH-3); the role counts
    /// the failed attempts in a row.
    StandUpFailed,
}

/// Why a role judges its robot unable to play (R-EXT-2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Unplayability {
    /// FindBall failed this many times in a row (camera broken?).
    BallNeverFound(u8),
    /// This many stand-up attempts in a row failed.
    CannotStandUp(u8),
    /// Repeated servo errors.
    ServoErrors(u8),
}

/// A status with its detail.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Report {
    pub status: Status,
    pub detail: Detail,
}

impl Report {
    pub const fn new(status: Status) -> Self {
        Report { status, detail: Detail::None }
    }
    pub const fn with(status: Status, detail: Detail) -> Self {
        Report { status, detail }
    }
}

/// Status message from the level below: `from` reports the status of its scenario `id`.
#[derive(Debug, Clone, Copy, PartialEq, actix::Message)]
#[rtype(result = "()")]
pub struct StatusUpdate {
    pub from: Level,
    pub id: ScenarioId,
    pub report: Report,
}
