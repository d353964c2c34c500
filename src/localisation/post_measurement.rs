//! Goal posts as measurements: a post seen on its own is one of the two posts of its colour
//! (one of four when the colours are not trusted), so a particle is weighed by the post it
//! explains best. A goal seen whole brings its two posts as well; they fix the heading more
//! sharply than the goal's centre alone, and a post is often seen where its goal is cut off by
//! the image border.

use super::config::MeasurementParams;
use super::map::{FieldMap, MapPoint, PoseFrame};
use super::observation::Observation;
use crate::world::percepts::GoalColour;

/// How well `pose` sees a post at the observation's body position (1: perfectly;
/// `outlier_weight` at worst), with the landmarks' noise model.
pub fn likelihood(pose: PoseFrame, observation: &Observation, map: &FieldMap, params: &MeasurementParams) -> f64 {
    let fit = |post: MapPoint| {
        let (forward, left) = pose.to_body(post);
        let sigma = params.noise_base + params.noise_per_metre * forward.hypot(left);
        let squared = (forward - observation.forward).powi(2) + (left - observation.left).powi(2);
        (-0.5 * squared / (sigma * sigma)).exp()
    };
    let best = |colour: GoalColour| map.posts(colour).into_iter().map(fit).fold(0.0, f64::max);
    let gauss = match observation.colour {
        Some(colour) => best(colour),
        None => best(GoalColour::Yellow).max(best(GoalColour::Blue)),
    };
    params.outlier_weight + (1.0 - params.outlier_weight) * gauss
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::localisation::config::LocalisationParams;
    use crate::localisation::map::MapPose;
    use crate::localisation::observation::LandmarkKind;

    #[test]
    fn a_post_is_explained_by_either_post_of_its_colour_and_not_by_the_other_goal() {
        let params = LocalisationParams::defaults().unwrap();
        let map = FieldMap::new(&params.map);
        let pose = MapPose { x: 1.0, y: 0.3, heading: 0.2 };
        let m = &params.measurement;
        for post in map.posts(GoalColour::Yellow) {
            let (forward, left) = pose.to_body(post);
            let seen = Observation { kind: LandmarkKind::Post, colour: Some(GoalColour::Yellow), forward, left };
            assert!((likelihood(pose.frame(), &seen, &map, m) - 1.0).abs() < 1e-9);
            let blue = Observation { colour: Some(GoalColour::Blue), ..seen };
            assert!(likelihood(pose.frame(), &blue, &map, m) < m.outlier_weight + 1e-6);
        }
    }
}
