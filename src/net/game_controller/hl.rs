//! `HlRoboCupGameControlData`, Humanoid League data version 12 (688 bytes), parsed and
//! encoded byte for byte (`../shared/protocols/README.md` §1; all little-endian, packed).

use super::bytes::{Reader, ShortPacket, Writer};
use super::codes::{SecondaryState, State};

pub const HEADER: [u8; 4] = *b"RGme";
pub const VERSION: u16 = 12;
pub const DATA_LEN: usize = 688;
pub const TEAM_INFO_LEN: usize = 332;
pub const ROBOT_INFO_LEN: usize = 6;
pub const MAX_PLAYERS: usize = 11;
pub const COACH_MESSAGE_LEN: usize = 253;

/// Why bytes are not an HL data packet.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ParseError {
    #[error("{0} bytes, expected {1}")]
    Length(usize, usize),
    #[error("header {0:02x?} is not \"RGme\"")]
    Header([u8; 4]),
    #[error("data version {0}, expected {1}")]
    Version(u16, u16),
    #[error("unknown game state {0}")]
    State(u8),
    #[error("unknown secondary state {0}")]
    SecondaryState(u8),
    #[error(transparent)]
    Short(#[from] ShortPacket),
}

/// `HlRobotInfo` (6 bytes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RobotInfo {
    pub penalty: u8,
    pub secs_till_unpenalised: u8,
    pub number_of_warnings: u8,
    pub yellow_card_count: u8,
    pub red_card_count: u8,
    pub goal_keeper: bool,
}

/// `HlTeamInfo` (332 bytes).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TeamInfo {
    pub team_number: u8,
    /// 0 cyan/blue, 1 magenta/red.
    pub field_player_colour: u8,
    pub score: u8,
    pub penalty_shot: u8,
    pub single_shots: u16,
    pub coach_sequence: u8,
    pub coach_message: [u8; COACH_MESSAGE_LEN],
    pub coach: RobotInfo,
    pub players: [RobotInfo; MAX_PLAYERS],
}

impl TeamInfo {
    pub fn new(team_number: u8, field_player_colour: u8) -> Self {
        TeamInfo {
            team_number,
            field_player_colour,
            score: 0,
            penalty_shot: 0,
            single_shots: 0,
            coach_sequence: 0,
            coach_message: [0; COACH_MESSAGE_LEN],
            coach: RobotInfo::default(),
            players: [RobotInfo::default(); MAX_PLAYERS],
        }
    }
}

/// `HlRoboCupGameControlData` (688 bytes).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GameControlData {
    pub packet_number: u8,
    pub players_per_team: u8,
    /// 0 KidSize, 1 Adult, 2 drop-in.
    pub game_type: u8,
    pub state: State,
    pub first_half: bool,
    /// A team number, or a drop ball (255, or 0x80 from the Java controller).
    pub kick_off_team: u8,
    pub secondary_state: SecondaryState,
    /// [0] team taking the free kick, [1] 0 / 1 prepare / 2 execute.
    pub secondary_state_info: [u8; 4],
    pub drop_in_team: u8,
    /// 0xFFFF before the first drop-in.
    pub drop_in_time: u16,
    pub secs_remaining: i16,
    pub secondary_time: u16,
    pub teams: [TeamInfo; 2],
}

fn robot_info(r: &mut Reader) -> Result<RobotInfo, ShortPacket> {
    Ok(RobotInfo {
        penalty: r.u8()?,
        secs_till_unpenalised: r.u8()?,
        number_of_warnings: r.u8()?,
        yellow_card_count: r.u8()?,
        red_card_count: r.u8()?,
        goal_keeper: r.u8()? != 0,
    })
}

fn team_info(r: &mut Reader) -> Result<TeamInfo, ShortPacket> {
    let team_number = r.u8()?;
    let field_player_colour = r.u8()?;
    let score = r.u8()?;
    let penalty_shot = r.u8()?;
    let single_shots = r.u16()?;
    let coach_sequence = r.u8()?;
    let coach_message = r.array::<COACH_MESSAGE_LEN>()?;
    let coach = robot_info(r)?;
    let mut players = [RobotInfo::default(); MAX_PLAYERS];
    for player in &mut players {
        *player = robot_info(r)?;
    }
    Ok(TeamInfo {
        team_number,
        field_player_colour,
        score,
        penalty_shot,
        single_shots,
        coach_sequence,
        coach_message,
        coach,
        players,
    })
}

