//! One proxy actor per remote teammate (spec §8): it holds the teammate's latest state,
//! mirrors it into the world model, answers the strategy's queries, and marks the teammate
//! lost after `teammate_timeout_s` of silence; its next valid packet brings it back.
//!
//! | event | proxy state | world model | levels told |
//! |---|---|---|---|
//! | valid packet | alive, timer restarted | `teammate(state)` | Teammates |
//! | timer expires | lost | `teammate(state, lost)` | Teammates |
//! | query while lost or penalised | — | — | answers None |

use std::rc::Rc;
use std::time::Duration;

use actix::{Actor, AsyncContext, Context, Handler, SpawnHandle};

use super::messages::{Heard, LatestReport, TeammateReport, WhoHasBehavior, WhoHasRole};
use super::state::teammate_from_packet;
use crate::clock::Clock;
use crate::world::NetworkWriter;
use crate::world::WorldChange;
use crate::world::WorldChanged;

pub struct TeammateProxy {
    robot: u8,
    timeout: Duration,
    clock: Clock,
    network: Rc<NetworkWriter>,
    notify: Rc<dyn WorldChanged>,
    latest: Option<TeammateReport>,
    timer: Option<SpawnHandle>,
}

impl TeammateProxy {
    pub fn new(
        robot: u8,
        timeout: Duration,
        clock: Clock,
        network: Rc<NetworkWriter>,
        notify: Rc<dyn WorldChanged>,
    ) -> Self {
        TeammateProxy { robot, timeout, clock, network, notify, latest: None, timer: None }
    }

    fn mirror(&self) {
        if let Some(report) = &self.latest {
            self.network.teammate(teammate_from_packet(&report.packet, report.heard_at, report.lost));
            self.notify.world_changed(WorldChange::Teammates);
        }
    }

    /// Alive and not penalised: takes part in decisions.
    fn takes_part(&self) -> Option<&TeammateReport> {
        self.latest.as_ref().filter(|r| !r.lost && !r.packet.body.penalised)
    }
}

impl Actor for TeammateProxy {
    type Context = Context<Self>;
}

impl Handler<Heard> for TeammateProxy {
    type Result = ();
    fn handle(&mut self, Heard(packet): Heard, ctx: &mut Context<Self>) {
        if packet.header.robot != self.robot {
            return;
        }
        let was_lost = self.latest.is_some_and(|r| r.lost);
        self.latest = Some(TeammateReport { packet, heard_at: self.clock.now(), lost: false });
        if was_lost {
            tracing::info!(robot = self.robot, "teammate heard again");
        }
        if let Some(timer) = self.timer.take() {
            ctx.cancel_future(timer);
        }
        self.timer = Some(ctx.run_later(self.timeout, |proxy, _| {
            proxy.timer = None;
            if let Some(report) = proxy.latest.as_mut() {
                report.lost = true;
                tracing::info!(robot = proxy.robot, "teammate lost (silent too long)");
            }
            proxy.mirror();
        }));
        self.mirror();
    }
}

impl Handler<WhoHasBehavior> for TeammateProxy {
    type Result = Option<u8>;
    fn handle(&mut self, WhoHasBehavior(behavior): WhoHasBehavior, _: &mut Context<Self>) -> Option<u8> {
        self.takes_part().filter(|r| r.packet.body.ids.behavior == Some(behavior)).map(|_| self.robot)
    }
}

impl Handler<WhoHasRole> for TeammateProxy {
    type Result = Option<u8>;
    fn handle(&mut self, WhoHasRole(role): WhoHasRole, _: &mut Context<Self>) -> Option<u8> {
        self.takes_part().filter(|r| r.packet.body.ids.role == Some(role)).map(|_| self.robot)
    }
}

impl Handler<LatestReport> for TeammateProxy {
    type Result = Option<TeammateReport>;
    fn handle(&mut self, _: LatestReport, _: &mut Context<Self>) -> Option<TeammateReport> {
        self.latest
    }
}
