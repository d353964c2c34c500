//! The shortcut for the many tiles that show one thing: a tile whose cone meets no solid and
//! whose rays all go to the sky, or all fall on one stretch of plain carpet (no paint and no
//! carpet edge under it), takes that one class without a ray being cast.
//!
//! The test is conservative — when it answers, casting every ray of the tile gives that class
//! at every pixel — so the frame's bytes are the same with and without it (a test renders
//! seeded views both ways).
//!
//! Geometry: the tile's cone (axis `a`, half angle `h`, turned into the field) holds rays whose
//! elevation lies within `h` of the axis's elevation `e`. Above the horizon by a margin, every
//! ray misses the floor. Below it, a ray of depression `δ` meets the floor at the ground
//! distance `H / tan δ` from the camera's foot point, and its azimuth is within `Δψ` of the
//! axis's (`sin Δψ = sin h / cos e`): the footprint lies in an annular sector, held by a disk
//! around the sector's middle whose radius is half the radial extent plus the outer arc.

use super::ground::Ground;
use super::labels::SceneObject;
use super::rays::Cone;
use crate::hw::camera::ColourClass;

/// Rays this far above the horizon (radians) surely miss the floor despite `f32` rounding.
const SKY_MARGIN: f64 = 2e-3;
/// Tiles reaching closer than this to the horizon (radians of depression) are left to the
/// pixels: their footprints run too far to be plain carpet.
const GROUND_MIN_DEPRESSION: f64 = 0.02;
/// Slack on the footprint's radius (metres) for the `f32` arithmetic of the pixels.
const FOOTPRINT_SLACK: f64 = 2e-3;

/// The one class and object every ray of a tile with `cone` (camera frame) shows, or None when
/// its pixels may differ. `r` turns camera-frame directions into the field; the optical centre
/// is at `origin` (absolute, `origin[2]` above the floor).
pub fn uniform_class(
    ground: &Ground,
    r: &[[f32; 3]; 3],
    origin: [f32; 3],
    cone: &Cone,
) -> Option<(ColourClass, SceneObject)> {
    let axis = cone.axis.map(f64::from);
    let turned: [f64; 3] = std::array::from_fn(|i| {
        f64::from(r[i][0]) * axis[0] + f64::from(r[i][1]) * axis[1] + f64::from(r[i][2]) * axis[2]
    });
    let norm = (turned[0] * turned[0] + turned[1] * turned[1] + turned[2] * turned[2]).sqrt();
    if norm < 1e-6 {
        return None;
    }
    let half = f64::from(cone.half_angle);
    let elevation = (turned[2] / norm).clamp(-1.0, 1.0).asin();
    if elevation - half > SKY_MARGIN {
        return Some((ColourClass::Unknown, SceneObject::Background));
    }
    let shallowest = -(elevation + half);
    if shallowest < GROUND_MIN_DEPRESSION {
        return None;
    }
    let steepest = (-(elevation - half)).min(std::f64::consts::FRAC_PI_2);
    let height = f64::from(origin[2]);
    let (near, far) = (height / steepest.tan(), height / shallowest.tan());
    let foot = [f64::from(origin[0]), f64::from(origin[1])];
    let horizontal = turned[0].hypot(turned[1]);
    let (centre, radius) = if half >= std::f64::consts::FRAC_PI_2 - elevation.abs() - 1e-6 || horizontal < 1e-9 {
        // The cone holds the vertical: every azimuth, out to the far distance.
        (foot, far)
    } else {
        let spread = (half.sin() / elevation.cos()).clamp(-1.0, 1.0).asin();
        let middle = (near + far) / 2.0;
        let direction = [turned[0] / horizontal, turned[1] / horizontal];
        ([foot[0] + middle * direction[0], foot[1] + middle * direction[1]], (far - near) / 2.0 + far * spread)
    };
    ground.uniform_in_disk(centre[0] as f32, centre[1] as f32, (radius + FOOTPRINT_SLACK) as f32)
}
