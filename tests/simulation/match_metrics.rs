//! A match that keeps no log takes its metrics from the log as it is written: the same hash,
//! event count and metrics as the same match with its log kept, and those metrics are the ones
//! computed afterwards from the kept log (what `csbp report` does with a saved log).

use csbp::sim::faults::FaultSpec;
use csbp::simulated_match::metrics;
use csbp::simulated_match::play::{play, MatchSetup};

use crate::common::matches::{quick_sim, team};

fn setup(keep_events: bool) -> MatchSetup {
    MatchSetup {
        home: team("two_wings", &[1, 2, 3]),
        away: team("naive", &[1, 2, 3]),
        sim: quick_sim(40.0),
        seed: 4,
        faults: vec![FaultSpec::parse("kill:home:1@20").unwrap()],
        limit: Some(std::time::Duration::from_secs(60)),
        log_file: None,
        vision_file: None,
        keep_events,
    }
}

#[test]
fn metrics_taken_as_the_log_is_written_are_those_of_the_whole_log() {
    let plain = play(&setup(false)).unwrap();
    let kept = play(&setup(true)).unwrap();
    assert!(plain.events.is_none(), "a plain match hands back no log");
    assert_eq!(plain.result.log_hash, kept.result.log_hash, "keeping the log changed the match");
    assert_eq!(plain.result.log_events, kept.result.log_events);
    assert_eq!(plain.metrics, kept.metrics);

    let events = kept.events.as_deref().unwrap();
    assert_eq!(events.len() as u64, kept.result.log_events);
    let (home, away) = (kept_team(&kept.metrics, 0), kept_team(&kept.metrics, 1));
    let members: Vec<(u8, u8)> = kept.metrics.robots.iter().map(|r| (r.team, r.id)).collect();
    let end_ms = (kept.result.sim_seconds * 1000.0).round() as u64;
    assert_eq!(metrics::compute(events, &[home, away], &members, end_ms), kept.metrics);

    // The situation has what the metrics count: PLAYING time and roles, and a robot killed
    // (its role taken over).
    assert!(kept.metrics.playing_seconds > 20.0, "{:?}", kept.metrics);
    assert!(kept.metrics.robots.iter().all(|r| !r.role_seconds.is_empty()), "{:?}", kept.metrics.robots);
}

fn kept_team(metrics: &metrics::Metrics, index: usize) -> u8 {
    metrics.teams.get(index).map(|t| t.team).unwrap()
}
