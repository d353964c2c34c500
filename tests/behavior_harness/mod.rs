//! Scenario-test harness for the Motion and Behavior levels: a strategy and a role that only
//! start the scenario under test, readers for the event log, and a small kinematic world
//! (a walking robot and a ball, camera frames at 12 fps) that answers the body commands.
#![allow(dead_code)]

use std::f64::consts::PI;

use csbp::actors::levels::{Behavior, Motion, Role, Strategy};
use csbp::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use csbp::log::EventKind;
use csbp::vocabulary::body::{BodyCommand, BodyEvent, WalkRequest};
use csbp::vocabulary::ids::{BehaviorId, Level, MotionId, RoleId, ScenarioId, StrategyId};
use csbp::vocabulary::status::{Report, Status};
use csbp::world::percepts::{GoalColour, GoalSighting, ImagePoint, RobotSighting};
use csbp::world::WorldChange;
use csbp::world::{BodySensors, FieldPosition, GamePhase, GameState, Percepts, Pose, Sighting};

use crate::common::{advance, TestRobot};

/// The strategy that starts the test role (and hands it a newer behavior on a same-id switch).
pub struct DriveStrategy(Option<Box<dyn Scenario<Behavior>>>);

impl Scenario<Strategy> for DriveStrategy {
    fn id(&self) -> StrategyId {
        StrategyId::Naive
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Strategy>) -> Progress {
        if trigger == Trigger::Started {
            if let Some(b) = self.0.take() {
                ctx.roles().switch(Box::new(DriveRole(Some(b))));
            }
        }
        Progress::Running
    }
    fn adopt(&mut self, newer: Box<dyn Scenario<Strategy>>, ctx: &mut Ctx<Strategy>) -> Progress {
        if let Ok(mut newer) = newer.into_any().downcast::<DriveStrategy>() {
            if let Some(b) = newer.0.take() {
                ctx.roles().switch(Box::new(DriveRole(Some(b))));
            }
        }
        Progress::Running
    }
}

/// The role that starts the behavior under test and nothing else.
pub struct DriveRole(Option<Box<dyn Scenario<Behavior>>>);

impl Scenario<Role> for DriveRole {
    fn id(&self) -> RoleId {
        RoleId::Striker
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Role>) -> Progress {
        if trigger == Trigger::Started {
            if let Some(b) = self.0.take() {
                ctx.behavior().switch(b);
            }
        }
        Progress::Running
    }
    fn adopt(&mut self, newer: Box<dyn Scenario<Role>>, ctx: &mut Ctx<Role>) -> Progress {
        if let Ok(mut newer) = newer.into_any().downcast::<DriveRole>() {
            if let Some(b) = newer.0.take() {
                ctx.behavior().switch(b);
            }
        }
        Progress::Running
    }
}

/// The behavior that starts the motion under test (and newer ones on a same-id switch).
pub struct DriveBehavior(pub Option<Box<dyn Scenario<Motion>>>);

impl Scenario<Behavior> for DriveBehavior {
    fn id(&self) -> BehaviorId {
        BehaviorId::GoToPosition
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if trigger == Trigger::Started {
            if let Some(m) = self.0.take() {
                ctx.motion().switch(m);
            }
        }
        Progress::Running
    }
    fn adopt(&mut self, newer: Box<dyn Scenario<Behavior>>, ctx: &mut Ctx<Behavior>) -> Progress {
        if let Ok(mut newer) = newer.into_any().downcast::<DriveBehavior>() {
            if let Some(m) = newer.0.take() {
                ctx.motion().switch(m);
            }
        }
        Progress::Running
    }
}

/// Starts (or, when one runs, switches to) the behavior under test.
pub fn start_behavior(robot: &TestRobot, behavior: Box<dyn Scenario<Behavior>>) {
    robot.robot.operator().switch_strategy(Box::new(DriveStrategy(Some(behavior))));
}

/// Starts (or switches to) the motion under test, through a test behavior.
pub fn start_motion(robot: &TestRobot, motion: Box<dyn Scenario<Motion>>) {
    start_behavior(robot, Box::new(DriveBehavior(Some(motion))));
}

