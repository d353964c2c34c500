//! Fitting the simulator's analytic camera model (`[perception.gen2009]` in
//! configs/sim/perception.toml) to the robot's own vision on the seeded scenes of
//! [`perception_scenes`](super::perception_scenes). The ball's parameters are read off its
//! samples —
//!
//! * `ball_falloff_start` and `ball_max_range`: the distance up to which the vision finds the
//!   ball at its near rate, and the one at which the rate, falling linearly, reaches none
//!   (fitted to the distance bins' rates, [`falloff`]);
//! * `fov_edge`: the far end of the border-share bins (the larger image coordinate of the
//!   model's ±1 image) in which the vision finds at least half as many balls as close by, where
//!   the fisheye squeezes the ball to a few pixels;
//! * `ball_detection_probability`: the share of balls the vision finds nearer than the falloff
//!   and inside the edge;
//! * `ball_noise_base` + `ball_noise_per_metre` · distance: the per-axis error of the found
//!   balls near the image centre, a line fitted through the distance bins, and
//!   `image_edge_noise` the growth towards the border on top of it;
//! * `ball_false_positive_rate`: frames with a ball the vision saw where none was;
//!
//! and the goals', poles' and robots' detection probability, noise line, range and false
//! sightings (rate per frame, and how far out they lie) alike, inside
//! the ball's field-of-view edge ([`object_calibration`](super::object_calibration)). The
//! fitted lines hold the noise's growth with distance, so `edge_noise` is 0 in a fitted model.

use serde::Serialize;

use super::object_calibration::{fit_object, ObjectFit};
use super::perception_scenes::FARTHEST_BALL as FARTHEST;
pub use super::perception_scenes::{sample, shipped_vision, BallSample, ObjectSample, Samples};
use crate::sim::config::CameraConfig;
use crate::sim::perception::ObjectKind;

/// Width of a distance bin (m) and of a border-share bin.
pub const DISTANCE_BIN: f64 = 0.5;
const BORDER_BIN: f64 = 0.1;
/// A bin counts as seeing when it finds at least this share of the near, central rate.
pub const HALF: f64 = 0.5;

/// One distance bin of the measured ball: detection rate and error.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DistanceBin {
    pub from_m: f64,
    pub to_m: f64,
    pub shown: usize,
    pub found: usize,
    pub detection_rate: f64,
    /// Root mean square of the per-axis error (m) of the found balls.
    pub error_rms_m: f64,
    /// Mean distance error (m) of the found balls.
    pub distance_error_mean_m: f64,
}

/// The fitted model and what it was fitted from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PerceptionFit {
    pub model: CameraConfig,
    pub scenes: usize,
    pub visible: usize,
    pub found: usize,
    pub false_balls: usize,
    pub by_distance: Vec<DistanceBin>,
    /// The goals', poles' and robots' fits, in [`ObjectKind::ALL`]'s order.
    pub objects: Vec<ObjectFit>,
}

/// Rate of `found` among `shown`, 0 for none shown.
pub fn rate(found: usize, shown: usize) -> f64 {
    if shown == 0 {
        0.0
    } else {
        found as f64 / shown as f64
    }
}

/// The end of the run of bins from the first outwards whose detection rate is at least half
/// `reference`; `bins` are (upper edge, shown, found).
pub fn seeing_edge(bins: &[(f64, usize, usize)], reference: f64) -> f64 {
    let mut edge = bins.first().map_or(0.0, |b| b.0);
    for &(upper, shown, found) in bins {
        // A bin with too few samples to tell continues the run.
        if shown >= 5 && rate(found, shown) < HALF * reference {
            break;
        }
        edge = upper;
    }
    edge
}

/// Mean of the per-axis squared error of a found ball.
pub fn squared(error: (f64, f64)) -> f64 {
    (error.0 * error.0 + error.1 * error.1) / 2.0
}

