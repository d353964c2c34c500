//! Goal posts as measurements: a post seen on its own is one of the two posts of its colour
//! (one of four when the colours are not trusted), so a particle is weighed by the post it
//! explains best. A goal seen whole brings its two posts as well; they fix the heading more
//! sharply than the goal's centre alone, and a post is often seen where its goal is cut off by
//! the image border.

use super::config::MeasurementParams;
use super::map::{FieldMap, MapPoint, PoseFrame};
use super::measurement_update::gauss_exponent;
use super::observation::Observation;
use crate::world::percepts::GoalColour;

/// How well `pose` sees a post at the observation's body position (1: perfectly;
/// `outlier_weight` at worst), with the landmarks' noise model.
pub fn likelihood(pose: PoseFrame, observation: &Observation, map: &FieldMap, params: &MeasurementParams) -> f64 {
    let exponent = |post: MapPoint| gauss_exponent(pose.to_body(post), observation, params);
    // The exponential rises with its argument: the best fit is the exponential of the largest
    // exponent (no exponent, or only NaN ones, leave minus infinity: a fit of 0, as before).
    let best = |colour: GoalColour| map.posts(colour).into_iter().map(exponent).fold(f64::NEG_INFINITY, f64::max);
    let gauss = match observation.colour {
        Some(colour) => best(colour),
        None => best(GoalColour::Yellow).max(best(GoalColour::Blue)),
    }
    .exp();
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
