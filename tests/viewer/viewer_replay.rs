//! Replay timeline: seeking anywhere gives the state the log describes at that time (from the
//! last snapshot plus the events after it), positions interpolated between samples.

use crate::browser;

use browser::synthetic::{self, synthetic_match, truth_ball, truth_pose};
use csbp::log::{EventKind, MatchEvent};
use csbp::replay::player::ReplayClock;
use csbp::replay::Timeline;
use csbp::viewer::{SimSpeed, ViewerCommand};
use csbp::vocabulary::ids::RoleId;
use csbp::world::GamePhase;

fn timeline() -> Timeline {
    Timeline::new(synthetic_match(None))
}

#[test]
fn seeking_gives_the_state_of_that_time_in_any_order() {
    let timeline = timeline();
    assert_eq!(timeline.snapshot_count() as u64, synthetic::END_MS / synthetic::SNAPSHOT_PERIOD_MS + 1);
    let frame = |t| timeline.frame_at(t, None).unwrap_or_else(|e| panic!("{e}"));
    // Forwards, backwards, across snapshots.
    for &t in &[16_000u64, 14_000, 9_000, 12_000, 30_000, 500] {
        let f = frame(t);
        assert_eq!(f.time_ms, t);
        let score = f.team(3).map(|t| t.score);
        assert_eq!(score, Some(u8::from(t >= synthetic::GOAL_AT_MS)), "score at {t}");
        let fallen = f.robot(3, 2).map(|r| r.state.fallen);
        assert_eq!(fallen, Some((synthetic::FALL_AT_MS..synthetic::STOOD_UP_AT_MS).contains(&t)), "fallen at {t}");
        assert_eq!(f.first_half, t < 21_000, "half at {t}");
        let striker = f.robot(3, 3).and_then(|r| r.ids.role);
        let expected = match t {
            t if t < 2_000 => None,
            t if t < synthetic::ROLE_SWAP_AT_MS => Some(RoleId::Supporter),
            t if t < 22_000 => Some(RoleId::Striker),
            _ => Some(RoleId::Supporter),
        };
        assert_eq!(striker, expected, "role of team 3 #3 at {t}");
        let pose = f.robots[4].pose;
        let truth = truth_pose(4, t);
        assert!(pose.position.distance(truth.position) < 0.01, "pose at {t}: {pose:?} vs {truth:?}");
    }
    assert_eq!(frame(19_000).phase, GamePhase::Playing);
    assert_eq!(frame(20_500).phase, GamePhase::Finished);
}

#[test]
fn positions_are_interpolated_between_samples() {
    let timeline = timeline();
    let f = timeline.frame_at(12_350, None).unwrap_or_else(|e| panic!("{e}"));
    let (a, b) = (truth_pose(0, 12_300).position, truth_pose(0, 12_400).position);
    let middle = ((a.x + b.x) / 2.0, (a.y + b.y) / 2.0);
    let got = f.robots[0].pose.position;
    assert!((got.x - middle.0).abs() < 0.006 && (got.y - middle.1).abs() < 0.006, "{got:?} vs {middle:?}");
    let ball = f.ball.unwrap_or_default();
    let expect = (truth_ball(12_300).x + truth_ball(12_400).x) / 2.0;
    assert!((ball.x - expect).abs() < 0.006, "{} vs {expect}", ball.x);
}

#[test]
fn a_seek_from_a_snapshot_agrees_with_reading_the_whole_log() {
    let timeline = timeline();
    for t in (0..synthetic::END_MS).step_by(700) {
        let f = timeline.frame_at(t, None).unwrap_or_else(|e| panic!("{e}"));
        let mut walked = None;
        timeline
            .walk(|e, s| {
                if e.time_ms <= t {
                    walked = Some(s.clone());
                }
            })
            .unwrap_or_else(|e| panic!("{e}"));
        let walked = walked.unwrap_or_else(|| panic!("no state at {t}"));
        for (a, b) in f.robots.iter().zip(&walked.robots) {
            assert_eq!((a.ids, a.state), (b.ids, b.state), "at {t} ms");
        }
        assert_eq!(
            f.teams.iter().map(|t| t.score).collect::<Vec<_>>(),
            walked.teams.iter().map(|t| t.score).collect::<Vec<_>>()
        );
    }
}

#[test]
fn a_broken_snapshot_is_reported_with_its_place() {
    let mut events = synthetic_match(None);
    let index =
        events.iter().position(|e| e.time_ms == 6_000 && matches!(e.kind, EventKind::Match(MatchEvent::Snapshot(_))));
    let index = index.unwrap_or_else(|| panic!("no snapshot at 6 s"));
    events[index].kind = EventKind::Match(MatchEvent::Snapshot(vec![1, 2, 3]));
    let timeline = Timeline::new(events);
    let error = timeline.frame_at(6_500, None).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(error.contains(&format!("event {index}")) && error.contains("6000 ms"), "{error}");
    assert!(timeline.frame_at(8_500, None).is_ok(), "later snapshots still work");
}

#[test]
fn the_replay_clock_follows_the_scrubber_and_the_speed_buttons() {
    let timeline = timeline();
    let mut clock = ReplayClock::new(&timeline, 33);
    clock.advance(std::time::Duration::from_millis(500));
    assert_eq!(clock.time_ms, 500);
    assert!(clock.apply(&ViewerCommand::Seek { time_ms: 25_000 }));
    assert_eq!(clock.time_ms, 25_000);
    clock.apply(&ViewerCommand::SetSpeed(SimSpeed::Faster(8)));
    clock.advance(std::time::Duration::from_secs(1));
    assert_eq!(clock.time_ms, 33_000);
    clock.advance(std::time::Duration::from_secs(10));
    assert_eq!(clock.time_ms, synthetic::END_MS, "stops at the end of the log");
    clock.apply(&ViewerCommand::Seek { time_ms: 999_999 });
    assert_eq!(clock.time_ms, synthetic::END_MS);
    clock.apply(&ViewerCommand::SetSpeed(SimSpeed::Paused));
    clock.apply(&ViewerCommand::Seek { time_ms: 1_000 });
    clock.apply(&ViewerCommand::Step);
    clock.advance(std::time::Duration::from_secs(3));
    assert_eq!(clock.time_ms, 1_033, "paused: only the single step");
    assert!(!clock.apply(&ViewerCommand::KillRobot { team: 3, robot: 1 }));
}
