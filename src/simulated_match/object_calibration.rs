//! Fitting the analytic model's goals, poles and robots to the robot's own vision (see
//! [`perception_calibration`](super::perception_calibration) for the ball and the scenes).

use serde::Serialize;

use super::perception_calibration::{noise_line, rate, squared, DISTANCE_BIN, HALF};
use super::perception_scenes::{ObjectSample, Samples};
use crate::sim::config::{CameraConfig, ObjectModel};
use crate::sim::perception::ObjectKind;

/// Farthest distance binned (m): beyond the field's diagonal from any point of it.
pub const FARTHEST_OBJECT: f64 = 7.5;

/// One distance bin of one kind: how often the vision found what the model had in view, and
/// its error.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObjectBin {
    pub from_m: f64,
    pub to_m: f64,
    pub shown: usize,
    pub found: usize,
    pub detection_rate: f64,
    /// Root mean square of the per-axis error (m) of the found objects.
    pub error_rms_m: f64,
    /// Mean distance error (m, signed: positive farther than the truth) and root mean square
    /// bearing error (rad) of the found objects.
    pub distance_error_mean_m: f64,
    pub bearing_error_rms_rad: f64,
}

/// The fit of one kind and what it was fitted from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObjectFit {
    pub kind: ObjectKind,
    pub model: ObjectModel,
    /// In the model's view (full image), found by the vision, detections that matched nothing.
    pub visible: usize,
    pub found: usize,
    pub false_detections: usize,
    pub by_distance: Vec<ObjectBin>,
}

/// The samples of one kind the model had in its view.
fn visible_of(samples: &Samples, kind: ObjectKind) -> Vec<&ObjectSample> {
    samples.objects.iter().filter(|s| s.kind == kind && s.visible).collect()
}

fn bins() -> impl Iterator<Item = (f64, f64)> {
    (0..(FARTHEST_OBJECT / DISTANCE_BIN).ceil() as usize)
        .map(|k| (k as f64 * DISTANCE_BIN, (k + 1) as f64 * DISTANCE_BIN))
}

/// A bin with fewer samples than this does not tell the detection rate.
const FILLED: usize = 20;

/// Where the vision stops seeing: the far edge of the run of bins (upper edge, shown, found)
/// from the best-seen one outwards whose rate is at least half the best, [`FARTHEST_OBJECT`]
/// when it never drops (the scenes reach no farther than the field); None without a filled bin.
/// Closer than the best bin the rate may be lower (a near goal's posts leave the image), which
/// the model's geometry holds, not its range.
fn fading_edge(bins: &[(f64, usize, usize)]) -> Option<f64> {
    let filled = |b: &&(f64, usize, usize)| b.1 >= FILLED;
    let best = bins
        .iter()
        .filter(filled)
        .map(|b| rate(b.2, b.1))
        .fold(None, |m: Option<f64>, r| Some(m.map_or(r, |m| m.max(r))))?;
    let start = bins.iter().position(|b| filled(&b) && rate(b.2, b.1) >= best)?;
    let mut edge = FARTHEST_OBJECT;
    for k in start..bins.len() {
        let (_, shown, found) = bins[k];
        if shown >= FILLED && rate(found, shown) < HALF * best {
            edge = bins[k - 1].0;
            break;
        }
    }
    Some(edge)
}

