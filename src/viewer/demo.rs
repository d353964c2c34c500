//! A small kinematic match that produces frames and obeys every operator command, so the
//! viewer, the page and the browser test run without the full simulator. Deterministic: a
//! pure function of the seed and the virtual time it is advanced by (fixed 10 ms substeps).
//!
//! Two teams of three; roles follow the team's strategy (the robot nearest the ball is the
//! striker); the striker walks to the ball and kicks it towards the opponent goal; goals count;
//! a hard push knocks a robot over for a while; a killed robot is benched with an alarm.

use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::command::{SimSpeed, ViewerCommand};
use super::frame::{Alarm, CameraView, Frame, PacketLine, RobotFrame, TeamFrame};
use crate::sim::field::{AbsolutePose, AbsolutePosition, TeamEnd};
use crate::vocabulary::body::StaticMotion;
use crate::vocabulary::ids::{BehaviorId, MotionId, RoleId, StrategyId};
use crate::world::geometry::normalize_angle;
use crate::world::percepts::GoalColour;
use crate::world::{FieldPosition, GamePhase};

const SUBSTEP_MS: u64 = 10;
const WALK_SPEED: f64 = 0.3;
const TURN_SPEED: f64 = 1.5;
const KICK_SPEED: f64 = 1.6;
const BALL_DECELERATION: f64 = 0.4;
const FALL_PUSH_SPEED: f64 = 1.0;
const DOWN_MS: u64 = 3_000;
const PACKET_PERIOD_MS: u64 = 500;
const HALF_LENGTH: f64 = 3.0;
const HALF_WIDTH: f64 = 2.0;
const GOAL_HALF_WIDTH: f64 = 0.75;

struct DemoTeam {
    team: u8,
    end: TeamEnd,
    score: u8,
    strategy: StrategyId,
}

struct DemoRobot {
    team: usize,
    id: u8,
    pose: AbsolutePose,
    push: (f64, f64),
    stopped: bool,
    dead: bool,
    down_until_ms: Option<u64>,
    role: RoleId,
    behavior: BehaviorId,
    motion: MotionId,
    belief: Option<AbsolutePosition>,
}

pub struct DemoMatch {
    time_ms: u64,
    carry_ms: u64,
    rng: ChaCha8Rng,
    camera: CameraView,
    ball: AbsolutePosition,
    ball_velocity: (f64, f64),
    teams: [DemoTeam; 2],
    robots: Vec<DemoRobot>,
    packets: Vec<PacketLine>,
    alarms: Vec<Alarm>,
    pub speed: SimSpeed,
}

impl DemoMatch {
    /// Teams 1 (attacking yellow) and 2, three robots each; `camera` is every robot's view.
    pub fn new(seed: u64, camera: CameraView) -> DemoMatch {
        let teams = [
            DemoTeam {
                team: 1,
                end: TeamEnd { attacks: GoalColour::Yellow },
                score: 0,
                strategy: StrategyId::StrikerTwoWings { goalkeeper: false },
            },
            DemoTeam {
                team: 2,
                end: TeamEnd { attacks: GoalColour::Blue },
                score: 0,
                strategy: StrategyId::StrikerWingSupporter { goalkeeper: true },
            },
        ];
        let mut robots = Vec::new();
        for (t, team) in teams.iter().enumerate() {
            for (i, (x, y)) in [(-0.8, 0.0), (-1.5, 1.0), (-1.5, -1.0)].into_iter().enumerate() {
                let pose = team.end.pose_to_absolute(crate::world::Pose::new(x, y, 0.0));
                robots.push(DemoRobot {
                    team: t,
                    id: i as u8 + 1,
                    pose,
                    push: (0.0, 0.0),
                    stopped: false,
                    dead: false,
                    down_until_ms: None,
                    role: RoleId::Inactive,
                    behavior: BehaviorId::Stand,
                    motion: MotionId::Stand,
                    belief: None,
                });
            }
        }
        DemoMatch {
            time_ms: 0,
            carry_ms: 0,
            rng: ChaCha8Rng::seed_from_u64(seed),
            camera,
            ball: AbsolutePosition::default(),
            ball_velocity: (0.0, 0.0),
            teams,
            robots,
            packets: Vec::new(),
            alarms: Vec::new(),
            speed: SimSpeed::RealTime,
        }
    }

