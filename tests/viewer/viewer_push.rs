//! The viewer's push with a direction, as the world applies it: a robot pushed from behind
//! falls forwards (prone), from the front backwards (supine), from the side on its side, and
//! slides the way it was pushed; the page's command becomes that fault.

use csbp::clock::Clock;
use csbp::log::{EventKind, EventLog, MatchEvent};
use csbp::sim::config::SimConfig;
use csbp::sim::engine_body::EngineBody;
use csbp::sim::world::{TeamInfo, World};
use csbp::viewer::world_frame::body_fault;
use csbp::viewer::ViewerCommand;
use csbp::vocabulary::body::LyingPose;
use csbp::vocabulary::robot::{Generation, RobotIdentity, TeamColour};
use csbp::world::Pose;

const TEAM: u8 = 5;

fn world(log: EventLog) -> World {
    // Every push topples: the direction is what is under test, not the chance.
    let config =
        SimConfig::with_overrides("[physics]\npush_fall_probability = 1.0\n").unwrap_or_else(|e| panic!("{e}"));
    let home = TeamInfo { number: TEAM, colour: TeamColour::Blue };
    let away = TeamInfo { number: 7, colour: TeamColour::Red };
    let mut world = World::new(config, 3, home, away, Clock::start(), log, &[]).unwrap_or_else(|e| panic!("{e}"));
    for number in 1..=3u8 {
        let identity = RobotIdentity { number, team_number: TEAM, generation: Generation::Gen2009, goal_keeper: false };
        let body = EngineBody::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
        world.add_robot(0, identity, Box::new(body), Pose::new(-2.0, 1.2 * f64::from(number) - 2.4, 0.3));
    }
    world
}

#[test]
fn a_pushed_robot_falls_and_slides_the_way_it_is_pushed() {
    let log = EventLog::in_memory();
    let mut world = world(log.clone());
    world.run_for(0.5);
    assert!(world.robots.iter().all(|r| !r.body.down()), "standing before the pushes");
    let before: Vec<_> = world.robots.iter().map(|r| r.body.pose).collect();
    let heading = before[0].heading;
    // From behind (along the heading), from the front, from the left side.
    let directions = [heading, heading + std::f64::consts::PI, heading + std::f64::consts::FRAC_PI_2];
    for (number, direction) in (1..=3u8).zip(directions) {
        let push = ViewerCommand::PushRobot { team: TEAM, robot: number, direction, speed: 1.5 };
        let (kind, text) = body_fault([TEAM, 7], &push).unwrap_or_else(|| panic!("no fault for {push:?}"));
        world.inject(kind, text);
    }
    world.run_for(0.6);

    let landed: Vec<(u8, LyingPose)> = log
        .events()
        .iter()
        .filter_map(|e| match e.kind {
            EventKind::Match(MatchEvent::Fall(pose)) if e.team == TEAM => Some((e.robot, pose)),
            _ => None,
        })
        .collect();
    assert_eq!(landed, vec![(1, LyingPose::Prone), (2, LyingPose::Supine), (3, LyingPose::Side)]);
    for ((robot, start), direction) in world.robots.iter().zip(&before).zip(directions) {
        let (dx, dy) = (robot.body.pose.position.x - start.position.x, robot.body.pose.position.y - start.position.y);
        let along = dx * direction.cos() + dy * direction.sin();
        // 1.5 m/s slowing to rest over the 0.3 s fall: 0.225 m.
        assert!((along - 0.225).abs() < 0.05, "robot {} slid {along:.3} m the pushed way", robot.identity.number);
    }
}

#[test]
fn an_undirected_push_still_parses_and_a_directed_one_needs_sane_numbers() {
    use csbp::sim::faults::{FaultKind, FaultSpec};
    assert!(matches!(FaultSpec::parse("push:home:1@3").map(|f| f.kind), Ok(FaultKind::Push(_))));
    assert!(matches!(
        FaultSpec::parse("push:home:1:45:2@3").map(|f| f.kind),
        Ok(FaultKind::PushToward { speed, .. }) if speed == 2.0
    ));
    assert!(FaultSpec::parse("push:home:1:45:20@3").is_err());
}
