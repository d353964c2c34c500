//! The follower's side of captain mode (R-EXT-1): a player takes the captain's plan while it is
//! fresh, and falls back to the distributed strategy (the trees of R-STR-6/7) when it hears no
//! fresh plan.
//!
//! | plan | age | the plan names a role for me | decision |
//! |---|---|---|---|
//! | none | — | — | distributed |
//! | some | ≥ `plan_freshness_s` | — | distributed |
//! | some | fresh | no | distributed |
//! | some | fresh | yes | the captain's role |
//!
//! The rules that come before any tree stay with the strategy: R-STR-4 (a robot that is down
//! keeps its role), R-STR-8 (the keeper), the game gate (only PLAYING reads the plan).

use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::clock::Timestamp;
use crate::net::packet::{CaptainData, MAX_ROBOTS};
use crate::vocabulary::ids::RoleId;

/// A captain's plan as this robot holds it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CaptainPlan {
    pub term: u32,
    pub epoch: u16,
    pub captain: u8,
    pub roles: [Option<RoleId>; MAX_ROBOTS],
    /// When it arrived (or was issued, on the captain).
    pub received_at: Timestamp,
}

impl CaptainPlan {
    pub fn from_data(data: &CaptainData, received_at: Timestamp) -> Self {
        CaptainPlan { term: data.term, epoch: data.epoch, captain: data.captain, roles: data.roles, received_at }
    }

    pub fn age(&self, now: Timestamp) -> Duration {
        now.since(self.received_at)
    }

    pub fn is_fresh(&self, now: Timestamp, freshness: Duration) -> bool {
        self.age(now) < freshness
    }

    /// The role the plan gives robot `number`.
    pub fn role_of(&self, number: u8) -> Option<RoleId> {
        usize::from(number).checked_sub(1).and_then(|i| self.roles.get(i)).copied().flatten()
    }
}

/// Where a follower's role comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Decision {
    /// The captain's order.
    Captain(RoleId),
    /// No fresh order for this robot: the distributed tree decides.
    Distributed,
}

/// The decision table of this file.
pub fn decide(plan: Option<&CaptainPlan>, me: u8, now: Timestamp, freshness: Duration) -> Decision {
    match plan {
        Some(plan) if plan.is_fresh(now, freshness) => match plan.role_of(me) {
            Some(role) => Decision::Captain(role),
            None => Decision::Distributed,
        },
        _ => Decision::Distributed,
    }
}

/// The plan as the captain actor publishes it and the strategy reads it (scenarios are
/// `Send`, hence the `Arc<Mutex<_>>`; on one arbiter the lock is never contended).
#[derive(Debug, Clone)]
pub struct PlanHandle {
    plan: Arc<Mutex<Option<CaptainPlan>>>,
    freshness: Duration,
}

impl PlanHandle {
    pub fn new(freshness: Duration) -> Self {
        PlanHandle { plan: Arc::new(Mutex::new(None)), freshness }
    }

    pub fn freshness(&self) -> Duration {
        self.freshness
    }

    pub fn set(&self, plan: Option<CaptainPlan>) {
        *self.plan.lock().unwrap_or_else(|poisoned| poisoned.into_inner()) = plan;
    }

    /// The newest plan, fresh or not.
    pub fn latest(&self) -> Option<CaptainPlan> {
        *self.plan.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// The decision for robot `me` at `now`.
    pub fn decide(&self, me: u8, now: Timestamp) -> Decision {
        decide(self.latest().as_ref(), me, now, self.freshness)
    }

    /// The captain's role for `me`, or the distributed tree's (`distributed` is only called
    /// when there is no fresh order).
    pub fn role_or(&self, me: u8, now: Timestamp, distributed: impl FnOnce() -> RoleId) -> RoleId {
        match self.decide(me, now) {
            Decision::Captain(role) => role,
            Decision::Distributed => distributed(),
        }
    }
}