    pub fn time_ms(&self) -> u64 {
        self.time_ms
    }

    /// The strategy `team` runs now.
    pub fn strategy(&self, team: u8) -> Option<StrategyId> {
        self.teams.iter().find(|t| t.team == team).map(|t| t.strategy)
    }

    /// Applies an operator command (speed commands are the pacer's, not the match's).
    pub fn apply(&mut self, command: &ViewerCommand) {
        let robot = |s: &mut Self, team: u8, id: u8| {
            let t = s.teams.iter().position(|x| x.team == team)?;
            s.robots.iter().position(|r| r.team == t && r.id == id)
        };
        match *command {
            ViewerCommand::SwitchStrategy { team, strategy } => {
                if let Some(t) = self.teams.iter_mut().find(|t| t.team == team) {
                    t.strategy = strategy;
                }
            }
            ViewerCommand::StartRobot { team, robot: id } | ViewerCommand::StopRobot { team, robot: id } => {
                if let Some(i) = robot(self, team, id) {
                    self.robots[i].stopped = matches!(command, ViewerCommand::StopRobot { .. });
                }
            }
            ViewerCommand::KillRobot { team, robot: id } => {
                if let Some(i) = robot(self, team, id) {
                    self.robots[i].dead = true;
                    self.alarms.push(Alarm { team, robot: id, text: "powered off: benched".into() });
                }
            }
            ViewerCommand::ReviveRobot { team, robot: id } => {
                if let Some(i) = robot(self, team, id) {
                    self.robots[i].dead = false;
                    self.robots[i].down_until_ms = Some(self.time_ms + DOWN_MS);
                }
            }
            ViewerCommand::PushRobot { team, robot: id, direction, speed } => {
                if let Some(i) = robot(self, team, id) {
                    let r = &mut self.robots[i];
                    r.push = (r.push.0 + speed * direction.cos(), r.push.1 + speed * direction.sin());
                    if speed >= FALL_PUSH_SPEED && !r.dead {
                        r.down_until_ms = Some(self.time_ms + DOWN_MS);
                    }
                }
            }
            ViewerCommand::SetSpeed(speed) => self.speed = speed,
            // The demo benches nobody it could bring back.
            ViewerCommand::Step | ViewerCommand::Seek { .. } | ViewerCommand::BringBack { .. } => {}
        }
    }

    /// Runs `ms` of virtual time.
    pub fn advance(&mut self, ms: u64) {
        self.carry_ms += ms;
        while self.carry_ms >= SUBSTEP_MS {
            self.carry_ms -= SUBSTEP_MS;
            self.substep();
        }
    }

    fn substep(&mut self) {
        let dt = SUBSTEP_MS as f64 / 1e3;
        self.time_ms += SUBSTEP_MS;
        self.assign_roles();
        for i in 0..self.robots.len() {
            self.move_robot(i, dt);
        }
        self.move_ball(dt);
        for r in self.robots.iter().filter(|r| !r.dead) {
            // Staggered: each robot sends every PACKET_PERIOD_MS; its live teammates get it.
            let phase = u64::from(r.id) * 90 + r.team as u64 * 40;
            if (self.time_ms + phase) % PACKET_PERIOD_MS == 0 {
                let mut line = PacketLine::to_all(self.teams[r.team].team, r.id);
                for mate in self.robots.iter().filter(|m| m.team == r.team && m.id != r.id && !m.dead) {
                    line.add_receiver(mate.id);
                }
                self.packets.push(line);
            }
        }
    }

