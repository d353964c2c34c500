//! The captain election of one robot as a pure state machine (R-EXT-1): no actor, no clock,
//! time comes in as an argument, so every message order, loss and timing can be replayed.
//!
//! **Who is captain.** The alive, unpenalised robot with the lowest number ("preferred"). A
//! robot becomes captain only by winning a majority of the configured team in a new *term*
//! (one vote per robot and term), and it issues plans (*epochs* of its term) only while it
//! holds a *lease*: a majority (itself included) acknowledged one of its epochs issued less
//! than `lease` ago. Every [`CaptainData`] carries term and epoch; data of a lower term, or an
//! older epoch of the same sender, is stale and dropped.
//!
//! **Why two captains never issue at once.** A follower that heard its captain at time r
//! promises not to vote for anybody else before r + `follower_timeout`. The captain counts a
//! follower's support only until issue(acknowledged epoch) + `lease` ≤ r + `lease` <
//! r + `follower_timeout`. A new captain needs a majority of votes; any two majorities share a
//! robot, and that robot voted only after its promise ended — when the old captain's lease on
//! it had already run out. So at any instant at most one robot holds a lease; the old one
//! notices within one tick (`tick_s` ≤ `follower_timeout − lease`). `tests/planning/captain_election.rs`
//! checks this over random message orders, losses, duplicates, delays, kills and partitions.
//!
//! **What a robot sends** ([`Election::outgoing`]):
//!
//! | mode | `captain` | `epoch` | `roles` |
//! |---|---|---|---|
//! | captain, leased | itself | the plan's epoch ≥ 1 | the plan (orders) |
//! | captain, lease lapsed | itself | last epoch | none (a heartbeat without orders) |
//! | candidate | itself | 0 (the candidacy) | none |
//! | follower | whom it voted for in the term (0: nobody) | epoch it follows (its acknowledgement) | none |
//! | stepped down | 0 (releases its followers) | last epoch + 1 | none |
//!
//! **What a robot does with a teammate's data** (first match wins):
//!
//! | data from s | condition | action |
//! |---|---|---|
//! | older than s's last data | — | stale: dropped (s still counts as heard) |
//! | term < mine | — | stale order or vote: dropped |
//! | term > mine, a plan of s | — | adopt the term, follow s |
//! | term > mine, no plan | I hold a lease and am preferred | re-election in a term above it |
//! | term > mine, no plan | promised to another robot | ignored (a lone robot cannot disrupt a living captain) |
//! | term > mine, no plan | otherwise | adopt the term (no vote yet), then as below |
//! | my term, a plan of s | I voted for s or nobody | follow s, promise renewed |
//! | my term, heartbeat of s | I voted for s | promise renewed |
//! | my term, candidacy of s | no vote yet, not promised elsewhere, s preferred, term open to me | vote for s, promise |
//! | my term, names me | candidate / captain | a vote / an acknowledgement |
//! | my term, captain 0 from the captain I follow | — | released: promise ends |
//!
//! **Timers** ([`Election::update`]): promise expiry; a follower with no living captain that
//! is itself preferred stands as candidate (term + 1); a candidate wins on a majority or tries
//! again after `election_timeout`; a captain steps down when penalised, when a preferred robot
//! has been alive for `takeover_delay`, or when its lease has lapsed for `follower_timeout`.
//!
//! One file on purpose: the transitions above are one state machine, read against the tables;
//! each mode's state is in `mode.rs`, the timing in `timing.rs`.

mod mode;
mod timing;

use std::collections::BTreeMap;

use crate::clock::Timestamp;
use crate::net::packet::{CaptainData, MAX_ROBOTS};
use crate::vocabulary::ids::RoleId;

/// `captain` value of "nobody" in [`CaptainData`].
pub const NOBODY: u8 = 0;

pub use mode::Mode;
pub use timing::ElectionTiming;

use mode::{Candidacy, Captaincy, ModeState};

/// A summary for viewers, logs and tests.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ElectionStatus {
    pub term: u32,
    pub mode: Mode,
    /// Captain with a valid lease: its plans are orders.
    pub issuing: bool,
    /// The captain this robot follows or is (None: none known in the current term).
    pub captain: Option<u8>,
    pub epoch: u16,
}

