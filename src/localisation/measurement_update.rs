//! The measurement update: a particle's weight is multiplied, for every landmark seen, by how
//! well the particle's pose predicts the sighting's body-frame position — a Gaussian whose
//! spread grows with the distance, floored by the outlier weight so that one false detection
//! cannot wipe out the right particles. A sighting of unknown colour is explained by the better
//! of the two landmarks of its kind.

use super::config::MeasurementParams;
use super::map::{FieldMap, MapPose, PoseFrame};
use super::observation::{LandmarkKind, Observation};
use super::particle::{weigh, Particle};
use crate::world::percepts::GoalColour;

/// How well `pose` explains one observation (1: perfectly; `outlier_weight` at worst, before
/// the carpet check).
pub fn likelihood(pose: MapPose, observation: &Observation, map: &FieldMap, params: &MeasurementParams) -> f64 {
    likelihood_in(pose.frame(), observation, map, params)
}

/// [`likelihood`] from the pose's body frame (its trigonometry taken once for all sightings).
fn likelihood_in(pose: PoseFrame, observation: &Observation, map: &FieldMap, params: &MeasurementParams) -> f64 {
    if observation.kind == LandmarkKind::Post {
        return super::post_measurement::likelihood(pose, observation, map, params);
    }
    let fit = |colour: GoalColour| {
        let landmark = match observation.kind {
            LandmarkKind::Goal => map.goal(colour),
            LandmarkKind::Pole => map.pole(colour),
            // Answered above: a post is one of two.
            LandmarkKind::Post => map.posts(colour)[0],
        };
        let (forward, left) = pose.to_body(landmark);
        let sigma = params.noise_base + params.noise_per_metre * forward.hypot(left);
        let squared = (forward - observation.forward).powi(2) + (left - observation.left).powi(2);
        (-0.5 * squared / (sigma * sigma)).exp()
    };
    let gauss = match observation.colour {
        Some(colour) => fit(colour),
        None => fit(GoalColour::Yellow).max(fit(GoalColour::Blue)),
    };
    params.outlier_weight + (1.0 - params.outlier_weight) * gauss
}

/// Weighs every particle by the frame's observations (a particle off the carpet weighs
/// nothing). Returns the mean fit of the frame (the average unnormalised weight factor), what
/// the sensor resetting compares over time.
pub fn apply(
    particles: &mut [Particle],
    observations: &[Observation],
    map: &FieldMap,
    params: &MeasurementParams,
) -> f64 {
    weigh(particles, |particle| {
        if map.on_carpet(particle.pose.x, particle.pose.y) {
            let frame = particle.pose.frame();
            observations.iter().map(|o| likelihood_in(frame, o, map, params)).product()
        } else {
            0.0
        }
    })
}
