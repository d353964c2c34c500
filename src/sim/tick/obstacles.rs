//! Robots against the field's fixed obstacles: a robot's footprint cannot enter a goal post, a
//! side pole or a goal's net (its side walls and back). The ball already bounces off all of
//! them (`sim::ball`); robots walked through them.

use super::*;
use crate::world::hypot::hypot;

impl World {
    /// Pushes every robot on the field out of the posts, poles and goal walls it overlaps.
    pub(super) fn keep_off_obstacles(&mut self) {
        let radius = self.config.physics.robot_radius;
        let round = self.field.round_obstacles();
        let walls = self.field.goal_walls();
        for robot in self.robots.iter_mut().filter(|r| !r.removed) {
            let mut position = robot.body.pose.position;
            for &(centre, obstacle_radius) in &round {
                position = out_of_circle(position, radius, centre, obstacle_radius);
            }
            for &(a, b) in &walls {
                // A wall is a thin net: the footprint stays on the side its centre is on.
                if let Some(closest) = position.closest_on_segment(a, b) {
                    position = out_of_circle(position, radius, closest, 0.0);
                }
            }
            robot.body.pose.position = position;
        }
    }
}

/// `position` moved straight away from `centre` until a footprint of `radius` there no longer
/// overlaps a disc of `obstacle_radius` at `centre` (unchanged if it does not). A footprint
/// centred on the obstacle's centre is moved along +x.
fn out_of_circle(
    position: AbsolutePosition,
    radius: f64,
    centre: AbsolutePosition,
    obstacle_radius: f64,
) -> AbsolutePosition {
    let (dx, dy) = (position.x - centre.x, position.y - centre.y);
    let distance = hypot(dx, dy);
    let reach = radius + obstacle_radius;
    if distance >= reach {
        return position;
    }
    let (nx, ny) = if distance > 1e-9 { (dx / distance, dy / distance) } else { (1.0, 0.0) };
    AbsolutePosition::new(centre.x + nx * reach, centre.y + ny * reach)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_footprint_overlapping_an_obstacle_ends_touching_it_on_its_own_side() {
        let post = AbsolutePosition::new(3.0, 0.7);
        let moved = out_of_circle(AbsolutePosition::new(2.9, 0.7), 0.11, post, 0.05);
        assert!((moved.x - 2.84).abs() < 1e-12 && (moved.y - 0.7).abs() < 1e-12, "{moved:?}");
        let clear = AbsolutePosition::new(2.5, 0.7);
        assert_eq!(out_of_circle(clear, 0.11, post, 0.05), clear, "not touching: not moved");
        let on_centre = out_of_circle(post, 0.11, post, 0.05);
        assert!((on_centre.x - 3.16).abs() < 1e-12);
    }
}
