//! Match events: what the world (simulator, referee) and the robots' bodies record beside the
//! planning events.

use serde::{Deserialize, Serialize};

use crate::hw::body::LyingPose;
use crate::world::GamePhase;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum MatchEvent {
    /// The referee changed the game phase.
    Phase(GamePhase),
    /// A goal for `team` (the event's robot is the scorer, 0 if unknown).
    Goal { team: u8 },
    /// A robot fell.
    Fall(LyingPose),
    /// A robot stood up again.
    StoodUp,
    /// A robot kicked the ball.
    Kick,
    /// An invariant was violated (its name).
    Invariant(String),
    /// A fault was injected (its description).
    Fault(String),
}