/// A plan as a follower received it (or as the captain issued it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReceivedPlan {
    pub data: CaptainData,
    pub received_at: Timestamp,
}

#[derive(Debug, Clone, Copy)]
struct Peer {
    heard_at: Timestamp,
    eligible: bool,
    data: Option<CaptainData>,
}

fn has_orders(data: &CaptainData) -> bool {
    data.roles.iter().any(Option::is_some)
}

fn is_plan_of(data: &CaptainData, sender: u8) -> bool {
    data.captain == sender && data.epoch >= 1 && has_orders(data)
}

/// The election state of one robot.
#[derive(Debug, Clone)]
pub struct Election {
    me: u8,
    members: Vec<u8>,
    timing: ElectionTiming,
    started_at: Timestamp,
    eligible: bool,
    term: u32,
    /// Terms up to this one are closed to this robot's vote (it may have voted before a restart).
    vote_floor: u32,
    vote: Option<u8>,
    /// Follower, candidate or captain, with what only that mode keeps.
    state: ModeState,
    /// No vote for anybody but this robot before the instant.
    promise: Option<(u8, Timestamp)>,
    /// The epoch this robot acknowledges (follower) or last issued (captain).
    epoch: u16,
    plan: Option<ReceivedPlan>,
    peers: BTreeMap<u8, Peer>,
}

impl Election {
    /// `team`: the configured robot numbers (this robot included); the majority is of them all.
    pub fn new(me: u8, team: &[u8], timing: ElectionTiming, now: Timestamp) -> Self {
        let mut members: Vec<u8> = team.to_vec();
        members.push(me);
        members.sort_unstable();
        members.dedup();
        Election {
            me,
            members,
            timing,
            started_at: now,
            eligible: true,
            term: 0,
            vote_floor: 0,
            vote: None,
            state: ModeState::Follower { released: false },
            promise: None,
            epoch: 0,
            plan: None,
            peers: BTreeMap::new(),
        }
    }

    pub fn me(&self) -> u8 {
        self.me
    }

    fn majority(&self) -> usize {
        self.members.len() / 2 + 1
    }

    fn quiet(&self, now: Timestamp) -> bool {
        now.since(self.started_at) < self.timing.boot_quiet
    }

    fn alive(&self, peer: &Peer, now: Timestamp) -> bool {
        now.since(peer.heard_at) < self.timing.follower_timeout
    }

    /// The preferred captain as this robot sees it: the lowest-numbered robot that is alive
    /// (itself, or heard within the follower timeout) and unpenalised.
    pub fn preferred(&self, now: Timestamp) -> Option<u8> {
        let me = self.eligible.then_some(self.me);
        let others = self.peers.iter().filter(|(_, p)| p.eligible && self.alive(p, now)).map(|(n, _)| *n);
        me.into_iter().chain(others).min()
    }

    /// Whether `robot` (a teammate) was heard within the followers' timeout: taken for alive.
    pub fn hears(&self, robot: u8, now: Timestamp) -> bool {
        self.peers.get(&robot).is_some_and(|peer| self.alive(peer, now))
    }

    fn promised_to_other(&self, robot: u8, now: Timestamp) -> bool {
        self.promise.is_some_and(|(to, until)| to != robot && now < until)
    }

    fn promise_to(&mut self, robot: u8, until: Timestamp) {
        let until = match self.promise {
            Some((to, old)) if to == robot => old.max(until),
            _ => until,
        };
        self.promise = Some((robot, until));
    }

    /// Whether this robot is unpenalised (may be captain). Penalised robots still vote.
    pub fn set_eligible(&mut self, eligible: bool) {
        self.eligible = eligible;
    }

    /// Captain with a valid lease at `now`: a majority acknowledged an epoch issued less than
    /// `lease` ago.
    pub fn leased(&self, now: Timestamp) -> bool {
        match &self.state {
            ModeState::Captain(captaincy) => 1 + captaincy.supporters(self.timing.lease, now) >= self.majority(),
            _ => false,
        }
    }

    pub fn mode(&self) -> Mode {
        self.state.mode()
    }

