//! The referee's decisions and the GameController packets that carry them to the robots.

use super::*;

impl World {
    pub(super) fn run_referee(&mut self, now_ms: u64) {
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
                    self.goals.push(crate::sim::metrics::GoalRecord {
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
                    self.ball = crate::sim::ball::Ball::at(p);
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

    pub(super) fn send_game_controller(&mut self, now_ms: u64) {
        if !self.referee.packet_due(now_ms) {
            return;
        }
        self.game_controller_packets += 1;
        let bytes = crate::sim::game_controller::encode(&self.referee, now_ms);
        for robot in self.robots.iter_mut().filter(|r| r.powered) {
            if let Some(attachment) = robot.attachment.as_mut() {
                attachment.game_controller(&bytes);
            }
        }
    }
}
