//! Leg kinematics: foot pose ↔ joint angles, for the 2009 double-knee leg and the 2008 leg.
//!
//! Frame: the hip frame of one leg, metres, +x forwards, +y left, +z up; the origin is the hip
//! joint (where the yaw, roll and pitch axes meet). The foot point is the centre of the sole.
//!
//! The chain, from the hip: yaw (about z) → roll (about x) → pitch (about y) → thigh →
//! knee(s) → shin → ankle pitch → ankle roll → foot height down to the sole. A 2009 leg has two
//! knee servos joined by a short knee link; both bend by half of the knee angle, so thigh and shin
//! stay symmetric and the leg moves equally well forwards and backwards (seed §1.3.2). The 2008
//! leg has one knee and no knee link: the same formulas with `knee_link = 0`.
//!
//! Joint angle conventions (radians, before the per-servo sign and centre of the body profile):
//! hip pitch positive swings the leg forwards, knee positive bends the knee (shin backwards),
//! roll positive moves the foot to the left, yaw positive turns the toes to the left. The ankle
//! angles keep the sole parallel to the ground: `ankle_pitch = hip_pitch − knee` and
//! `ankle_roll = −hip_roll`.

use nalgebra::{Rotation3, Vector3};
use serde::{Deserialize, Serialize};

use crate::config::Validation;

/// Lengths of one leg, metres (from `[hardware.walk.gen2009.leg]` / `gen2008.leg`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LegGeometry {
    /// Hip pitch axis to the (upper) knee axis.
    pub thigh: f64,
    /// Upper knee axis to lower knee axis; 0 for a leg with one knee.
    pub knee_link: f64,
    /// (Lower) knee axis to the ankle axis.
    pub shin: f64,
    /// Ankle axis down to the sole.
    pub foot_height: f64,
    /// Lateral distance of each hip joint from the body centre.
    pub hip_offset: f64,
    /// Largest knee bend the servos allow (radians, whole knee).
    pub knee_max: f64,
}

impl LegGeometry {
    /// Checks ranges; keys are reported under `prefix`.
    pub fn validate(&self, v: &mut Validation, prefix: &str) {
        let key = |name: &str| format!("{prefix}.{name}");
        v.range(&key("thigh"), self.thigh, 0.02, 0.5);
        v.range(&key("knee_link"), self.knee_link, 0.0, 0.2);
        v.range(&key("shin"), self.shin, 0.02, 0.5);
        v.range(&key("foot_height"), self.foot_height, 0.0, 0.2);
        v.range(&key("hip_offset"), self.hip_offset, 0.0, 0.3);
        v.range(&key("knee_max"), self.knee_max, 0.5, 3.0);
    }

    /// Hip (ankle axis) to ankle distance for a whole-knee bend `knee`.
    fn reach(&self, knee: f64) -> f64 {
        let (along, across) = self.knee_frame(knee);
        (along * along + across * across).sqrt()
    }

    /// The hip→ankle vector in the frame of the knee link: (along the link, forwards of it).
    fn knee_frame(&self, knee: f64) -> (f64, f64) {
        let half = knee / 2.0;
        let along = (self.thigh + self.shin) * half.cos() + self.knee_link;
        let across = (self.thigh - self.shin) * half.sin();
        (along, across)
    }

    /// The longest hip→ankle distance (leg stretched).
    pub fn max_reach(&self) -> f64 {
        self.reach(0.0)
    }

    /// The shortest hip→ankle distance (knee at its limit).
    pub fn min_reach(&self) -> f64 {
        self.reach(self.knee_max)
    }
}

/// Where a foot should be: sole centre in the hip frame plus the foot's yaw; the sole is flat.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FootTarget {
    pub position: Vector3<f64>,
    pub yaw: f64,
}

/// The joint angles of one leg (radians). For a one-knee leg `knee_upper + knee_lower` is the knee.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LegAngles {
    pub hip_yaw: f64,
    pub hip_roll: f64,
    pub hip_pitch: f64,
    pub knee_upper: f64,
    pub knee_lower: f64,
    pub ankle_pitch: f64,
    pub ankle_roll: f64,
}

