//! Driving the world on virtual time.
//!
//! * [`run`]: the match loop for worlds with attached planning stacks. It runs on the actix
//!   arbiter of a paused tokio clock (`crate::actor_system::paused_system()`): it sleeps until the
//!   next body cycle or the next team-packet arrival, whichever is first, so the robots' actors
//!   run in between at their exact virtual times and the whole match is deterministic.
//! * [`World::run_ticks`]: the same ticks without tokio, for headless worlds (bodies only).

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use super::metrics::MatchResult;
use super::world::World;
use crate::clock::Timestamp;

/// Runs the world until the match is over or `limit` of match time has passed.
pub async fn run(world: Rc<RefCell<World>>, limit: Option<Duration>) -> MatchResult {
    run_observed(world, limit, &mut |_| Flow::Continue).await
}

/// What an observer of [`run_observed`] wants after a tick.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    Continue,
    /// End the match here (the viewer's page closed the simulation, say).
    Stop,
}

/// [`run`] with `observe` called after every body cycle, while no actor runs: the live viewer
/// paces the match and takes its pictures there. The match itself still runs on the paused
/// clock, so the observer changes the world only through what it does to it (operator
/// commands, injected faults), never through wall time.
pub async fn run_observed(
    world: Rc<RefCell<World>>,
    limit: Option<Duration>,
    observe: &mut dyn FnMut(&mut World) -> Flow,
) -> MatchResult {
    let clock = world.borrow().clock;
    let limit_ms = limit.map(|l| l.as_millis() as u64);
    loop {
        let (tick_ms, over) = {
            let w = world.borrow();
            (w.now_ms(), w.is_over())
        };
        if over || limit_ms.is_some_and(|l| tick_ms >= l) {
            break;
        }
        // Team packets arriving before the next tick are delivered at their own time.
        loop {
            let next = world.borrow().network.borrow().next_arrival_us();
            match next {
                Some(us) if us < tick_ms * 1000 => {
                    let at = Timestamp(Duration::from_micros(us));
                    tokio::time::sleep_until(clock.instant_of(at)).await;
                    world.borrow_mut().deliver_packets(at);
                }
                _ => break,
            }
        }
        let at = Timestamp::from_millis(tick_ms);
        tokio::time::sleep_until(clock.instant_of(at)).await;
        let mut w = world.borrow_mut();
        w.deliver_packets(at);
        w.tick();
        if observe(&mut w) == Flow::Stop {
            break;
        }
    }
    let result = world.borrow().result();
    result
}

impl World {
    /// Runs `ticks` body cycles without tokio (headless: no planning stacks attached; team
    /// packets are delivered at tick granularity).
    pub fn run_ticks(&mut self, ticks: u64) {
        for _ in 0..ticks {
            let at = Timestamp::from_millis(self.now_ms());
            self.deliver_packets(at);
            self.tick();
            if self.is_over() {
                break;
            }
        }
    }

    /// Runs headless for `seconds` of match time.
    pub fn run_for(&mut self, seconds: f64) {
        let ticks = (seconds * 1000.0 / self.tick_ms() as f64).round() as u64;
        self.run_ticks(ticks);
    }
}
