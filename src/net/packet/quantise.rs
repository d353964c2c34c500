//! Quantised positions for the wire: centimetres and milliradians in `i16`.
//!
//! ±327 m and ±32 rad are far beyond any field, so saturating at the `i16` range loses
//! nothing real; a non-finite value is sent as 0.

use serde::{Deserialize, Serialize};

use crate::world::{BodyPosition, FieldPosition, Pose};

fn centimetres(metres: f64) -> i16 {
    if metres.is_finite() {
        // `as` saturates at the i16 range.
        (metres * 100.0).round() as i16
    } else {
        0
    }
}

fn milliradians(radians: f64) -> i16 {
    if radians.is_finite() {
        (crate::world::geometry::normalize_angle(radians) * 1000.0).round() as i16
    } else {
        0
    }
}

/// A field-frame point in centimetres.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub struct FieldCm {
    pub x: i16,
    pub y: i16,
}

impl FieldCm {
    pub fn from_field(p: FieldPosition) -> Self {
        FieldCm { x: centimetres(p.x), y: centimetres(p.y) }
    }
    pub fn to_field(self) -> FieldPosition {
        FieldPosition::new(f64::from(self.x) / 100.0, f64::from(self.y) / 100.0)
    }
}

/// A body-frame point in centimetres.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub struct BodyCm {
    pub x: i16,
    pub y: i16,
}

impl BodyCm {
    pub fn from_body(p: BodyPosition) -> Self {
        BodyCm { x: centimetres(p.x), y: centimetres(p.y) }
    }
    pub fn to_body(self) -> BodyPosition {
        BodyPosition::new(f64::from(self.x) / 100.0, f64::from(self.y) / 100.0)
    }
}

/// A pose: position in centimetres, heading in milliradians (−π, π].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub struct PoseCm {
    pub position: FieldCm,
    pub heading_mrad: i16,
}

impl PoseCm {
    pub fn from_pose(pose: Pose) -> Self {
        PoseCm { position: FieldCm::from_field(pose.position), heading_mrad: milliradians(pose.heading) }
    }
    pub fn to_pose(self) -> Pose {
        let p = self.position.to_field();
        Pose::new(p.x, p.y, f64::from(self.heading_mrad) / 1000.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantisation_keeps_a_centimetre_and_a_milliradian() {
        let pose = Pose::new(2.345, -1.994, 3.0);
        let back = PoseCm::from_pose(pose).to_pose();
        assert!((back.position.x - 2.35).abs() < 1e-9 && (back.position.y + 1.99).abs() < 1e-9);
        assert!((back.heading - 3.0).abs() < 0.0005);
    }

    #[test]
    fn out_of_range_values_saturate_and_nan_becomes_zero() {
        assert_eq!(FieldCm::from_field(FieldPosition::new(1e9, -1e9)), FieldCm { x: i16::MAX, y: i16::MIN });
        assert_eq!(FieldCm::from_field(FieldPosition::new(f64::NAN, f64::INFINITY)), FieldCm { x: 0, y: 0 });
    }
}
