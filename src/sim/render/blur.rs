//! Motion blur (seed §1.2 names it the main difficulty): the camera turns during the exposure
//! (head servos, body turn), so each pixel integrates the scene along a short path. The path is
//! taken as the image motion of the optical axis's scene point between the exposure's start and
//! end, the same for the whole image, and the sharp image is averaged along it.

use nalgebra::{Rotation3, Vector3};

use super::sensor::Planes;
use crate::hw::camera::{CameraRay, Lens};

/// How far (pixels, x and y) the scene point on the optical axis at mid-exposure moves in the
/// image from the exposure's start to its end. `rotation_at(dt)` is the camera's rotation `dt`
/// seconds after the middle.
pub fn image_motion(lens: &Lens, rotation_at: impl Fn(f64) -> Rotation3<f64>, exposure_s: f64) -> (f32, f32) {
    if exposure_s <= 0.0 {
        return (0.0, 0.0);
    }
    let scene_point = rotation_at(0.0) * Vector3::x();
    let seen = |dt: f64| lens.project(CameraRay(rotation_at(dt).inverse() * scene_point));
    match (seen(-exposure_s / 2.0), seen(exposure_s / 2.0)) {
        (Some(start), Some(end)) => ((end.x - start.x) as f32, (end.y - start.y) as f32),
        _ => (0.0, 0.0),
    }
}

/// The planes averaged along `motion` with at most `max_taps` samples; unchanged when the
/// motion is under half a pixel.
pub fn apply(planes: Planes, motion: (f32, f32), max_taps: u32) -> Planes {
    let length = motion.0.hypot(motion.1);
    if length.is_nan() || length < 0.5 {
        return planes;
    }
    let taps = ((length.ceil() as u32) + 1).clamp(2, max_taps.max(2));
    let mut offsets: Vec<(i64, i64)> = (0..taps)
        .map(|k| {
            let share = k as f32 / (taps - 1) as f32 - 0.5;
            ((share * motion.0).round() as i64, (share * motion.1).round() as i64)
        })
        .collect();
    offsets.dedup();
    let (width, height) = (i64::from(planes.width), i64::from(planes.height));
    let mut out = Planes::new(planes.width, planes.height);
    let weight = 1.0 / offsets.len() as f32;
    for (source, target) in [(&planes.y, &mut out.y), (&planes.u, &mut out.u), (&planes.v, &mut out.v)] {
        for y in 0..height {
            for x in 0..width {
                let mut sum = 0.0;
                for &(ox, oy) in &offsets {
                    let (sx, sy) = ((x + ox).clamp(0, width - 1), (y + oy).clamp(0, height - 1));
                    sum += source.get((sy * width + sx) as usize).copied().unwrap_or(0.0);
                }
                if let Some(value) = target.get_mut((y * width + x) as usize) {
                    *value = sum * weight;
                }
            }
        }
    }
    out
}
