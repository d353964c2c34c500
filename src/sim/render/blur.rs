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
    let mut out = Planes::new(planes.width, planes.height);
    if apply_into(&planes, &mut out, motion, max_taps) {
        out
    } else {
        planes
    }
}

/// [`apply`] into `out` (of the same size, its old content overwritten): false, and `out`
/// untouched, when the motion is under half a pixel and the sharp image stands.
pub fn apply_into(planes: &Planes, out: &mut Planes, motion: (f32, f32), max_taps: u32) -> bool {
    let Some(offsets) = taps(motion, max_taps) else {
        return false;
    };
    let (width, height) = (planes.width as usize, planes.height as usize);
    (out.width, out.height) = (planes.width, planes.height);
    for (source, target) in [(&planes.y, &mut out.y), (&planes.u, &mut out.u), (&planes.v, &mut out.v)] {
        target.resize(source.len(), 0.0);
        blur_rows(source, target, 0, (width, height), &offsets);
    }
    true
}

/// The image offsets (pixels, x and y) the blur averages for `motion` with at most `max_taps`
/// samples, without repeats; None when the motion is under half a pixel.
pub fn taps(motion: (f32, f32), max_taps: u32) -> Option<Vec<(i64, i64)>> {
    let length = motion.0.hypot(motion.1);
    if length.is_nan() || length < 0.5 {
        return None;
    }
    let taps = ((length.ceil() as u32) + 1).clamp(2, max_taps.max(2));
    let mut offsets: Vec<(i64, i64)> = (0..taps)
        .map(|k| {
            let share = k as f32 / (taps - 1) as f32 - 0.5;
            ((share * motion.0).round() as i64, (share * motion.1).round() as i64)
        })
        .collect();
    offsets.dedup();
    Some(offsets)
}

/// The blurred rows of one plane from `first_row` on into `target` (whole rows of `width`):
/// each the mean of `source` (the whole sharp plane, `width` × `height`) at the `offsets`,
/// summed in their order. Rows are independent: a frame may blur its bands on several threads.
pub fn blur_rows(
    source: &[f32],
    target: &mut [f32],
    first_row: usize,
    (width, height): (usize, usize),
    offsets: &[(i64, i64)],
) {
    if width == 0 || height == 0 {
        return;
    }
    let weight = 1.0 / offsets.len().max(1) as f32;
    for (row, to) in target.chunks_exact_mut(width).enumerate() {
        let y = first_row + row;
        // The first tap is copied, the others added: the sum in the same order as from zero.
        for (tap, &(ox, oy)) in offsets.iter().enumerate() {
            let sy = (y as i64 + oy).clamp(0, height as i64 - 1) as usize;
            let Some(from) = source.get(sy * width..(sy + 1) * width) else {
                continue;
            };
            if tap == 0 {
                copy_shifted(to, from, ox);
            } else {
                add_shifted(to, from, ox);
            }
        }
        to.iter_mut().for_each(|value| *value *= weight);
    }
}

/// `to[x] = from[clamp(x + shift)]` for a row.
fn copy_shifted(to: &mut [f32], from: &[f32], shift: i64) {
    let width = to.len().min(from.len());
    if width == 0 {
        return;
    }
    let (first, last) = (from[0], from[width - 1]);
    let magnitude = (shift.unsigned_abs() as usize).min(width);
    if shift >= 0 {
        let inner = width - magnitude;
        to[..inner].copy_from_slice(&from[magnitude..width]);
        to[inner..width].fill(last);
    } else {
        to[..magnitude].fill(first);
        to[magnitude..width].copy_from_slice(&from[..width - magnitude]);
    }
}

/// `to[x] += from[clamp(x + shift)]` for a row.
fn add_shifted(to: &mut [f32], from: &[f32], shift: i64) {
    let width = to.len().min(from.len());
    if width == 0 {
        return;
    }
    let (first, last) = (from[0], from[width - 1]);
    let magnitude = (shift.unsigned_abs() as usize).min(width);
    if shift >= 0 {
        let inner = width - magnitude;
        to[..inner].iter_mut().zip(&from[magnitude..width]).for_each(|(t, f)| *t += f);
        to[inner..width].iter_mut().for_each(|t| *t += last);
    } else {
        to[..magnitude].iter_mut().for_each(|t| *t += first);
        to[magnitude..width].iter_mut().zip(&from[..width - magnitude]).for_each(|(t, f)| *t += f);
    }
}
