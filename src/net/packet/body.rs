//! The content of a team packet (R-ARCH-8): what a robot tells its teammates.

use serde::{Deserialize, Serialize};

use super::captain::CaptainData;
use super::quantise::{BodyCm, FieldCm, PoseCm};
use crate::vocabulary::ids::IdSet;
use crate::vocabulary::robot::TeamColour;
use crate::world::percepts::GoalColour;

/// Who sent a packet and its place in the sender's sequence. Carried in the fixed-layout
/// header (see [`super::frame`]), so it is read before the body is decoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct PacketHeader {
    pub team: u8,
    pub robot: u8,
    /// Strictly increasing per sender (the replay window is kept on it).
    pub sequence: u64,
}

/// The virtual identification path and the shared world-model facts of one robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct PacketBody {
    /// The running scenario of every level.
    pub ids: IdSet,
    /// The ball in the team's field frame (needs localisation).
    pub ball: Option<FieldCm>,
    /// The ball in the sender's body frame.
    pub ball_relative: Option<BodyCm>,
    /// Age of the ball sighting when the packet was sent, milliseconds (saturates at 65.5 s).
    pub ball_age_ms: u16,
    /// The sender's own global pose.
    pub pose: Option<PoseCm>,
    pub opponent_goal: GoalColour,
    /// Our team has the kick-off (None: drop ball or not known).
    pub our_kick_off: Option<bool>,
    pub team_colour: TeamColour,
    pub fallen: bool,
    /// A sensor device of the sender's body has a fault (its fall detection runs degraded).
    pub sensor_fault: bool,
    pub penalised: bool,
    pub benched: bool,
    pub captain: Option<CaptainData>,
}

impl PacketBody {
    /// A body with nothing known yet (no ball, no pose, no ids).
    pub fn empty(team_colour: TeamColour, opponent_goal: GoalColour) -> Self {
        PacketBody {
            ids: IdSet::default(),
            ball: None,
            ball_relative: None,
            ball_age_ms: 0,
            pose: None,
            opponent_goal,
            our_kick_off: None,
            team_colour,
            fallen: false,
            sensor_fault: false,
            penalised: false,
            benched: false,
            captain: None,
        }
    }
}

/// A whole team packet: header and body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct TeamPacket {
    pub header: PacketHeader,
    pub body: PacketBody,
}
