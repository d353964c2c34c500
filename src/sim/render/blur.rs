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
        // The first tap is copied, the others added: the sum in the same order as from zero;
        // the last tap's pass also scales (the same operations, one pass fewer).
        let last = offsets.len().saturating_sub(1);
        for (tap, &(ox, oy)) in offsets.iter().enumerate() {
            let sy = (y as i64 + oy).clamp(0, height as i64 - 1) as usize;
            let Some(from) = source.get(sy * width..(sy + 1) * width) else {
                continue;
            };
            match (tap == 0, tap == last) {
                (true, true) => copy_shifted(to, from, ox, Some(weight)),
                (true, false) => copy_shifted(to, from, ox, None),
                (false, true) => add_shifted(to, from, ox, Some(weight)),
                (false, false) => add_shifted(to, from, ox, None),
            }
        }
    }
}

/// A row of `width` read at `x + shift`, clamped at its ends: the target range read from the
/// source range, and the target range repeating the edge value `from[edge_source]`.
struct Shifted {
    target: std::ops::Range<usize>,
    source: std::ops::Range<usize>,
    edge: std::ops::Range<usize>,
    edge_source: usize,
}

impl Shifted {
    fn new(width: usize, shift: i64) -> Shifted {
        let magnitude = (shift.unsigned_abs() as usize).min(width);
        if shift >= 0 {
            Shifted {
                target: 0..width - magnitude,
                source: magnitude..width,
                edge: width - magnitude..width,
                edge_source: width - 1,
            }
        } else {
            Shifted { target: magnitude..width, source: 0..width - magnitude, edge: 0..magnitude, edge_source: 0 }
        }
    }
}

/// `to[x] = from[clamp(x + shift)]` for a row, times `scale` when given.
fn copy_shifted(to: &mut [f32], from: &[f32], shift: i64, scale: Option<f32>) {
    let width = to.len().min(from.len());
    if width == 0 {
        return;
    }
    let (to, from) = (&mut to[..width], &from[..width]);
    let Shifted { target, source, edge, edge_source } = Shifted::new(width, shift);
    let fill = from[edge_source];
    match scale {
        None => {
            to[target].copy_from_slice(&from[source]);
            to[edge].fill(fill);
        }
        Some(scale) => {
            to[target].iter_mut().zip(&from[source]).for_each(|(t, f)| *t = f * scale);
            to[edge].fill(fill * scale);
        }
    }
}

/// `to[x] += from[clamp(x + shift)]` for a row, the sum then times `scale` when given.
fn add_shifted(to: &mut [f32], from: &[f32], shift: i64, scale: Option<f32>) {
    let width = to.len().min(from.len());
    if width == 0 {
        return;
    }
    let (to, from) = (&mut to[..width], &from[..width]);
    let Shifted { target, source, edge, edge_source } = Shifted::new(width, shift);
    let fill = from[edge_source];
    match scale {
        None => {
            to[target].iter_mut().zip(&from[source]).for_each(|(t, f)| *t += f);
            to[edge].iter_mut().for_each(|t| *t += fill);
        }
        Some(scale) => {
            to[target].iter_mut().zip(&from[source]).for_each(|(t, f)| *t = (*t + f) * scale);
            to[edge].iter_mut().for_each(|t| *t = (*t + fill) * scale);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each pixel as the mean of its taps, one pixel at a time: the sum in the taps' order from
    /// the first, then scaled, with the source clamped at the plane's edges.
    fn pixel_by_pixel(source: &[f32], (width, height): (usize, usize), offsets: &[(i64, i64)]) -> Vec<f32> {
        let weight = 1.0 / offsets.len() as f32;
        let mut out = Vec::with_capacity(width * height);
        for y in 0..height as i64 {
            for x in 0..width as i64 {
                let at = |&(ox, oy): &(i64, i64)| {
                    let (sx, sy) = ((x + ox).clamp(0, width as i64 - 1), (y + oy).clamp(0, height as i64 - 1));
                    source[sy as usize * width + sx as usize]
                };
                let mut taps = offsets.iter();
                let first = taps.next().map_or(0.0, at);
                out.push(taps.fold(first, |sum, tap| sum + at(tap)) * weight);
            }
        }
        out
    }

    #[test]
    fn the_rows_equal_the_mean_of_the_taps_bit_for_bit() {
        let (width, height) = (37, 11);
        let source: Vec<f32> = (0..width * height).map(|k| ((k * 7919) % 1013) as f32 * 0.37 + 0.011).collect();
        let motions = [(0.7, 0.0), (3.4, -1.2), (-5.0, 2.5), (-0.2, 0.6), (60.0, 0.0), (-2.0, -30.0)];
        for motion in motions {
            let offsets = taps(motion, 8).unwrap_or_else(|| panic!("{motion:?} blurs"));
            let mut blurred = vec![f32::NAN; width * height];
            blur_rows(&source, &mut blurred, 0, (width, height), &offsets);
            let expected = pixel_by_pixel(&source, (width, height), &offsets);
            let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&blurred), bits(&expected), "motion {motion:?}, taps {offsets:?}");
        }
        // One tap (a motion rounding to no shift at all): the sharp row itself.
        let mut single = vec![0.0; width * height];
        blur_rows(&source, &mut single, 0, (width, height), &[(0, 0)]);
        assert_eq!(single, source);
    }
}
