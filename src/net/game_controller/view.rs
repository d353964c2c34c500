//! What csbp takes from a GameController packet of either league, and how it becomes the
//! [`GameState`] of one robot.

use super::codes::{is_drop_ball, State, COLOUR_BLUE, COLOUR_RED};
use super::hl::{self, GameControlData, ParseError};
use super::spl::{self, SplGameControlData};
use crate::clock::Timestamp;
use crate::vocabulary::robot::TeamColour;
use crate::world::percepts::GoalColour;
use crate::world::{GamePhase, GameState};

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TeamView {
    pub number: u8,
    pub colour: u8,
    pub score: u8,
    /// Penalty of player n at index n − 1.
    pub penalties: Vec<u8>,
}

/// The league-independent content of one packet.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RefereeView {
    pub packet_number: u8,
    pub state: State,
    pub first_half: bool,
    pub kick_off_team: u8,
    pub secs_remaining: i16,
    pub teams: [TeamView; 2],
}

impl From<&GameControlData> for RefereeView {
    fn from(d: &GameControlData) -> Self {
        let team = |t: &hl::TeamInfo| TeamView {
            number: t.team_number,
            colour: t.field_player_colour,
            score: t.score,
            penalties: t.players.iter().map(|p| p.penalty).collect(),
        };
        RefereeView {
            packet_number: d.packet_number,
            state: d.state,
            first_half: d.first_half,
            kick_off_team: d.kick_off_team,
            secs_remaining: d.secs_remaining,
            teams: [team(&d.teams[0]), team(&d.teams[1])],
        }
    }
}

impl From<&SplGameControlData> for RefereeView {
    fn from(d: &SplGameControlData) -> Self {
        let team = |t: &spl::SplTeamInfo| TeamView {
            number: t.team_number,
            colour: t.field_player_colour,
            score: t.score,
            penalties: t.players.iter().map(|p| p.penalty).collect(),
        };
        RefereeView {
            packet_number: d.packet_number,
            state: d.state,
            first_half: d.first_half,
            kick_off_team: d.kicking_team,
            secs_remaining: d.secs_remaining,
            teams: [team(&d.teams[0]), team(&d.teams[1])],
        }
    }
}

/// Which league's GameController sent a packet (and so which return message it expects).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum League {
    /// Humanoid League, data version 12; return version 2.
    Humanoid,
    /// Standard Platform League, data version 18; return version 4.
    StandardPlatform,
}

impl League {
    /// The league of a packet [`parse_any`] accepts, by its length (as `parse_any` decides).
    pub fn of_packet(bytes: &[u8]) -> League {
        match bytes.len() {
            spl::DATA_LEN => League::StandardPlatform,
            _ => League::Humanoid,
        }
    }
}

/// Parses an HL version 12 packet (688 bytes) or an SPL version 18 packet (118 bytes).
pub fn parse_any(bytes: &[u8]) -> Result<RefereeView, ParseError> {
    match bytes.len() {
        spl::DATA_LEN => SplGameControlData::parse(bytes).map(|d| RefereeView::from(&d)),
        _ => GameControlData::parse(bytes).map(|d| RefereeView::from(&d)),
    }
}

/// The phase a robot plays by (SPL STANDBY: stand like INITIAL).
pub fn phase_of(state: State) -> GamePhase {
    match state {
        State::Initial | State::Standby => GamePhase::Initial,
        State::Ready => GamePhase::Ready,
        State::Set => GamePhase::Set,
        State::Playing => GamePhase::Playing,
        State::Finished => GamePhase::Finished,
    }
}

/// The goal a team attacks: the blue team attacks `blue_first_half` in the first half, the red
/// team the other one; sides swap at half time.
pub fn opponent_goal(colour: TeamColour, first_half: bool, blue_first_half: GoalColour) -> GoalColour {
    let first = match colour {
        TeamColour::Blue => blue_first_half,
        TeamColour::Red => blue_first_half.other(),
    };
    if first_half {
        first
    } else {
        first.other()
    }
}

impl RefereeView {
    /// Index of our team in `teams`, if we play in this game.
    pub fn our_index(&self, team: u8) -> Option<usize> {
        self.teams.iter().position(|t| t.number == team)
    }

    /// The game as robot `robot` of team `team` sees it (None: the team is not in this game).
    /// `fallback_colour` is used when the packet's colour is neither blue nor red.
    pub fn game_state(
        &self,
        team: u8,
        robot: u8,
        fallback_colour: TeamColour,
        blue_first_half: GoalColour,
        now: Timestamp,
    ) -> Option<GameState> {
        let ours = self.our_index(team)?;
        let us = self.teams.get(ours)?;
        let them = self.teams.get(1 - ours)?;
        let colour = match us.colour {
            COLOUR_BLUE => TeamColour::Blue,
            COLOUR_RED => TeamColour::Red,
            _ => fallback_colour,
        };
        let our_kick_off = match self.kick_off_team {
            k if is_drop_ball(k) => None,
            k if k == team => Some(true),
            k if k == them.number => Some(false),
            _ => None,
        };
        let penalty = usize::from(robot).checked_sub(1).and_then(|i| us.penalties.get(i)).copied().unwrap_or(0);
        Some(GameState {
            phase: phase_of(self.state),
            first_half: self.first_half,
            our_kick_off,
            seconds_remaining: i32::from(self.secs_remaining),
            penalised: penalty != 0,
            our_score: us.score,
            their_score: them.score,
            opponent_goal: opponent_goal(colour, self.first_half, blue_first_half),
            updated_at: now,
        })
    }
}