impl GameControlData {
    /// Parses one packet; it must be exactly 688 bytes of data version 12.
    pub fn parse(bytes: &[u8]) -> Result<Self, ParseError> {
        if bytes.len() != DATA_LEN {
            return Err(ParseError::Length(bytes.len(), DATA_LEN));
        }
        let mut r = Reader::new(bytes);
        let header = r.array::<4>()?;
        if header != HEADER {
            return Err(ParseError::Header(header));
        }
        let version = r.u16()?;
        if version != VERSION {
            return Err(ParseError::Version(version, VERSION));
        }
        let packet_number = r.u8()?;
        let players_per_team = r.u8()?;
        let game_type = r.u8()?;
        let state_code = r.u8()?;
        let state =
            State::from_code(state_code).filter(|s| *s != State::Standby).ok_or(ParseError::State(state_code))?;
        let first_half = r.u8()? != 0;
        let kick_off_team = r.u8()?;
        let secondary_code = r.u8()?;
        let secondary_state =
            SecondaryState::from_code(secondary_code).ok_or(ParseError::SecondaryState(secondary_code))?;
        let secondary_state_info = r.array::<4>()?;
        let drop_in_team = r.u8()?;
        let drop_in_time = r.u16()?;
        let secs_remaining = r.i16()?;
        let secondary_time = r.u16()?;
        let teams = [team_info(&mut r)?, team_info(&mut r)?];
        Ok(GameControlData {
            packet_number,
            players_per_team,
            game_type,
            state,
            first_half,
            kick_off_team,
            secondary_state,
            secondary_state_info,
            drop_in_team,
            drop_in_time,
            secs_remaining,
            secondary_time,
            teams,
        })
    }

    /// The 688 bytes of this packet (what the simulated referee sends).
    pub fn encode(&self) -> Vec<u8> {
        let mut w = Writer { bytes: Vec::with_capacity(DATA_LEN) };
        w.raw(&HEADER);
        w.u16(VERSION);
        w.u8(self.packet_number);
        w.u8(self.players_per_team);
        w.u8(self.game_type);
        w.u8(self.state as u8);
        w.u8(u8::from(self.first_half));
        w.u8(self.kick_off_team);
        w.u8(self.secondary_state as u8);
        w.raw(&self.secondary_state_info);
        w.u8(self.drop_in_team);
        w.u16(self.drop_in_time);
        w.i16(self.secs_remaining);
        w.u16(self.secondary_time);
        for team in &self.teams {
            w.u8(team.team_number);
            w.u8(team.field_player_colour);
            w.u8(team.score);
            w.u8(team.penalty_shot);
            w.u16(team.single_shots);
            w.u8(team.coach_sequence);
            w.raw(&team.coach_message);
            for robot in std::iter::once(&team.coach).chain(team.players.iter()) {
                w.raw(&[
                    robot.penalty,
                    robot.secs_till_unpenalised,
                    robot.number_of_warnings,
                    robot.yellow_card_count,
                    robot.red_card_count,
                    u8::from(robot.goal_keeper),
                ]);
            }
        }
        w.bytes
    }

    /// A KidSize game between two teams in INITIAL, first half, 600 s, no drop-in yet.
    pub fn new_game(blue_team: u8, red_team: u8, players_per_team: u8) -> Self {
        GameControlData {
            packet_number: 0,
            players_per_team,
            game_type: 0,
            state: State::Initial,
            first_half: true,
            kick_off_team: blue_team,
            secondary_state: SecondaryState::Normal,
            secondary_state_info: [0; 4],
            drop_in_team: 0,
            drop_in_time: 0xFFFF,
            secs_remaining: 600,
            secondary_time: 0,
            teams: [
                TeamInfo::new(blue_team, super::codes::COLOUR_BLUE),
                TeamInfo::new(red_team, super::codes::COLOUR_RED),
            ],
        }
    }
}
