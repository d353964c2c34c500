//! Fault injection and invariants: kill / revive, a failing servo, packet loss from a time,
//! robots inside each other, a behavior stuck without progress.

use csbp::clock::{Clock, Timestamp};
use csbp::log::{EventKind, EventLog};
use csbp::sim::attachment::SharedRecorder;
use csbp::sim::config::SimConfig;
use csbp::sim::engine_body::EngineBody;
use csbp::sim::faults::FaultSpec;
use csbp::sim::world::{TeamInfo, World};
use csbp::vocabulary::body::BodyEvent;
use csbp::vocabulary::ids::{BehaviorId, Level, ScenarioId};
use csbp::vocabulary::robot::{Generation, RobotIdentity, TeamColour};
use csbp::world::Pose;

fn world(faults: &[&str], log: EventLog) -> (World, Vec<SharedRecorder>) {
    let config = SimConfig::with_overrides("[referee]\ninitial_s = 0.5\nready_s = 0.5\nset_s = 0.5\n")
        .unwrap_or_else(|e| panic!("{e}"));
    let faults: Vec<FaultSpec> = faults.iter().map(|f| FaultSpec::parse(f).unwrap_or_else(|e| panic!("{e}"))).collect();
    let home = TeamInfo { number: 5, colour: TeamColour::Blue };
    let away = TeamInfo { number: 7, colour: TeamColour::Red };
    let mut world = World::new(config, 5, home, away, Clock::start(), log, &faults).unwrap_or_else(|e| panic!("{e}"));
    let mut recorders = Vec::new();
    for number in 1..=2u8 {
        let identity = RobotIdentity { number, team_number: 5, generation: Generation::Gen2009, goal_keeper: false };
        let body = EngineBody::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
        let handles = world.add_robot(0, identity, Box::new(body), Pose::new(-1.0, f64::from(number) - 1.5, 0.0));
        let recorder = SharedRecorder::default();
        world.attach(handles.index, Box::new(recorder.clone()));
        recorders.push(recorder);
    }
    (world, recorders)
}

#[test]
fn a_killed_robot_sees_and_hears_nothing_until_revived() {
    let (mut world, recorders) = world(&["kill:blue:2@2", "revive:blue:2@5"], EventLog::in_memory());
    world.run_for(2.5);
    let frames_before = recorders[1].0.borrow().frame_count;
    world.run_for(2.0);
    assert_eq!(recorders[1].0.borrow().frame_count, frames_before, "no frames while powered off");
    assert!(world.robots[1].body.down(), "a powered-off robot collapses");
    world.run_for(2.0);
    assert!(recorders[1].0.borrow().frame_count > frames_before, "frames again after the revive");
    // Revived lying: the engine detects the fall and reports it.
    assert!(recorders[1].0.borrow().body_events.iter().any(|e| matches!(e, BodyEvent::Fallen(_))));
}

#[test]
fn a_failed_servo_is_reported_by_the_body() {
    let (mut world, recorders) = world(&["servo:blue:1:1@1"], EventLog::in_memory());
    world.run_for(2.0);
    let events = recorders[0].0.borrow().body_events.clone();
    assert!(
        events.iter().any(|e| matches!(e, BodyEvent::ServoFault(report) if report.servo_id == 1)),
        "events: {events:?}"
    );
}

#[test]
fn packet_loss_from_a_time() {
    let (mut world, _) = world(&["loss:1.0@10"], EventLog::in_memory());
    let network = world.network.clone();
    let a = csbp::sim::network::EndpointId(0);
    for t in 0..20u64 {
        world.run_for(1.0);
        network.borrow_mut().send(a, &[1, 2, 3], Timestamp::from_millis(t * 1000 + 1000));
    }
    world.run_for(1.0);
    let stats = network.borrow().stats();
    assert!(stats.delivered <= 11 && stats.delivered >= 8, "{stats:?}");
    assert!(stats.lost >= 10, "{stats:?}");
}

#[test]
fn robots_inside_each_other_are_counted() {
    let (mut world, _) = world(&[], EventLog::in_memory());
    world.run_for(1.0);
    world.robots[1].body.pose.position = world.robots[0].body.pose.position;
    world.run_for(1.0);
    let result = world.result();
    assert_eq!(result.invariant_violations.get("robot_inside_robot"), Some(&1));
    let a = world.robots[0].body.pose.position;
    let b = world.robots[1].body.pose.position;
    assert!(a.distance(b) > 0.15, "pushed apart: {a:?} {b:?}");
}

#[test]
fn a_behavior_stuck_without_progress_is_counted_once() {
    let log = EventLog::in_memory();
    let (mut world, _) = world(&[], log.clone());
    world.run_for(2.0); // PLAYING from 1.5 s
    let me = RobotIdentity { number: 1, team_number: 5, generation: Generation::Gen2009, goal_keeper: false };
    log.record(
        Timestamp::from_millis(2000),
        me,
        Level::Behavior,
        EventKind::Id(Some(ScenarioId::Behavior(BehaviorId::SearchBall))),
    );
    world.robots[0].body.hardware.command(csbp::vocabulary::body::BodyCommand::StopWalk);
    world.run_for(59.0);
    assert_eq!(world.result().invariant_violations.get("behavior_stuck"), None);
    world.run_for(5.0);
    assert_eq!(world.result().invariant_violations.get("behavior_stuck"), Some(&1));
}
