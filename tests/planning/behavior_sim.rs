//! Behaviors on the simulator's bodies (real walk engine, motion player, camera model): a lone
//! robot approaches the ball along the arc and kicks it towards the opponent goal; a pushed
//! robot stands up with the matching motion.

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use csbp::actors::behavior::{ApproachBall, FindBall, Kick, StandUp};
use csbp::actors::levels::{Behavior, Role, Strategy};
use csbp::actors::params::PlanningParams;
use csbp::actors::robot::{Robot, RobotSetup};
use csbp::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use csbp::clock::Clock;
use csbp::log::{EventKind, EventLog};
use csbp::net::transport::IncomingPacket;
use csbp::sim::attachment::RobotAttachment;
use csbp::sim::config::SimConfig;
use csbp::sim::engine_body::EngineBody;
use csbp::sim::faults::FaultSpec;
use csbp::sim::world::{TeamInfo, World};
use csbp::vocabulary::body::BodyEvent;
use csbp::vocabulary::ids::{Level, RoleId, ScenarioId, StrategyId};
use csbp::vocabulary::robot::{Generation, RobotIdentity, TeamColour};
use csbp::vocabulary::status::{Report, Status};
use csbp::world::WorldChange;
use csbp::world::{BodySensors, GamePhase, GameState, Percepts, Pose};

/// Feeds one robot's stack what the simulator gives it; the game is PLAYING from the start.
struct Stack {
    robot: Robot,
    world: csbp::world::WorldModelHandles,
}

impl RobotAttachment for Stack {
    fn body_event(&mut self, event: BodyEvent) {
        self.robot.body_event(event);
    }
    fn camera_frame(&mut self, percepts: Percepts) {
        self.world.perception.frame(percepts, 0.1);
        self.robot.world_changed(WorldChange::Percepts);
    }
    fn camera_image(&mut self, _image: csbp::sim::attachment::CameraImage) {}
    fn body_sensors(&mut self, sensors: BodySensors) {
        self.world.perception.sensors(sensors);
    }
    fn game_controller(&mut self, _bytes: &[u8]) {}
    fn team_packet(&mut self, _packet: IncomingPacket) {}
}

type Make = fn() -> Box<dyn Scenario<Behavior>>;

/// A role that runs its behaviors in order: each Success starts the next, anything else starts
/// the list over (a Fallen goes through StandUp first).
struct Script {
    steps: Vec<Make>,
    at: usize,
    /// Step 1 is SearchBall: a failed FindBall (step 0) goes there.
    search_after_find: bool,
}

impl Scenario<Role> for Script {
    fn id(&self) -> RoleId {
        RoleId::Striker
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Role>) -> Progress {
        match trigger {
            Trigger::Started => ctx.behavior().switch((self.steps[0])()),
            Trigger::Below(update) if update.from == Level::Behavior && update.report.status.is_terminal() => {
                match update.report.status {
                    Status::Success if self.at + 1 < self.steps.len() => self.at += 1,
                    Status::Success => return Progress::Done(Report::new(Status::Success)),
                    Status::Fallen => {
                        self.at = 0;
                        ctx.behavior().switch(Box::new(StandUp::new()));
                        return Progress::Running;
                    }
                    // FindBall failed: search (when the script has a search), else start over.
                    _ if self.at == 0 && self.search_after_find => self.at = 1,
                    _ => self.at = 0,
                }
                ctx.behavior().switch((self.steps[self.at])());
            }
            _ => {}
        }
        Progress::Running
    }
}

struct Run(Option<Script>);

impl Scenario<Strategy> for Run {
    fn id(&self) -> StrategyId {
        StrategyId::Naive
    }
    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Strategy>) -> Progress {
        if let (Trigger::Started, Some(script)) = (trigger, self.0.take()) {
            ctx.roles().switch(Box::new(script));
        }
        Progress::Running
    }
}

/// One home robot at `start` (team frame), ball at the centre; returns the world.
fn match_with(steps: Vec<Make>, start: Pose, faults: &[&str], seconds: f64) -> Rc<RefCell<World>> {
    let search_after_find = steps.len() > 1 && (steps[1])().id() == csbp::vocabulary::ids::BehaviorId::SearchBall;
    csbp::actor_system::paused_system().block_on(async move {
        let overrides = "[referee]\ninitial_s = 0.05\nready_s = 0.05\nset_s = 0.05\n\
                         [physics]\nstand_up_success_probability = 1.0\n";
        let config = SimConfig::with_overrides(overrides).unwrap_or_else(|e| panic!("{e}"));
        let home = TeamInfo { number: 5, colour: TeamColour::Blue };
        let away = TeamInfo { number: 7, colour: TeamColour::Red };
        let faults: Vec<FaultSpec> =
            faults.iter().map(|f| FaultSpec::parse(f).unwrap_or_else(|e| panic!("{e}"))).collect();
        let clock = Clock::start();
        let log = EventLog::in_memory();
        let mut world =
            World::new(config, 11, home, away, clock, log.clone(), &faults).unwrap_or_else(|e| panic!("{e}"));
        let identity = RobotIdentity { number: 1, team_number: 5, generation: Generation::Gen2009, goal_keeper: false };
        let body = EngineBody::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
        let handles = world.add_robot(0, identity, Box::new(body), start);
        let beliefs = csbp::world::WorldModelHandles::new(identity);
        beliefs.game_state.set(GameState { phase: GamePhase::Playing, ..GameState::default() });
        let robot = Robot::spawn(RobotSetup {
            identity,
            params: PlanningParams::default(),
            clock,
            world: beliefs.view.clone(),
            body: Box::new(handles.body_port),
            log,
            seed: 3,
        });
        robot.operator().switch_strategy(Box::new(Run(Some(Script { steps, at: 0, search_after_find }))));
        world.attach(handles.index, Box::new(Stack { robot, world: beliefs }));
        let world = Rc::new(RefCell::new(world));
        csbp::sim::run::run(world.clone(), Some(Duration::from_secs_f64(seconds))).await;
        world
    })
}

