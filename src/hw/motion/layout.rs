//! The servos of a body as motions and the walk see them: name, bus id, model and mounting
//! direction, in the body profile's order (a servo's index is its column everywhere).
//!
//! Joint angles in motion files and the walk are *anatomical* (radians; degrees in files):
//! pitch positive swings a limb forwards, a knee or elbow positive bends it, roll and yaw
//! positive turn outwards (away from the body's mid-plane), head pan positive turns left, tilt
//! positive looks down. A mirror-symmetric posture therefore has the same values on both sides.
//! The goal position is `512 + direction · angle + offset` in position steps.

use crate::hw::servo::model::{position_to_radians, radians_to_position, ServoModel};

#[derive(Debug, Clone, PartialEq)]
pub struct BodyLayout {
    /// The profile's year (2008 or 2009).
    pub profile: u16,
    pub names: Vec<String>,
    pub ids: Vec<u8>,
    pub models: Vec<ServoModel>,
    /// +1 or −1: the servo's mounting direction relative to the anatomical angle.
    pub directions: Vec<f64>,
}

/// What checking motion and offset files needs of the body.
pub type ServoNames = BodyLayout;

impl BodyLayout {
    /// From (name, id, model, direction) per servo, in profile order.
    pub fn new(profile: u16, servos: impl IntoIterator<Item = (String, u8, ServoModel, f64)>) -> BodyLayout {
        let mut layout =
            BodyLayout { profile, names: Vec::new(), ids: Vec::new(), models: Vec::new(), directions: Vec::new() };
        for (name, id, model, direction) in servos {
            layout.names.push(name);
            layout.ids.push(id);
            layout.models.push(model);
            layout.directions.push(if direction < 0.0 { -1.0 } else { 1.0 });
        }
        layout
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

    /// The goal position of servo `index` for an anatomical angle plus the robot's offset.
    pub fn position_of(&self, index: usize, angle: f64, offset: f64) -> u16 {
        radians_to_position(self.direction(index) * angle + offset)
    }

    /// The anatomical angle of servo `index` at `position`, the robot's offset removed.
    pub fn angle_of(&self, index: usize, position: u16, offset: f64) -> f64 {
        self.direction(index) * (position_to_radians(position) - offset)
    }
}
