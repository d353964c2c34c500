//! Whole hierarchies on virtual time: long runs stay cheap, and the event log is a pure
//! function of the seed.

use csbp::bench::hierarchy;
use csbp::log::{EventKind, EventLog};

#[test]
fn ten_virtual_minutes_of_six_robots_tick_every_level_at_its_rate() {
    let log = EventLog::in_memory();
    let started = std::time::Instant::now();
    hierarchy::run(6, 42, 600.0, &log);
    let wall = started.elapsed();
    // Speed is measured by `csbp bench core`; here we only show it.
    eprintln!("600 virtual seconds of 6 robots took {wall:?} of wall time");
    let events = log.events();
    // Every robot's strategy started, roles were assigned, behaviors and walks ran.
    for team in [1u8, 2] {
        for robot in 1u8..=3 {
            let mine: Vec<_> = events.iter().filter(|e| e.team == team && e.robot == robot).collect();
            assert!(mine
                .iter()
                .any(|e| matches!(e.kind, EventKind::Started(csbp::vocabulary::ids::ScenarioId::Role(_)))));
            let behavior_starts = mine
                .iter()
                .filter(|e| matches!(e.kind, EventKind::Started(csbp::vocabulary::ids::ScenarioId::Behavior(_))))
                .count();
            // Behaviors end with probability 0.02 per 83 ms tick and roles re-pick: over 600 s
            // that is hundreds of behavior runs.
            assert!(behavior_starts > 100, "team {team} robot {robot}: {behavior_starts} behavior starts");
        }
    }
    let last = events.last().map(|e| e.time_ms).unwrap_or(0);
    assert!(last > 595_000 && last <= 600_000, "the run reached the end of the 10 minutes: {last} ms");
}

#[test]
fn the_same_seed_gives_a_byte_identical_log_and_another_seed_changes_it() {
    let run = |seed| {
        let log = EventLog::in_memory();
        hierarchy::run(6, seed, 60.0, &log);
        log
    };
    let (a, b, c) = (run(7), run(7), run(8));
    assert!(a.len() > 1000);
    assert_eq!(a.bytes(), b.bytes());
    assert_eq!(a.hash(), b.hash());
    assert_ne!(a.hash(), c.hash());
    assert_ne!(a.bytes(), c.bytes());
}
