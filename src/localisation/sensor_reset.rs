//! Sensor resetting: when the frame's percepts fit the particles much worse than they have on
//! average (the robot was moved, or the cloud converged on a wrong pose), a share of the
//! particles is replaced by poses drawn from the percepts themselves. The share follows the
//! ratio of a fast to a slow average of the fit (augmented MCL): 1 − fast / slow, when positive.
//!
//! A drawn pose: with two landmarks seen, the pose that puts both where they were seen
//! (triangulation); with one, a pose on the circle around it at the seen distance, facing it
//! at the seen bearing. Landmarks of unknown colour are assigned a colour at random, so both
//! mirrored hypotheses are drawn.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use super::config::ResetParams;
use super::map::{FieldMap, MapPoint, MapPose};
use super::observation::{LandmarkKind, Observation};
use crate::world::geometry::normalize_angle;
use crate::world::percepts::GoalColour;

/// The slow and fast averages of the percepts' fit.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FitAverages {
    slow: f64,
    fast: f64,
}

impl FitAverages {
    /// Takes the frame's mean fit; returns the share of particles to replace.
    pub fn update(&mut self, fit: f64, params: &ResetParams) -> f64 {
        if self.slow == 0.0 {
            *self = FitAverages { slow: fit, fast: fit };
            return 0.0;
        }
        self.slow += params.slow_rate * (fit - self.slow);
        self.fast += params.fast_rate * (fit - self.fast);
        if self.slow <= 0.0 {
            return 0.0;
        }
        (1.0 - self.fast / self.slow).clamp(0.0, params.max_share)
    }

    /// Starts over (after a reset of the particles by game knowledge).
    pub fn clear(&mut self) {
        *self = FitAverages::default();
    }
}

fn landmark(map: &FieldMap, observation: &Observation, rng: &mut ChaCha8Rng) -> MapPoint {
    let colour = observation.colour.unwrap_or(if rng.gen::<bool>() { GoalColour::Yellow } else { GoalColour::Blue });
    match observation.kind {
        LandmarkKind::Goal => map.goal(colour),
        LandmarkKind::Pole => map.pole(colour),
        // Which of the two posts, the camera cannot tell: either, at random.
        LandmarkKind::Post => map.posts(colour)[usize::from(rng.gen::<bool>())],
    }
}

/// A pose drawn from the frame's observations, on the carpet; None after a few tries that fell
/// off it (or without observations). The draws per call vary with the tries, so the caller
/// makes them in a fixed order.
pub fn draw(
    observations: &[Observation],
    map: &FieldMap,
    params: &ResetParams,
    rng: &mut ChaCha8Rng,
) -> Option<MapPose> {
    if observations.is_empty() {
        return None;
    }
    for _ in 0..4 {
        let first = rng.gen_range(0..observations.len());
        let a = &observations[first];
        let la = landmark(map, a, rng);
        let pose = if observations.len() >= 2 {
            let second = (first + 1 + rng.gen_range(0..observations.len() - 1)) % observations.len();
            let b = &observations[second];
            let lb = landmark(map, b, rng);
            // Heading: the map direction a→b minus the body direction a→b.
            let map_angle = (lb.y - la.y).atan2(lb.x - la.x);
            let body_angle = (b.left - a.left).atan2(b.forward - a.forward);
            let heading = normalize_angle(map_angle - body_angle);
            position_from(la, a, heading)
        } else {
            let heading = rng.gen::<f64>() * std::f64::consts::TAU - std::f64::consts::PI;
            position_from(la, a, heading)
        };
        let nx: f64 = rng.sample(StandardNormal);
        let ny: f64 = rng.sample(StandardNormal);
        let nh: f64 = rng.sample(StandardNormal);
        let pose = MapPose {
            x: pose.x + params.position_noise * nx,
            y: pose.y + params.position_noise * ny,
            heading: normalize_angle(pose.heading + params.heading_noise * nh),
        };
        if map.on_carpet(pose.x, pose.y) {
            return Some(pose);
        }
    }
    None
}

/// The pose with this heading that sees `landmark` at the observation's body position.
fn position_from(landmark: MapPoint, observation: &Observation, heading: f64) -> MapPose {
    let (sin, cos) = heading.sin_cos();
    let (f, l) = (observation.forward, observation.left);
    MapPose { x: landmark.x - (cos * f - sin * l), y: landmark.y - (sin * f + cos * l), heading }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::localisation::config::LocalisationParams;
    use rand::SeedableRng;

    #[test]
    fn two_landmarks_give_the_pose_that_sees_them() {
        let params = LocalisationParams::defaults().unwrap();
        let map = FieldMap::new(&params.map);
        let truth = MapPose { x: 1.0, y: -0.5, heading: 0.4 };
        let seen = |kind, colour, point| {
            let (forward, left) = truth.to_body(point);
            Observation { kind, colour: Some(colour), forward, left }
        };
        let observations = [
            seen(LandmarkKind::Goal, GoalColour::Yellow, map.goal(GoalColour::Yellow)),
            seen(LandmarkKind::Pole, GoalColour::Yellow, map.pole(GoalColour::Yellow)),
        ];
        let exact = ResetParams { position_noise: 0.0, heading_noise: 0.0, ..params.reset.clone() };
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let pose = draw(&observations, &map, &exact, &mut rng).unwrap();
        assert!((pose.x - truth.x).abs() < 1e-9 && (pose.y - truth.y).abs() < 1e-9, "{pose:?}");
        assert!((pose.heading - truth.heading).abs() < 1e-9);
    }
}
