//! The team-communication actor of one robot (R-ARCH-8, the virtual identification path).
//!
//! * It taps the robot's ids ([`IdUpdate`], from `Robot::tap_ids`), reads the world model,
//!   and sends the robot's packet at the send rate through its [`PacketSink`] (slowed, then
//!   stopped, by the message budget: [`SendPacer`]).
//! * Every [`IncomingPacket`] goes through the [`Opener`] (dropped and counted unless valid);
//!   a valid one goes to the teammate's [`TeammateProxy`], started on its first packet.
//! * Malformed bytes are warned about at most once per `malformed_warning_interval_s`.
//!
//! All timing is on the [`Clock`] (tokio time), so it runs on tokio's paused clock too.

use std::collections::BTreeMap;
use std::rc::Rc;
use std::time::Duration;

use actix::{
    Actor, ActorFutureExt, Addr, AsyncContext, Context, Handler, MessageResult, ResponseActFuture, ResponseFuture,
    WrapFuture,
};

use super::messages::{
    AllReports, GetCounters, Heard, LatestReport, SetCaptainData, TeammateReport, WhoHasBehavior, WhoHasRole,
};
use super::proxy::TeammateProxy;
use super::queries;
use super::state::body_from_world;
use crate::clock::Clock;
use crate::net::auth::{Authenticator, Opener, RateLimitedWarning, Rejection, Sealer};
use crate::net::config::NetworkConfig;
use crate::net::packet::CaptainData;
use crate::net::transport::{IncomingPacket, PacketSink, SendPacer};
use crate::vocabulary::ids::{IdSet, IdUpdate};
use crate::vocabulary::robot::{RobotIdentity, TeamColour};
use crate::world::WorldChanged;
use crate::world::{NetworkWriter, WorldView};

/// What a [`TeamComm`] is built from.
pub struct TeamCommSetup {
    pub identity: RobotIdentity,
    pub team_colour: TeamColour,
    pub clock: Clock,
    pub world: WorldView,
    pub network: NetworkWriter,
    /// Told of every teammate change (the robot: `Robot::world_changed`).
    pub notify: Rc<dyn WorldChanged>,
    pub sink: Box<dyn PacketSink>,
    pub sealer: Sealer,
    pub opener: Opener,
    pub pacer: SendPacer,
    pub teammate_timeout: Duration,
    pub malformed_warning_interval: Duration,
}

impl TeamCommSetup {
    /// From a robot's identity, its team colour and its `[network]` section. `first_sequence`:
    /// 0 in simulation, [`crate::net::auth::production_first_sequence`] on a robot.
    #[allow(clippy::too_many_arguments)]
    pub fn from_config(
        identity: RobotIdentity,
        team_colour: TeamColour,
        net: &NetworkConfig,
        clock: Clock,
        world: WorldView,
        network: NetworkWriter,
        notify: Rc<dyn WorldChanged>,
        sink: Box<dyn PacketSink>,
        first_sequence: u64,
    ) -> Result<Self, String> {
        let auth = Authenticator::from_config(net)?;
        Ok(TeamCommSetup {
            identity,
            team_colour,
            clock,
            world,
            network,
            notify,
            sink,
            sealer: Sealer::new(identity.team_number, identity.number, first_sequence, auth.clone()),
            opener: Opener::new(identity.team_number, identity.number, auth),
            pacer: SendPacer::from_config(net),
            teammate_timeout: Duration::from_secs_f64(net.teammate_timeout_s),
            malformed_warning_interval: Duration::from_secs_f64(net.malformed_warning_interval_s),
        })
    }
}

pub struct TeamComm {
    identity: RobotIdentity,
    team_colour: TeamColour,
    clock: Clock,
    world: WorldView,
    network: Rc<NetworkWriter>,
    notify: Rc<dyn WorldChanged>,
    sink: Box<dyn PacketSink>,
    sealer: Sealer,
    opener: Opener,
    pacer: SendPacer,
    teammate_timeout: Duration,
    ids: IdSet,
    captain: Option<CaptainData>,
    proxies: BTreeMap<u8, Addr<TeammateProxy>>,
    malformed: RateLimitedWarning,
    send_failed: RateLimitedWarning,
}

impl TeamComm {
    pub fn new(setup: TeamCommSetup) -> Self {
        let interval = setup.malformed_warning_interval;
        TeamComm {
            identity: setup.identity,
            team_colour: setup.team_colour,
            clock: setup.clock,
            world: setup.world,
            network: Rc::new(setup.network),
            notify: setup.notify,
            sink: setup.sink,
            sealer: setup.sealer,
            opener: setup.opener,
            pacer: setup.pacer,
            teammate_timeout: setup.teammate_timeout,
            ids: IdSet::default(),
            captain: None,
            proxies: BTreeMap::new(),
            malformed: RateLimitedWarning::new("dropped malformed team packet", interval),
            send_failed: RateLimitedWarning::new("team packet send failed", interval),
        }
    }

