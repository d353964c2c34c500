//! One world tick (one body cycle): faults, bodies, kicks, collisions, ball, referee,
//! GameController packets, camera frames, sensors, invariants. Plus the delivery of team
//! packets at their arrival times.

use rand::Rng;
use rand_distr::StandardNormal;

use super::ball::MovingCircle;
use super::body::{FallCause, Physical};
use super::faults::FaultKind;
use super::field::{AbsolutePose, AbsolutePosition};
use super::invariants::{BALL_OUTSIDE_FIELD, PACKET_TOO_LONG, WRONG_STAND_UP};
use super::network::Partition;
use super::perception::{HeadAngles, Scene, Viewer};
use super::referee::{Observation, RefereeAction};
use super::world::World;
use crate::clock::Timestamp;
use crate::log::MatchEvent;
use crate::net::transport::IncomingPacket;
use crate::vocabulary::body::{Side, StaticMotion};
use crate::world::{BodyPosition, BodySensors, Percepts};

/// Robots this close (m) beyond touching still count as one continuing contact.
const CONTACT_MARGIN: f64 = 0.03;
/// Extra passes that push overlapping robots apart after the contact pass: in a cluster of three
/// or more, separating one pair can push a robot into a third one.
const SEPARATION_PASSES: usize = 4;

impl World {
    /// Match time of the next tick.
    pub fn now_ms(&self) -> u64 {
        self.ticks * self.dt_ms
    }

    /// Runs one body cycle of the whole world.
    pub fn tick(&mut self) {
        let now_ms = self.now_ms();
        let at = Timestamp::from_millis(now_ms);
        let dt = self.dt_ms as f64 / 1000.0;
        self.apply_faults(now_ms);
        self.cycle_bodies(now_ms, dt);
        self.kicks();
        self.collisions(at);
        self.step_ball(dt);
        self.run_referee(now_ms);
        self.send_game_controller(now_ms);
        self.camera_frames(now_ms);
        self.check_invariants(at);
        self.log_truth(now_ms);
        self.ticks += 1;
    }

    /// Delivers every team packet due by now to its robot.
    pub fn deliver_packets(&mut self, now: Timestamp) {
        let due = self.network.borrow_mut().due(now);
        for delivery in due {
            let (team, from) = match self.robots.get(delivery.from.0) {
                Some(r) => (r.identity.team_number, r.identity.number),
                None => continue,
            };
            let port = 10_038;
            if let Some(robot) = self.robots.iter_mut().find(|r| r.endpoint == delivery.to) {
                if let (true, Some(attachment)) = (robot.powered, robot.attachment.as_mut()) {
                    attachment.team_packet(IncomingPacket {
                        bytes: delivery.bytes.to_vec(),
                        from: super::transport::robot_address(team, from, port),
                    });
                }
            }
        }
    }

    fn log_robot(&self, index: usize, event: MatchEvent) {
        let r = &self.robots[index];
        self.log.record_match(Timestamp::from_millis(self.now_ms()), r.identity.team_number, r.identity.number, event);
    }

    fn apply_faults(&mut self, now_ms: u64) {
        while let Some(fault) = self.faults.get(self.next_fault).cloned() {
            if (fault.at_s * 1000.0).round() as u64 > now_ms {
                break;
            }
            self.next_fault += 1;
            self.log.record_match(Timestamp::from_millis(now_ms), 0, 0, MatchEvent::Fault(fault.text.clone()));
            let find = |world: &World, r: super::faults::RobotRef| world.find(r.team, r.number);
            match fault.kind {
                FaultKind::Kill(r) => {
                    if let Some(i) = find(self, r) {
                        self.power(i, false);
                    }
                }
                FaultKind::Revive(r) => {
                    if let Some(i) = find(self, r) {
                        self.power(i, true);
                    }
                }
                FaultKind::Push(r) => {
                    if let Some(i) = find(self, r) {
                        let p = self.rng.gen::<f64>();
                        if p < self.config.physics.push_fall_probability {
                            self.start_fall(i, FallCause::Push);
                        }
                    }
                }
                // The same draw as an undirected push; the direction decides how it falls.
                FaultKind::PushToward { robot, direction, speed } => {
                    if let Some(i) = find(self, robot) {
                        let p = self.rng.gen::<f64>();
                        if p < self.config.physics.push_fall_probability {
                            self.start_fall(i, FallCause::Push);
                            self.robots[i].body.pushed_towards(direction, speed);
                        }
                    }
                }
                FaultKind::Blind { robot, until_s } => {
                    if let Some(i) = find(self, robot) {
                        self.robots[i].blind_until = Some(until_s.map_or(u64::MAX, |t| (t * 1000.0).round() as u64));
                    }
                }
                FaultKind::Loss(p) => self.network.borrow_mut().set_loss(p),
                FaultKind::Partition { team, left, right, until_s } => {
                    let team = team.and_then(|t| (0..2).find(|&i| self.is_team(i, t)).map(|i| self.teams[i].number));
                    let until = Timestamp::from_millis((until_s * 1000.0).round() as u64);
                    self.network.borrow_mut().add_partition(Partition { team, left, right, until });
                }
                FaultKind::Servo { robot, servo_id } => {
                    if let Some(i) = find(self, robot) {
                        self.robots[i].body.hardware.fail_servo(servo_id);
                    }
                }
            }
        }
    }