    /// A teammate's data as its packet carried it, `heard_at` when the packet arrived.
    /// `eligible`: the sender is unpenalised.
    pub fn hear(&mut self, from: u8, data: Option<CaptainData>, eligible: bool, heard_at: Timestamp) {
        if from == self.me || !self.members.contains(&from) {
            return; // not a member of the configured team
        }
        let entry = self.peers.entry(from).or_insert(Peer { heard_at, eligible, data: None });
        entry.heard_at = entry.heard_at.max(heard_at);
        entry.eligible = eligible;
        let Some(data) = data else { return };
        // Per sender, (term, epoch) only grows: an older packet is a stale duplicate or reorder.
        if entry.data.is_some_and(|old| (data.term, data.epoch) < (old.term, old.epoch)) {
            return;
        }
        entry.data = Some(data);
        self.process(from, data, heard_at);
    }

    fn process(&mut self, from: u8, data: CaptainData, now: Timestamp) {
        if data.term < self.term {
            return; // a stale order or vote
        }
        if data.term > self.term {
            if is_plan_of(&data, from) {
                self.adopt_term(data.term);
            } else if self.mode() == Mode::Captain && self.leased(now) && self.preferred(now) == Some(self.me) {
                // A robot stuck in a higher term (it lost us for a while): re-elect above it.
                self.stand(data.term, now);
                return;
            } else if self.promised_to_other(from, now) {
                return; // a living captain holds our promise
            } else {
                self.adopt_term(data.term);
            }
        }
        // Same term from here on.
        if data.captain == from && data.epoch >= 1 {
            // A plan, or a captain's heartbeat without orders. Its sender has a majority of
            // this term, so no other robot can win it: follow it.
            if self.mode() == Mode::Captain {
                return; // two captains in one term cannot happen (majorities overlap)
            }
            self.state = ModeState::Follower { released: false };
            self.vote = Some(from);
            self.promise_to(from, now.plus(self.timing.follower_timeout));
            self.epoch = self.epoch.max(data.epoch);
            if has_orders(&data) && self.plan.map_or(true, |p| (p.data.term, p.data.epoch) < (data.term, data.epoch)) {
                self.plan = Some(ReceivedPlan { data, received_at: now });
            }
        } else if data.captain == from && data.epoch == 0 {
            // A candidacy.
            let open = self.mode() == Mode::Follower
                && self.vote.is_none()
                && self.term > self.vote_floor
                && !self.quiet(now)
                && !self.promised_to_other(from, now)
                && self.preferred(now) == Some(from);
            if open {
                self.vote = Some(from);
                self.state = ModeState::Follower { released: false };
                self.epoch = 0;
                self.promise_to(from, now.plus(self.timing.follower_timeout));
            }
        } else if data.captain == self.me {
            match &mut self.state {
                ModeState::Candidate(candidacy) if data.epoch == 0 => {
                    candidacy.votes.insert(from);
                }
                ModeState::Captain(captaincy) => captaincy.acknowledged(from, data.epoch),
                _ => {}
            }
        } else if data.captain == NOBODY && self.promise.is_some_and(|(to, _)| to == from) {
            self.promise = None; // our captain stepped down
        }
    }

    fn adopt_term(&mut self, term: u32) {
        if term <= self.term {
            return;
        }
        self.term = term;
        self.vote = None;
        self.state = ModeState::Follower { released: false };
        self.epoch = 0;
    }

    /// Stand as candidate in a term above `above` (and above everything this robot knows).
    fn stand(&mut self, above: u32, now: Timestamp) {
        let term = self.term.max(above).max(self.vote_floor).saturating_add(1);
        self.adopt_term(term);
        self.state = ModeState::Candidate(Candidacy::new(now));
        self.vote = Some(self.me);
        self.promise = None;
    }

    fn step_down(&mut self) {
        self.state = ModeState::Follower { released: true };
        self.epoch = self.epoch.saturating_add(1);
    }