impl LegAngles {
    pub fn knee(&self) -> f64 {
        self.knee_upper + self.knee_lower
    }
}

/// Where a foot is: sole centre in the hip frame and the sole's orientation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FootPose {
    pub position: Vector3<f64>,
    pub rotation: Rotation3<f64>,
}

impl FootPose {
    /// Yaw of the foot (rotation about z), radians.
    ///
    /// The yaw part of `Rotation3::euler_angles`, computed alone (bit-identical to it; the
    /// roll it would also compute costs an `atan2` per foot and body cycle).
    pub fn yaw(&self) -> f64 {
        let m = self.rotation.matrix();
        let (m00, m10, m20) = (m[(0, 0)], m[(1, 0)], m[(2, 0)]);
        if m20.abs() < 1.0 {
            let pitch = -m20.asin();
            let pitch_cos = pitch.cos();
            (m10 / pitch_cos).atan2(m00 / pitch_cos)
        } else {
            0.0
        }
    }
    /// How far the sole is tilted from flat, radians (0 = flat on level ground).
    pub fn tilt(&self) -> f64 {
        let normal = self.rotation * Vector3::z();
        normal.z.clamp(-1.0, 1.0).acos()
    }
}

/// A target the leg cannot reach.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("foot target at hip distance {distance:.4} m is out of reach ({min:.4} ..= {max:.4} m)")]
pub struct Unreachable {
    pub distance: f64,
    pub min: f64,
    pub max: f64,
}

/// Inverse kinematics: joint angles that put the sole flat at `target`.
pub fn inverse(leg: &LegGeometry, target: &FootTarget) -> Result<LegAngles, Unreachable> {
    let yaw = target.yaw;
    // The ankle point is straight above the flat sole.
    let ankle = target.position + Vector3::new(0.0, 0.0, leg.foot_height);
    // Into the yawed hip frame.
    let local = Rotation3::from_axis_angle(&Vector3::z_axis(), -yaw) * ankle;
    let hip_roll = local.y.atan2(-local.z);
    let planar_down = (local.y * local.y + local.z * local.z).sqrt();
    let distance = (local.x * local.x + planar_down * planar_down).sqrt();
    let (min, max) = (leg.min_reach(), leg.max_reach());
    if !(distance >= min - 1e-12 && distance <= max + 1e-12 && distance.is_finite()) {
        return Err(Unreachable { distance, min, max });
    }
    let knee = knee_for_reach(leg, distance);
    let (along, across) = leg.knee_frame(knee);
    // Angle of the hip→ankle line from straight down towards forwards, and of the knee link.
    let direction = local.x.atan2(planar_down);
    let link = direction - across.atan2(along);
    let hip_pitch = link + knee / 2.0;
    Ok(LegAngles {
        hip_yaw: yaw,
        hip_roll,
        hip_pitch,
        knee_upper: knee / 2.0,
        knee_lower: knee / 2.0,
        ankle_pitch: hip_pitch - knee,
        ankle_roll: -hip_roll,
    })
}

/// The knee bend whose reach is `distance`, in closed form.
///
/// With `h` half the knee bend, `c = cos h`, thigh `T`, shin `S` and knee link `L`, the squared
/// reach is `4·T·S·c² + 2·(T+S)·L·c + L² + (T−S)²` (from [`LegGeometry::knee_frame`]): a
/// quadratic in `c` whose positive root is taken in the cancellation-free form
/// `c = 2q / (b + √(b² + 4aq))`, `q = d² − L² − (T−S)²`. The bend is clamped to
/// `0 ..= knee_max` (the caller has checked the distance against both reaches). One `acos`
/// instead of a bisection that evaluated the reach (a `sin_cos`) 60 times.
fn knee_for_reach(leg: &LegGeometry, distance: f64) -> f64 {
    let (thigh, shin, link) = (leg.thigh, leg.shin, leg.knee_link);
    let a = 4.0 * thigh * shin;
    let b = 2.0 * (thigh + shin) * link;
    let q = distance * distance - link * link - (thigh - shin) * (thigh - shin);
    let denominator = b + (b * b + 4.0 * a * q).max(0.0).sqrt();
    let cosine = if denominator > 0.0 { 2.0 * q / denominator } else { 1.0 };
    let knee = 2.0 * cosine.clamp(-1.0, 1.0).acos();
    if knee.is_finite() {
        knee.clamp(0.0, leg.knee_max)
    } else {
        0.0
    }
}

