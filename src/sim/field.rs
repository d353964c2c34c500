//! The KidSize 2009 field in the simulator's absolute frame (spec §1).
//!
//! Absolute frame ([`AbsolutePosition`], [`AbsolutePose`]): origin at the centre spot, +x towards
//! the yellow goal, +y to the left seen from the blue goal. It is ground truth: robots never see
//! it. A team's field frame (`FieldPosition`, +x towards the opponent goal) is the absolute frame
//! for the team attacking yellow and the absolute frame turned by π for the team attacking blue;
//! teams swap ends at half time ([`TeamEnd`]).

use serde::{Deserialize, Serialize};

use super::config::FieldConfig;
use crate::world::geometry::normalize_angle;
use crate::world::hypot::hypot;
use crate::world::percepts::GoalColour;
use crate::world::{FieldPosition, Pose};

/// A point in the absolute frame (metres, +x towards the yellow goal).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct AbsolutePosition {
    pub x: f64,
    pub y: f64,
}

impl AbsolutePosition {
    pub const fn new(x: f64, y: f64) -> Self {
        AbsolutePosition { x, y }
    }
    pub fn distance(self, other: AbsolutePosition) -> f64 {
        hypot(self.x - other.x, self.y - other.y)
    }

    /// The point of the segment a–b nearest to this one (None for a segment of no length).
    pub fn closest_on_segment(self, a: AbsolutePosition, b: AbsolutePosition) -> Option<AbsolutePosition> {
        let (ex, ey) = (b.x - a.x, b.y - a.y);
        let length2 = ex * ex + ey * ey;
        if length2 <= 0.0 {
            return None;
        }
        let t = (((self.x - a.x) * ex + (self.y - a.y) * ey) / length2).clamp(0.0, 1.0);
        Some(AbsolutePosition::new(a.x + t * ex, a.y + t * ey))
    }
}

/// A robot's ground-truth position and heading (radians, counter-clockwise from +x).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct AbsolutePose {
    pub position: AbsolutePosition,
    pub heading: f64,
}

impl AbsolutePose {
    pub const fn new(x: f64, y: f64, heading: f64) -> Self {
        AbsolutePose { position: AbsolutePosition { x, y }, heading }
    }
    /// A point given in the robot's body frame (x forwards, y left), in the absolute frame.
    pub fn body_to_absolute(&self, x: f64, y: f64) -> AbsolutePosition {
        let (sin, cos) = self.heading.sin_cos();
        AbsolutePosition::new(self.position.x + cos * x - sin * y, self.position.y + sin * x + cos * y)
    }
    /// An absolute point in the robot's body frame, as (x, y).
    pub fn absolute_to_body(&self, point: AbsolutePosition) -> (f64, f64) {
        let (dx, dy) = (point.x - self.position.x, point.y - self.position.y);
        let (sin, cos) = self.heading.sin_cos();
        (cos * dx + sin * dy, -sin * dx + cos * dy)
    }
}

/// Which goal a team attacks in the current half.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct TeamEnd {
    pub attacks: GoalColour,
}

impl TeamEnd {
    /// +1 when the team frame equals the absolute frame (attacking yellow), −1 otherwise.
    fn sign(self) -> f64 {
        match self.attacks {
            GoalColour::Yellow => 1.0,
            GoalColour::Blue => -1.0,
        }
    }
    pub fn to_team(self, p: AbsolutePosition) -> FieldPosition {
        FieldPosition::new(self.sign() * p.x, self.sign() * p.y)
    }
    pub fn to_absolute(self, p: FieldPosition) -> AbsolutePosition {
        AbsolutePosition::new(self.sign() * p.x, self.sign() * p.y)
    }
    pub fn pose_to_team(self, pose: AbsolutePose) -> Pose {
        let turn = if self.sign() > 0.0 { 0.0 } else { std::f64::consts::PI };
        let p = self.to_team(pose.position);
        Pose::new(p.x, p.y, normalize_angle(pose.heading + turn))
    }
    pub fn pose_to_absolute(self, pose: Pose) -> AbsolutePose {
        let turn = if self.sign() > 0.0 { 0.0 } else { std::f64::consts::PI };
        let p = self.to_absolute(pose.position);
        AbsolutePose { position: p, heading: normalize_angle(pose.heading + turn) }
    }
    /// The other end (half-time side change).
    pub fn swapped(self) -> TeamEnd {
        TeamEnd { attacks: self.attacks.other() }
    }
}