    fn assign_roles(&mut self) {
        for t in 0..self.teams.len() {
            let strategy = self.teams[t].strategy;
            // match table: strategy → roles of the robots in play, striker first.
            let (keeper, field_roles): (bool, &[RoleId]) = match strategy {
                StrategyId::StrikerTwoWings { goalkeeper } => {
                    (goalkeeper, &[RoleId::Striker, RoleId::Wing, RoleId::Wing])
                }
                StrategyId::StrikerWingSupporter { goalkeeper } => {
                    (goalkeeper, &[RoleId::Striker, RoleId::Wing, RoleId::Supporter])
                }
                StrategyId::Naive => (false, &[RoleId::Chaser; 3]),
                StrategyId::Static => (false, &[RoleId::Defender; 3]),
                StrategyId::OffensiveDefensive => (false, &[RoleId::Striker, RoleId::Wing, RoleId::Goalkeeper]),
                StrategyId::TimeToBall => (false, &[RoleId::Striker, RoleId::Wing, RoleId::Defender]),
                StrategyId::Stopped => (false, &[RoleId::Inactive; 3]),
            };
            let ball = self.ball;
            let mut players: Vec<usize> = (0..self.robots.len())
                .filter(|&i| self.robots[i].team == t && !self.robots[i].dead && !self.robots[i].stopped)
                .collect();
            for r in self.robots.iter_mut().filter(|r| r.team == t) {
                r.role = if r.dead { RoleId::Benched } else { RoleId::Inactive };
            }
            if keeper {
                if let Some(k) = players.iter().position(|&i| self.robots[i].id == 1) {
                    let i = players.remove(k);
                    self.robots[i].role = RoleId::Goalkeeper;
                }
            }
            players.sort_by(|&a, &b| {
                let (da, db) =
                    (self.robots[a].pose.position.distance(ball), self.robots[b].pose.position.distance(ball));
                da.total_cmp(&db).then(self.robots[a].id.cmp(&self.robots[b].id))
            });
            for (slot, &i) in players.iter().enumerate() {
                self.robots[i].role = field_roles.get(slot).copied().unwrap_or(RoleId::Supporter);
            }
        }
    }

    fn move_robot(&mut self, i: usize, dt: f64) {
        let end = self.teams[self.robots[i].team].end;
        let ball = end.to_team(self.ball);
        let r = &mut self.robots[i];
        r.pose.position.x += r.push.0 * dt;
        r.pose.position.y += r.push.1 * dt;
        r.push = (r.push.0 * 0.9, r.push.1 * 0.9);
        if let Some(until) = r.down_until_ms {
            if self.time_ms < until || r.dead {
                r.behavior = if r.dead { BehaviorId::Stand } else { BehaviorId::StandUp };
                r.motion = MotionId::PlayStatic(StaticMotion::StandUpFromProne);
                return;
            }
            r.down_until_ms = None;
        }
        let pose = end.pose_to_team(r.pose);
        let side = if r.id % 2 == 0 { 1.0 } else { -1.0 };
        // match table: role → behavior and where it goes (team frame).
        let (behavior, target) = match r.role {
            RoleId::Striker | RoleId::Chaser => {
                let behind = FieldPosition::new(ball.x - 0.12, ball.y);
                let near = pose.position.distance(behind) < 0.5;
                (if near { BehaviorId::GoBehindBall } else { BehaviorId::GoToBall }, Some(behind))
            }
            RoleId::Wing => {
                let behavior = if side > 0.0 { BehaviorId::SupportLeft } else { BehaviorId::SupportRight };
                (behavior, Some(FieldPosition::new(ball.x - 0.4, side * 1.1)))
            }
            RoleId::Supporter => (BehaviorId::SupportFront, Some(FieldPosition::new(ball.x - 1.2, ball.y * 0.5))),
            RoleId::Goalkeeper => (BehaviorId::DefendGoal, Some(FieldPosition::new(-2.7, ball.y.clamp(-0.6, 0.6)))),
            RoleId::Defender => (BehaviorId::HoldSpot, Some(FieldPosition::new(-2.0, side * 0.6))),
            RoleId::Inactive | RoleId::KickOffPosition | RoleId::Benched => (BehaviorId::Stand, None),
        };
        r.behavior = behavior;
        r.motion = MotionId::Stand;
        if let Some(target) = target {
            let (dx, dy) = (target.x - pose.position.x, target.y - pose.position.y);
            let distance = dx.hypot(dy);
            if distance > 0.04 {
                let want = dy.atan2(dx);
                let turn = normalize_angle(want - pose.heading).clamp(-TURN_SPEED * dt, TURN_SPEED * dt);
                let step = (WALK_SPEED * dt).min(distance) * (normalize_angle(want - pose.heading).cos().max(0.2));
                let heading = pose.heading + turn;
                let moved = crate::world::Pose::new(
                    pose.position.x + step * heading.cos(),
                    pose.position.y + step * heading.sin(),
                    heading,
                );
                r.pose = end.pose_to_absolute(moved);
                r.motion = MotionId::Walk;
            }
        }
        // The camera looks at the ball when it can turn that far.
        let (bx, by) = r.pose.absolute_to_body(self.ball);
        let bearing = by.atan2(bx);
        let range = bx.hypot(by);
        if bearing.abs() < 1.6 + self.camera.fov / 2.0 && range < self.camera.range {
            let noise = 0.02 + 0.02 * range;
            let seen = AbsolutePosition::new(
                self.ball.x + self.rng.gen_range(-noise..=noise),
                self.ball.y + self.rng.gen_range(-noise..=noise),
            );
            r.belief = Some(seen);
        }
        let kick = matches!(r.role, RoleId::Striker | RoleId::Chaser) && range < 0.16 && bx > 0.0;
        if kick {
            let aim = end.to_absolute(FieldPosition::new(HALF_LENGTH, 0.0));
            let direction = (aim.y - self.ball.y).atan2(aim.x - self.ball.x) + self.rng.gen_range(-0.3..=0.3);
            self.ball_velocity = (KICK_SPEED * direction.cos(), KICK_SPEED * direction.sin());
            r.behavior = BehaviorId::Kick;
            r.motion = MotionId::PlayStatic(if by > 0.0 { StaticMotion::KickLeft } else { StaticMotion::KickRight });
        }
    }

