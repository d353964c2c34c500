//! Scenario tests of the scenario library in the simulator: team play.

use crate::common;

use common::matches::*;
use csbp::log::MatchEvent;
use csbp::vocabulary::ids::{BehaviorId, Level, RoleId, ScenarioId};

const TWO_WINGS: u8 = 11;
const KEEPER_TEAM: u8 = 13;

#[test]
fn three_robots_fallen_at_once_all_stand_up() {
    // The 2009 deadlock: constant re-assignment interrupted StandUp and nobody got up (R-STR-4).
    let outcome = play_scripted(
        team("two_wings", &[1, 2, 3]),
        team("naive", &[]),
        quick_sim(120.0),
        11,
        &["push:home:1@20", "push:home:2@20", "push:home:3@20"],
        Some(60.0),
    );
    let events = events(&outcome);
    for robot in 1..=3 {
        let mine = match_events(events, TWO_WINGS, robot);
        let fell = mine.iter().find(|(t, e)| *t >= 20_000 && matches!(e, MatchEvent::Fall(_))).map(|(t, _)| *t);
        let fell = fell.unwrap_or_else(|| panic!("robot {robot} was pushed over"));
        let up = mine.iter().find(|(t, e)| *t > fell && *e == MatchEvent::StoodUp).map(|(t, _)| *t);
        let up = up.unwrap_or_else(|| panic!("robot {robot} fell at {fell} ms and never stood up"));
        assert!(up - fell <= 30_000, "robot {robot} was down {} s", (up - fell) / 1000);
        // While it stood up, its role did not change.
        let roles_while_down: Vec<_> = timeline(events, TWO_WINGS, robot, Level::Role)
            .into_iter()
            .filter(|(t, id)| *t > fell && *t < up && id.is_some())
            .collect();
        assert!(roles_while_down.is_empty(), "robot {robot} got a new role while down: {roles_while_down:?}");
    }
}

#[test]
fn the_keeper_never_leaves_its_role() {
    let outcome =
        play_scripted(team("two_wings_keeper", &[1, 2, 3]), team("naive", &[1, 2, 3]), quick_sim(90.0), 4, &[], None);
    let events = events(&outcome);
    let end = (outcome.result.sim_seconds * 1000.0) as u64;
    let stretches = playing_stretches(events, end);
    assert!(!stretches.is_empty());
    for (start, stop) in stretches {
        let roles: Vec<_> = timeline(events, KEEPER_TEAM, 1, Level::Role)
            .into_iter()
            .filter(|(t, id)| *t > start + 1000 && *t < stop && id.is_some())
            .filter(|(_, id)| *id != Some(ScenarioId::Role(RoleId::Goalkeeper)))
            .collect();
        assert!(roles.is_empty(), "the keeper left its role while playing: {roles:?}");
        assert_eq!(role_at(events, KEEPER_TEAM, 1, (start + stop) / 2), Some(RoleId::Goalkeeper));
    }
}

#[test]
fn a_striker_who_falls_is_replaced_within_2_s_and_keeps_its_role_while_standing_up() {
    let home = || team("two_wings", &[1, 2, 3]);
    let away = || team("naive", &[1, 2, 3]);
    let reference = play_scripted(home(), away(), quick_sim(120.0), 21, &[], Some(60.0));
    let before = events(&reference);
    let end = (reference.result.sim_seconds * 1000.0) as u64;
    // Candidate moments: every second of PLAYING at least 3 s before the stretch ends, with a
    // striker on the field. Push that striker; keep the first trial in which play goes on for
    // the 2 s the replacement may take.
    let candidates: Vec<(u64, u8)> = playing_stretches(before, end)
        .into_iter()
        .flat_map(|(start, stop)| (start + 3_000..stop.saturating_sub(3_000)).step_by(1000))
        .filter_map(|t| (1..=3).find(|&r| role_at(before, TWO_WINGS, r, t) == Some(RoleId::Striker)).map(|r| (t, r)))
        .collect();
    assert!(!candidates.is_empty(), "a striker plays at some time");
    for (t, striker) in candidates.into_iter().take(8) {
        let fault = format!("push:home:{striker}@{:.2}", t as f64 / 1000.0);
        let outcome = play_scripted(home(), away(), quick_sim(120.0), 21, &[&fault], Some(90.0));
        let events = events(&outcome);
        let Some(fell) = match_events(events, TWO_WINGS, striker)
            .into_iter()
            .find(|(at, e)| *at >= t && matches!(e, MatchEvent::Fall(_)))
            .map(|(at, _)| at)
        else {
            continue;
        };
        let end = (outcome.result.sim_seconds * 1000.0) as u64;
        let in_play = playing_stretches(events, end).iter().any(|&(a, b)| a <= fell && fell + 2_000 < b);
        if !in_play {
            continue; // a goal or the half's end came first: no replacement to judge
        }
        let replaced = (1..=3u8)
            .filter(|&r| r != striker)
            .any(|r| role_at(events, TWO_WINGS, r, fell + 2_000) == Some(RoleId::Striker));
        assert!(replaced, "another robot is striker 2 s after the striker fell at {fell} ms");
        let up = match_events(events, TWO_WINGS, striker)
            .into_iter()
            .find(|(at, e)| *at > fell && *e == MatchEvent::StoodUp)
            .map(|(at, _)| at)
            .expect("it stood up");
        let switched: Vec<_> = timeline(events, TWO_WINGS, striker, Level::Role)
            .into_iter()
            .filter(|(at, id)| *at > fell && *at < up && id.is_some())
            .filter(|(at, _)| playing_stretches(events, end).iter().any(|&(a, b)| a <= *at && *at < b))
            .collect();
        assert!(switched.is_empty(), "no new role while standing up: {switched:?}");
        assert_eq!(behavior_at(events, TWO_WINGS, striker, (fell + up) / 2), Some(BehaviorId::StandUp));
        return;
    }
    panic!("no trial kept the game in play for 2 s after the push");
}