/// A goal: its colour, its posts and the box behind the goal line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Goal {
    pub colour: GoalColour,
    /// Centre of the goal mouth on the goal line.
    pub centre: AbsolutePosition,
    pub left_post: AbsolutePosition,
    pub right_post: AbsolutePosition,
    /// x of the goal's back wall.
    pub back_x: f64,
}

/// Which line the ball crossed when it left the field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exit {
    /// Over a touch line (y = ±width/2).
    TouchLine,
    /// Over the goal line beside the goal, at the end of the goal of this colour.
    GoalLine(GoalColour),
    /// Into the goal of this colour (between the posts).
    Goal(GoalColour),
}

/// The field geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct Field {
    pub config: FieldConfig,
    pub goals: [Goal; 2],
    /// Poles on the extension of the half-way line: (colour, centre). The yellow pole is on the
    /// +y side.
    pub poles: [(GoalColour, AbsolutePosition); 2],
}

impl Field {
    pub fn new(config: &FieldConfig) -> Field {
        let half_length = config.length / 2.0;
        let half_goal = config.goal_width / 2.0 + config.post_radius;
        let goal = |colour, sign: f64| Goal {
            colour,
            centre: AbsolutePosition::new(sign * half_length, 0.0),
            left_post: AbsolutePosition::new(sign * half_length, sign * half_goal),
            right_post: AbsolutePosition::new(sign * half_length, -sign * half_goal),
            back_x: sign * (half_length + config.goal_depth),
        };
        let pole_y = config.width / 2.0 + config.pole_distance_outside;
        Field {
            config: config.clone(),
            goals: [goal(GoalColour::Yellow, 1.0), goal(GoalColour::Blue, -1.0)],
            poles: [
                (GoalColour::Yellow, AbsolutePosition::new(0.0, pole_y)),
                (GoalColour::Blue, AbsolutePosition::new(0.0, -pole_y)),
            ],
        }
    }

    pub fn half_length(&self) -> f64 {
        self.config.length / 2.0
    }
    pub fn half_width(&self) -> f64 {
        self.config.width / 2.0
    }

    pub fn goal(&self, colour: GoalColour) -> &Goal {
        match colour {
            GoalColour::Yellow => &self.goals[0],
            GoalColour::Blue => &self.goals[1],
        }
    }

    /// The penalty mark in front of the goal of `colour`.
    pub fn penalty_mark(&self, colour: GoalColour) -> AbsolutePosition {
        let sign = if colour == GoalColour::Yellow { 1.0 } else { -1.0 };
        AbsolutePosition::new(sign * (self.half_length() - self.config.penalty_mark_distance), 0.0)
    }

    /// A point is on the playing field (lines included).
    pub fn inside(&self, p: AbsolutePosition) -> bool {
        p.x.abs() <= self.half_length() && p.y.abs() <= self.half_width()
    }

    /// Inside the carpet: field plus border (robots beyond it have left the field).
    pub fn inside_carpet(&self, p: AbsolutePosition) -> bool {
        p.x.abs() <= self.half_length() + self.config.border && p.y.abs() <= self.half_width() + self.config.border
    }

    /// Inside a goal box (behind the goal line, between the side walls).
    pub fn inside_goal(&self, p: AbsolutePosition) -> Option<GoalColour> {
        let behind = p.x.abs() > self.half_length() && p.x.abs() <= self.half_length() + self.config.goal_depth;
        (behind && p.y.abs() < self.config.goal_width / 2.0).then_some(if p.x > 0.0 {
            GoalColour::Yellow
        } else {
            GoalColour::Blue
        })
    }

    /// How the ball (centre at `p`, fully across a line) left the field, if it did.
    pub fn exit(&self, p: AbsolutePosition, ball_radius: f64) -> Option<Exit> {
        let colour = if p.x > 0.0 { GoalColour::Yellow } else { GoalColour::Blue };
        if p.x.abs() > self.half_length() + ball_radius {
            if p.y.abs() < self.config.goal_width / 2.0 {
                return Some(Exit::Goal(colour));
            }
            return Some(Exit::GoalLine(colour));
        }
        (p.y.abs() > self.half_width() + ball_radius).then_some(Exit::TouchLine)
    }

