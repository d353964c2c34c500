//! Chaser (baseline `naive`): chase the ball and kick it towards the goal; no roles exchange,
//! no teammates.

use super::machine::{RoleTable, Situation};
use super::params::RoleParams;
use super::plan::BehaviorPlan;
use crate::vocabulary::ids::RoleId;
use crate::vocabulary::status::{Report, Status};

pub struct ChaserTable;

impl RoleTable for ChaserTable {
    fn id(&self) -> RoleId {
        RoleId::Chaser
    }

    fn first(&mut self, _: &Situation, _: &RoleParams) -> BehaviorPlan {
        BehaviorPlan::ChaseBall
    }

    fn next(&mut self, ended: BehaviorPlan, report: Report, _: &Situation, _: &RoleParams) -> BehaviorPlan {
        use BehaviorPlan as P;
        match (ended, report.status) {
            (P::ChaseBall, Status::Success) => P::ChaseBall,
            (P::ChaseBall, _) => P::FindBall,
            (P::FindBall | P::SearchBall, Status::Success) => P::ChaseBall,
            (P::FindBall, _) => P::SearchBall,
            (P::SearchBall, _) => P::FindBall,
            (_, _) => P::ChaseBall,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::role::test_support::{params, situation};
    use BehaviorPlan as P;

    #[test]
    fn chases_finds_and_searches() {
        let next = |ended, status| ChaserTable.next(ended, Report::new(status), &situation(None), &params());
        assert_eq!(ChaserTable.first(&situation(None), &params()), P::ChaseBall);
        assert_eq!(next(P::ChaseBall, Status::Success), P::ChaseBall);
        assert_eq!(next(P::ChaseBall, Status::Failure), P::FindBall);
        assert_eq!(next(P::FindBall, Status::Success), P::ChaseBall);
        assert_eq!(next(P::FindBall, Status::Failure), P::SearchBall);
        assert_eq!(next(P::SearchBall, Status::Success), P::ChaseBall);
        assert_eq!(next(P::SearchBall, Status::Failure), P::FindBall);
    }
}
