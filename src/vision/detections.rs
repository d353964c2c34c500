//! What the vision finds in one frame: each detection with its image position, its size in the
//! image, a confidence in 0..=1 and, projected, its position in the body frame.

use serde::{Deserialize, Serialize};

use crate::hw::camera::{ColourClass, PixelPoint};
use crate::world::percepts::{CrossingKind, GoalColour};
use crate::world::BodyPosition;

/// The ball.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BallDetection {
    /// The fitted circle's centre and radius (pixels).
    pub centre: PixelPoint,
    pub radius_px: f64,
    /// The centre's ray met with the plane at ball-radius height.
    pub by_ground: Option<BodyPosition>,
    /// Distance from the apparent size (m, horizontal), when the size could be measured.
    pub distance_by_size: Option<f64>,
    /// The two fused: the position the percepts carry.
    pub body: BodyPosition,
    pub confidence: f64,
}

/// A goal post: where it meets the field.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PostDetection {
    pub colour: GoalColour,
    pub foot: PixelPoint,
    /// Its height in the image (pixels), from its foot to its top seen.
    pub height_px: f64,
    /// The post's centre on the floor.
    pub body: BodyPosition,
    pub confidence: f64,
}

/// A goal: both posts seen, its centre between them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GoalDetection {
    pub colour: GoalColour,
    /// The middle of the goal's blob in the image, and its width (pixels).
    pub image: PixelPoint,
    pub width_px: f64,
    pub left: PostDetection,
    pub right: PostDetection,
    pub body: BodyPosition,
    pub confidence: f64,
}

/// One of the striped poles; its colour is that of its outer bands.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PoleDetection {
    pub colour: GoalColour,
    pub foot: PixelPoint,
    pub image: PixelPoint,
    pub height_px: f64,
    pub body: BodyPosition,
    pub confidence: f64,
}

/// Another robot (an obstacle), with the team marker colour when one is seen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RobotDetection {
    pub foot: PixelPoint,
    pub image: PixelPoint,
    pub width_px: f64,
    pub height_px: f64,
    pub marker: Option<ColourClass>,
    pub body: BodyPosition,
    pub confidence: f64,
}

/// A point on the field: where green begins below the background (the border), or the middle
/// of a white line crossed by a scan line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FieldPoint {
    pub image: PixelPoint,
    pub body: BodyPosition,
}

/// Two fitted lines meeting at about a right angle: where (body frame) and the kind seen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CrossingDetection {
    /// The image position of the line point nearest the crossing (for drawing).
    pub image: PixelPoint,
    pub body: BodyPosition,
    pub kind: CrossingKind,
}

/// Everything found in one frame.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Detections {
    pub ball: Option<BallDetection>,
    pub posts: Vec<PostDetection>,
    pub goals: Vec<GoalDetection>,
    pub poles: Vec<PoleDetection>,
    pub robots: Vec<RobotDetection>,
    pub field_border: Vec<FieldPoint>,
    pub line_points: Vec<FieldPoint>,
    pub crossings: Vec<CrossingDetection>,
    /// Pixels classified for this frame (the grid plus the ball's window).
    pub pixels_classified: usize,
}
