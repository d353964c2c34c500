//! The SPL variant, `RoboCupGameControlData` data version 18 (118 bytes), parsed and encoded.
//! The robot answers an SPL controller with the SPL return message, version 4
//! ([`super::spl_return`]).

use super::bytes::{Reader, Writer};
use super::codes::State;
use super::hl::ParseError;

pub const HEADER: [u8; 4] = *b"RGme";
pub const VERSION: u8 = 18;
pub const DATA_LEN: usize = 118;
pub const MAX_PLAYERS: usize = 20;

/// `RobotInfo` (2 bytes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SplRobotInfo {
    pub penalty: u8,
    pub secs_till_unpenalised: u8,
}

/// `TeamInfo` (50 bytes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplTeamInfo {
    pub team_number: u8,
    pub field_player_colour: u8,
    pub goal_keeper_colour: u8,
    /// Player number of the goalkeeper.
    pub goal_keeper: u8,
    pub score: u8,
    pub penalty_shot: u8,
    pub single_shots: u16,
    /// Team messages the team may still send this game.
    pub message_budget: u16,
    pub players: [SplRobotInfo; MAX_PLAYERS],
}

/// `RoboCupGameControlData` (118 bytes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplGameControlData {
    pub packet_number: u8,
    pub players_per_team: u8,
    pub competition_phase: u8,
    pub competition_type: u8,
    pub game_phase: u8,
    pub state: State,
    pub set_play: u8,
    pub first_half: bool,
    pub kicking_team: u8,
    pub secs_remaining: i16,
    pub secondary_time: i16,
    pub teams: [SplTeamInfo; 2],
}

impl SplGameControlData {
    pub fn parse(bytes: &[u8]) -> Result<Self, ParseError> {
        if bytes.len() != DATA_LEN {
            return Err(ParseError::Length(bytes.len(), DATA_LEN));
        }
        let mut r = Reader::new(bytes);
        let header = r.array::<4>()?;
        if header != HEADER {
            return Err(ParseError::Header(header));
        }
        let version = r.u8()?;
        if version != VERSION {
            return Err(ParseError::Version(u16::from(version), u16::from(VERSION)));
        }
        let packet_number = r.u8()?;
        let players_per_team = r.u8()?;
        let competition_phase = r.u8()?;
        let competition_type = r.u8()?;
        let game_phase = r.u8()?;
        let state_code = r.u8()?;
        let state = State::from_code(state_code).ok_or(ParseError::State(state_code))?;
        let set_play = r.u8()?;
        let first_half = r.u8()? != 0;
        let kicking_team = r.u8()?;
        let secs_remaining = r.i16()?;
        let secondary_time = r.i16()?;
        let mut teams = [SplTeamInfo {
            team_number: 0,
            field_player_colour: 0,
            goal_keeper_colour: 0,
            goal_keeper: 0,
            score: 0,
            penalty_shot: 0,
            single_shots: 0,
            message_budget: 0,
            players: [SplRobotInfo::default(); MAX_PLAYERS],
        }; 2];
        for team in &mut teams {
            team.team_number = r.u8()?;
            team.field_player_colour = r.u8()?;
            team.goal_keeper_colour = r.u8()?;
            team.goal_keeper = r.u8()?;
            team.score = r.u8()?;
            team.penalty_shot = r.u8()?;
            team.single_shots = r.u16()?;
            team.message_budget = r.u16()?;
            for player in &mut team.players {
                player.penalty = r.u8()?;
                player.secs_till_unpenalised = r.u8()?;
            }
        }
        Ok(SplGameControlData {
            packet_number,
            players_per_team,
            competition_phase,
            competition_type,
            game_phase,
            state,
            set_play,
            first_half,
            kicking_team,
            secs_remaining,
            secondary_time,
            teams,
        })
    }

    pub fn encode(&self) -> Vec<u8> {
        let mut w = Writer { bytes: Vec::with_capacity(DATA_LEN) };
        w.raw(&HEADER);
        for b in [
            VERSION,
            self.packet_number,
            self.players_per_team,
            self.competition_phase,
            self.competition_type,
            self.game_phase,
            self.state as u8,
            self.set_play,
            u8::from(self.first_half),
            self.kicking_team,
        ] {
            w.u8(b);
        }
        w.i16(self.secs_remaining);
        w.i16(self.secondary_time);
        for team in &self.teams {
            for b in [
                team.team_number,
                team.field_player_colour,
                team.goal_keeper_colour,
                team.goal_keeper,
                team.score,
                team.penalty_shot,
            ] {
                w.u8(b);
            }
            w.u16(team.single_shots);
            w.u16(team.message_budget);
            for player in &team.players {
                w.u8(player.penalty);
                w.u8(player.secs_till_unpenalised);
            }
        }
        w.bytes
    }
}
