//! What the perception side writes: the detections of one camera frame and the body sensors.

use serde::{Deserialize, Serialize};

use super::geometry::{BodyPosition, Pose};
pub use super::line_crossing::CrossingKind;
use super::odometry::Odometry;
use crate::clock::Timestamp;

/// A point in the image, normalised: (0, 0) is the image centre, ±1 the image borders
/// (x to the right, y downwards).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ImagePoint {
    pub x: f64,
    pub y: f64,
}

/// One detected object: where it is in the image and, projected, in the body frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sighting {
    pub image: ImagePoint,
    pub body: BodyPosition,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum GoalColour {
    Yellow,
    Blue,
}

impl GoalColour {
    pub fn other(self) -> GoalColour {
        match self {
            GoalColour::Yellow => GoalColour::Blue,
            GoalColour::Blue => GoalColour::Yellow,
        }
    }
}

/// A goal seen in the image (its centre between the posts).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GoalSighting {
    pub colour: GoalColour,
    pub sighting: Sighting,
}

/// One of the two coloured poles beside the half-way line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PoleSighting {
    pub colour: GoalColour,
    pub sighting: Sighting,
}

/// A goal post seen where it meets the field, whether or not its whole goal was seen (which of
/// the goal's two posts it is, the camera cannot tell on its own).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PostSighting {
    pub colour: GoalColour,
    pub sighting: Sighting,
}

/// What the self-localisation reads beyond the goals and poles.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct FieldMarks {
    /// Goal posts, each where it was seen (a goal's two posts are here as well as the goal).
    pub posts: Vec<PostSighting>,
    /// Points on the painted white lines (the middle of a line a scan line crossed), body frame.
    pub line_points: Vec<BodyPosition>,
    /// Where two lines the vision fitted to the line points meet at a right angle.
    #[serde(default)]
    pub crossings: Vec<CrossingSighting>,
}

/// A line crossing on the ground, body frame, with the kind it looked like (a lower bound: a
/// line leaving the image looks as if it ended, see [`CrossingKind::could_be`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CrossingSighting {
    pub kind: CrossingKind,
    pub body: BodyPosition,
}

/// Another robot in view (team unknown to the camera model unless its marker is seen).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RobotSighting {
    pub sighting: Sighting,
}

/// The robot's own feet, located in the image (used by Dribble and Kick, R-BEH-5/6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FeetSighting {
    pub left: BodyPosition,
    pub right: BodyPosition,
}

/// The detections of one camera frame.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Percepts {
    /// When the image was taken.
    pub frame_time: Timestamp,
    pub ball: Option<Sighting>,
    pub goals: Vec<GoalSighting>,
    pub poles: Vec<PoleSighting>,
    /// The goal posts and the line points (boxed: most consumers of a frame never read them,
    /// and the frame stays small where it is passed by value).
    #[serde(default)]
    pub marks: Box<FieldMarks>,
    pub robots: Vec<RobotSighting>,
    pub feet: Option<FeetSighting>,
    /// Self-localisation (2009 profile only): the global pose in the team's field frame.
    pub localisation: Option<Pose>,
}

impl Percepts {
    /// The frame as seen by a camera on a fallen body: its time and pose, no detections. Such a
    /// camera looks along the floor or at the ceiling, and the vision's geometry (an upright
    /// body, eq. 4.1) would put everything it sees in the wrong place.
    pub fn without_detections(self) -> Percepts {
        Percepts { frame_time: self.frame_time, localisation: self.localisation, ..Percepts::default() }
    }
}

/// Body sensors as the perception side last read them.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct BodySensors {
    /// Head pan and tilt (radians) read back from the head servos.
    pub head_pan: f64,
    pub head_tilt: f64,
    /// Summed foot pressure per foot, in newtons (left, right).
    pub foot_pressure: [f64; 2],
    /// The robot is lying on the floor (as detected by the real-time loop).
    pub fallen: bool,
    /// A sensor device of the body has a fault (the engine runs degraded).
    #[serde(default)]
    pub sensor_fault: bool,
    /// The walk's intended odometry, integrated since the body started.
    #[serde(default)]
    pub odometry: Odometry,
}
