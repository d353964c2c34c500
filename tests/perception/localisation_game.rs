//! Game knowledge and the limits of what the percepts tell: a penalised robot re-enters at the
//! penalty position and is localised at once; a colour-blind robot on the symmetric field says
//! it does not know which half it is in; bad input is rejected and counted.

use csbp::sim::field::AbsolutePose;
use csbp::world::odometry::OdometryStep;
use csbp::world::percepts::GoalSighting;
use csbp::world::{BodyPosition, PoseCertainty, Sighting};

use crate::localisation_harness::{params, Scripted};

#[test]
fn a_penalised_robot_reenters_at_the_penalty_position_and_is_localised_at_once() {
    let mut robot = Scripted::new(params(), AbsolutePose::new(1.5, -1.0, 0.0));
    assert!(robot.frames_to_localise(0.3, 6, 36).is_some());
    // Penalised: taken off the field; the camera sees nothing meanwhile.
    robot.world.game.penalised = true;
    for _ in 0..12 {
        let empty = csbp::world::Percepts::default();
        robot.frame_with(empty);
    }
    // Back on the own half's touch line at x = -1.5 (left side), facing into the field.
    robot.truth = AbsolutePose::new(-1.5, 2.0, -std::f64::consts::FRAC_PI_2);
    robot.world.game.penalised = false;
    robot.frame();
    let first = robot.error();
    assert_eq!(robot.localiser.watch().penalty_returns, 1);
    assert!(first.is_some_and(|(p, _)| p < 0.5), "first frame after re-entry: error {first:?}");
    let frames = robot.frames_to_localise(0.25, 3, 12);
    println!("penalty: error {first:?} in the first frame, localised after {frames:?} more frames");
    assert!(frames.is_some(), "not localised within a second of re-entry");
}

#[test]
fn with_the_goal_colours_hidden_the_filter_reports_the_ambiguity_not_a_confident_wrong_pose() {
    let mut blind = params();
    blind.measurement.goal_colours = false;
    let mut robot = Scripted::new(blind, AbsolutePose::new(-1.5, 0.8, 0.3));
    let mut ambiguous = 0;
    for _ in 0..120 {
        robot.frame();
        if robot.certainty() == Some(PoseCertainty::Ambiguous) {
            ambiguous += 1;
        }
        if robot.certainty() == Some(PoseCertainty::Localised) {
            let (p, _) = robot.error().unwrap();
            assert!(p < 0.5, "confident at a wrong pose ({p:.2} m off)");
        }
    }
    println!("colour-blind: ambiguous in {ambiguous} of 120 frames");
    assert!(ambiguous >= 90, "ambiguous in only {ambiguous} of 120 frames");
    assert_eq!(robot.certainty(), Some(PoseCertainty::Ambiguous));
    assert!(robot.error().is_none(), "an ambiguous belief publishes no pose");

    // The same robot seeing colours knows its half.
    let mut seeing = Scripted::new(params(), AbsolutePose::new(-1.5, 0.8, 0.3));
    assert!(seeing.frames_to_localise(0.3, 6, 36).is_some());
}

#[test]
fn bad_input_is_rejected_and_counted_and_does_not_poison_the_estimate() {
    let mut robot = Scripted::new(params(), AbsolutePose::new(0.5, 0.5, 1.0));
    assert!(robot.frames_to_localise(0.3, 6, 36).is_some());
    let fake = |x: f64, y: f64| GoalSighting {
        colour: csbp::world::percepts::GoalColour::Blue,
        sighting: Sighting { image: Default::default(), body: BodyPosition::new(x, y) },
    };
    for _ in 0..12 {
        let mut percepts = robot.percepts();
        percepts.goals.push(fake(f64::NAN, 1.0));
        percepts.goals.push(fake(40.0, -3.0));
        robot.frame_with(percepts);
    }
    // A jump of the odometry reading (a reset body, a corrupted value): 3 m in one frame.
    robot.walk(OdometryStep::default(), OdometryStep { forward: 3.0, left: 0.0, turn: 0.0 });
    robot.frame();
    let counts = robot.localiser.counts().rejected;
    assert_eq!(counts.not_finite, 12, "{counts:?}");
    assert_eq!(counts.out_of_field, 12, "{counts:?}");
    assert_eq!(counts.odometry_jumps, 1, "{counts:?}");
    let error = robot.error();
    assert!(error.is_some_and(|(p, h)| p < 0.3 && h < 0.2), "estimate after bad input: {error:?}");
}
