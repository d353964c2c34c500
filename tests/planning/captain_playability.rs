//! R-EXT-2: the role's judgement of whether its robot can still play, as scripted sequences of
//! observations with the details the role must report upward.

use csbp::actors::playability::{Observation, PlayabilityJudge, PlayabilityParams};
use csbp::clock::Timestamp;
use csbp::vocabulary::status::{Detail, Unplayability};

fn params() -> PlayabilityParams {
    PlayabilityParams { find_ball_failures: 3, stand_up_failures: 2, servo_errors: 3, servo_window_s: 10.0 }
}

fn at(seconds: u64) -> Timestamp {
    Timestamp::from_millis(seconds * 1000)
}

#[test]
fn the_shipped_defaults_parse_and_are_valid() {
    let defaults = PlayabilityParams::defaults().expect("playability defaults");
    assert!(defaults.find_ball_failures >= 2 && defaults.stand_up_failures >= 2);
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
fn stand_up_failing_m_times_in_a_row_is_unplayable_until_it_stands() {
    let mut judge = PlayabilityJudge::new(params());
    assert_eq!(judge.observe(Observation::StandUpFailed, at(1)), None);
    // Standing in between starts the count again.
    assert_eq!(judge.observe(Observation::StoodUp, at(2)), None);
    assert_eq!(judge.observe(Observation::StandUpFailed, at(3)), None);
    assert_eq!(
        judge.observe(Observation::StandUpFailed, at(4)),
        Some(Detail::Unplayable(Unplayability::CannotStandUp(2)))
    );
    // Reported once; the count goes on.
    assert_eq!(judge.observe(Observation::StandUpFailed, at(5)), None);
    assert_eq!(judge.unplayable(), Some(Unplayability::CannotStandUp(3)));
    assert_eq!(judge.observe(Observation::StoodUp, at(6)), Some(Detail::PlayableAgain));
    // A clean stand-up later does not count the old failures.
    assert_eq!(judge.observe(Observation::StandUpFailed, at(7)), None);
    assert_eq!(judge.observe(Observation::StoodUp, at(8)), None);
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
    judge.observe(Observation::StandUpFailed, at(4));
    assert_eq!(judge.observe(Observation::StandUpFailed, at(5)), None, "already unplayable");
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

// ---------------------------------------------------------------------------------------------
// The whole status path with a scripted body: the real StandUp behavior reports every failed
// attempt (Detail::StandUpFailed), the role counts them, the strategy benches and reinstates.

use crate::common;
use crate::role_scripted;

use std::sync::Arc;

use common::{identity, run_paused};
use csbp::actors::behavior::stand_up::StandUp;
use csbp::actors::levels::Behavior;
use csbp::actors::role::{BehaviorLibrary, BehaviorPlan, Library};
use csbp::actors::scenario::Scenario;
use csbp::actors::strategy::{TeamStrategy, Tree};
use csbp::log::{EventKind, MatchEvent};
use csbp::vocabulary::body::{ArmTestResult, BodyCommand, BodyEvent, LyingPose, StaticMotion};
use csbp::vocabulary::ids::{BehaviorId, RoleId};
use csbp::world::{BodySensors, GamePhase};
use role_scripted::{fail, ScriptedLibrary, Team};

/// The real StandUp (over the real Motion level), every other behavior scripted.
struct RealStandUp(Arc<ScriptedLibrary>);

impl BehaviorLibrary for RealStandUp {
    fn build(&self, plan: BehaviorPlan) -> Box<dyn Scenario<Behavior>> {
        match plan {
            BehaviorPlan::StandUp => Box::new(StandUp::new()),
            other => self.0.build(other),
        }
    }
}

/// One striker of StrikerTwoWings with the judgement on (`params()`: benched after 3 FindBall
/// failures or 2 failed stand-up attempts in a row), in PLAYING.
fn judged_striker(scripted: &Arc<ScriptedLibrary>) -> (Team, Library) {
    let team = Team::new(&[identity(1)]);
    let library: Library = Arc::new(RealStandUp(scripted.clone()));
    let strategy = TeamStrategy::new(Tree::StrikerTwoWings, false, library.clone()).with_playability(Some(params()));
    team.robots[0].robot.operator().switch_strategy(Box::new(strategy));
    team.phase(GamePhase::Playing);
    (team, library)
}

/// A body lying on its front that answers the static motions StandUp plays: the next
/// `failures` stand-up motions leave it down (the foot check reports Fallen), the one after
/// brings it up.
struct ProneBody {
    answered: usize,
    failures: usize,
}

impl ProneBody {
    /// The robot falls onto its front now.
    fn fall(team: &Team, failures: usize) -> ProneBody {
        let robot = &team.robots[0];
        robot.world.perception.sensors(BodySensors { fallen: true, ..BodySensors::default() });
        robot.body_event(BodyEvent::Fallen(LyingPose::Prone));
        ProneBody { answered: robot.body_commands().len(), failures }
    }

    /// Answers the commands sent since the last call; true once the robot stands.
    fn answer(&mut self, team: &Team) -> bool {
        let robot = &team.robots[0];
        let commands = robot.body_commands();
        let new: Vec<BodyCommand> = commands.iter().skip(self.answered).copied().collect();
        self.answered = commands.len();
        for command in new {
            let BodyCommand::PlayStatic(motion) = command else { continue };
            match motion {
                StaticMotion::RaiseArms => {
                    robot
                        .body_event(BodyEvent::ArmsTested(ArmTestResult { left_reached: false, right_reached: false }));
                    robot.body_event(BodyEvent::MotionFinished(motion));
                }
                StaticMotion::StandUpFromProne if self.failures > 0 => {
                    self.failures -= 1;
                    robot.body_event(BodyEvent::MotionFinished(motion));
                    robot.body_event(BodyEvent::Fallen(LyingPose::Prone));
                }
                StaticMotion::StandUpFromProne => {
                    let sensors = BodySensors { fallen: false, foot_pressure: [14.0, 14.0], ..BodySensors::default() };
                    robot.world.perception.sensors(sensors);
                    robot.body_event(BodyEvent::MotionFinished(motion));
                    robot.body_event(BodyEvent::Standing);
                    return true;
                }
                other => robot.body_event(BodyEvent::MotionFinished(other)),
            }
        }
        false
    }

    /// Plays until `done` holds (or it stands, or 20 s pass); returns whether `done` held.
    async fn until(&mut self, team: &Team, done: impl Fn(&Team) -> bool) -> bool {
        for _ in 0..100 {
            team.run(0.2).await;
            let stood = self.answer(team);
            if done(team) {
                return true;
            }
            if stood {
                team.run(1.0).await;
                return done(team);
            }
        }
        false
    }
}

fn stand_up_motions(team: &Team) -> usize {
    let commands = team.robots[0].body_commands();
    commands.iter().filter(|c| **c == BodyCommand::PlayStatic(StaticMotion::StandUpFromProne)).count()
}

/// The alarms (true) and their clearings (false) of robot 1, in order, with their text.
fn alarms(team: &Team) -> Vec<(bool, String)> {
    team.log
        .events()
        .into_iter()
        .filter(|e| e.robot == 1)
        .filter_map(|e| match e.kind {
            EventKind::Match(MatchEvent::Alarm { reason }) => Some((true, reason)),
            EventKind::Match(MatchEvent::AlarmCleared { reason }) => Some((false, reason)),
            _ => None,
        })
        .collect()
}

fn benched(team: &Team) -> bool {
    team.role(0) == Some(RoleId::Benched)
}

#[test]
fn each_failed_stand_up_attempt_counts_and_m_in_a_row_bench_the_robot_until_it_stands() {
    run_paused(|| async {
        let scripted = ScriptedLibrary::new();
        let (team, _) = judged_striker(&scripted);
        team.run(1.0).await;
        assert_eq!(team.role(0), Some(RoleId::Striker));
        // One failed attempt, then it stands: one failure is no reason to bench.
        let mut body = ProneBody::fall(&team, 1);
        assert!(
            body.until(&team, |t| t.role(0) == Some(RoleId::Striker) && t.behavior(0) != Some(BehaviorId::StandUp))
                .await
        );
        assert_eq!(stand_up_motions(&team), 2);
        // R-BEH-3: idle position, arm test, stand-up; after the failure the arm test again (the
        // stand-up motion ended in the idle posture), then the stand-up that brings it up.
        let statics: Vec<StaticMotion> = team.robots[0]
            .body_commands()
            .into_iter()
            .filter_map(|c| match c {
                BodyCommand::PlayStatic(motion) => Some(motion),
                _ => None,
            })
            .collect();
        use StaticMotion::{Idle, RaiseArms, StandUpFromProne};
        // (The first Idle is the robot's start, R-MOT-6.)
        assert_eq!(statics, [Idle, Idle, RaiseArms, StandUpFromProne, RaiseArms, StandUpFromProne]);
        assert!(alarms(&team).is_empty(), "{:?}", alarms(&team));
        // Down again: two failed attempts in a row (the count started afresh) bench it, while
        // StandUp carries on (R-BEH-3: it cannot be aborted).
        let before = stand_up_motions(&team);
        let mut body = ProneBody::fall(&team, usize::MAX);
        assert!(body.until(&team, benched).await, "never benched");
        assert_eq!(stand_up_motions(&team) - before, 2, "benched right after the second failed attempt");
        assert_eq!(team.behavior(0), Some(BehaviorId::StandUp), "the benched robot keeps trying to stand up");
        let raised = alarms(&team);
        assert_eq!(raised.len(), 1);
        assert!(raised[0].0 && raised[0].1.contains("CannotStandUp(2)"), "{raised:?}");
        // More failures keep it benched; then an attempt brings it up: it plays again.
        body.failures = 2;
        assert!(body.until(&team, |t| t.role(0) == Some(RoleId::Striker)).await, "never back in play");
        assert_eq!(stand_up_motions(&team) - before, 5);
        let after = alarms(&team);
        assert_eq!(after.len(), 2);
        assert!(!after[1].0 && after[1].1.contains("plays again"), "{after:?}");
    });
}

#[test]
fn the_operator_brings_a_benched_robot_back_and_a_lasting_fault_benches_it_again() {
    run_paused(|| async {
        // A broken camera: FindBall and SearchBall always fail.
        let scripted = ScriptedLibrary::new();
        scripted.always("FindBall", &[(0.5, fail())]).always("SearchBall", &[(0.5, fail())]);
        let (team, library) = judged_striker(&scripted);
        let bring_back = || Box::new(TeamStrategy::new(Tree::StrikerTwoWings, false, library.clone()).bringing_back());
        assert!(team.run_until(10.0, benched).await.is_some(), "the blind robot is never benched");
        let raised = alarms(&team);
        assert!(raised.len() == 1 && raised[0].1.contains("BallNeverFound(3)"), "{raised:?}");
        // The operator brings it back: it plays at once (the running strategy adopted the order).
        let finds_before = scripted.built_kinds().iter().filter(|k| **k == "FindBall").count();
        team.robots[0].robot.operator().switch_strategy(bring_back());
        team.run(0.2).await;
        assert_eq!(team.role(0), Some(RoleId::Striker));
        let cleared = alarms(&team);
        assert!(cleared.len() == 2 && !cleared[1].0 && cleared[1].1.contains("operator"), "{cleared:?}");
        // The camera is still broken: the normal judgement (three more failures) benches it again.
        assert!(team.run_until(10.0, benched).await.is_some(), "never benched again");
        let finds = scripted.built_kinds().iter().filter(|k| **k == "FindBall").count() - finds_before;
        assert_eq!(finds, 3, "benched again after the judgement's three failures, not at once");
        assert_eq!(alarms(&team).len(), 3);
        // An order for a robot that plays changes nothing.
        let (playing, _) = judged_striker(&ScriptedLibrary::new());
        playing.run(1.0).await;
        playing.robots[0].robot.operator().switch_strategy(bring_back());
        playing.run(1.0).await;
        assert_eq!(playing.role(0), Some(RoleId::Striker));
        assert!(alarms(&playing).is_empty());
    });
}