/// The final reports of a level's scenarios, in order.
pub fn reports(robot: &TestRobot, level: Level) -> Vec<(ScenarioId, Report)> {
    robot
        .log
        .events()
        .into_iter()
        .filter(|e| e.level == Some(level))
        .filter_map(|e| match e.kind {
            EventKind::Status(id, report) if report.status != Status::Active => Some((id, report)),
            _ => None,
        })
        .collect()
}

/// The behavior ids shown, in order (consecutive repeats removed).
pub fn behavior_ids(robot: &TestRobot) -> Vec<BehaviorId> {
    let mut ids: Vec<BehaviorId> = robot
        .log
        .events()
        .into_iter()
        .filter_map(|e| match e.kind {
            EventKind::Id(Some(ScenarioId::Behavior(id))) => Some(id),
            _ => None,
        })
        .collect();
    ids.dedup();
    ids
}

/// The motion ids started, in order.
pub fn motions_started(robot: &TestRobot) -> Vec<MotionId> {
    robot
        .log
        .events()
        .into_iter()
        .filter_map(|e| match e.kind {
            EventKind::Started(ScenarioId::Motion(id)) => Some(id),
            _ => None,
        })
        .collect()
}

pub fn set_game(robot: &TestRobot, phase: GamePhase) {
    robot.world.game_state.set(GameState { phase, ..GameState::default() });
    robot.changed(WorldChange::Game);
}

/// One camera frame, stamped now.
pub fn frame(robot: &TestRobot, mut percepts: Percepts) {
    percepts.frame_time = robot.clock.now();
    robot.world.perception.frame(percepts, 0.1);
    robot.changed(WorldChange::Percepts);
}

pub const FRAME_S: f64 = 1.0 / 12.0;
/// The 2009 lens of the default planning parameters.
pub const FOV_HORIZONTAL: f64 = 3.05;

/// A robot walking on an empty field with a ball, answering its body commands the way the
/// simulator's body does (the walk moves the pose, StopWalk settles, static motions finish),
/// and producing camera frames.
pub struct Kinematics {
    pub pose: Pose,
    pub ball: FieldPosition,
    pub walk: WalkRequest,
    pub walking: bool,
    pub head_pan: f64,
    pub head_tilt: f64,
    pub fov: f64,
    pub others: Vec<FieldPosition>,
    /// The frames carry the robot's pose (the 2009 localisation); false: none (2008).
    pub localised: bool,
    /// The frames show the goals in view (the opponent's yellow at +x, the own blue at −x).
    pub goals: bool,
    /// Commands already handled.
    seen: usize,
    /// Static motion being played and the frames it has left.
    playing: Option<(csbp::vocabulary::body::StaticMotion, u32)>,
    pub closest_to_ball: f64,
    pub kicks: Vec<csbp::vocabulary::body::StaticMotion>,
}

impl Kinematics {
    pub fn new(pose: Pose, ball: FieldPosition) -> Self {
        Kinematics {
            pose,
            ball,
            walk: WalkRequest::default(),
            walking: false,
            head_pan: 0.0,
            head_tilt: 0.3,
            fov: FOV_HORIZONTAL,
            others: Vec::new(),
            localised: true,
            goals: false,
            seen: 0,
            playing: None,
            closest_to_ball: f64::INFINITY,
            kicks: Vec::new(),
        }
    }

