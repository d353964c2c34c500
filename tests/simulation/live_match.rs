//! The live viewer's hook into a whole match (`csbp sim --viewer`): observing every body cycle
//! changes nothing by itself (same log hash as the plain match), and what an observer injects
//! through the world's fault mechanism happens in the match.

use std::path::Path;
use std::time::Duration;

use csbp::log::{EventKind, MatchEvent};
use csbp::sim::faults::{FaultKind, RobotRef, TeamRef};
use csbp::sim::run::Flow;
use csbp::sim::world::World;
use csbp::simulated_match::play::{play, play_live, MatchSetup, Observer};
use csbp::simulated_match::setup::{self, MatchOptions};

fn short_match() -> anyhow::Result<MatchSetup> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let options = MatchOptions { seed: 3, ..MatchOptions::default() };
    let mut setup = setup::build(&root.join(setup::DEFAULT_HOME), &root.join(setup::DEFAULT_AWAY), &options)?;
    setup.limit = Some(Duration::from_secs(4));
    setup.keep_events = true;
    Ok(setup)
}

#[test]
fn an_observer_that_only_looks_keeps_the_match_identical() -> anyhow::Result<()> {
    let setup = short_match()?;
    let plain = play(&setup)?;
    let observed = play_live(
        &setup,
        Box::new(|world: &World, robots| -> anyhow::Result<Observer> {
            assert_eq!(robots.len(), world.robots.len(), "a robot stack per simulated robot");
            Ok(Box::new(|world: &mut World| {
                // Looking at the world is all this observer does.
                let _ = world.referee.state.phase;
                Flow::Continue
            }))
        }),
    )?;
    assert_eq!(plain.result.ticks, observed.result.ticks);
    assert_eq!(plain.result.log_hash, observed.result.log_hash, "observing changed the match");
    assert_eq!(plain.result.log_events, observed.result.log_events);
    Ok(())
}

#[test]
fn a_kill_injected_by_the_observer_powers_the_robot_off() -> anyhow::Result<()> {
    let setup = short_match()?;
    let home = setup.home.team().number;
    let outcome = play_live(
        &setup,
        Box::new(|_world: &World, _robots| -> anyhow::Result<Observer> {
            let mut injected = false;
            Ok(Box::new(move |world: &mut World| {
                if !injected && world.now_ms() >= 1_000 {
                    injected = true;
                    let robot = RobotRef { team: TeamRef::Home, number: 2 };
                    world.inject(FaultKind::Kill(robot), "test: kill home 2".into());
                }
                Flow::Continue
            }))
        }),
    )?;
    let events = outcome.events.unwrap_or_default();
    let fault = events
        .iter()
        .find(|e| matches!(&e.kind, EventKind::Match(MatchEvent::Fault(text)) if text == "test: kill home 2"))
        .map(|e| e.time_ms);
    assert!(fault.is_some_and(|t| (1_000..=1_050).contains(&t)), "the fault fires at the next cycle: {fault:?}");
    let fell = events
        .iter()
        .any(|e| e.team == home && e.robot == 2 && matches!(e.kind, EventKind::Match(MatchEvent::Fall(_))));
    assert!(fell, "the killed robot drops");
    let robot = outcome.result.robots.iter().find(|r| r.team == home && r.number == 2);
    assert!(robot.is_some_and(|r| r.falls >= 1), "{robot:?}");
    Ok(())
}
