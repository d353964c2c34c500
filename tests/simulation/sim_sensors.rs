//! The robot feels (no oracle): the simulator writes the body's load and tilt into the robot's
//! emulated foot modules and IMU, and the robot's engine reads them over its bus. Every fall,
//! lying pose and standing check below is the engine's own conclusion from those reads; the
//! world's posture is only used to check it.
//!
//! * a pushed robot detects its fall and how it lies (2009: the feet; 2010: the IMU), stands
//!   up and is confirmed standing by its foot sensors, and its world model says so;
//! * walking for 10 minutes gives no fall the body did not make;
//! * a silent foot module is reported and the fall is still detected (the ankle servos);
//! * the fall → detection latency in virtual time (printed).

use csbp::clock::Clock;
use csbp::log::EventLog;
use csbp::sim::attachment::SharedRecorder;
use csbp::sim::body::SimBodyPort;
use csbp::sim::config::SimConfig;
use csbp::sim::engine_body::EngineBody;
use csbp::sim::faults::FaultSpec;
use csbp::sim::headless::Headless;
use csbp::sim::world::{TeamInfo, World};
use csbp::vocabulary::body::{
    BodyCommand, BodyEvent, BodyPort, LyingPose, SensorFaultKind, SensorFaultReport, StaticMotion, WalkRequest,
};
use csbp::vocabulary::robot::{Generation, RobotIdentity, TeamColour};
use csbp::world::Pose;

fn landing(pose: LyingPose) -> String {
    let (p, s, side) = match pose {
        LyingPose::Prone => (1.0, 0.0, 0.0),
        LyingPose::Supine => (0.0, 1.0, 0.0),
        LyingPose::Side => (0.0, 0.0, 1.0),
    };
    format!(
        "[physics]\nlanding_prone = {p}\nlanding_supine = {s}\nlanding_side = {side}\nstand_up_success_probability = 1.0\nside_roll_s = 60.0\n"
    )
}

/// One robot of `generation`, walking slowly, with `faults`.
fn robot(generation: Generation, overrides: &str, faults: &[&str], seed: u64) -> (World, SimBodyPort, SharedRecorder) {
    let config = SimConfig::with_overrides(overrides).unwrap_or_else(|e| panic!("{e}"));
    let home = TeamInfo { number: 5, colour: TeamColour::Blue };
    let away = TeamInfo { number: 7, colour: TeamColour::Red };
    let faults: Vec<FaultSpec> = faults.iter().map(|f| FaultSpec::parse(f).unwrap_or_else(|e| panic!("{e}"))).collect();
    let mut world = World::new(config, seed, home, away, Clock::start(), EventLog::in_memory(), &faults)
        .unwrap_or_else(|e| panic!("{e}"));
    let identity = RobotIdentity { number: 1, team_number: 5, generation, goal_keeper: false };
    let body = EngineBody::shipped(generation).unwrap_or_else(|e| panic!("{e}"));
    let mut handles = world.add_robot(0, identity, Box::new(body), Pose::new(-1.0, 0.0, 0.0));
    let recorder = SharedRecorder::default();
    world.attach(handles.index, Box::new(recorder.clone()));
    handles.body_port.command(BodyCommand::PlayStatic(StaticMotion::Idle));
    world.run_for(2.0);
    handles.body_port.command(BodyCommand::Walk(WalkRequest { forward: 0.05, ..WalkRequest::default() }));
    (world, handles.body_port, recorder)
}

fn events(recorder: &SharedRecorder) -> Vec<BodyEvent> {
    std::mem::take(&mut recorder.0.borrow_mut().body_events)
}

fn fallen_in_world_model(recorder: &SharedRecorder) -> bool {
    recorder.0.borrow().last_sensors.is_some_and(|s| s.fallen)
}

