//! What the robot's self-localisation believes: its pose with an uncertainty, whether it is
//! sure, and the objects it sees placed on the field from that pose. Written by the perception
//! side (the localisation filter runs there); read by whoever wants more than the pose itself
//! (the viewer, the team ball, tests).

use serde::{Deserialize, Serialize};

use super::geometry::{FieldPosition, Pose};

/// How sure the localisation is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PoseCertainty {
    /// One pose explains the percepts; its spread is small.
    Localised,
    /// One pose is best, but its spread is wide (after a reset, a long walk without landmarks).
    Uncertain,
    /// Two poses mirrored through the centre spot explain the percepts alike (the goal colours
    /// were not told apart): the robot does not know which half it is in.
    Ambiguous,
    /// No pose explains the percepts.
    Lost,
}

/// The pose belief: the best pose in the team's field frame and its covariance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PoseBelief {
    pub pose: Pose,
    /// Covariance of (x, y, heading), metres and radians.
    pub covariance: [[f64; 3]; 3],
    pub certainty: PoseCertainty,
    /// Share of the belief on the mirrored pose (0: none, 1: all of it).
    pub mirror_share: f64,
}

impl PoseBelief {
    /// Standard deviation of the position (metres): the root of the larger principal variance.
    pub fn position_sigma(&self) -> f64 {
        let [[a, b, _], [_, d, _], _] = self.covariance;
        let half_trace = (a + d) / 2.0;
        let root = ((a - d) * (a - d) / 4.0 + b * b).sqrt();
        (half_trace + root).max(0.0).sqrt()
    }

    pub fn heading_sigma(&self) -> f64 {
        self.covariance[2][2].max(0.0).sqrt()
    }
}

/// The seen objects in the field frame, placed by the believed pose.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct FieldObjects {
    /// The ball of this frame.
    pub ball: Option<FieldPosition>,
    /// Other robots of this frame.
    pub obstacles: Vec<FieldPosition>,
    /// The team ball: the own ball and the teammates' shared balls fused.
    pub team_ball: Option<FieldPosition>,
}
