//! Transparent scenarios (R-ARCH-2): a scenario made of sub-scenarios whose sequence solves the
//! same task. The sub-scenarios are ordinary [`Scenario`]s of the same level; the composite is
//! one too, so a level runs it like any other — no special case anywhere.
//!
//! [`Sequence`] runs its parts in order: each part's Success starts the next, any other end
//! ends the whole with that report. While it runs it shows the id of the current part, so the
//! identification path tells which step of the task the robot is in.

use std::collections::VecDeque;
use std::time::Duration;

use super::levels::LevelKind;
use super::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::status::{Report, Status};

pub struct Sequence<L: LevelKind> {
    current: Box<dyn Scenario<L>>,
    rest: VecDeque<Box<dyn Scenario<L>>>,
}

impl<L: LevelKind> Sequence<L> {
    pub fn new(first: Box<dyn Scenario<L>>, rest: Vec<Box<dyn Scenario<L>>>) -> Self {
        Sequence { current: first, rest: rest.into() }
    }
}

impl<L: LevelKind> Scenario<L> for Sequence<L> {
    fn id(&self) -> L::Id {
        self.current.id()
    }

    fn tick_period(&self) -> Option<Duration> {
        // The shortest period any part wants; parts that want none ignore ticks.
        std::iter::once(&self.current).chain(self.rest.iter()).filter_map(|p| p.tick_period()).min()
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<L>) -> Progress {
        let mut progress = self.current.react(trigger, ctx);
        loop {
            match progress {
                Progress::Done(Report { status: Status::Success, .. }) => match self.rest.pop_front() {
                    Some(next) => {
                        self.current = next;
                        progress = self.current.react(Trigger::Started, ctx);
                    }
                    None => return progress,
                },
                other => return other,
            }
        }
    }

    fn stop(&mut self, ctx: &mut Ctx<L>) {
        self.current.stop(ctx);
    }
}