fn stand_up(world: &mut World, port: &mut SimBodyPort, recorder: &SharedRecorder, motion: StaticMotion) {
    port.command(BodyCommand::PlayStatic(motion));
    world.run_for(10.0);
    let seen = events(recorder);
    assert!(seen.contains(&BodyEvent::Standing), "confirmed standing by the foot sensors: {seen:?}");
    assert!(world.robots[0].body.standing());
    assert!(!fallen_in_world_model(recorder), "the world model hears the robot is up");
    let sensors = recorder.0.borrow().last_sensors.unwrap_or_default();
    assert!(sensors.foot_pressure.iter().all(|&n| n > 5.0), "both feet carry it: {sensors:?}");
}

#[test]
fn a_pushed_2009_robot_feels_its_fall_and_pose_in_its_feet_and_is_confirmed_standing() {
    for (pose, motion) in
        [(LyingPose::Prone, StaticMotion::StandUpFromProne), (LyingPose::Supine, StaticMotion::StandUpFromSupine)]
    {
        let (mut world, mut port, recorder) = robot(Generation::Gen2009, &landing(pose), &["push:blue:1@4"], 3);
        world.run_for(1.0);
        assert!(!fallen_in_world_model(&recorder), "standing and walking before the push");
        world.run_for(3.0);
        let seen = events(&recorder);
        assert!(world.robots[0].body.down());
        assert!(seen.contains(&BodyEvent::Fallen(pose)), "{pose:?}: {seen:?}");
        assert!(fallen_in_world_model(&recorder), "the world model hears the fall from the engine");
        stand_up(&mut world, &mut port, &recorder, motion);
    }
}

#[test]
fn a_pushed_2010_robot_takes_its_pose_from_the_imu_even_on_its_side() {
    for pose in [LyingPose::Prone, LyingPose::Supine, LyingPose::Side] {
        let (mut world, _port, recorder) = robot(Generation::Gen2010, &landing(pose), &["push:blue:1@4"], 5);
        world.run_for(4.0);
        let seen = events(&recorder);
        assert!(seen.contains(&BodyEvent::Fallen(pose)), "{pose:?}: {seen:?}");
    }
}

#[test]
fn a_silent_foot_module_is_reported_and_the_fall_is_still_felt_by_the_ankle_servos() {
    let faults = ["sensor:blue:1:112:silent@3", "push:blue:1@6"];
    let (mut world, _port, recorder) = robot(Generation::Gen2009, &landing(LyingPose::Prone), &faults, 7);
    world.run_for(3.0);
    let seen = events(&recorder);
    let fault = SensorFaultReport { device_id: 112, kind: SensorFaultKind::NoAnswer };
    assert_eq!(seen.iter().filter(|e| **e == BodyEvent::SensorFault(fault)).count(), 1, "reported once: {seen:?}");
    assert!(!seen.iter().any(|e| matches!(e, BodyEvent::Fallen(_))), "no false fall on the fallback: {seen:?}");
    assert!(recorder.0.borrow().last_sensors.is_some_and(|s| s.sensor_fault && !s.fallen));
    world.run_for(3.0);
    let seen = events(&recorder);
    assert!(seen.iter().any(|e| matches!(e, BodyEvent::Fallen(_))), "the fall, from the ankles: {seen:?}");
    assert!(fallen_in_world_model(&recorder));
}

#[test]
fn a_stuck_cell_and_a_damaged_imu_are_reported_and_the_robot_plays_on() {
    let faults = ["sensor:blue:1:111:stuck2@3", "sensor:blue:1:200:damaged@3"];
    let (mut world, _port, recorder) = robot(Generation::Gen2010, &landing(LyingPose::Prone), &faults, 9);
    world.run_for(8.0);
    let seen = events(&recorder);
    let stuck = SensorFaultReport { device_id: 111, kind: SensorFaultKind::StuckCell { cell: 2 } };
    let damaged = SensorFaultReport { device_id: 200, kind: SensorFaultKind::BadChecksum };
    assert!(seen.contains(&BodyEvent::SensorFault(stuck)), "{seen:?}");
    assert!(seen.contains(&BodyEvent::SensorFault(damaged)), "{seen:?}");
    assert!(!seen.iter().any(|e| matches!(e, BodyEvent::Fallen(_))), "{seen:?}");
    assert!(world.robots[0].body.standing());
}