/// The line `base + per_metre · distance` (both at least 0) through the root mean square
/// errors of the distance bins of `errors` (distance, squared per-axis error) up to `farthest`,
/// each bin weighed by its samples; None without two bins of at least three samples.
pub fn noise_line(errors: &[(f64, f64)], farthest: f64) -> Option<(f64, f64)> {
    let (mut sw, mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for k in 0..(farthest / DISTANCE_BIN).ceil() as usize {
        let (from, to) = (k as f64 * DISTANCE_BIN, (k + 1) as f64 * DISTANCE_BIN);
        let bin: Vec<&(f64, f64)> = errors.iter().filter(|e| e.0 >= from && e.0 < to).collect();
        if bin.len() < 3 {
            continue;
        }
        let w = bin.len() as f64;
        let x = bin.iter().map(|e| e.0).sum::<f64>() / w;
        let y = (bin.iter().map(|e| e.1).sum::<f64>() / w).sqrt();
        (sw, sx, sy, sxx, sxy) = (sw + w, sx + w * x, sy + w * y, sxx + w * x * x, sxy + w * x * y);
    }
    let denominator = sw * sxx - sx * sx;
    if sw <= 0.0 || denominator.abs() <= 1e-12 {
        return None;
    }
    let slope = ((sw * sxy - sx * sy) / denominator).max(0.0);
    Some((((sy - slope * sx) / sw).max(0.0), slope))
}

/// Fits the model to `samples`, keeping the rest of `shipped` (rate, lens).
pub fn fit(samples: &Samples, shipped: &CameraConfig) -> PerceptionFit {
    let mut fitted = fit_ball(&samples.balls, shipped);
    // The fitted noise lines hold the growth with distance themselves.
    fitted.model.edge_noise = 0.0;
    for kind in ObjectKind::ALL {
        let object = fit_object(samples, kind, fitted.model.fov_edge, shipped);
        fitted.model = fitted.model.with_object(kind, object.model);
        fitted.objects.push(object);
    }
    fitted
}

/// Fits the ball's part of the model to `samples`, keeping the rest of `shipped`.
pub fn fit_ball(samples: &[BallSample], shipped: &CameraConfig) -> PerceptionFit {
    let visible: Vec<&BallSample> = samples.iter().filter(|s| s.visible).collect();
    let count = |filter: &dyn Fn(&BallSample) -> bool| {
        let shown = visible.iter().filter(|s| filter(s)).count();
        let found = visible.iter().filter(|s| filter(s) && s.error.is_some()).count();
        (shown, found)
    };
    let (near_shown, near_found) = count(&|s| s.distance <= 2.0 && s.border <= 0.5);
    let reference = rate(near_found, near_shown);
    let central: Vec<(f64, bool)> =
        visible.iter().filter(|s| s.border <= 0.6).map(|s| (s.distance, s.error.is_some())).collect();
    let (falloff_start, range) = falloff(&central);
    let ball_max_range = range.max(shipped.min_range);
    let ball_falloff_start = falloff_start.clamp(shipped.min_range, ball_max_range);
    let border_bins: Vec<(f64, usize, usize)> = (0..(1.0 / BORDER_BIN).round() as usize)
        .map(|k| {
            let (from, to) = (k as f64 * BORDER_BIN, (k + 1) as f64 * BORDER_BIN);
            let (shown, found) =
                count(&|s| s.border >= from && s.border < to + 1e-9 && s.distance <= ball_falloff_start.min(3.0));
            (to, shown, found)
        })
        .collect();
    let fov_edge = seeing_edge(&border_bins, reference).clamp(0.1, 1.0);
    let (shown, found) = count(&|s| s.distance <= ball_falloff_start && s.border <= fov_edge);
    let detection_probability = rate(found, shown);
    let inside = |s: &BallSample| s.distance <= ball_max_range && s.border <= fov_edge;

    // The noise near the image centre: a line through the distance bins' RMS errors.
    let errors: Vec<(f64, f64, f64)> = visible
        .iter()
        .filter(|s| inside(s))
        .filter_map(|s| s.error.map(|e| (s.distance, s.border, squared(e))))
        .collect();
    let central: Vec<(f64, f64)> = errors.iter().filter(|e| e.1 <= 0.5).map(|e| (e.0, e.2)).collect();
    let (noise_base, noise_per_metre) =
        noise_line(&central, FARTHEST).unwrap_or((shipped.ball_noise_base, shipped.ball_noise_per_metre));
    // Towards the border: (1 + k·b²) fitted through the border bins' error ratios.
    let (mut num, mut den) = (0.0, 0.0);
    for k in 0..(1.0 / BORDER_BIN).round() as usize {
        let (from, to) = (k as f64 * BORDER_BIN, (k + 1) as f64 * BORDER_BIN);
        let ratios: Vec<f64> = errors
            .iter()
            .filter(|e| e.1 >= from && e.1 < to)
            .map(|e| e.2 / (noise_base + noise_per_metre * e.0).max(1e-4).powi(2))
            .collect();
        if ratios.len() < 3 {
            continue;
        }
        let w = ratios.len() as f64;
        let b = (from + to) / 2.0;
        let excess = (ratios.iter().sum::<f64>() / w).sqrt() - 1.0;
        num += w * b * b * excess;
        den += w * b.powi(4);
    }
    let image_edge_noise = if den > 0.0 { (num / den).clamp(0.0, 10.0) } else { 0.0 };
    let false_balls = samples.iter().filter(|s| s.false_ball).count();
    let model = CameraConfig {
        ball_max_range,
        ball_falloff_start,
        fov_edge,
        ball_detection_probability: detection_probability,
        ball_noise_base: noise_base,
        ball_noise_per_metre: noise_per_metre,
        image_edge_noise,
        ball_false_positive_rate: rate(false_balls, samples.len()),
        ..shipped.clone()
    };
    PerceptionFit {
        model,
        scenes: samples.len(),
        visible: visible.len(),
        found: visible.iter().filter(|s| s.error.is_some()).count(),
        false_balls,
        by_distance: by_distance(&visible),
        objects: Vec::new(),
    }
}

/// Width of the bins the falloff is fitted on (m), and the step of its grid search.
const FALLOFF_BIN: f64 = 0.25;
const FALLOFF_STEP: f64 = 0.05;

/// The ball's detection falloff from `samples` (distance, found): the distance up to which the
/// rate holds (`p0`, the rate nearer than it) and the range at which it has fallen linearly to
/// none, the pair whose model `p0 · share(d)` is nearest to the bins' rates (squared
/// differences weighed by the bins' samples), searched on a grid from the nearest bin out to
/// two metres beyond the farthest sample. The first best pair wins: the same samples give the
/// same fit.
pub fn falloff(samples: &[(f64, bool)]) -> (f64, f64) {
    let farthest = samples.iter().map(|s| s.0).fold(0.0, f64::max);
    let bins: Vec<(f64, f64, f64)> = (0..(farthest / FALLOFF_BIN).ceil() as usize + 1)
        .filter_map(|k| {
            let (from, to) = (k as f64 * FALLOFF_BIN, (k + 1) as f64 * FALLOFF_BIN);
            let bin: Vec<&(f64, bool)> = samples.iter().filter(|s| s.0 >= from && s.0 < to).collect();
            let shown = bin.len();
            (shown > 0).then(|| {
                let mean = bin.iter().map(|s| s.0).sum::<f64>() / shown as f64;
                (mean, shown as f64, rate(bin.iter().filter(|s| s.1).count(), shown))
            })
        })
        .collect();
    let steps = |from: f64, to: f64| {
        let count = ((to - from) / FALLOFF_STEP).floor().max(0.0) as usize;
        (0..=count).map(move |k| from + k as f64 * FALLOFF_STEP)
    };
    let mut best = (farthest, farthest, f64::INFINITY);
    for start in steps(FALLOFF_BIN, farthest) {
        let (near, found) =
            samples.iter().filter(|s| s.0 <= start).fold((0, 0), |(n, f), s| (n + 1, f + usize::from(s.1)));
        let p0 = rate(found, near);
        for end in steps(start, farthest + 2.0) {
            let share = |d: f64| {
                if d <= start {
                    1.0
                } else {
                    ((end - d) / (end - start).max(1e-9)).clamp(0.0, 1.0)
                }
            };
            let cost: f64 = bins.iter().map(|&(d, w, r)| w * (r - p0 * share(d)).powi(2)).sum();
            if cost < best.2 {
                best = (start, end, cost);
            }
        }
    }
    (best.0, best.1)
}

/// Detection rate and errors by distance, over the model's whole image.
fn by_distance(visible: &[&BallSample]) -> Vec<DistanceBin> {
    (0..(FARTHEST / DISTANCE_BIN).ceil() as usize)
        .map(|k| {
            let (from, to) = (k as f64 * DISTANCE_BIN, (k + 1) as f64 * DISTANCE_BIN);
            let bin: Vec<&&BallSample> = visible.iter().filter(|s| s.distance >= from && s.distance < to).collect();
            let errors: Vec<(f64, f64)> = bin.iter().filter_map(|s| s.error).collect();
            let n = errors.len().max(1) as f64;
            // The found ball's distance minus the truth's, with the truth on the x axis of its bin.
            let distance_errors: f64 =
                bin.iter().filter_map(|s| s.error.map(|e| ((s.distance + e.0).hypot(e.1) - s.distance).abs())).sum();
            DistanceBin {
                from_m: from,
                to_m: to,
                shown: bin.len(),
                found: errors.len(),
                detection_rate: rate(errors.len(), bin.len()),
                error_rms_m: (errors.iter().map(|&e| squared(e)).sum::<f64>() / n).sqrt(),
                distance_error_mean_m: distance_errors / n,
            }
        })
        .collect()
}

/// The fitted values as the lines of `[perception.gen2009]` they replace.
pub fn as_toml(model: &CameraConfig) -> String {
    let mut text = format!(
        "edge_noise = {:.1}\nball_max_range = {:.2}\nball_falloff_start = {:.2}\nball_noise_base = {:.4}\nball_noise_per_metre = {:.4}\nball_detection_probability = {:.3}\nfov_edge = {:.2}\nimage_edge_noise = {:.3}\nball_false_positive_rate = {:.4}\n",
        model.edge_noise,
        model.ball_max_range,
        model.ball_falloff_start,
        model.ball_noise_base,
        model.ball_noise_per_metre,
        model.ball_detection_probability,
        model.fov_edge,
        model.image_edge_noise,
        model.ball_false_positive_rate
    );
    for kind in ObjectKind::ALL {
        let (name, object) = (kind.name(), model.object(kind));
        text += &format!(
            "{name}_max_range = {:.1}\n{name}_detection_probability = {:.3}\n{name}_noise_base = {:.4}\n{name}_noise_per_metre = {:.4}\n{name}_false_positive_rate = {:.4}\n{name}_false_range = {:.2}\n",
            object.max_range,
            object.detection_probability,
            object.noise_base,
            object.noise_per_metre,
            object.false_positive_rate,
            object.false_range
        );
        if kind == ObjectKind::Goal {
            text += &format!("goal_distance_bias = {:.4}\n", object.distance_bias);
        }
    }
    text
}
