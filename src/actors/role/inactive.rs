//! Inactive: no part in play — stand still (INITIAL, SET, FINISHED, penalised). A robot that
//! is down stands up first (the machine), then stands.

use super::machine::{RoleTable, Situation};
use super::params::RoleParams;
use super::plan::BehaviorPlan;
use crate::vocabulary::ids::RoleId;
use crate::vocabulary::status::Report;

/// Stand, whatever happens (Fallen → StandUp → Stand is the machine's).
pub struct StandStillTable {
    pub role: RoleId,
}

impl RoleTable for StandStillTable {
    fn id(&self) -> RoleId {
        self.role
    }
    fn first(&mut self, _: &Situation, _: &RoleParams) -> BehaviorPlan {
        BehaviorPlan::Stand
    }
    fn next(&mut self, _: BehaviorPlan, _: Report, _: &Situation, _: &RoleParams) -> BehaviorPlan {
        BehaviorPlan::Stand
    }
}

/// The Inactive role's table.
pub fn inactive() -> StandStillTable {
    StandStillTable { role: RoleId::Inactive }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::role::test_support::{params, situation};
    use crate::vocabulary::status::Status;

    #[test]
    fn inactive_only_stands() {
        let mut table = inactive();
        assert_eq!(table.first(&situation(None), &params()), BehaviorPlan::Stand);
        for status in [Status::Success, Status::Failure] {
            let next = table.next(BehaviorPlan::Stand, Report::new(status), &situation(None), &params());
            assert_eq!(next, BehaviorPlan::Stand);
        }
    }
}