    /// The circular obstacles of the field: posts and poles, as (centre, radius).
    pub fn round_obstacles(&self) -> [(AbsolutePosition, f64); 6] {
        let post = self.config.post_radius;
        let pole = self.config.pole_radius;
        [
            (self.goals[0].left_post, post),
            (self.goals[0].right_post, post),
            (self.goals[1].left_post, post),
            (self.goals[1].right_post, post),
            (self.poles[0].1, pole),
            (self.poles[1].1, pole),
        ]
    }

    /// The goals' walls as segments (side walls and back): the ball bounces off them, robots
    /// stop at them.
    pub fn goal_walls(&self) -> [(AbsolutePosition, AbsolutePosition); 6] {
        let walls = |goal: &Goal| {
            let (l, r) = (goal.left_post, goal.right_post);
            let bl = AbsolutePosition::new(goal.back_x, l.y);
            let br = AbsolutePosition::new(goal.back_x, r.y);
            [(l, bl), (bl, br), (br, r)]
        };
        let ([a, b, c], [d, e, f]) = (walls(&self.goals[0]), walls(&self.goals[1]));
        [a, b, c, d, e, f]
    }

    /// The field lines as segments (for drawing and line percepts): outer lines, half-way line,
    /// goal areas (penalty areas).
    pub fn lines(&self) -> Vec<(AbsolutePosition, AbsolutePosition)> {
        let (hl, hw) = (self.half_length(), self.half_width());
        let p = AbsolutePosition::new;
        let mut lines = vec![
            (p(-hl, -hw), p(hl, -hw)),
            (p(hl, -hw), p(hl, hw)),
            (p(hl, hw), p(-hl, hw)),
            (p(-hl, hw), p(-hl, -hw)),
            (p(0.0, -hw), p(0.0, hw)),
        ];
        let (d, w) = (self.config.penalty_area_depth, self.config.penalty_area_width / 2.0);
        for sign in [1.0, -1.0] {
            let inner = sign * (hl - d);
            lines.push((p(sign * hl, w), p(inner, w)));
            lines.push((p(inner, w), p(inner, -w)));
            lines.push((p(inner, -w), p(sign * hl, -w)));
        }
        lines
    }

    /// Centre circle radius.
    pub fn centre_circle_radius(&self) -> f64 {
        self.config.centre_circle_diameter / 2.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::config::SimConfig;

    fn field() -> Field {
        Field::new(&SimConfig::defaults().map(|c| c.field).unwrap_or_else(|e| panic!("{e}")))
    }

    #[test]
    fn kidsize_2009_dimensions() {
        let f = field();
        assert_eq!(f.half_length(), 3.0);
        assert_eq!(f.half_width(), 2.0);
        assert!((f.penalty_mark(GoalColour::Yellow).x - 1.2).abs() < 1e-12);
        assert!((f.poles[0].1.y - 2.4).abs() < 1e-12);
        assert!((f.goal(GoalColour::Blue).back_x + 3.5).abs() < 1e-12);
    }

    #[test]
    fn exits_are_classified() {
        let f = field();
        assert_eq!(f.exit(AbsolutePosition::new(3.2, 0.1), 0.04), Some(Exit::Goal(GoalColour::Yellow)));
        assert_eq!(f.exit(AbsolutePosition::new(-3.2, 1.5), 0.04), Some(Exit::GoalLine(GoalColour::Blue)));
        assert_eq!(f.exit(AbsolutePosition::new(0.0, -2.1), 0.04), Some(Exit::TouchLine));
        assert_eq!(f.exit(AbsolutePosition::new(2.9, 1.9), 0.04), None);
    }

    #[test]
    fn team_frames_flip_for_the_team_attacking_blue() {
        let end = TeamEnd { attacks: GoalColour::Blue };
        let p = end.to_team(AbsolutePosition::new(-2.0, 1.0));
        assert_eq!((p.x, p.y), (2.0, -1.0));
        let pose = end.pose_to_team(AbsolutePose::new(0.0, 0.0, std::f64::consts::PI));
        assert!(pose.heading.abs() < 1e-12);
    }
}
