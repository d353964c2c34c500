//! The frame model: one picture of the match for the page — what the simulation (or a replay)
//! hands the viewer about 30 times a second. Positions are ground truth in the simulator's
//! absolute frame (metres, +x towards the yellow goal); [`super::encoding`] turns a frame into
//! a compact binary message.

use serde::{Deserialize, Serialize};

use super::command::SimSpeed;
use crate::sim::field::{AbsolutePose, AbsolutePosition};
use crate::vocabulary::ids::{IdSet, StrategyId};
use crate::world::percepts::GoalColour;
use crate::world::{GamePhase, PoseCertainty};

/// One picture of the match.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Frame {
    /// Match clock (virtual time since the start of the simulation).
    pub time_ms: u64,
    pub phase: GamePhase,
    pub first_half: bool,
    /// Game clock shown to the spectators.
    pub seconds_remaining: i32,
    /// How fast the simulation runs now (shown on the page).
    pub speed: SimSpeed,
    pub teams: Vec<TeamFrame>,
    pub robots: Vec<RobotFrame>,
    /// The true ball (None: not on the field, e.g. being replaced).
    pub ball: Option<AbsolutePosition>,
    /// Team packets sent since the previous frame, drawn as short-lived lines.
    pub packets: Vec<PacketLine>,
    /// Alarms raised since the previous frame (the page keeps them on screen).
    pub alarms: Vec<Alarm>,
    /// Whose picture this is: None for ground truth (simulator, world server, replay); a robot
    /// for `csbp robot --viewer`, where poses and the ball are that robot's beliefs and its
    /// teammates are drawn as it heard them.
    pub view: Option<ViewOf>,
}

/// The robot whose beliefs a frame shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ViewOf {
    pub team: u8,
    pub robot: u8,
}

/// Per team.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TeamFrame {
    /// GameController team number.
    pub team: u8,
    /// The goal this team attacks in this half.
    pub attacks: GoalColour,
    pub score: u8,
    /// The strategy the team's robots run (the operator switches it).
    pub strategy: Option<StrategyId>,
    /// The team's captain and its term, once the captain election fills it in.
    pub captain: Option<Captain>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Captain {
    pub robot: u8,
    pub term: u32,
}

/// Per robot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotFrame {
    pub team: u8,
    pub id: u8,
    /// Ground-truth pose.
    pub pose: AbsolutePose,
    /// The running scenario of each level (role, behavior, motion, strategy).
    pub ids: IdSet,
    pub state: RobotState,
    pub camera: CameraView,
    /// Where the robot believes the ball is (absolute frame), if it has a belief.
    pub ball_belief: Option<AbsolutePosition>,
    /// Where the robot's self-localisation believes it is (None: no filter runs, or the
    /// picture does not know it).
    pub pose_belief: Option<BeliefFrame>,
}

/// A robot's localisation belief in the absolute frame: the best pose, the one-sigma ellipse of
/// its position and the spread of its heading, and how sure the filter is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BeliefFrame {
    pub pose: AbsolutePose,
    /// Semi-axes of the one-sigma position ellipse (metres), the major one first.
    pub major: f64,
    pub minor: f64,
    /// Direction of the major axis (radians, absolute frame).
    pub axis: f64,
    /// One sigma of the heading (radians).
    pub heading_sigma: f64,
    pub certainty: PoseCertainty,
}

/// Flags of a robot's condition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct RobotState {
    /// Lying on the ground.
    pub fallen: bool,
    /// Taken out of play by its strategy (R-EXT-2).
    pub benched: bool,
    /// Penalised by the referee.
    pub penalised: bool,
    /// Stopped by the operator.
    pub stopped: bool,
    /// Killed by the operator (powered off, as if broken).
    pub dead: bool,
    /// A teammate not heard for longer than the teammate timeout (robot view only).
    pub lost: bool,
    /// A teammate whose packets announce a failed sensor device (robot view only).
    #[serde(default)]
    pub sensor_fault: bool,
}

/// The camera's field of view on the ground: a sector around `heading + pan`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CameraView {
    /// Head pan, relative to the body heading (radians).
    pub pan: f64,
    /// Full horizontal opening angle (radians).
    pub fov: f64,
    /// How far the ball can be seen (metres).
    pub range: f64,
}

/// A team packet from `from`, delivered to the robots in `receivers`: bit `n - 1` stands for
/// robot `n` (robots 1..=16); 0 means every teammate (sent, receivers not known).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct PacketLine {
    pub team: u8,
    pub from: u8,
    pub receivers: u16,
}

impl PacketLine {
    /// Sent to the whole team (who got it is not known).
    pub fn to_all(team: u8, from: u8) -> PacketLine {
        PacketLine { team, from, receivers: 0 }
    }

    /// Delivered to these robots (numbers outside 1..=16 are left out).
    pub fn delivered(team: u8, from: u8, receivers: &[u8]) -> PacketLine {
        let mut line = PacketLine::to_all(team, from);
        for &robot in receivers {
            line.add_receiver(robot);
        }
        line
    }

    pub fn add_receiver(&mut self, robot: u8) {
        if (1..=16).contains(&robot) {
            self.receivers |= 1 << (robot - 1);
        }
    }

    /// The receivers' numbers, ascending (empty: every teammate).
    pub fn receiver_list(&self) -> Vec<u8> {
        (1..=16u8).filter(|&n| self.receivers & (1 << (n - 1)) != 0).collect()
    }
}

/// An alarm of a robot (benched robots raise them: broken, cannot stand up, ...).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Alarm {
    pub team: u8,
    pub robot: u8,
    pub text: String,
}

impl Frame {
    pub fn robot(&self, team: u8, id: u8) -> Option<&RobotFrame> {
        self.robots.iter().find(|r| r.team == team && r.id == id)
    }
    pub fn robot_mut(&mut self, team: u8, id: u8) -> Option<&mut RobotFrame> {
        self.robots.iter_mut().find(|r| r.team == team && r.id == id)
    }
    pub fn team(&self, team: u8) -> Option<&TeamFrame> {
        self.teams.iter().find(|t| t.team == team)
    }
    pub fn team_mut(&mut self, team: u8) -> Option<&mut TeamFrame> {
        self.teams.iter_mut().find(|t| t.team == team)
    }
}

impl RobotFrame {
    /// A robot standing at `pose` with no scenario running yet.
    pub fn new(team: u8, id: u8, pose: AbsolutePose, camera: CameraView) -> RobotFrame {
        RobotFrame {
            team,
            id,
            pose,
            ids: IdSet::default(),
            state: RobotState::default(),
            camera,
            ball_belief: None,
            pose_belief: None,
        }
    }
}
