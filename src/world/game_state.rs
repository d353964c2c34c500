//! What the game-state side writes: the GameController's view of the game, for this robot.

use serde::{Deserialize, Serialize};

use super::percepts::GoalColour;
use crate::clock::Timestamp;

/// GameController states (data version 12 numbering).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default, Serialize, Deserialize)]
pub enum GamePhase {
    #[default]
    Initial,
    Ready,
    Set,
    Playing,
    Finished,
}

/// The game as this robot knows it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GameState {
    pub phase: GamePhase,
    pub first_half: bool,
    /// Our team has the kick-off (None: drop ball or unknown).
    pub our_kick_off: Option<bool>,
    pub seconds_remaining: i32,
    /// This robot is penalised (stands still, left out of role assignment).
    pub penalised: bool,
    pub our_score: u8,
    pub their_score: u8,
    pub opponent_goal: GoalColour,
    /// When the last game-controller packet was applied.
    pub updated_at: Timestamp,
}

impl Default for GameState {
    fn default() -> Self {
        GameState {
            phase: GamePhase::Initial,
            first_half: true,
            our_kick_off: None,
            seconds_remaining: 600,
            penalised: false,
            our_score: 0,
            their_score: 0,
            opponent_goal: GoalColour::Yellow,
            updated_at: Timestamp::ZERO,
        }
    }
}

impl GameState {
    /// Robots may move their legs only in READY and PLAYING, and only when not penalised.
    pub fn may_walk(&self) -> bool {
        !self.penalised && matches!(self.phase, GamePhase::Ready | GamePhase::Playing)
    }
    pub fn playing(&self) -> bool {
        !self.penalised && self.phase == GamePhase::Playing
    }
}
