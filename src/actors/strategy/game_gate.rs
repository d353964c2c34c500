//! The game state gates play (RoboCup rules): nothing moves before READY, the robots walk to
//! their kick-off positions in READY, stand still in SET, INITIAL, FINISHED and while
//! penalised, and play their roles in PLAYING.

use crate::vocabulary::ids::RoleId;
use crate::world::{GamePhase, GameState};

/// What the game state allows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Gate {
    /// Stand still: the Inactive role.
    Still,
    /// Walk to the kick-off position: the KickOffPosition role.
    KickOff,
    /// Play: the strategy's decision tree chooses the role.
    Play,
}

impl Gate {
    /// The gate of a game state (the decision table of the rules).
    pub fn of(game: &GameState) -> Gate {
        match (game.penalised, game.phase) {
            (true, _) => Gate::Still,
            (false, GamePhase::Initial | GamePhase::Set | GamePhase::Finished) => Gate::Still,
            (false, GamePhase::Ready) => Gate::KickOff,
            (false, GamePhase::Playing) => Gate::Play,
        }
    }

    /// The role the gate itself fixes; None in PLAYING, where the decision tree chooses.
    pub fn fixed_role(self) -> Option<RoleId> {
        match self {
            Gate::Still => Some(RoleId::Inactive),
            Gate::KickOff => Some(RoleId::KickOffPosition),
            Gate::Play => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rules_table() {
        let game = |phase, penalised| GameState { phase, penalised, ..GameState::default() };
        assert_eq!(Gate::of(&game(GamePhase::Initial, false)), Gate::Still);
        assert_eq!(Gate::of(&game(GamePhase::Ready, false)), Gate::KickOff);
        assert_eq!(Gate::of(&game(GamePhase::Set, false)), Gate::Still);
        assert_eq!(Gate::of(&game(GamePhase::Playing, false)), Gate::Play);
        assert_eq!(Gate::of(&game(GamePhase::Finished, false)), Gate::Still);
        for phase in [GamePhase::Initial, GamePhase::Ready, GamePhase::Set, GamePhase::Playing, GamePhase::Finished] {
            assert_eq!(Gate::of(&game(phase, true)), Gate::Still, "penalised in {phase:?}");
        }
        assert_eq!(Gate::Still.fixed_role(), Some(RoleId::Inactive));
        assert_eq!(Gate::KickOff.fixed_role(), Some(RoleId::KickOffPosition));
        assert_eq!(Gate::Play.fixed_role(), None);
    }
}
