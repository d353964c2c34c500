//! The `Captain` actor of one robot (R-EXT-1), on the robot's arbiter. Time comes only from the
//! [`Clock`], so it runs on tokio's paused clock as in real time.
//!
//! Every `tick_s` it
//! 1. takes in what the teammates' packets said (pushed as [`Observe`], or polled from the
//!    team communication with [`AllReports`] when `reports` is set);
//! 2. runs the [`Election`] timers (its own eligibility: not penalised);
//! 3. as captain, at every heartbeat, computes the whole team's roles from the world model
//!    ([`assign`], holding on to the roles of the team's plans so far: [`PlanMemory`]) and
//!    issues them;
//! 4. hands the robot's [`CaptainData`] to the team communication when it changed
//!    ([`Outgoing`], e.g. [`to_team_comm`] → `TeamComm`'s `SetCaptainData`);
//! 5. publishes the newest plan to the strategy through the [`PlanHandle`].
//!
//! It also answers [`GetCaptainStatus`] and taps the robot's own ids ([`IdUpdate`]).

use std::collections::BTreeMap;
use std::time::Duration;

use actix::{Actor, ActorFutureExt, AsyncContext, Context, Handler, Message, MessageResult, Recipient, WrapFuture};

use super::assignment::{assign, Formation, Member, Snapshot};
use super::election::{Election, ElectionStatus, ElectionTiming};
use super::memory::PlanMemory;
use super::params::CaptainParams;
use super::plan::{CaptainPlan, PlanHandle};
use crate::clock::{Clock, Timestamp};
use crate::log::{EventLog, MatchEvent};
use crate::net::packet::CaptainData;
use crate::net::team::{AllReports, SetCaptainData, TeammateReport};
use crate::vocabulary::ids::{IdSet, IdUpdate, RoleId};
use crate::vocabulary::robot::RobotIdentity;
use crate::world::{FieldPosition, WorldView};

/// Where the robot's captain data goes (the team communication).
pub type Outgoing = Box<dyn Fn(CaptainData)>;

/// An [`Outgoing`] that sends to `TeamComm` (`comm.clone().recipient()`).
pub fn to_team_comm(comm: Recipient<SetCaptainData>) -> Outgoing {
    Box::new(move |data| comm.do_send(SetCaptainData(Some(data))))
}

/// What a [`Captain`] is built from.
pub struct CaptainSetup {
    pub identity: RobotIdentity,
    /// The configured robot numbers of the team (the majority is of them all).
    pub team: Vec<u8>,
    /// The robot marked goalkeeper before kick-off, if any (R-ROLE-4).
    pub keeper: Option<u8>,
    pub goalkeeper_subtree: bool,
    pub formation: Formation,
    pub params: CaptainParams,
    pub clock: Clock,
    pub world: WorldView,
    pub outgoing: Outgoing,
    /// Polled every tick for the teammates' latest packets (None: only [`Observe`] feeds it).
    pub reports: Option<Recipient<AllReports>>,
    pub plan: PlanHandle,
    /// Where the election's changes are recorded as [`MatchEvent::Captain`] (None: nowhere).
    pub log: Option<EventLog>,
}

/// A teammate's captain data as its packet carried it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Message)]
#[rtype(result = "()")]
pub struct Observe {
    pub from: u8,
    pub data: Option<CaptainData>,
    pub penalised: bool,
    /// When the packet arrived.
    pub heard_at: Timestamp,
}

/// The election's state now.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Message)]
#[rtype(result = "ElectionStatus")]
pub struct GetCaptainStatus;

pub struct Captain {
    setup: CaptainSetup,
    election: Option<Election>,
    ids: IdSet,
    last_sent: Option<CaptainData>,
    last_heard: BTreeMap<u8, Timestamp>,
    last_status: Option<(u32, Option<u8>, bool)>,
    /// The roles of the newest plans this robot held (issued or followed).
    memory: PlanMemory,
}

impl Captain {
    pub fn new(setup: CaptainSetup) -> Self {
        Captain {
            setup,
            election: None,
            ids: IdSet::default(),
            last_sent: None,
            last_heard: BTreeMap::new(),
            last_status: None,
            memory: PlanMemory::new(),
        }
    }

    fn now(&self) -> Timestamp {
        self.setup.clock.now()
    }

    fn election(&mut self) -> &mut Election {
        let (me, now) = (self.setup.identity.number, self.now());
        let timing = ElectionTiming::from_params(&self.setup.params);
        let team = self.setup.team.clone();
        self.election.get_or_insert_with(|| Election::new(me, &team, timing, now))
    }

    fn observe(&mut self, observation: Observe) {
        // The same packet polled twice brings nothing new.
        if self.last_heard.get(&observation.from) == Some(&observation.heard_at) {
            return;
        }
        self.last_heard.insert(observation.from, observation.heard_at);
        self.election().hear(observation.from, observation.data, !observation.penalised, observation.heard_at);
    }

