//! A robot's localisation belief as the page draws it: the pose from the robot's own field frame
//! turned into the absolute frame, and the position covariance as an ellipse (its principal
//! axes), so the page needs no linear algebra.

use super::frame::BeliefFrame;
use crate::sim::field::TeamEnd;
use crate::world::geometry::normalize_angle;
use crate::world::PoseBelief;

/// The belief of a robot whose team plays towards `end`.
pub fn belief_frame(belief: &PoseBelief, end: TeamEnd) -> BeliefFrame {
    let pose = end.pose_to_absolute(belief.pose);
    let [[a, b, _], [_, d, _], _] = belief.covariance;
    let half_trace = (a + d) / 2.0;
    let root = ((a - d) * (a - d) / 4.0 + b * b).sqrt();
    let major = (half_trace + root).max(0.0).sqrt();
    let minor = (half_trace - root).max(0.0).sqrt();
    // The team frame is the absolute one or turned by half a turn: the turn maps the ellipse
    // onto itself, only its axis direction is measured from the other side.
    let team_axis = 0.5 * (2.0 * b).atan2(a - d);
    let turn = pose.heading - belief.pose.heading;
    BeliefFrame {
        pose,
        major,
        minor,
        axis: normalize_angle(team_axis + turn),
        heading_sigma: belief.heading_sigma(),
        certainty: belief.certainty,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::percepts::GoalColour;
    use crate::world::{Pose, PoseCertainty};

    fn belief(covariance: [[f64; 3]; 3]) -> PoseBelief {
        PoseBelief {
            pose: Pose::new(1.0, 0.5, 0.3),
            covariance,
            certainty: PoseCertainty::Uncertain,
            mirror_share: 0.0,
        }
    }

    #[test]
    fn the_ellipse_has_the_covariance_axes() {
        let wide_in_y = belief([[0.01, 0.0, 0.0], [0.0, 0.04, 0.0], [0.0, 0.0, 0.09]]);
        let frame = belief_frame(&wide_in_y, TeamEnd { attacks: GoalColour::Yellow });
        assert!((frame.major - 0.2).abs() < 1e-9 && (frame.minor - 0.1).abs() < 1e-9, "{frame:?}");
        assert!((frame.axis.abs() - std::f64::consts::FRAC_PI_2).abs() < 1e-9, "major axis along y: {frame:?}");
        assert!((frame.heading_sigma - 0.3).abs() < 1e-9);
        assert_eq!(frame.certainty, PoseCertainty::Uncertain);
    }

    #[test]
    fn the_pose_is_turned_into_the_absolute_frame() {
        let other_end = TeamEnd { attacks: GoalColour::Blue };
        let frame = belief_frame(&belief([[0.04, 0.0, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.0]]), other_end);
        let expected = other_end.pose_to_absolute(Pose::new(1.0, 0.5, 0.3));
        assert_eq!(frame.pose, expected);
        // Along the team's x axis, which is the absolute -x axis: the same line.
        assert!(frame.axis.cos().abs() > 1.0 - 1e-9, "{frame:?}");
    }
}
