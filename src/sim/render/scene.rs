//! What one rendered frame shows and from where: the moving objects (the field is the
//! renderer's), the camera's pose and its motion during the exposure.

use crate::hw::camera::HeadJoints;
use crate::sim::field::{AbsolutePose, AbsolutePosition};
use crate::vocabulary::robot::TeamColour;

/// The ball lying on the floor: its centre is `radius` above `position`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneBall {
    pub position: AbsolutePosition,
    pub radius: f64,
}

/// Another robot: an upright dark body of footprint `radius` with its team's marker.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneRobot {
    pub position: AbsolutePosition,
    pub radius: f64,
    pub team: TeamColour,
}

/// The moving part of the world in one frame (ground truth).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RenderScene {
    /// None while the ball is off the field (being replaced).
    pub ball: Option<SceneBall>,
    /// Every robot but the viewing one.
    pub robots: Vec<SceneRobot>,
}

/// How the camera turns during the exposure (rad/s): the head servos' speeds and the body's
/// turn rate. It blurs the image along the motion.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CameraMotion {
    pub pan_rate: f64,
    pub tilt_rate: f64,
    pub turn_rate: f64,
}

/// How far the body leans from upright (rad): `pitch` forward (+) or backward, `roll` to the
/// side. Zero for a standing robot; a falling one leans ever more, a lying one ~1.5 rad.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyLean {
    pub pitch: f64,
    pub roll: f64,
}

/// Where the camera is at the middle of the exposure: the body's pose on the floor, how it
/// leans and the head joints read back from the servos (the camera sits the profile's height
/// above the feet along the body's axis).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CameraView {
    pub body: AbsolutePose,
    pub head: HeadJoints,
    pub motion: CameraMotion,
    pub lean: BodyLean,
}