    fn move_ball(&mut self, dt: f64) {
        let speed = self.ball_velocity.0.hypot(self.ball_velocity.1);
        if speed > 1e-6 {
            let slower = (speed - BALL_DECELERATION * dt).max(0.0) / speed;
            self.ball_velocity = (self.ball_velocity.0 * slower, self.ball_velocity.1 * slower);
        }
        self.ball.x += self.ball_velocity.0 * dt;
        self.ball.y += self.ball_velocity.1 * dt;
        if self.ball.y.abs() > HALF_WIDTH {
            self.ball.y = self.ball.y.clamp(-HALF_WIDTH, HALF_WIDTH);
            self.ball_velocity.1 = -self.ball_velocity.1 * 0.5;
        }
        if self.ball.x.abs() > HALF_LENGTH {
            let goal = if self.ball.x > 0.0 { GoalColour::Yellow } else { GoalColour::Blue };
            if self.ball.y.abs() < GOAL_HALF_WIDTH {
                if let Some(t) = self.teams.iter_mut().find(|t| t.end.attacks == goal) {
                    t.score = t.score.saturating_add(1);
                }
                self.ball = AbsolutePosition::default();
                self.ball_velocity = (0.0, 0.0);
            } else {
                self.ball.x = self.ball.x.clamp(-HALF_LENGTH, HALF_LENGTH);
                self.ball_velocity.0 = -self.ball_velocity.0 * 0.5;
            }
        }
    }

    /// The frame of now; packets and alarms since the previous frame go with it.
    pub fn frame(&mut self) -> Frame {
        let teams = self
            .teams
            .iter()
            .map(|t| TeamFrame {
                team: t.team,
                attacks: t.end.attacks,
                score: t.score,
                strategy: Some(t.strategy),
                captain: None,
            })
            .collect();
        let robots = self
            .robots
            .iter()
            .map(|r| {
                let mut frame = RobotFrame::new(self.teams[r.team].team, r.id, r.pose, self.camera);
                let (bx, by) = r.pose.absolute_to_body(self.ball);
                frame.camera.pan = by.atan2(bx).clamp(-1.6, 1.6);
                frame.ids.role = Some(r.role);
                frame.ids.behavior = Some(r.behavior);
                frame.ids.motion = Some(r.motion);
                frame.ids.strategy = Some(if r.stopped { StrategyId::Stopped } else { self.teams[r.team].strategy });
                frame.state.fallen = r.down_until_ms.is_some() || r.dead;
                frame.state.benched = r.dead;
                frame.state.dead = r.dead;
                frame.state.stopped = r.stopped;
                frame.ball_belief = r.belief;
                frame
            })
            .collect();
        Frame {
            time_ms: self.time_ms,
            phase: GamePhase::Playing,
            first_half: true,
            seconds_remaining: 600 - (self.time_ms / 1000).min(600) as i32,
            speed: self.speed,
            teams,
            robots,
            ball: Some(self.ball),
            packets: std::mem::take(&mut self.packets),
            alarms: std::mem::take(&mut self.alarms),
            view: None,
        }
    }
}
