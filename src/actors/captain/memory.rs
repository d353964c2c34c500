//! What the team's plans said so far, for the hysteresis of the captain's assignment (R-ARCH-9):
//! the role the plans gave each robot and since when.
//!
//! Every robot keeps it from the newest plan it holds — its own as captain, or the captain's it
//! follows — so a robot that takes over as captain (failover, R-EXT-1) starts with the roles and
//! ages of its predecessor's plan instead of from nothing. The robots' own role ids lag a plan by
//! a packet or two; this memory does not, so the captain's next plan does not undo its last one
//! because the robots have not shown it yet.
//!
//! | plan (newer than the last one taken in) | robot's entry |
//! |---|---|
//! | gives it the role it has in the memory | unchanged (the age keeps growing) |
//! | gives it another role | that role, since the plan was issued / received |
//! | gives it no role (penalised, benched) | removed |

use std::collections::BTreeMap;
use std::time::Duration;

use super::plan::CaptainPlan;
use crate::clock::Timestamp;
use crate::vocabulary::ids::RoleId;

#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlanMemory {
    roles: BTreeMap<u8, (RoleId, Timestamp)>,
    /// (term, epoch) of the last plan taken in.
    last: Option<(u32, u16)>,
}

impl PlanMemory {
    pub fn new() -> Self {
        Self::default()
    }

    /// Takes in `plan` if it is newer than the last one (the table above).
    pub fn record(&mut self, plan: &CaptainPlan) {
        let stamp = (plan.term, plan.epoch);
        if self.last.is_some_and(|last| last >= stamp) {
            return;
        }
        self.last = Some(stamp);
        for (index, role) in plan.roles.iter().enumerate() {
            let Ok(robot) = u8::try_from(index + 1) else { break };
            match role {
                Some(role) if self.roles.get(&robot).is_some_and(|(known, _)| known == role) => {}
                Some(role) => {
                    self.roles.insert(robot, (*role, plan.received_at));
                }
                None => {
                    self.roles.remove(&robot);
                }
            }
        }
    }

    /// The role the plans give `robot`, and for how long they have given it.
    pub fn planned(&self, robot: u8, now: Timestamp) -> Option<(RoleId, Duration)> {
        self.roles.get(&robot).map(|(role, since)| (*role, now.since(*since)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::net::packet::MAX_ROBOTS;

    fn plan(term: u32, epoch: u16, roles: &[(u8, RoleId)], at_ms: u64) -> CaptainPlan {
        let mut all = [None; MAX_ROBOTS];
        for (robot, role) in roles {
            all[usize::from(*robot) - 1] = Some(*role);
        }
        CaptainPlan { term, epoch, captain: 1, roles: all, received_at: Timestamp::from_millis(at_ms) }
    }

    #[test]
    fn a_role_ages_while_the_plans_keep_it_and_restarts_when_they_change_it() {
        let mut memory = PlanMemory::new();
        memory.record(&plan(1, 1, &[(1, RoleId::Striker), (2, RoleId::Wing)], 1000));
        memory.record(&plan(1, 2, &[(1, RoleId::Striker), (2, RoleId::Striker)], 3000));
        let now = Timestamp::from_millis(4000);
        assert_eq!(memory.planned(1, now), Some((RoleId::Striker, Duration::from_millis(3000))));
        assert_eq!(memory.planned(2, now), Some((RoleId::Striker, Duration::from_millis(1000))));
        assert_eq!(memory.planned(3, now), None);
        // An older plan (a reordered packet) changes nothing; a plan without robot 2 forgets it.
        memory.record(&plan(1, 1, &[(1, RoleId::Wing)], 3500));
        assert_eq!(memory.planned(1, now), Some((RoleId::Striker, Duration::from_millis(3000))));
        memory.record(&plan(2, 1, &[(1, RoleId::Striker)], 3900));
        assert_eq!(memory.planned(2, now), None);
        assert_eq!(memory.planned(1, now), Some((RoleId::Striker, Duration::from_millis(3000))));
    }
}
