//! The referee's state as the GameController data packet a real field broadcasts (HL data
//! version 12, 688 bytes), encoded with the network side's codec, so robots read the game state
//! from the same bytes in simulation and on a real field.

use super::referee::Referee;
use crate::net::game_controller::codes::{State, COLOUR_BLUE, COLOUR_RED};
use crate::net::game_controller::hl::GameControlData;
use crate::vocabulary::robot::TeamColour;
use crate::world::GamePhase;

/// The packet for the referee's current state.
pub fn data(referee: &Referee, now_ms: u64) -> GameControlData {
    let state = &referee.state;
    let colour = |c: TeamColour| match c {
        TeamColour::Blue => COLOUR_BLUE,
        TeamColour::Red => COLOUR_RED,
    };
    let mut data = GameControlData::new_game(state.teams[0].number, state.teams[1].number, referee.players_per_team());
    data.packet_number = state.packet_number;
    data.state = match state.phase {
        GamePhase::Initial => State::Initial,
        GamePhase::Ready => State::Ready,
        GamePhase::Set => State::Set,
        GamePhase::Playing => State::Playing,
        GamePhase::Finished => State::Finished,
    };
    data.first_half = state.first_half;
    data.kick_off_team = state.teams[state.kick_off.min(1)].number;
    data.secs_remaining = state.seconds_remaining.clamp(i16::MIN.into(), i16::MAX.into()) as i16;
    // While the kick-off rule holds, the seconds the defending team must still keep out of the
    // centre circle (as the HL GameController counts the kick-off down in secondaryTime).
    data.secondary_time = referee.kick_off_seconds_left(now_ms);
    for (index, team) in state.teams.iter().enumerate() {
        let info = &mut data.teams[index];
        info.team_number = team.number;
        info.field_player_colour = colour(referee.packet_colour(index));
        info.score = team.score;
        for (slot, player) in info.players.iter_mut().enumerate() {
            let number = (slot + 1) as u8;
            if referee.penalised(index, number) {
                player.penalty = referee.penalty_code(index, number);
                player.secs_till_unpenalised = referee.seconds_till_unpenalised(index, number, now_ms);
            }
        }
    }
    data
}

/// The packet's bytes.
pub fn encode(referee: &Referee, now_ms: u64) -> Vec<u8> {
    data(referee, now_ms).encode()
}
