//! What a robot is in the election, with what only that mode keeps: a candidate its votes, a
//! captain its lease clock (the epochs it issued and who acknowledged which), its rival and
//! how long its lease has lapsed. Leaving a mode drops its state, so nothing of an old
//! candidacy or captaincy can be read by mistake later.

use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::time::Duration;

use super::timing::ElectionTiming;
use crate::clock::Timestamp;

/// What the robot is in the election (the summary viewers, logs and tests see).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Follower,
    Candidate,
    Captain,
}

/// The mode with its state.
#[derive(Debug, Clone)]
pub(super) enum ModeState {
    /// `released`: stepped down (or gave up a candidacy) in this term: announces nobody.
    Follower {
        released: bool,
    },
    Candidate(Candidacy),
    Captain(Captaincy),
}

impl ModeState {
    pub(super) fn mode(&self) -> Mode {
        match self {
            ModeState::Follower { .. } => Mode::Follower,
            ModeState::Candidate(_) => Mode::Candidate,
            ModeState::Captain(_) => Mode::Captain,
        }
    }
}

/// A candidacy: since when, and who voted for it.
#[derive(Debug, Clone)]
pub(super) struct Candidacy {
    pub(super) since: Timestamp,
    pub(super) votes: BTreeSet<u8>,
}

impl Candidacy {
    pub(super) fn new(now: Timestamp) -> Self {
        Candidacy { since: now, votes: BTreeSet::new() }
    }
}

/// A captaincy.
#[derive(Debug, Clone)]
pub(super) struct Captaincy {
    /// Epochs of the current term this robot issued, with when (the lease clock). The
    /// candidacy counts as epoch 0.
    issued: VecDeque<(u16, Timestamp)>,
    /// The newest epoch each follower acknowledged (a vote acknowledges epoch 0).
    acks: BTreeMap<u8, u16>,
    lease_lapsed_since: Option<Timestamp>,
    /// A preferred robot other than this one, and since when it has been so.
    rival_since: Option<(u8, Timestamp)>,
}

impl Captaincy {
    /// Won: the votes acknowledge the candidacy, which the lease counts from.
    pub(super) fn elected(candidacy: &Candidacy) -> Self {
        Captaincy {
            issued: VecDeque::from([(0, candidacy.since)]),
            acks: candidacy.votes.iter().map(|voter| (*voter, 0)).collect(),
            lease_lapsed_since: None,
            rival_since: None,
        }
    }

    /// Followers that acknowledged an epoch issued less than `lease` before `now`.
    pub(super) fn supporters(&self, lease: Duration, now: Timestamp) -> usize {
        let fresh = |epoch: u16| self.issued.iter().any(|(e, at)| *e == epoch && now.since(*at) < lease && *at <= now);
        self.acks.values().filter(|epoch| fresh(**epoch)).count()
    }

    pub(super) fn acknowledged(&mut self, follower: u8, epoch: u16) {
        let ack = self.acks.entry(follower).or_insert(epoch);
        *ack = (*ack).max(epoch);
    }

    /// A heartbeat has passed since the last epoch (or only the candidacy was issued).
    pub(super) fn due(&self, heartbeat: Duration, now: Timestamp) -> bool {
        self.issued.back().map_or(true, |(epoch, at)| *epoch == 0 || now.since(*at) >= heartbeat)
    }

    /// Records an issued epoch, keeping as many as a lease can span.
    pub(super) fn issued(&mut self, epoch: u16, now: Timestamp, timing: &ElectionTiming) {
        self.issued.push_back((epoch, now));
        let keep = (timing.lease.as_secs_f64() / timing.heartbeat.as_secs_f64().max(1e-3)) as usize + 4;
        while self.issued.len() > keep.max(4) {
            self.issued.pop_front();
        }
    }

    /// Tracks the preferred other robot; true once it has been preferred for `takeover_delay`.
    pub(super) fn watch_rival(&mut self, rival: Option<u8>, now: Timestamp, takeover_delay: Duration) -> bool {
        match rival {
            Some(rival) => match self.rival_since {
                Some((known, _)) if known == rival => {}
                _ => self.rival_since = Some((rival, now)),
            },
            None => self.rival_since = None,
        }
        self.rival_since.is_some_and(|(_, since)| now.since(since) >= takeover_delay)
    }

    /// Tracks the lease; true once it has lapsed for `follower_timeout`.
    pub(super) fn watch_lease(&mut self, leased: bool, now: Timestamp, follower_timeout: Duration) -> bool {
        if leased {
            self.lease_lapsed_since = None;
        } else if self.lease_lapsed_since.is_none() {
            self.lease_lapsed_since = Some(now);
        }
        self.lease_lapsed_since.is_some_and(|since| now.since(since) >= follower_timeout)
    }
}