    /// Timers: call at every tick (and after hearing).
    pub fn update(&mut self, now: Timestamp) {
        if self.quiet(now) {
            // Terms heard while listening after a (re)start are closed to this robot's vote.
            self.vote_floor = self.vote_floor.max(self.term);
            let seen = self.peers.values().filter_map(|p| p.data.map(|d| d.term)).max().unwrap_or(0);
            self.vote_floor = self.vote_floor.max(seen);
        }
        if self.promise.is_some_and(|(_, until)| now >= until) {
            self.promise = None;
        }
        let preferred = self.preferred(now);
        match &self.state {
            // A follower with no living captain that is itself preferred stands.
            ModeState::Follower { .. } => {
                if self.promise.is_none() && !self.quiet(now) && preferred == Some(self.me) {
                    self.stand(self.term, now);
                }
            }
            ModeState::Candidate(candidacy) => {
                if !self.eligible || preferred != Some(self.me) {
                    self.state = ModeState::Follower { released: true };
                } else if 1 + candidacy.votes.len() >= self.majority() {
                    self.state = ModeState::Captain(Captaincy::elected(candidacy));
                    self.epoch = 0;
                } else if now.since(candidacy.since) >= self.timing.election_timeout {
                    self.stand(self.term, now);
                }
            }
            ModeState::Captain(_) => self.update_captain(preferred, now),
        }
    }

    fn update_captain(&mut self, preferred: Option<u8>, now: Timestamp) {
        let leased = self.leased(now);
        let (me, timing) = (self.me, self.timing);
        let ModeState::Captain(captaincy) = &mut self.state else { return };
        // Takeover by a lower-numbered robot, once it has been alive for the takeover delay.
        let handover = captaincy.watch_rival(preferred.filter(|p| *p != me), now, timing.takeover_delay);
        let lapsed_long = captaincy.watch_lease(leased, now, timing.follower_timeout);
        if !self.eligible || handover || lapsed_long {
            self.step_down();
        } else if self.epoch == u16::MAX {
            self.stand(self.term, now); // epochs of this term used up: a new term
        }
    }

    /// The captain issues its next epoch now: a heartbeat has passed since its last one (or it
    /// has just been elected).
    pub fn due(&self, now: Timestamp) -> bool {
        match &self.state {
            ModeState::Captain(captaincy) => captaincy.due(self.timing.heartbeat, now),
            _ => false,
        }
    }

    /// Issues the next epoch. With the lease it carries `roles` (orders); without it, it is a
    /// heartbeat without orders, which the followers acknowledge and so renew the lease.
    /// Returns the orders when there are any.
    pub fn issue(&mut self, roles: [Option<RoleId>; MAX_ROBOTS], now: Timestamp) -> Option<CaptainData> {
        if self.epoch == u16::MAX {
            return None;
        }
        let leased = self.leased(now);
        let ModeState::Captain(captaincy) = &mut self.state else { return None };
        self.epoch += 1;
        captaincy.issued(self.epoch, now, &self.timing);
        if !leased {
            return None;
        }
        let data = CaptainData { term: self.term, epoch: self.epoch, captain: self.me, roles };
        self.plan = Some(ReceivedPlan { data, received_at: now });
        Some(data)
    }

    /// What this robot's packets carry now.
    pub fn outgoing(&self, now: Timestamp) -> CaptainData {
        let none = [None; MAX_ROBOTS];
        let base = CaptainData { term: self.term, epoch: self.epoch, captain: NOBODY, roles: none };
        match self.state {
            ModeState::Captain(_) => match self.plan {
                Some(plan) if self.leased(now) && plan.data.term == self.term && plan.data.epoch == self.epoch => {
                    plan.data
                }
                _ => CaptainData { captain: self.me, ..base },
            },
            ModeState::Candidate(_) => CaptainData { epoch: 0, captain: self.me, ..base },
            ModeState::Follower { released: true } => CaptainData { captain: NOBODY, ..base },
            ModeState::Follower { released: false } => CaptainData { captain: self.vote.unwrap_or(NOBODY), ..base },
        }
    }

    /// The newest plan this robot has (received, or issued as captain).
    pub fn plan(&self) -> Option<ReceivedPlan> {
        self.plan
    }

    pub fn status(&self, now: Timestamp) -> ElectionStatus {
        let captain = match self.state {
            ModeState::Captain(_) => Some(self.me),
            ModeState::Candidate(_) | ModeState::Follower { released: true } => None,
            ModeState::Follower { released: false } => {
                self.vote.filter(|v| self.plan.is_some_and(|p| p.data.term == self.term && p.data.captain == *v))
            }
        };
        ElectionStatus { term: self.term, mode: self.mode(), issuing: self.leased(now), captain, epoch: self.epoch }
    }
}
