//! Contacts: feet on the ball (kicks), robots on robots (collisions, separation), the ball's
//! motion.

use super::*;
use crate::world::hypot::hypot;

impl World {
    /// A kicking foot moving forwards through the ball sets it rolling.
    pub(super) fn kicks(&mut self) {
        if !self.ball_in_play {
            return;
        }
        let ball_config = self.config.ball.clone();
        for index in 0..self.robots.len() {
            let robot = &mut self.robots[index];
            let state = robot.body.state;
            let kick = match (state.playing, state.dynamic_kick) {
                (Some(StaticMotion::KickLeft), _) => Some((Side::Left, ball_config.static_kick_speed)),
                (Some(StaticMotion::KickRight), _) => Some((Side::Right, ball_config.static_kick_speed)),
                (_, Some(side)) => Some((side, ball_config.dynamic_kick_speed)),
                _ => None,
            };
            let Some((side, speed)) = kick.filter(|_| robot.body.standing() && !robot.removed) else {
                robot.kicked_in_this_motion = false;
                continue;
            };
            let foot = if side == Side::Left { state.left_foot } else { state.right_foot };
            let (bx, by) = robot.body.pose.absolute_to_body(self.ball.position);
            let ahead = bx - foot.x;
            let reach = ball_config.kick_reach_forward + ball_config.radius;
            let speed_noise: f64 = robot.rng.sample(StandardNormal);
            let direction_noise: f64 = robot.rng.sample(StandardNormal);
            let in_reach = (-0.02..=reach).contains(&ahead)
                && (by - foot.y).abs() <= ball_config.kick_reach_sideways + ball_config.radius;
            if robot.kicked_in_this_motion || !in_reach || robot.body.foot_advance(side) <= 0.0 {
                continue;
            }
            robot.kicked_in_this_motion = true;
            robot.metrics.kicks += 1;
            let direction = robot.body.pose.heading + ball_config.kick_direction_noise * direction_noise;
            let speed = (speed * (1.0 + ball_config.kick_speed_noise * speed_noise)).max(0.0);
            self.ball.kick(direction, speed, index);
            self.log_robot(index, MatchEvent::Kick);
        }
    }

    /// Robots push each other apart; a hard collision may make them fall.
    pub(super) fn collisions(&mut self, at: Timestamp) {
        let radius = self.config.physics.robot_radius;
        let on_field: Vec<usize> = (0..self.robots.len()).filter(|&i| !self.robots[i].removed).collect();
        let circles: Vec<(u8, u8, AbsolutePosition, f64)> = on_field
            .iter()
            .map(|&i| {
                (
                    self.robots[i].identity.team_number,
                    self.robots[i].identity.number,
                    self.robots[i].body.pose.position,
                    radius,
                )
            })
            .collect();
        self.invariants.check_overlaps(at, &circles, &self.log);
        let mut contacts = std::collections::BTreeSet::new();
        for (n, &a) in on_field.iter().enumerate() {
            for &b in &on_field[n + 1..] {
                let (pa, pb) = (self.robots[a].body.pose.position, self.robots[b].body.pose.position);
                let (dx, dy) = (pb.x - pa.x, pb.y - pa.y);
                let distance = hypot(dx, dy);
                // In contact (with a little hysteresis, so robots pressing on each other are one
                // contact, not a new one every tick).
                if distance >= 2.0 * radius + CONTACT_MARGIN {
                    continue;
                }
                let new_contact = !self.contacts.contains(&(a, b));
                contacts.insert((a, b));
                let (nx, ny) = if distance > 1e-9 { (dx / distance, dy / distance) } else { (1.0, 0.0) };
                self.separate(a, b, radius);
                let (va, vb) = (self.robots[a].body.velocity, self.robots[b].body.velocity);
                let closing = (va.0 - vb.0) * nx + (va.1 - vb.1) * ny;
                let draws = (self.rng.gen::<f64>(), self.rng.gen::<f64>());
                if new_contact && closing > self.config.physics.collision_fall_speed {
                    let p = self.config.physics.collision_fall_probability;
                    if draws.0 < p {
                        self.start_fall(a, FallCause::Collision);
                    }
                    if draws.1 < p {
                        self.start_fall(b, FallCause::Collision);
                    }
                }
            }
        }
        self.contacts = contacts;
        for _ in 0..SEPARATION_PASSES {
            let mut moved = false;
            for (n, &a) in on_field.iter().enumerate() {
                for &b in &on_field[n + 1..] {
                    moved |= self.separate(a, b, radius);
                }
            }
            if !moved {
                break;
            }
        }
    }

    /// Pushes robots `a` and `b` apart, half each, if their footprints overlap; whether they did.
    pub(super) fn separate(&mut self, a: usize, b: usize, radius: f64) -> bool {
        let (pa, pb) = (self.robots[a].body.pose.position, self.robots[b].body.pose.position);
        let (dx, dy) = (pb.x - pa.x, pb.y - pa.y);
        let distance = hypot(dx, dy);
        if distance >= 2.0 * radius {
            return false;
        }
        let (nx, ny) = if distance > 1e-9 { (dx / distance, dy / distance) } else { (1.0, 0.0) };
        let push = (2.0 * radius - distance) / 2.0;
        self.robots[a].body.pose.position = AbsolutePosition::new(pa.x - nx * push, pa.y - ny * push);
        self.robots[b].body.pose.position = AbsolutePosition::new(pb.x + nx * push, pb.y + ny * push);
        true
    }

    pub(super) fn step_ball(&mut self, dt: f64) {
        if !self.ball_in_play {
            return;
        }
        let radius = self.config.physics.robot_radius;
        let circles: Vec<MovingCircle> = (0..self.robots.len())
            .filter(|&i| !self.robots[i].removed)
            .map(|i| MovingCircle {
                centre: self.robots[i].body.pose.position,
                radius,
                velocity: self.robots[i].body.velocity,
                robot: i,
            })
            .collect();
        self.ball.step(dt, &self.config.ball, &self.field, &circles);
    }
}
