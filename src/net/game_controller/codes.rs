//! The numbers of the GameController protocol (`RoboCupGameControlData.h`).

use serde::{Deserialize, Serialize};

/// Game states (HL data version 12; SPL adds STANDBY = 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum State {
    Initial = 0,
    Ready = 1,
    Set = 2,
    Playing = 3,
    Finished = 4,
    /// SPL only: robots stand, waiting for the referee's whistle before READY.
    Standby = 5,
}

impl State {
    pub fn from_code(code: u8) -> Option<State> {
        Some(match code {
            0 => State::Initial,
            1 => State::Ready,
            2 => State::Set,
            3 => State::Playing,
            4 => State::Finished,
            5 => State::Standby,
            _ => return None,
        })
    }
}

/// Secondary states (HL).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum SecondaryState {
    Normal = 0,
    PenaltyShoot = 1,
    Overtime = 2,
    Timeout = 3,
    DirectFreekick = 4,
    IndirectFreekick = 5,
    PenaltyKick = 6,
    CornerKick = 7,
    GoalKick = 8,
    ThrowIn = 9,
}

impl SecondaryState {
    pub fn from_code(code: u8) -> Option<SecondaryState> {
        use SecondaryState::*;
        [
            Normal,
            PenaltyShoot,
            Overtime,
            Timeout,
            DirectFreekick,
            IndirectFreekick,
            PenaltyKick,
            CornerKick,
            GoalKick,
            ThrowIn,
        ]
        .get(usize::from(code))
        .copied()
    }
}

/// The kick-off team number meaning "drop ball" in the C header.
pub const DROPBALL: u8 = 255;
/// The same in the older Java controller.
pub const DROPBALL_JAVA: u8 = 0x80;

/// Whether a kick-off team number means a drop ball (both encodings are accepted).
pub fn is_drop_ball(kick_off_team: u8) -> bool {
    kick_off_team == DROPBALL || kick_off_team == DROPBALL_JAVA
}

/// HL penalties.
pub mod penalty {
    pub const NONE: u8 = 0;
    pub const SUBSTITUTE: u8 = 14;
    pub const MANUAL: u8 = 15;
    pub const BALL_MANIPULATION: u8 = 30;
    pub const PHYSICAL_CONTACT: u8 = 31;
    pub const ILLEGAL_ATTACK: u8 = 32;
    pub const ILLEGAL_DEFENSE: u8 = 33;
    pub const PICKUP_OR_INCAPABLE: u8 = 34;
    pub const SERVICE: u8 = 35;
    pub const UNKNOWN: u8 = 255;
}

/// Field-player colours (HL: 0 cyan/blue, 1 magenta/red; SPL numbers 0 blue, 1 red too).
pub const COLOUR_BLUE: u8 = 0;
pub const COLOUR_RED: u8 = 1;