    fn power(&mut self, index: usize, on: bool) {
        let robot = &mut self.robots[index];
        if robot.powered == on {
            return;
        }
        robot.powered = on;
        robot.body.power(on);
        self.network.borrow_mut().set_powered(robot.endpoint, on);
        if !on {
            robot.metrics.falls += 1;
            robot.down_since_ms.get_or_insert(self.ticks * self.dt_ms);
            self.log_robot(index, MatchEvent::Fall(crate::vocabulary::body::LyingPose::Prone));
        }
    }

    fn start_fall(&mut self, index: usize, cause: FallCause) {
        let physics = &self.config.physics;
        let robot = &mut self.robots[index];
        if robot.body.fall(physics, &mut robot.rng) {
            robot.down_since_ms.get_or_insert(self.ticks * self.dt_ms);
            match cause {
                FallCause::Push => robot.metrics.falls_pushed += 1,
                FallCause::Collision => robot.metrics.falls_collision += 1,
                FallCause::UnstableWalk => robot.metrics.falls_unstable += 1,
                FallCause::PowerOff => {}
            }
        }
    }

    fn cycle_bodies(&mut self, now_ms: u64, dt: f64) {
        let mut physical = Vec::new();
        for index in 0..self.robots.len() {
            physical.clear();
            let unstable = {
                let robot = &mut self.robots[index];
                robot.body.cycle(dt, &self.config.physics, &mut robot.rng, &mut physical);
                let p = &self.config.physics;
                // The walk's speeds over about a step, as for the body velocity: the gait moves
                // the support foot by whole steps, and one cycle at a step boundary may carry
                // up to two cycles' share of a step, which is no faster walking.
                if dt > 0.0 {
                    let intended = robot.body.state.intended;
                    let alpha = (dt / p.velocity_smoothing_s).min(1.0);
                    let (sideways, rotation) = robot.walk_rates;
                    robot.walk_rates = (
                        sideways + alpha * (intended.left / dt - sideways),
                        rotation + alpha * (intended.turn / dt - rotation),
                    );
                }
                let (sideways, rotation) = robot.walk_rates;
                let draw = robot.rng.gen::<f64>();
                robot.body.standing()
                    && dt > 0.0
                    && rotation.abs() > p.unstable_rotation
                    && sideways.abs() > p.unstable_sideways
                    && draw < p.unstable_fall_rate * dt
            };
            if unstable {
                self.start_fall(index, FallCause::UnstableWalk);
            }
            for change in physical.iter().copied() {
                self.physical(index, change, now_ms);
            }
            let robot = &mut self.robots[index];
            if robot.powered {
                if let Some(attachment) = robot.attachment.as_mut() {
                    for event in robot.body.events.iter().copied() {
                        attachment.body_event(event);
                    }
                    let feet = robot.body.inputs.feet.unwrap_or_default();
                    attachment.body_sensors(BodySensors {
                        head_pan: robot.body.state.head_pan,
                        head_tilt: robot.body.state.head_tilt,
                        foot_pressure: [feet.left.total(), feet.right.total()],
                        fallen: robot.body.down(),
                    });
                }
            }
        }
    }

    fn physical(&mut self, index: usize, change: Physical, now_ms: u64) {
        match change {
            Physical::Landed(pose) => {
                self.robots[index].metrics.falls += 1;
                self.log_robot(index, MatchEvent::Fall(pose));
            }
            Physical::StoodUp => {
                let robot = &mut self.robots[index];
                robot.metrics.standups += 1;
                if let Some(since) = robot.down_since_ms.take() {
                    let down = now_ms.saturating_sub(since) as f64 / 1000.0;
                    robot.metrics.down_seconds += down;
                    robot.metrics.down_max_seconds = robot.metrics.down_max_seconds.max(down);
                }
                self.log_robot(index, MatchEvent::StoodUp);
            }
            Physical::WrongStandUp { pose, motion } => {
                self.robots[index].metrics.wrong_standups += 1;
                self.log_robot(index, MatchEvent::Hazard(format!("{motion:?} played lying {pose:?}")));
                let (team, number) = (self.robots[index].identity.team_number, self.robots[index].identity.number);
                self.invariants.violated(WRONG_STAND_UP, Timestamp::from_millis(now_ms), team, number, &self.log);
            }
            Physical::StandUpFailed => {
                self.robots[index].metrics.failed_standups += 1;
                self.log_robot(index, MatchEvent::StandUpFailed);
            }
            // Rolling from the side onto front or back is not a new fall.
            Physical::RolledOver(_) => {}
        }
    }