    fn send_now(&mut self) {
        let now = self.clock.now();
        let body = {
            let world = self.world.read();
            body_from_world(&world, &self.ids, self.team_colour, self.captain, now)
        };
        match self.sealer.seal(&body) {
            Ok(bytes) => match self.sink.send(&bytes) {
                Ok(()) => self.opener.counters_mut().sent += 1,
                Err(error) => {
                    self.opener.counters_mut().send_failed += 1;
                    self.send_failed.note(now, &error);
                }
            },
            Err(error) => tracing::error!(%error, "team packet does not encode"),
        }
        self.pacer.record_sent();
    }

    fn schedule_send(&mut self, ctx: &mut Context<Self>) {
        match self.pacer.next_interval() {
            Some(interval) => {
                ctx.run_later(interval, |comm, ctx| {
                    comm.send_now();
                    comm.schedule_send(ctx);
                });
            }
            None => {
                self.opener.counters_mut().budget_skipped += 1;
                tracing::warn!(robot = self.identity.number, "message budget spent: no more team packets");
            }
        }
    }

    fn proxy(&mut self, robot: u8) -> Addr<TeammateProxy> {
        let (timeout, clock) = (self.teammate_timeout, self.clock);
        let (network, notify) = (&self.network, &self.notify);
        self.proxies
            .entry(robot)
            .or_insert_with(|| TeammateProxy::new(robot, timeout, clock, network.clone(), notify.clone()).start())
            .clone()
    }
}

impl Actor for TeamComm {
    type Context = Context<Self>;
    fn started(&mut self, ctx: &mut Context<Self>) {
        self.schedule_send(ctx);
    }
}

impl Handler<IdUpdate> for TeamComm {
    type Result = ();
    fn handle(&mut self, update: IdUpdate, _: &mut Context<Self>) {
        self.ids.set(update.level, update.id);
    }
}

impl Handler<IncomingPacket> for TeamComm {
    type Result = ();
    fn handle(&mut self, incoming: IncomingPacket, _: &mut Context<Self>) {
        match self.opener.open(&incoming.bytes) {
            Ok(packet) => self.proxy(packet.header.robot).do_send(Heard(packet)),
            Err(Rejection::Malformed(error)) => {
                let now = self.clock.now();
                self.malformed.note(now, &format_args!("from {}: {error}", incoming.from));
            }
            Err(Rejection::Own | Rejection::OtherTeam(_)) => {}
            Err(rejection) => tracing::debug!(from = %incoming.from, %rejection, "team packet dropped"),
        }
    }
}

impl Handler<SetCaptainData> for TeamComm {
    type Result = ();
    /// A new term or captain goes out at once (faster failover, R-EXT-1); plans of the same
    /// term ride on the periodic packets.
    fn handle(&mut self, SetCaptainData(data): SetCaptainData, _: &mut Context<Self>) {
        let leadership = |d: &Option<CaptainData>| d.map(|d| (d.term, d.captain));
        let changed = leadership(&self.captain) != leadership(&data);
        self.captain = data;
        if changed && self.pacer.may_send() {
            self.send_now();
        }
    }
}

impl Handler<GetCounters> for TeamComm {
    type Result = MessageResult<GetCounters>;
    fn handle(&mut self, _: GetCounters, _: &mut Context<Self>) -> Self::Result {
        MessageResult(*self.opener.counters())
    }
}

impl Handler<WhoHasBehavior> for TeamComm {
    type Result = Option<u8>;
    /// The team's answer, this robot included (the same rule as [`queries::who_has_behavior`]).
    fn handle(&mut self, WhoHasBehavior(behavior): WhoHasBehavior, _: &mut Context<Self>) -> Option<u8> {
        queries::who_has_behavior(&self.world.read(), &self.ids, behavior)
    }
}

impl Handler<WhoHasRole> for TeamComm {
    type Result = Option<u8>;
    fn handle(&mut self, WhoHasRole(role): WhoHasRole, _: &mut Context<Self>) -> Option<u8> {
        queries::who_has_role(&self.world.read(), &self.ids, role)
    }
}

impl Handler<AllReports> for TeamComm {
    type Result = ResponseActFuture<Self, Vec<TeammateReport>>;
    fn handle(&mut self, _: AllReports, _: &mut Context<Self>) -> Self::Result {
        let asks: Vec<ResponseFuture<Option<TeammateReport>>> = self
            .proxies
            .values()
            .map(|proxy| {
                let request = proxy.send(LatestReport);
                Box::pin(async move { request.await.ok().flatten() }) as ResponseFuture<_>
            })
            .collect();
        Box::pin(
            async move {
                let mut reports = Vec::with_capacity(asks.len());
                for ask in asks {
                    reports.extend(ask.await);
                }
                reports
            }
            .into_actor(self)
            .map(|reports, _, _| reports),
        )
    }
}
