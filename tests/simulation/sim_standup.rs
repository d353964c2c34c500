//! The floor and the stand-up motions (R-BEH-3): a prone robot cannot raise its arms, a supine
//! one can; the matching stand-up motion brings it up, the wrong one does not (hazard).

use csbp::clock::Clock;
use csbp::log::EventLog;
use csbp::sim::attachment::SharedRecorder;
use csbp::sim::body::SimBodyPort;
use csbp::sim::config::SimConfig;
use csbp::sim::engine_body::EngineBody;
use csbp::sim::faults::FaultSpec;
use csbp::sim::world::{TeamInfo, World};
use csbp::vocabulary::body::{ArmTestResult, BodyCommand, BodyEvent, BodyPort, LyingPose, StaticMotion};
use csbp::vocabulary::robot::{Generation, RobotIdentity, TeamColour};
use csbp::world::Pose;

/// One 2009 robot pushed at 1 s, landing in `pose`; stand-ups always succeed when right.
fn fallen_robot(pose: &str) -> (World, SimBodyPort, SharedRecorder) {
    let weights = match pose {
        "prone" => (1.0, 0.0),
        _ => (0.0, 1.0),
    };
    let overrides = format!(
        "[physics]\nlanding_prone = {}\nlanding_supine = {}\nlanding_side = 0.0\nstand_up_success_probability = 1.0\n",
        weights.0, weights.1
    );
    let config = SimConfig::with_overrides(&overrides).unwrap_or_else(|e| panic!("{e}"));
    let home = TeamInfo { number: 5, colour: TeamColour::Blue };
    let away = TeamInfo { number: 7, colour: TeamColour::Red };
    let push = FaultSpec::parse("push:blue:1@1").unwrap_or_else(|e| panic!("{e}"));
    let mut world = World::new(config, 3, home, away, Clock::start(), EventLog::in_memory(), &[push])
        .unwrap_or_else(|e| panic!("{e}"));
    let identity = RobotIdentity { number: 1, team_number: 5, generation: Generation::Gen2009, goal_keeper: false };
    let body = EngineBody::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
    let handles = world.add_robot(0, identity, Box::new(body), Pose::new(-1.0, 0.0, 0.0));
    let recorder = SharedRecorder::default();
    world.attach(handles.index, Box::new(recorder.clone()));
    world.run_for(4.0);
    (world, handles.body_port, recorder)
}

fn events(recorder: &SharedRecorder) -> Vec<BodyEvent> {
    std::mem::take(&mut recorder.0.borrow_mut().body_events)
}

fn arm_test(world: &mut World, port: &mut SimBodyPort, recorder: &SharedRecorder) -> Option<ArmTestResult> {
    port.command(BodyCommand::ShoulderStiffness(0.0));
    port.command(BodyCommand::PlayStatic(StaticMotion::RaiseArms));
    world.run_for(6.0);
    events(recorder).into_iter().find_map(|e| match e {
        BodyEvent::ArmsTested(test) => Some(test),
        _ => None,
    })
}

#[test]
fn a_prone_robot_cannot_raise_its_arms_and_stands_up_with_the_prone_motion() {
    let (mut world, mut port, recorder) = fallen_robot("prone");
    assert!(events(&recorder).contains(&BodyEvent::Fallen(LyingPose::Prone)));
    assert!(world.robots[0].body.down());
    let test = arm_test(&mut world, &mut port, &recorder);
    assert_eq!(test, Some(ArmTestResult { left_reached: false, right_reached: false }));
    port.command(BodyCommand::PlayStatic(StaticMotion::StandUpFromProne));
    world.run_for(10.0);
    assert!(events(&recorder).contains(&BodyEvent::Standing));
    assert!(world.robots[0].body.standing());
    let result = world.result();
    assert_eq!((result.robots[0].falls, result.robots[0].standups, result.robots[0].wrong_standups), (1, 1, 0));
}

#[test]
fn a_supine_robot_raises_its_arms_and_the_wrong_motion_leaves_it_down() {
    let (mut world, mut port, recorder) = fallen_robot("supine");
    let test = arm_test(&mut world, &mut port, &recorder);
    assert_eq!(test, Some(ArmTestResult { left_reached: true, right_reached: true }));
    port.command(BodyCommand::PlayStatic(StaticMotion::StandUpFromProne));
    world.run_for(10.0);
    assert!(!events(&recorder).contains(&BodyEvent::Standing));
    assert!(world.robots[0].body.down(), "the wrong stand-up motion must not bring it up");
    let result = world.result();
    assert_eq!(result.robots[0].wrong_standups, 1);
    assert_eq!(result.invariant_violations.get("wrong_stand_up"), Some(&1));
    port.command(BodyCommand::PlayStatic(StaticMotion::StandUpFromSupine));
    world.run_for(10.0);
    assert!(world.robots[0].body.standing());
}

/// StandUp (R-BEH-3) repeats the arm test after a failed stand-up without playing the idle
/// position again (`src/actors/behavior/stand_up.rs`): every shipped stand-up motion must end in
/// the idle posture, so the servos already hold it when the attempt has failed.
#[test]
fn every_stand_up_motion_ends_in_the_idle_position() {
    use csbp::hw::motion::file::MotionFile;
    use csbp::hw::motion::library::MotionLibrary;
    use std::collections::BTreeMap;
    let directory = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/motions");
    let last_keyframe = |profile: u16, motion: StaticMotion| -> BTreeMap<String, String> {
        let path = MotionLibrary::path_of(&directory, profile, motion);
        let file = MotionFile::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let last = file.steps.last().unwrap_or_else(|| panic!("{}: no steps", path.display()));
        last.positions_deg.iter().map(|(servo, angle)| (servo.clone(), angle.to_string())).collect()
    };
    for profile in [2008, 2009] {
        let idle = last_keyframe(profile, StaticMotion::Idle);
        assert!(!idle.is_empty());
        for motion in [StaticMotion::StandUpFromProne, StaticMotion::StandUpFromSupine] {
            assert_eq!(last_keyframe(profile, motion), idle, "{profile}: {motion:?} does not end in the idle position");
        }
    }
}