    /// A kicking foot moving forwards through the ball sets it rolling.
    fn kicks(&mut self) {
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
    fn collisions(&mut self, at: Timestamp) {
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
                let distance = dx.hypot(dy);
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
    fn separate(&mut self, a: usize, b: usize, radius: f64) -> bool {
        let (pa, pb) = (self.robots[a].body.pose.position, self.robots[b].body.pose.position);
        let (dx, dy) = (pb.x - pa.x, pb.y - pa.y);
        let distance = dx.hypot(dy);
        if distance >= 2.0 * radius {
            return false;
        }
        let (nx, ny) = if distance > 1e-9 { (dx / distance, dy / distance) } else { (1.0, 0.0) };
        let push = (2.0 * radius - distance) / 2.0;
        self.robots[a].body.pose.position = AbsolutePosition::new(pa.x - nx * push, pa.y - ny * push);
        self.robots[b].body.pose.position = AbsolutePosition::new(pb.x + nx * push, pb.y + ny * push);
        true
    }

    fn step_ball(&mut self, dt: f64) {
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

    fn run_referee(&mut self, now_ms: u64) {
        let robots: Vec<(usize, u8, AbsolutePosition)> = self
            .robots
            .iter()
            .filter(|r| !r.removed)
            .map(|r| (r.team, r.identity.number, r.body.pose.position))
            .collect();
        let exit = if self.ball_in_play { self.field.exit(self.ball.position, self.config.ball.radius) } else { None };
        let last_touch_team = self.ball.last_touch.and_then(|i| self.robots.get(i)).map(|r| r.team);
        let seen = Observation { ball: self.ball.position, ball_exit: exit, last_touch_team, robots: &robots };
        let actions = self.referee.step(now_ms, self.dt_ms, &seen);
        let at = Timestamp::from_millis(now_ms);
        for action in actions {
            match action {
                RefereeAction::Phase(phase) => self.log.record_match(at, 0, 0, MatchEvent::Phase(phase)),
                RefereeAction::Goal { team } => {
                    let number = self.referee.state.teams[team].number;
                    let scorer = self.ball.last_touch.and_then(|i| self.robots.get_mut(i)).filter(|r| r.team == team);
                    let scorer = scorer.map(|r| {
                        r.metrics.goals += 1;
                        r.identity.number
                    });
                    self.goals.push(super::metrics::GoalRecord {
                        time_s: now_ms as f64 / 1000.0,
                        team: number,
                        scorer,
                    });
                    self.log.record_match(at, number, scorer.unwrap_or(0), MatchEvent::Goal { team: number });
                }
                RefereeAction::BallOut => {
                    self.ball_in_play = false;
                    self.log.record_match(at, 0, 0, MatchEvent::BallOut);
                }
                RefereeAction::PlaceBall(p) => {
                    self.ball = super::ball::Ball::at(p);
                    self.ball_in_play = true;
                    let cm = |v: f64| (v * 100.0).round() as i32;
                    self.log.record_match(at, 0, 0, MatchEvent::BallPlaced { x_cm: cm(p.x), y_cm: cm(p.y) });
                }
                RefereeAction::Remove { team, number } => {
                    if let Some(i) = self.robots.iter().position(|r| r.team == team && r.identity.number == number) {
                        let robot = &mut self.robots[i];
                        robot.removed = true;
                        robot.metrics.penalties += 1;
                        let side = if robot.body.pose.position.y >= 0.0 { 1.0 } else { -1.0 };
                        let y = side * (self.field.half_width() + self.field.config.border + 1.0);
                        robot.body.pose.position = AbsolutePosition::new(robot.body.pose.position.x, y);
                        self.log_robot(i, MatchEvent::Penalised);
                    }
                }
                RefereeAction::Return { team, number, at: place, heading } => {
                    if let Some(i) = self.robots.iter().position(|r| r.team == team && r.identity.number == number) {
                        // Not onto another robot: further along the touch line towards the own goal.
                        let step = if place.x <= 0.0 { -0.3 } else { 0.3 };
                        let clearance = 2.0 * self.config.physics.robot_radius + 0.05;
                        let mut place = place;
                        for _ in 0..20 {
                            let taken =
                                self.robots.iter().enumerate().any(|(j, r)| {
                                    j != i && !r.removed && r.body.pose.position.distance(place) < clearance
                                });
                            if !taken {
                                break;
                            }
                            place = AbsolutePosition::new(place.x + step, place.y);
                        }
                        self.robots[i].removed = false;
                        self.robots[i].body.pose = AbsolutePose { position: place, heading };
                        self.log_robot(i, MatchEvent::Unpenalised);
                    }
                }
                RefereeAction::SidesSwapped => {}
                RefereeAction::MatchOver => self.over = true,
            }
        }
    }

    fn send_game_controller(&mut self, now_ms: u64) {
        if !self.referee.packet_due(now_ms) {
            return;
        }
        self.game_controller_packets += 1;
        let bytes = super::game_controller::encode(&self.referee, now_ms);
        for robot in self.robots.iter_mut().filter(|r| r.powered) {
            if let Some(attachment) = robot.attachment.as_mut() {
                attachment.game_controller(&bytes);
            }
        }
    }

    fn camera_frames(&mut self, now_ms: u64) {
        let radius = self.config.physics.robot_radius;
        let positions: Vec<Option<AbsolutePosition>> =
            self.robots.iter().map(|r| (!r.removed).then_some(r.body.pose.position)).collect();
        for index in 0..self.robots.len() {
            if self.robots[index].next_frame_ms > now_ms {
                continue;
            }
            let period = self.robots[index].camera.frame_period_ms();
            let others: Vec<(AbsolutePosition, f64)> = positions
                .iter()
                .enumerate()
                .filter_map(|(i, p)| p.filter(|_| i != index).map(|p| (p, radius)))
                .collect();
            let end = self.end_of(self.robots[index].team);
            let ball = self.ball_in_play.then_some(self.ball.position);
            let robot = &mut self.robots[index];
            robot.next_frame_ms += period;
            if !robot.powered {
                continue;
            }
            let at = Timestamp::from_millis(now_ms);
            let blind = robot.blind_until.is_some_and(|until| now_ms < until);
            let percepts = if blind || robot.removed || robot.body.down() {
                // A blind camera, a robot off the field, or one lying on the floor: no detections.
                Percepts { frame_time: at, ..Percepts::default() }
            } else {
                let state = robot.body.state;
                let viewer = Viewer {
                    pose: robot.body.pose,
                    head: HeadAngles { pan: state.head_pan, tilt: state.head_tilt },
                    feet: Some((
                        BodyPosition::new(state.left_foot.x, state.left_foot.y),
                        BodyPosition::new(state.right_foot.x, state.right_foot.y),
                    )),
                };
                let scene = Scene { field: &self.field, ball, ball_radius: self.config.ball.radius, robots: &others };
                let mut percepts = robot.camera.frame(at, &viewer, &scene, &mut robot.rng);
                if let Some(localisation) = robot.localisation.as_mut() {
                    percepts.localisation = Some(localisation.estimate(robot.body.pose, end, &mut robot.rng));
                }
                percepts
            };
            robot.metrics.frames += 1;
            if let Some(attachment) = robot.attachment.as_mut() {
                attachment.camera_frame(percepts);
            }
        }
    }

    fn log_truth(&self, now_ms: u64) {
        let period = ((self.config.invariants.truth_log_period_s * 1000.0).round() as u64).max(1);
        if now_ms % period >= self.dt_ms {
            return;
        }
        let cm = |v: f64| (v * 100.0).round() as i32;
        let robots = self
            .robots
            .iter()
            .map(|r| {
                (cm(r.body.pose.position.x), cm(r.body.pose.position.y), (r.body.pose.heading * 1000.0).round() as i32)
            })
            .collect();
        let ball = (cm(self.ball.position.x), cm(self.ball.position.y));
        self.log.record_match(Timestamp::from_millis(now_ms), 0, 0, MatchEvent::GroundTruth { ball, robots });
    }

    fn check_invariants(&mut self, at: Timestamp) {
        // The ball must be on the field whenever the referee is not replacing it (SET and
        // PLAYING): whether the world still rolls it or took it out of play without a referee
        // decision.
        let outside = self.field.exit(self.ball.position, self.config.ball.radius).is_some();
        if outside && !self.referee.replacing_ball() {
            self.invariants.violated(BALL_OUTSIDE_FIELD, at, 0, 0, &self.log);
        }
        let oversize = self.network.borrow().stats().oversize;
        while self.reported_oversize < oversize {
            self.reported_oversize += 1;
            self.invariants.violated(PACKET_TOO_LONG, at, 0, 0, &self.log);
        }
        let playing = self.referee.state.phase == crate::world::GamePhase::Playing;
        for index in 0..self.robots.len() {
            let r = &self.robots[index];
            let key = (r.identity.team_number, r.identity.number);
            let behavior =
                if playing && r.powered && !r.removed { self.behaviors.borrow().get(&key).copied() } else { None };
            let (position, ball) = (r.body.pose.position, self.ball.position);
            self.invariants.check_progress(at, key.0, key.1, behavior, position, ball, &self.log);
        }
    }
}
