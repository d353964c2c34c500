//! Match events: what the world (simulator, referee) and the robots' bodies record beside the
//! planning events.

use serde::{Deserialize, Serialize};

use crate::vocabulary::body::LyingPose;
use crate::world::GamePhase;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum MatchEvent {
    /// The referee changed the game phase.
    Phase(GamePhase),
    /// A goal for `team` (the event's robot is the scorer, 0 if unknown).
    Goal { team: u8 },
    /// A robot fell.
    Fall(LyingPose),
    /// A robot stood up again.
    StoodUp,
    /// A robot kicked the ball.
    Kick,
    /// An invariant was violated (its name).
    Invariant(String),
    /// A fault was injected (its description).
    Fault(String),
    /// A hardware hazard, e.g. a stand-up motion played that does not match the lying pose.
    Hazard(String),
    /// The ball left the field (it is being replaced).
    BallOut,
    /// The referee put the ball back at this absolute position (centimetres).
    BallPlaced { x_cm: i32, y_cm: i32 },
    /// The robot was penalised (taken off the field).
    Penalised,
    /// The penalised robot is back on the field.
    Unpenalised,
    /// A stand-up motion ended with the robot still down.
    StandUpFailed,
    /// A periodic sample of the simulator's ground truth (absolute frame): the ball (cm) and
    /// every robot (x cm, y cm, heading in milliradians), in world order.
    GroundTruth { ball: (i32, i32), robots: Vec<(i32, i32, i32)> },
    /// A replay keyframe: the viewer's whole frame (`crate::replay::snapshot`: version byte +
    /// bincode of `viewer::Frame`, robots in world order), written every few seconds.
    Snapshot(Vec<u8>),
    /// R-EXT-1: this robot's view of the captain election changed: the term, the captain it
    /// follows (None: none known), and whether it is itself the issuing captain.
    Captain { term: u32, captain: Option<u8>, issuing: bool },
    /// R-EXT-2: an operator alarm raised by the robot's strategy (e.g. the robot was benched).
    Alarm { reason: String },
    /// R-EXT-2: the condition behind an alarm cleared; the robot plays again.
    AlarmCleared { reason: String },
    /// What the robot's camera delivered and its vision found, with its localisation belief
    /// then (`csbp sim --log-frames`; `crate::replay::logged_frame`: version byte + bincode).
    CameraFrame(Vec<u8>),
}