/// Forward kinematics: where the sole is for the given joint angles (e.g. present positions).
pub fn forward(leg: &LegGeometry, angles: &LegAngles) -> FootPose {
    let z = Vector3::z_axis();
    let x = Vector3::x_axis();
    let y = Vector3::y_axis();
    // Positive pitch swings the leg forwards: a rotation about −y in the right-handed frame.
    let hip = Rotation3::from_axis_angle(&z, angles.hip_yaw)
        * Rotation3::from_axis_angle(&x, angles.hip_roll)
        * Rotation3::from_axis_angle(&y, -angles.hip_pitch);
    let down = Vector3::new(0.0, 0.0, -1.0);
    let knee_upper = hip * Rotation3::from_axis_angle(&y, angles.knee_upper);
    let knee_lower = knee_upper * Rotation3::from_axis_angle(&y, angles.knee_lower);
    let ankle = knee_lower * Rotation3::from_axis_angle(&y, angles.ankle_pitch);
    let foot = ankle * Rotation3::from_axis_angle(&x, angles.ankle_roll);
    let position = hip * (down * leg.thigh)
        + knee_upper * (down * leg.knee_link)
        + knee_lower * (down * leg.shin)
        + foot * (down * leg.foot_height);
    FootPose { position, rotation: foot }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn double_knee() -> LegGeometry {
        LegGeometry { thigh: 0.1, knee_link: 0.03, shin: 0.1, foot_height: 0.035, hip_offset: 0.05, knee_max: 2.4 }
    }

    #[test]
    fn stretched_leg_points_straight_down() {
        let leg = double_knee();
        let pose = forward(&leg, &LegAngles::default());
        let expected = -(leg.thigh + leg.knee_link + leg.shin + leg.foot_height);
        assert!((pose.position - Vector3::new(0.0, 0.0, expected)).norm() < 1e-12);
        assert!(pose.tilt() < 1e-12);
    }

    #[test]
    fn out_of_reach_is_an_error() {
        let leg = double_knee();
        let target = FootTarget { position: Vector3::new(0.0, 0.0, -1.0), yaw: 0.0 };
        assert!(inverse(&leg, &target).is_err());
    }

    #[test]
    fn knee_for_reach_inverts_the_reach() {
        let asymmetric = LegGeometry {
            thigh: 0.12,
            knee_link: 0.02,
            shin: 0.09,
            foot_height: 0.03,
            hip_offset: 0.05,
            knee_max: 2.2,
        };
        let one_knee = LegGeometry { knee_link: 0.0, ..double_knee() };
        for leg in [double_knee(), asymmetric, one_knee] {
            for step in 0..=100 {
                let knee = leg.knee_max * f64::from(step) / 100.0;
                let distance = leg.reach(knee);
                let solved = knee_for_reach(&leg, distance);
                assert!((leg.reach(solved) - distance).abs() < 1e-12, "{leg:?} knee {knee}");
                if knee > 0.05 {
                    assert!((solved - knee).abs() < 1e-9, "{leg:?} knee {knee} solved {solved}");
                }
            }
        }
    }

    #[test]
    fn inverse_then_forward_returns_the_target() {
        let leg = double_knee();
        let target = FootTarget { position: Vector3::new(0.03, -0.02, -0.24), yaw: 0.2 };
        let angles = inverse(&leg, &target).unwrap_or_default();
        let pose = forward(&leg, &angles);
        assert!((pose.position - target.position).norm() < 1e-12, "{:?}", pose.position);
        assert!(pose.tilt() < 1e-6, "tilt {}", pose.tilt());
        assert!((pose.yaw() - 0.2).abs() < 1e-12);
        assert_eq!(pose.yaw().to_bits(), pose.rotation.euler_angles().2.to_bits());
    }
}
