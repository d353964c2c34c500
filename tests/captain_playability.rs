//! R-EXT-2: the role's judgement of whether its robot can still play, as scripted sequences of
//! observations with the details the role must report upward.

use csbp::actors::paths::status::{Detail, Unplayability};
use csbp::actors::playability::{Observation, PlayabilityJudge, PlayabilityParams};
use csbp::clock::Timestamp;

fn params() -> PlayabilityParams {
    PlayabilityParams { find_ball_failures: 3, stand_up_attempts: 2, servo_errors: 3, servo_window_s: 10.0 }
}

fn at(seconds: u64) -> Timestamp {
    Timestamp::from_millis(seconds * 1000)
}

#[test]
fn the_shipped_defaults_parse_and_are_valid() {
    let defaults = PlayabilityParams::defaults().expect("playability defaults");
    assert!(defaults.find_ball_failures >= 2 && defaults.stand_up_attempts >= 2);
}

#[test]
fn find_ball_failing_n_times_in_a_row_is_unplayable_until_the_ball_is_seen() {
    let mut judge = PlayabilityJudge::new(params());
    assert_eq!(judge.observe(Observation::FindBallFailed, at(1)), None);
    assert_eq!(judge.observe(Observation::FindBallFailed, at(2)), None);
    // A success in between starts the count again.
    assert_eq!(judge.observe(Observation::FindBallSucceeded, at(3)), None);
    assert_eq!(judge.observe(Observation::FindBallFailed, at(4)), None);
    assert_eq!(judge.observe(Observation::FindBallFailed, at(5)), None);
    assert_eq!(
        judge.observe(Observation::FindBallFailed, at(6)),
        Some(Detail::Unplayable(Unplayability::BallNeverFound(3)))
    );
    // Reported once, not at every further failure.
    assert_eq!(judge.observe(Observation::FindBallFailed, at(7)), None);
    assert_eq!(judge.unplayable(), Some(Unplayability::BallNeverFound(4)));
    assert_eq!(judge.observe(Observation::BallSeen, at(8)), Some(Detail::PlayableAgain));
    assert_eq!(judge.unplayable(), None);
}

#[test]
fn stand_up_attempted_m_times_is_unplayable_until_it_stands() {
    let mut judge = PlayabilityJudge::new(params());
    assert_eq!(judge.observe(Observation::StandUpStarted, at(1)), None);
    assert_eq!(judge.observe(Observation::StandUpFailed, at(2)), None);
    assert_eq!(
        judge.observe(Observation::StandUpStarted, at(3)),
        Some(Detail::Unplayable(Unplayability::CannotStandUp(2)))
    );
    assert_eq!(judge.observe(Observation::StoodUp, at(4)), Some(Detail::PlayableAgain));
    // A clean stand-up later does not count the old attempts.
    assert_eq!(judge.observe(Observation::StandUpStarted, at(5)), None);
    assert_eq!(judge.observe(Observation::StoodUp, at(6)), None);
}

#[test]
fn repeated_servo_errors_within_the_window_are_unplayable_and_clear_after_a_quiet_window() {
    let mut judge = PlayabilityJudge::new(params());
    assert_eq!(judge.observe(Observation::ServoError, at(0)), None);
    assert_eq!(judge.observe(Observation::ServoError, at(4)), None);
    // The first error has left the window: still two.
    assert_eq!(judge.observe(Observation::ServoError, at(11)), None);
    assert_eq!(judge.observe(Observation::ServoError, at(12)), Some(Detail::Unplayable(Unplayability::ServoErrors(3))));
    assert_eq!(judge.tick(at(20)), None, "errors at 11 and 12 s are still in the window");
    assert_eq!(judge.tick(at(22)), Some(Detail::PlayableAgain));
}

#[test]
fn with_two_reasons_it_is_playable_again_only_when_both_cleared() {
    let mut judge = PlayabilityJudge::new(params());
    for t in 0..3 {
        judge.observe(Observation::FindBallFailed, at(t));
    }
    assert_eq!(judge.unplayable(), Some(Unplayability::BallNeverFound(3)));
    judge.observe(Observation::StandUpStarted, at(4));
    assert_eq!(judge.observe(Observation::StandUpStarted, at(5)), None, "already unplayable");
    assert_eq!(judge.observe(Observation::BallSeen, at(6)), None, "still cannot stand up");
    assert_eq!(judge.unplayable(), Some(Unplayability::CannotStandUp(2)));
    assert_eq!(judge.observe(Observation::StoodUp, at(7)), Some(Detail::PlayableAgain));
}

#[test]
fn the_operator_brings_the_robot_back() {
    let mut judge = PlayabilityJudge::new(params());
    for t in 0..3 {
        judge.observe(Observation::FindBallFailed, at(t));
    }
    assert_eq!(judge.reset(), Some(Detail::PlayableAgain));
    assert_eq!(judge.reset(), None);
    assert_eq!(judge.observe(Observation::FindBallFailed, at(5)), None, "the count starts again");
}