/// (fall start, detection) in virtual ms for one pushed robot: the world model's `fallen`
/// (the engine's controlled fall started) is the detection.
fn detection_latency(generation: Generation, seed: u64) -> Option<u64> {
    let push_s = 3.0 + (seed % 7) as f64 * 0.13;
    let push = format!("push:blue:1@{push_s}");
    let (mut world, _port, recorder) = robot(generation, &landing(LyingPose::Prone), &[&push], seed);
    let tick = world.tick_ms();
    let mut fell_at = None;
    for _ in 0..(8000 / tick) {
        world.run_ticks(1);
        let now = world.now_ms();
        if fell_at.is_none() && world.robots[0].body.down() {
            fell_at = Some(now);
        }
        if let (Some(start), true) = (fell_at, fallen_in_world_model(&recorder)) {
            return Some(now - start);
        }
    }
    None
}

#[test]
fn falls_are_detected_within_half_a_second_of_virtual_time() {
    for generation in [Generation::Gen2009, Generation::Gen2010] {
        let mut latencies: Vec<u64> =
            (1..=20).map(|seed| detection_latency(generation, seed).unwrap_or(u64::MAX)).collect();
        latencies.sort_unstable();
        let p50 = latencies[latencies.len() / 2];
        let p99 = latencies[(latencies.len() * 99).div_ceil(100) - 1];
        println!(
            "{generation:?}: fall → detection latency p50 {p50} ms, p99 {p99} ms (virtual, {} falls)",
            latencies.len()
        );
        assert!(p99 <= 500, "{generation:?}: {latencies:?}");
    }
}

/// Ten minutes (virtual) of six robots walking circles: every fall the engines report is one
/// the world made (a collision); none is felt that did not happen.
#[test]
fn ten_minutes_of_walking_give_no_false_fall() {
    let config = SimConfig::defaults().unwrap_or_else(|e| panic!("{e}"));
    let mut headless =
        Headless::walking(config, 21, Generation::Gen2009, Clock::start()).unwrap_or_else(|e| panic!("{e}"));
    for _ in 0..600 {
        headless.run_for(1.0);
        for recorder in &headless.recorders {
            recorder.0.borrow_mut().body_events.retain(|e| matches!(e, BodyEvent::Fallen(_)));
        }
    }
    let mut false_falls = 0;
    for (index, recorder) in headless.recorders.iter().enumerate() {
        let felt = recorder.0.borrow().body_events.len();
        let real = headless.world.robots[index].metrics.falls as usize;
        false_falls += felt.saturating_sub(real);
    }
    let walked: f64 = headless.world.robots.iter().map(|r| r.body.distance_walked).sum();
    println!("false falls in 6 × 600 s of walking ({walked:.0} m): {false_falls}");
    assert!(walked > 100.0, "they walked: {walked} m");
    assert_eq!(false_falls, 0);
}

/// In a match with planning stacks: a silent foot module raises the operator alarm on the
/// robot's strategy level (the log's `Alarm`), once.
#[test]
fn a_silent_foot_module_raises_the_operator_alarm_in_a_match() {
    use crate::common::matches::{events, play_scripted, team};
    use csbp::log::{EventKind, MatchEvent};
    let sim = SimConfig::defaults().unwrap_or_else(|e| panic!("{e}"));
    let outcome = play_scripted(
        team("two_wings", &[1, 2, 3]),
        team("naive", &[1, 2]),
        sim,
        4,
        &["sensor:home:2:112:silent@20"],
        Some(40.0),
    );
    let alarms: Vec<(u8, String)> = events(&outcome)
        .iter()
        .filter_map(|e| match &e.kind {
            EventKind::Match(MatchEvent::Alarm { reason }) if reason.contains("sensor fault") => {
                Some((e.robot, reason.clone()))
            }
            _ => None,
        })
        .collect();
    assert_eq!(alarms.len(), 1, "{alarms:?}");
    assert_eq!(alarms[0].0, 2, "{alarms:?}");
    assert!(alarms[0].1.contains("device 112"), "{alarms:?}");
}