#[test]
fn two_wings_never_announce_the_same_side() {
    let outcome =
        play_scripted(team("two_wings", &[1, 2, 3]), team("naive", &[1, 2, 3]), quick_sim(120.0), 8, &[], None);
    let events = events(&outcome);
    let end = (outcome.result.sim_seconds * 1000.0) as u64;
    // Sample every 100 ms of PLAYING: never LEFT/LEFT or RIGHT/RIGHT for longer than the
    // team packets need to carry the announcement (latency + one send period).
    let mut conflict_ms = 0u64;
    let mut longest = 0u64;
    let mut sides_seen = 0u64;
    for (start, stop) in playing_stretches(events, end) {
        let mut t = start;
        while t < stop {
            let sides: Vec<_> = (1..=3).filter_map(|r| behavior_at(events, TWO_WINGS, r, t)).collect();
            let left = sides.iter().filter(|b| **b == BehaviorId::SupportLeft).count();
            let right = sides.iter().filter(|b| **b == BehaviorId::SupportRight).count();
            if left + right == 2 {
                sides_seen += 1;
            }
            if left > 1 || right > 1 {
                conflict_ms += 100;
                longest = longest.max(conflict_ms);
            } else {
                conflict_ms = 0;
            }
            t += 100;
        }
    }
    assert!(sides_seen > 0, "two wings were on their sides at some time");
    assert!(longest <= 400, "a side conflict lasted {longest} ms");
}

#[test]
fn a_returning_robot_gets_the_free_wing_side() {
    // Robot 2 is powered off at 45 s and on again at 50 s while the game stays in play: it lies
    // down, stands up and must join as the wing on the side the other wing does not hold. (Seed
    // 2 keeps the game in play throughout, with the other wing on the field, since the frames
    // arrive two body cycles after the exposure; seed 12 did before, since the model sees false
    // poles and robots; seed 3 before that, seed 5 before that.)
    let (killed_at, revived_at) = (45_000u64, 50_000u64);
    let outcome = play_scripted(
        team("two_wings", &[1, 2, 3]),
        team("naive", &[1, 2, 3]),
        // The situation was found on seed 2 under the shipped pose model.
        quick_sim_with_the_pose_model(120.0),
        2,
        &["kill:home:2@45", "revive:home:2@50"],
        Some(75.0),
    );
    let events = events(&outcome);
    let end = (outcome.result.sim_seconds * 1000.0) as u64;
    let up = match_events(events, TWO_WINGS, 2)
        .into_iter()
        .find(|(t, e)| *t > revived_at && *e == MatchEvent::StoodUp)
        .map(|(t, _)| t)
        .expect("the revived robot stands up");
    let stretch = playing_stretches(events, end).into_iter().find(|&(a, b)| a <= killed_at && up + 15_000 < b);
    assert!(stretch.is_some(), "the game stays in play from the power-off until 15 s after the stand-up");
    // It joins as a wing: its first role after standing up is Wing, never Striker.
    let roles_after: Vec<_> = timeline(events, TWO_WINGS, 2, Level::Role)
        .into_iter()
        .filter(|(t, id)| *t >= up && *t <= up + 15_000 && id.is_some())
        .collect();
    assert_eq!(roles_after.first().map(|(_, id)| *id), Some(Some(ScenarioId::Role(RoleId::Wing))), "{roles_after:?}");
    assert!(roles_after.iter().all(|(_, id)| *id == Some(ScenarioId::Role(RoleId::Wing))), "{roles_after:?}");
    // The side robot 2 takes and the one the other wing holds, every 100 ms for 15 s.
    let side = |robot, t| match behavior_at(events, TWO_WINGS, robot, t) {
        Some(b @ (BehaviorId::SupportLeft | BehaviorId::SupportRight)) => Some(b),
        _ => None,
    };
    let other_wing = |t| (1..=3u8).find(|&r| r != 2 && role_at(events, TWO_WINGS, r, t) == Some(RoleId::Wing));
    let mut sides_at = Vec::new();
    let mut conflict_ms = 0u64;
    for t in (up..up + 15_000).step_by(100) {
        let Some(other) = other_wing(t) else { continue };
        let (mine, theirs) = (side(2, t), side(other, t));
        if let (Some(mine), Some(theirs)) = (mine, theirs) {
            sides_at.push((t, mine, theirs));
            conflict_ms = if mine == theirs { conflict_ms + 100 } else { 0 };
            assert!(conflict_ms <= 400, "LEFT/LEFT or RIGHT/RIGHT for {conflict_ms} ms at {t} ms: {mine:?}");
        }
    }
    let Some(&(first, mine, theirs)) = sides_at.first() else {
        // Say whether the situation arose at all: with the other wing penalised or striker,
        // there is no side to share (a seed to change, not a failure of the rule).
        let with_other_wing = (up..up + 15_000).step_by(100).filter(|&t| other_wing(t).is_some()).count();
        panic!(
            "robot 2 takes a side beside the other wing within 15 s (another wing was on the field in \
             {with_other_wing} of the 150 samples)"
        );
    };
    assert!(first <= up + 5_000, "it took a side only {} ms after standing up", first - up);
    assert_ne!(mine, theirs, "robot 2 took the side the other wing holds");
    let (_, mine_last, theirs_last) = *sides_at.last().expect("sides");
    assert_ne!(mine_last, theirs_last, "the wings end on opposite sides");
}
