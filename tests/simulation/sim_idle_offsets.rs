//! R-MOT-6 and R-MOT-2 in the simulator: every robot of a match plays the idle motion first;
//! a simulated robot with servo offsets is the robot they calibrate (its servos mounted with
//! the errors they correct) — its engine writes each goal position with the offset added, and
//! the body stands exactly as the one without offsets.

use std::path::Path;

use crate::common;

use common::matches::{play_scripted, quick_sim, team, timeline};
use csbp::hw::motion::{BodyLayout, Offsets};
use csbp::hw::servo::BodyProfile;
use csbp::sim::engine_body::EngineBody;
use csbp::sim::hardware::SimulatedHardware;
use csbp::vocabulary::body::{BodyCommand, StaticMotion};
use csbp::vocabulary::ids::{Level, MotionId, ScenarioId};
use csbp::vocabulary::robot::Generation;

#[test]
fn every_robot_of_a_match_plays_the_idle_motion_first() {
    let home = team("two_wings", &[1, 2, 3]);
    let away = team("naive", &[1, 2]);
    let naive = away.section.number;
    let outcome = play_scripted(home, away, quick_sim(30.0), 3, &[], Some(4.0));
    let events = common::matches::events(&outcome);
    let mut robots = 0;
    for (team_number, robot) in [(11, 1), (11, 2), (11, 3)] {
        let first = timeline(events, team_number, robot, Level::Motion).into_iter().find_map(|(_, id)| id);
        assert_eq!(first, Some(ScenarioId::Motion(MotionId::PlayStatic(StaticMotion::Idle))), "robot {robot}");
        robots += 1;
    }
    for robot in [1, 2] {
        let first = timeline(events, naive, robot, Level::Motion).into_iter().find_map(|(_, id)| id);
        assert_eq!(first, Some(ScenarioId::Motion(MotionId::PlayStatic(StaticMotion::Idle))), "naive {robot}");
        robots += 1;
    }
    assert_eq!(robots, 5);
}

/// Plays the idle motion on a simulated 2009 body; returns its servos' goal positions (profile
/// order) and the posture read back (feet heights, head).
fn idle_body(offsets: Option<Offsets>) -> (Vec<u16>, [f64; 4]) {
    let mut body = EngineBody::shipped_with_offsets(Generation::Gen2009, offsets).unwrap_or_else(|e| panic!("{e}"));
    let mut events = Vec::new();
    let mut state = None;
    for cycle in 0..500 {
        if cycle == 10 {
            body.command(BodyCommand::PlayStatic(StaticMotion::Idle));
        }
        state = Some(body.cycle(0.01, &mut events));
    }
    let state = state.unwrap_or_else(|| panic!("no cycle"));
    let layout = body.engine().layout().clone();
    let goals = layout.ids.iter().map(|&id| body.chain().servo(id).map_or(0, |s| s.goal_position())).collect();
    (goals, [state.left_foot.z, state.right_foot.z, state.head_pan, state.head_tilt])
}

#[test]
fn a_simulated_robot_with_offsets_writes_them_into_every_goal_and_stands_as_without() {
    let profile = BodyProfile::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
    let layout = BodyLayout::from_profile(&profile);
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/offsets/example_2009.toml");
    let offsets = Offsets::load(&file, &layout).unwrap_or_else(|e| panic!("{e}"));
    let (plain_goals, plain_posture) = idle_body(None);
    let (goals, posture) = idle_body(Some(offsets.clone()));
    let mut shifted = 0;
    for (index, (&with, &without)) in goals.iter().zip(&plain_goals).enumerate() {
        let units = (offsets.of(index).to_degrees() * 1024.0 / 300.0).abs();
        let difference = (f64::from(with) - f64::from(without)).abs();
        assert!((difference - units).abs() <= 1.0, "{}: {with} vs {without}", layout.names[index]);
        shifted += usize::from(units > 1.0);
    }
    assert!(shifted >= 6, "the example's offsets moved {shifted} goals");
    for (with, without) in posture.iter().zip(&plain_posture) {
        assert!((with - without).abs() < 0.01, "the same posture: {posture:?} vs {plain_posture:?}");
    }
}