fn behavior_reports(world: &World) -> Vec<(ScenarioId, Report)> {
    world
        .log
        .events()
        .into_iter()
        .filter(|e| e.level == Some(Level::Behavior))
        .filter_map(|e| match e.kind {
            EventKind::Status(id, r) if r.status.is_terminal() => Some((id, r)),
            _ => None,
        })
        .collect()
}

#[test]
fn a_lone_robot_finds_approaches_and_kicks_the_ball_into_the_opponent_goal() {
    let steps: Vec<Make> =
        vec![|| Box::new(FindBall::new()), || Box::new(ApproachBall::new()), || Box::new(Kick::new())];
    let world = match_with(steps, Pose::new(-1.2, 0.8, -0.3), &[], 60.0);
    let world = world.borrow();
    let reports = behavior_reports(&world);
    let kick = ScenarioId::Behavior(csbp::vocabulary::ids::BehaviorId::Kick);
    assert!(
        reports.contains(&(kick, Report::with(Status::Success, csbp::vocabulary::status::Detail::Kicked))),
        "{reports:?}"
    );
    // A lone robot on an empty field scores from the kick-off position within a minute.
    let result = world.result();
    assert_eq!(result.score, (1, 0), "goals: {:?}", result.goals);
    assert!(result.goals.first().is_some_and(|g| g.scorer == Some(1) && g.time_s < 60.0), "{:?}", result.goals);
    assert_eq!(result.robots[0].kicks, 1, "one kick did it");
    assert_eq!(world.result().robots[0].wrong_standups, 0);
}

#[test]
fn a_pushed_robot_stands_up_with_the_matching_motion() {
    let steps: Vec<Make> = vec![|| Box::new(FindBall::new()), || Box::new(ApproachBall::new())];
    let world = match_with(steps, Pose::new(-1.5, 0.0, 0.0), &["push:blue:1@2"], 30.0);
    let world = world.borrow();
    let result = world.result();
    assert!(result.robots[0].falls >= 1, "the push made it fall");
    assert!(result.robots[0].standups >= 1, "it stood up");
    assert_eq!(result.robots[0].wrong_standups, 0, "never the wrong stand-up motion");
    let stand_ups: Vec<Report> = behavior_reports(&world)
        .into_iter()
        .filter(|(id, _)| *id == ScenarioId::Behavior(csbp::vocabulary::ids::BehaviorId::StandUp))
        .map(|(_, r)| r)
        .collect();
    assert!(!stand_ups.is_empty() && stand_ups.iter().all(|r| r.status == Status::Success), "{stand_ups:?}");
}

#[test]
fn the_naive_chaser_also_gets_the_ball_into_the_goal() {
    let steps: Vec<Make> = vec![|| Box::new(csbp::actors::behavior::ChaseBall::new())];
    let world = match_with(steps, Pose::new(-1.2, -0.8, 0.5), &[], 90.0);
    let world = world.borrow();
    let result = world.result();
    assert!(result.score.0 >= 1, "the chaser scored: {:?}, kicks {}", result.goals, result.robots[0].kicks);
    assert_eq!(result.robots[0].wrong_standups, 0);
}

#[test]
fn a_robot_that_cannot_find_the_ball_searches_it_at_the_field_centre_and_then_scores() {
    // The camera is blind for the first 3 s: FindBall's one scan fails, SearchBall walks towards
    // the field centre (no teammate shares a ball) and succeeds as soon as the ball is in view.
    let steps: Vec<Make> = vec![
        || Box::new(FindBall::new()),
        || Box::new(csbp::actors::behavior::SearchBall::new()),
        || Box::new(ApproachBall::new()),
        || Box::new(Kick::new()),
    ];
    let world = match_with(steps, Pose::new(-2.5, 1.5, 0.0), &["blind:blue:1@0-3"], 90.0);
    let world = world.borrow();
    let reports = behavior_reports(&world);
    let id = |b| ScenarioId::Behavior(b);
    use csbp::vocabulary::ids::BehaviorId;
    assert_eq!(
        reports.first().map(|(i, r)| (*i, r.status)),
        Some((id(BehaviorId::FindBall), Status::Failure)),
        "{reports:?}"
    );
    assert!(
        reports.iter().any(|(i, r)| *i == id(BehaviorId::SearchBall) && r.status == Status::Success),
        "{reports:?}"
    );
    assert!(world.result().score.0 >= 1, "{reports:?}");
}

#[test]
fn the_robot_dribbles_to_the_shot_distance_then_kicks_and_scores() {
    let steps: Vec<Make> = vec![
        || Box::new(FindBall::new()),
        || Box::new(ApproachBall::new()),
        || Box::new(csbp::actors::behavior::Dribble::new(1.5)),
        || Box::new(Kick::new()),
    ];
    let world = match_with(steps, Pose::new(-0.8, 0.0, 0.0), &[], 90.0);
    let world = world.borrow();
    let reports = behavior_reports(&world);
    use csbp::vocabulary::ids::BehaviorId;
    assert!(
        reports.iter().any(|(i, r)| *i == ScenarioId::Behavior(BehaviorId::Dribble) && r.status == Status::Success),
        "{reports:?}"
    );
    assert!(world.result().score.0 >= 1, "{reports:?}");
}
