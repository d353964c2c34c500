//! The map the filter localises against, in its own frame: the **map frame** has +x towards
//! the yellow goal and the yellow pole at +y (the colours fix it; which goal a team attacks
//! changes at half time, the map does not). The published pose is in the team's field frame:
//! the map frame itself for a team attacking yellow, turned by π for one attacking blue.

use super::config::MapParams;
use crate::world::geometry::normalize_angle;
use crate::world::percepts::GoalColour;
use crate::world::{FieldPosition, Pose};

/// A particle's pose in the map frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MapPose {
    pub x: f64,
    pub y: f64,
    pub heading: f64,
}

/// A point in the map frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MapPoint {
    pub x: f64,
    pub y: f64,
}

impl MapPose {
    /// The pose mirrored through the centre spot (the field's symmetry without colours).
    pub fn mirrored(self) -> MapPose {
        MapPose { x: -self.x, y: -self.y, heading: normalize_angle(self.heading + std::f64::consts::PI) }
    }

    /// A map point in this pose's body frame, as (forward, left).
    pub fn to_body(self, point: MapPoint) -> (f64, f64) {
        self.frame().to_body(point)
    }

    /// This pose with its heading's sine and cosine taken once, for the several points one
    /// pose is compared with in an update.
    pub fn frame(self) -> PoseFrame {
        let (sin, cos) = self.heading.sin_cos();
        self.frame_from(sin, cos)
    }

    /// [`MapPose::frame`] from the heading's sine and cosine taken elsewhere.
    pub fn frame_from(self, sin: f64, cos: f64) -> PoseFrame {
        PoseFrame { x: self.x, y: self.y, sin, cos }
    }

    /// A body-frame point (forward, left) of this pose in the map frame.
    pub fn to_map(self, forward: f64, left: f64) -> MapPoint {
        let (sin, cos) = self.heading.sin_cos();
        MapPoint { x: self.x + cos * forward - sin * left, y: self.y + sin * forward + cos * left }
    }
}

/// A pose's body frame: its position and its heading's sine and cosine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseFrame {
    x: f64,
    y: f64,
    sin: f64,
    cos: f64,
}

impl PoseFrame {
    /// A map point in this body frame, as (forward, left).
    pub fn to_body(self, point: MapPoint) -> (f64, f64) {
        let (dx, dy) = (point.x - self.x, point.y - self.y);
        (self.cos * dx + self.sin * dy, -self.sin * dx + self.cos * dy)
    }
}

/// Which way the team's field frame lies on the map: by the goal the team attacks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TeamSide {
    pub opponent_goal: GoalColour,
}

impl TeamSide {
    fn turned(self) -> bool {
        self.opponent_goal == GoalColour::Blue
    }

    pub fn pose_to_team(self, pose: MapPose) -> Pose {
        match self.turned() {
            false => Pose::new(pose.x, pose.y, normalize_angle(pose.heading)),
            true => Pose::new(-pose.x, -pose.y, normalize_angle(pose.heading + std::f64::consts::PI)),
        }
    }

    pub fn pose_to_map(self, pose: Pose) -> MapPose {
        let (x, y, heading) = (pose.position.x, pose.position.y, pose.heading);
        match self.turned() {
            false => MapPose { x, y, heading: normalize_angle(heading) },
            true => MapPose { x: -x, y: -y, heading: normalize_angle(heading + std::f64::consts::PI) },
        }
    }

    pub fn point_to_team(self, point: MapPoint) -> FieldPosition {
        match self.turned() {
            false => FieldPosition::new(point.x, point.y),
            true => FieldPosition::new(-point.x, -point.y),
        }
    }
}

/// The landmarks the camera reports, where they stand on the map.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldMap {
    pub params: MapParams,
}

impl FieldMap {
    pub fn new(params: &MapParams) -> FieldMap {
        FieldMap { params: params.clone() }
    }

    /// The centre of the goal mouth of this colour.
    pub fn goal(&self, colour: GoalColour) -> MapPoint {
        let x = self.params.half_length;
        match colour {
            GoalColour::Yellow => MapPoint { x, y: 0.0 },
            GoalColour::Blue => MapPoint { x: -x, y: 0.0 },
        }
    }

    /// The pole of this colour beside the half-way line.
    pub fn pole(&self, colour: GoalColour) -> MapPoint {
        let y = self.params.pole_distance;
        match colour {
            GoalColour::Yellow => MapPoint { x: 0.0, y },
            GoalColour::Blue => MapPoint { x: 0.0, y: -y },
        }
    }

    /// The two posts of the goal of this colour (their centres on the goal line).
    pub fn posts(&self, colour: GoalColour) -> [MapPoint; 2] {
        let goal = self.goal(colour);
        let offset = self.params.post_offset;
        [MapPoint { x: goal.x, y: offset }, MapPoint { x: goal.x, y: -offset }]
    }

    /// Where a robot may stand: the field and its border.
    pub fn on_carpet(&self, x: f64, y: f64) -> bool {
        x.abs() <= self.params.half_length + self.params.border
            && y.abs() <= self.params.half_width + self.params.border
    }

    /// The farthest a robot can be from a landmark and still stand on the carpet (the
    /// corner of the carpet to the pole on the far side).
    pub fn largest_distance(&self) -> f64 {
        let (l, w) = (self.params.half_length + self.params.border, self.params.half_width + self.params.border);
        (2.0 * l).hypot(w + self.params.pole_distance)
    }
}