/// Fits `kind`'s detection probability, noise line and range inside the field-of-view edge
/// `fov_edge` (the ball's), keeping `shipped`'s where the samples cannot tell.
pub fn fit_object(samples: &Samples, kind: ObjectKind, fov_edge: f64, shipped: &CameraConfig) -> ObjectFit {
    let visible = visible_of(samples, kind);
    let in_edge: Vec<&ObjectSample> = visible.iter().copied().filter(|s| s.border <= fov_edge).collect();
    let count = |from: f64, to: f64| {
        let bin = in_edge.iter().filter(|s| s.distance >= from && s.distance < to);
        let (shown, found) = bin.fold((0, 0), |(shown, found), s| (shown + 1, found + usize::from(s.error.is_some())));
        (to, shown, found)
    };
    let range_bins: Vec<(f64, usize, usize)> = bins().map(|(from, to)| count(from, to)).collect();
    let shipped_model = shipped.object(kind);
    let max_range = fading_edge(&range_bins).unwrap_or(shipped_model.max_range).max(shipped.min_range);
    let inside: Vec<&ObjectSample> = in_edge.iter().copied().filter(|s| s.distance <= max_range).collect();
    let found = inside.iter().filter(|s| s.error.is_some()).count();
    let detection_probability =
        if inside.is_empty() { shipped_model.detection_probability } else { rate(found, inside.len()) };
    let distance_bias =
        if kind == ObjectKind::Goal { distance_bias(&inside).unwrap_or(shipped_model.distance_bias) } else { 0.0 };
    // The noise around the biased position.
    let unbiased = |s: &ObjectSample, e: (f64, f64)| {
        let reach = distance_bias * s.distance;
        (e.0 - reach * s.bearing.cos(), e.1 - reach * s.bearing.sin())
    };
    let errors: Vec<(f64, f64)> = inside
        .iter()
        .filter(|s| s.border <= 0.5)
        .filter_map(|s| s.error.map(|e| (s.distance, squared(unbiased(s, e)))))
        .collect();
    let (noise_base, noise_per_metre) =
        noise_line(&errors, FARTHEST_OBJECT).unwrap_or((shipped_model.noise_base, shipped_model.noise_per_metre));
    let false_distances = &samples.false_objects[kind as usize];
    let false_positive_rate = rate(false_distances.len(), samples.scenes());
    let near = shipped.false_near().min(max_range);
    let false_range =
        false_range(false_distances, near, max_range).unwrap_or(shipped_model.false_range.clamp(near, max_range));
    ObjectFit {
        kind,
        model: ObjectModel {
            detection_probability,
            noise_base,
            noise_per_metre,
            max_range,
            distance_bias,
            false_positive_rate,
            false_range,
        },
        visible: visible.len(),
        found: visible.iter().filter(|s| s.error.is_some()).count(),
        false_detections: false_distances.len(),
        by_distance: by_distance(&visible),
    }
}

/// How far out the model puts false sightings, drawn uniformly in distance from `near`: the
/// range that gives the mean distance of the false detections within `max_range` (those beyond
/// it the model cannot draw), clamped to `near..=max_range`. None without one.
fn false_range(distances: &[f64], near: f64, max_range: f64) -> Option<f64> {
    let inside: Vec<f64> = distances.iter().copied().filter(|d| *d <= max_range).collect();
    if inside.is_empty() {
        return None;
    }
    let mean = inside.iter().sum::<f64>() / inside.len() as f64;
    Some((near + 2.0 * (mean - near)).clamp(near, max_range))
}

/// A found sample's error (body frame) turned into the truth's direction: along it (positive
/// farther) and across it.
fn along_and_across(sample: &ObjectSample, error: (f64, f64)) -> (f64, f64) {
    let (cos, sin) = (sample.bearing.cos(), sample.bearing.sin());
    (error.0 * cos + error.1 * sin, error.1 * cos - error.0 * sin)
}

/// The share of the distance by which the found samples come out too far: the least-squares
/// slope through the origin of their error along the truth's direction against the distance.
/// None without a found sample.
fn distance_bias(samples: &[&ObjectSample]) -> Option<f64> {
    let (along, squares) = samples
        .iter()
        .filter_map(|s| s.error.map(|e| (s.distance, along_and_across(s, e).0)))
        .fold((0.0, 0.0), |(a, q), (distance, along)| (a + along * distance, q + distance * distance));
    (squares > 0.0).then(|| along / squares)
}

/// Detection rate and errors by distance, over the model's whole image.
fn by_distance(visible: &[&ObjectSample]) -> Vec<ObjectBin> {
    bins()
        .map(|(from, to)| {
            let bin: Vec<&&ObjectSample> = visible.iter().filter(|s| s.distance >= from && s.distance < to).collect();
            // The error turned into the truth's direction: along it (distance) and across it.
            let polar: Vec<(f64, f64, (f64, f64))> = bin
                .iter()
                .filter_map(|s| {
                    s.error.map(|e| {
                        let (along, across) = along_and_across(s, e);
                        ((s.distance + along).hypot(across) - s.distance, across.atan2(s.distance + along), e)
                    })
                })
                .collect();
            let n = polar.len().max(1) as f64;
            ObjectBin {
                from_m: from,
                to_m: to,
                shown: bin.len(),
                found: polar.len(),
                detection_rate: rate(polar.len(), bin.len()),
                error_rms_m: (polar.iter().map(|p| squared(p.2)).sum::<f64>() / n).sqrt(),
                distance_error_mean_m: polar.iter().map(|p| p.0).sum::<f64>() / n,
                bearing_error_rms_rad: (polar.iter().map(|p| p.1 * p.1).sum::<f64>() / n).sqrt(),
            }
        })
        .collect()
}
