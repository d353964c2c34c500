//! The measurement update: a particle's weight is multiplied, for every landmark seen, by how
//! well the particle's pose predicts the sighting's body-frame position — a Gaussian whose
//! spread grows with the distance, floored by the outlier weight so that one false detection
//! cannot wipe out the right particles. A sighting of unknown colour is explained by the better
//! of the two landmarks of its kind. [`super::measurement_blocks`] runs it over the particle set,
//! four particles at a time.

use super::config::MeasurementParams;
use super::map::{FieldMap, MapPose};
use super::observation::{LandmarkKind, Observation};
use crate::world::hypot::hypot;
use crate::world::percepts::GoalColour;

/// How well `pose` explains one observation (1: perfectly; `outlier_weight` at worst, before
/// the carpet check).
pub fn likelihood(pose: MapPose, observation: &Observation, map: &FieldMap, params: &MeasurementParams) -> f64 {
    let pose = pose.frame();
    if observation.kind == LandmarkKind::Post {
        return super::post_measurement::likelihood(pose, observation, map, params);
    }
    let exponent = |colour: GoalColour| {
        let landmark = match observation.kind {
            LandmarkKind::Goal => map.goal(colour),
            LandmarkKind::Pole => map.pole(colour),
            // Answered above: a post is one of two.
            LandmarkKind::Post => map.posts(colour)[0],
        };
        gauss_exponent(pose.to_body(landmark), observation, params)
    };
    // The exponential rises with its argument: the better of two fits is the exponential of
    // the larger exponent, one library call instead of two.
    let gauss = match observation.colour {
        Some(colour) => exponent(colour),
        None => exponent(GoalColour::Yellow).max(exponent(GoalColour::Blue)),
    }
    .exp();
    params.outlier_weight + (1.0 - params.outlier_weight) * gauss
}

/// The exponent of the Gaussian fit of a landmark predicted at `(forward, left)` in the body
/// frame to the sighting: its spread grows with the predicted distance.
pub(super) fn gauss_exponent(predicted: (f64, f64), observation: &Observation, params: &MeasurementParams) -> f64 {
    let (forward, left) = predicted;
    let sigma = params.noise_base + params.noise_per_metre * hypot(forward, left);
    let squared = (forward - observation.forward).powi(2) + (left - observation.left).powi(2);
    -0.5 * squared / (sigma * sigma)
}
