//! The servos of a body as motions and the walk see them: name, bus id, model and mounting
//! direction, in the body profile's order (a servo's index is its column everywhere).
//!
//! Joint angles in motion files and the walk are *anatomical* (radians; degrees in files):
//! pitch positive swings a limb forwards, a knee or elbow positive bends it, roll and yaw
//! positive turn outwards (away from the body's mid-plane), head pan positive turns left, tilt
//! positive looks down. A mirror-symmetric posture therefore has the same values on both sides.
//! The goal position is `512 + direction · angle + offset` in position steps.

use crate::hw::servo::model::{position_to_radians, radians_to_position, ServoModel};
use crate::hw::servo::profile::BodyProfile;

#[derive(Debug, Clone, PartialEq)]
pub struct BodyLayout {
    /// The profile's year (2008 or 2009).
    pub profile: u16,
    pub names: Vec<String>,
    pub ids: Vec<u8>,
    pub models: Vec<ServoModel>,
    /// +1 or −1: the servo's mounting direction relative to the anatomical angle.
    pub directions: Vec<f64>,
    /// The joint's mechanical range (positions).
    pub limits: Vec<(u16, u16)>,
    /// The servo moves a leg (a fault there stops the walk; elsewhere it does not).
    pub is_leg: Vec<bool>,
}

/// What checking motion and offset files needs of the body.
pub type ServoNames = BodyLayout;

impl BodyLayout {
    /// The layout of a body profile (a mirrored servo turns the other way).
    pub fn from_profile(body: &BodyProfile) -> BodyLayout {
        BodyLayout {
            profile: u16::from(body.generation.body()),
            names: body.servo.iter().map(|s| s.name.clone()).collect(),
            ids: body.servo.iter().map(|s| s.id).collect(),
            models: body.servo.iter().map(|s| s.model).collect(),
            directions: body.servo.iter().map(|s| if s.inverted { -1.0 } else { 1.0 }).collect(),
            limits: body.servo.iter().map(|s| (s.min_position, s.max_position)).collect(),
            is_leg: body.servo.iter().map(|s| s.limb.is_leg()).collect(),
        }
    }

    pub fn len(&self) -> usize {
        self.names.len()
    }

    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    pub fn index_of_id(&self, id: u8) -> Option<usize> {
        self.ids.iter().position(|&i| i == id)
    }

    pub fn name(&self, index: usize) -> &str {
        self.names.get(index).map(String::as_str).unwrap_or("?")
    }

    fn direction(&self, index: usize) -> f64 {
        self.directions.get(index).copied().unwrap_or(1.0)
    }

    /// The goal position of servo `index` for an anatomical angle plus the robot's offset,
    /// kept inside the joint's mechanical range.
    pub fn position_of(&self, index: usize, angle: f64, offset: f64) -> u16 {
        let position = radians_to_position(self.direction(index) * angle + offset);
        match self.limits.get(index) {
            Some(&(low, high)) if low <= high => position.clamp(low, high),
            _ => position,
        }
    }

    /// The anatomical angle range (degrees) of servo `index` with no offset.
    pub fn angle_range_deg(&self, index: usize) -> (f64, f64) {
        let (low, high) = self.limits.get(index).copied().unwrap_or((0, 1023));
        let a = self.angle_of(index, low, 0.0).to_degrees();
        let b = self.angle_of(index, high, 0.0).to_degrees();
        (a.min(b), a.max(b))
    }

    pub fn is_leg(&self, index: usize) -> bool {
        self.is_leg.get(index).copied().unwrap_or(false)
    }

    /// The anatomical angle of servo `index` at `position`, the robot's offset removed.
    pub fn angle_of(&self, index: usize, position: u16, offset: f64) -> f64 {
        self.direction(index) * (position_to_radians(position) - offset)
    }
}