    fn step(&mut self) {
        let now = self.now();
        let eligible = !self.setup.world.read().game.penalised;
        let election = self.election();
        election.set_eligible(eligible);
        election.update(now);
        if self.election().due(now) {
            let roles = assign(&self.snapshot(now), self.setup.formation, &self.setup.params.assignment);
            self.election().issue(roles, now);
        }
        let election = self.election();
        let outgoing = election.outgoing(now);
        let status = election.status(now);
        let plan = election.plan().map(|p| CaptainPlan::from_data(&p.data, p.received_at));
        if let Some(plan) = &plan {
            self.memory.record(plan);
        }
        if self.last_sent != Some(outgoing) {
            (self.setup.outgoing)(outgoing);
            self.last_sent = Some(outgoing);
        }
        self.setup.plan.set(plan);
        let summary = (status.term, status.captain, status.issuing);
        if self.last_status != Some(summary) {
            tracing::debug!(robot = self.setup.identity.number, term = status.term, captain = ?status.captain,
                issuing = status.issuing, "captain election");
            if let Some(log) = &self.setup.log {
                let me = self.setup.identity;
                let event = MatchEvent::Captain { term: status.term, captain: status.captain, issuing: status.issuing };
                log.record_match(now, me.team_number, me.number, event);
            }
            self.last_status = Some(summary);
        }
    }

    /// The team as the captain sees it, from the world model.
    fn snapshot(&self, now: Timestamp) -> Snapshot {
        let world = self.setup.world.read();
        let me = self.setup.identity;
        let own_age = world.own_ball.seen_at.map(|t| now.since(t));
        let mut members = vec![Member {
            robot: me.number,
            role: self.ids.role,
            behavior: self.ids.behavior,
            fallen: world.sensors.fallen,
            penalised: world.game.penalised,
            benched: self.ids.role == Some(RoleId::Benched),
            keeper: me.goal_keeper,
            pose: world.own_pose(),
            ball_body: world.own_ball.body,
            ball_age: own_age,
            planned: self.memory.planned(me.number, now),
        }];
        // The freshest ball sighting of the team (own first on equal age).
        let mut team_ball: Option<(Duration, FieldPosition)> = own_age.zip(world.own_ball.field);
        // A teammate the election has not heard for the followers' timeout is taken for dead
        // (the team communication marks it lost only after `teammate_timeout_s`): a dead
        // striker must not keep the role in the plan.
        let heard = |robot: u8| self.election.as_ref().map_or(true, |election| election.hears(robot, now));
        for mate in world
            .alive_teammates()
            .filter(|m| m.robot != me.number && self.setup.team.contains(&m.robot) && heard(m.robot))
        {
            let age = Duration::from_millis(u64::from(mate.ball_age_ms)) + now.since(mate.heard_at);
            if let Some(ball) = mate.ball {
                if team_ball.map_or(true, |(best, _)| age < best) {
                    team_ball = Some((age, ball));
                }
            }
            members.push(Member {
                robot: mate.robot,
                role: mate.ids.role,
                behavior: mate.ids.behavior,
                fallen: mate.fallen,
                penalised: mate.penalised,
                benched: mate.benched,
                keeper: self.setup.keeper == Some(mate.robot) || mate.ids.role == Some(RoleId::Goalkeeper),
                pose: mate.pose,
                ball_body: mate.pose.zip(mate.ball).map(|(pose, ball)| pose.to_body(ball)),
                ball_age: mate.ball.map(|_| age),
                planned: self.memory.planned(mate.robot, now),
            });
        }
        Snapshot { members, ball: team_ball.map(|(_, b)| b), goalkeeper_subtree: self.setup.goalkeeper_subtree }
    }

    fn poll(&mut self, ctx: &mut Context<Self>) {
        let Some(reports) = self.setup.reports.clone() else { return };
        let request = reports.send(AllReports);
        ctx.spawn(request.into_actor(self).map(|answer, captain, _| {
            let reports: Vec<TeammateReport> = answer.unwrap_or_default();
            for report in reports.into_iter().filter(|r| !r.lost) {
                captain.observe(Observe {
                    from: report.packet.header.robot,
                    data: report.packet.body.captain,
                    penalised: report.packet.body.penalised,
                    heard_at: report.heard_at,
                });
            }
        }));
    }
}

impl Actor for Captain {
    type Context = Context<Self>;

    fn started(&mut self, ctx: &mut Context<Self>) {
        self.election();
        self.step();
        ctx.run_interval(self.setup.params.tick(), |captain, ctx| {
            captain.poll(ctx);
            captain.step();
        });
    }
}

impl Handler<Observe> for Captain {
    type Result = ();
    fn handle(&mut self, observation: Observe, _: &mut Context<Self>) {
        self.observe(observation);
    }
}

impl Handler<IdUpdate> for Captain {
    type Result = ();
    fn handle(&mut self, update: IdUpdate, _: &mut Context<Self>) {
        self.ids.set(update.level, update.id);
    }
}

impl Handler<GetCaptainStatus> for Captain {
    type Result = MessageResult<GetCaptainStatus>;
    fn handle(&mut self, _: GetCaptainStatus, _: &mut Context<Self>) -> Self::Result {
        let now = self.now();
        MessageResult(self.election().status(now))
    }
}