    /// Handles the new body commands, moves one frame, and shows the camera frame.
    pub fn step(&mut self, robot: &TestRobot) {
        let commands = robot.body_commands();
        for command in &commands[self.seen..] {
            match *command {
                BodyCommand::Walk(request) => {
                    self.walk = request;
                    self.walking = true;
                }
                BodyCommand::StopWalk => {
                    self.walk = WalkRequest::default();
                    self.walking = false;
                    robot.body_event(BodyEvent::WalkStopped);
                }
                BodyCommand::OrthoDribble(side) => {
                    // Walking sideways, one foot before the other: the ball goes to that side.
                    let sideways = if side == csbp::vocabulary::body::Side::Left { 0.1 } else { -0.1 };
                    self.walk = WalkRequest { sideways, ..WalkRequest::default() };
                    self.walking = true;
                }
                BodyCommand::Head { pan, tilt } => {
                    self.head_pan = pan.clamp(-1.57, 1.57);
                    self.head_tilt = tilt;
                }
                BodyCommand::PlayStatic(motion) => {
                    self.walking = false;
                    self.playing = Some((motion, 6));
                    if matches!(
                        motion,
                        csbp::vocabulary::body::StaticMotion::KickLeft
                            | csbp::vocabulary::body::StaticMotion::KickRight
                    ) {
                        self.kicks.push(motion);
                    }
                }
                _ => {}
            }
        }
        self.seen = commands.len();
        if let Some((motion, left)) = self.playing {
            self.playing = if left <= 1 {
                robot.body_event(BodyEvent::MotionFinished(motion));
                None
            } else {
                Some((motion, left - 1))
            };
        }
        if self.walking {
            // The central filter, roughly: |(f, s)| ≤ 0.3 m/s, |r| ≤ 1 rad/s.
            let (mut f, mut s) = (self.walk.forward, self.walk.sideways);
            let n = f.hypot(s);
            if n > 0.3 {
                f *= 0.3 / n;
                s *= 0.3 / n;
            }
            let r = self.walk.rotation.clamp(-1.0, 1.0);
            let (sin, cos) = self.pose.heading.sin_cos();
            self.pose.position.x += (cos * f - sin * s) * FRAME_S;
            self.pose.position.y += (sin * f + cos * s) * FRAME_S;
            self.pose.heading = csbp::world::geometry::normalize_angle(self.pose.heading + r * FRAME_S);
        }
        self.closest_to_ball = self.closest_to_ball.min(self.pose.position.distance(self.ball));
        robot.world.perception.sensors(BodySensors {
            head_pan: self.head_pan,
            head_tilt: self.head_tilt,
            foot_pressure: [20.0, 20.0],
            fallen: false,
            sensor_fault: false,
            ..BodySensors::default()
        });
        frame(robot, self.percepts());
    }

    fn sighting(&self, at: FieldPosition) -> Option<Sighting> {
        self.sighting_within(at, 4.0)
    }

    fn sighting_within(&self, at: FieldPosition, range: f64) -> Option<Sighting> {
        let body = self.pose.to_body(at);
        let camera = csbp::world::geometry::normalize_angle(body.angle() - self.head_pan);
        (camera.abs() < self.fov / 2.0 && body.distance() < range)
            .then(|| Sighting { image: ImagePoint { x: -camera / (self.fov / 2.0), y: 0.0 }, body })
    }

    /// The goals in view: large, seen across the whole field.
    fn goal_sightings(&self) -> Vec<GoalSighting> {
        if !self.goals {
            return Vec::new();
        }
        [(GoalColour::Yellow, FieldPosition::new(3.0, 0.0)), (GoalColour::Blue, FieldPosition::new(-3.0, 0.0))]
            .into_iter()
            .filter_map(|(colour, at)| self.sighting_within(at, 7.5).map(|sighting| GoalSighting { colour, sighting }))
            .collect()
    }

    pub fn percepts(&self) -> Percepts {
        Percepts {
            ball: self.sighting(self.ball),
            robots: self
                .others
                .iter()
                .filter_map(|&o| self.sighting(o))
                .map(|sighting| RobotSighting { sighting })
                .collect(),
            goals: self.goal_sightings(),
            localisation: self.localised.then_some(self.pose),
            ..Percepts::default()
        }
    }

    /// Runs frames until `done` or `seconds` of virtual time have passed.
    pub async fn run_until(
        &mut self,
        robot: &TestRobot,
        seconds: f64,
        mut done: impl FnMut(&TestRobot) -> bool,
    ) -> bool {
        let frames = (seconds / FRAME_S).ceil() as usize;
        for _ in 0..frames {
            self.step(robot);
            advance(FRAME_S).await;
            if done(robot) {
                return true;
            }
        }
        false
    }
}

/// The heading from a point towards another.
pub fn bearing(from: FieldPosition, to: FieldPosition) -> f64 {
    (to.y - from.y).atan2(to.x - from.x)
}

pub fn degrees(radians: f64) -> f64 {
    radians * 180.0 / PI
}
