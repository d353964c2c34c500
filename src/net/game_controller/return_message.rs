//! `HlRoboCupGameControlReturnData`, version 2 (8 bytes): robot → GameController on port 3939.

use super::bytes::Reader;

pub const HEADER: [u8; 4] = *b"RGrt";
pub const VERSION: u8 = 2;
pub const RETURN_LEN: usize = 8;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ReturnKind {
    ManPenalise = 0,
    ManUnpenalise = 1,
    Alive = 2,
    Goalkeeper = 3,
    GameInterruptionReady = 4,
}

impl ReturnKind {
    pub fn from_code(code: u8) -> Option<Self> {
        use ReturnKind::*;
        [ManPenalise, ManUnpenalise, Alive, Goalkeeper, GameInterruptionReady].get(usize::from(code)).copied()
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ReturnMessage {
    pub team: u8,
    /// Player number, from 1.
    pub player: u8,
    pub message: ReturnKind,
}

impl ReturnMessage {
    pub fn encode(&self) -> [u8; RETURN_LEN] {
        let [h0, h1, h2, h3] = HEADER;
        [h0, h1, h2, h3, VERSION, self.team, self.player, self.message as u8]
    }

    /// Parses a return message (the simulated referee reads them); None if it is not one.
    pub fn parse(bytes: &[u8]) -> Option<Self> {
        if bytes.len() != RETURN_LEN {
            return None;
        }
        let mut r = Reader::new(bytes);
        let header = r.array::<4>().ok()?;
        let version = r.u8().ok()?;
        if header != HEADER || version != VERSION {
            return None;
        }
        let team = r.u8().ok()?;
        let player = r.u8().ok()?;
        let message = ReturnKind::from_code(r.u8().ok()?)?;
        Some(ReturnMessage { team, player, message })
    }
}
