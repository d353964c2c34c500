//! Defender (baseline `static`): hold a defensive spot (by robot number, `role.defender_spots`)
//! and kick when the ball comes close (inside HoldSpot).

use super::machine::{RoleTable, Situation};
use super::params::{by_robot_number, RoleParams};
use super::plan::BehaviorPlan;
use crate::vocabulary::ids::RoleId;
use crate::vocabulary::status::{Report, Status};

pub struct DefenderTable;

impl RoleTable for DefenderTable {
    fn id(&self) -> RoleId {
        RoleId::Defender
    }

    fn first(&mut self, situation: &Situation, params: &RoleParams) -> BehaviorPlan {
        BehaviorPlan::HoldSpot { spot: by_robot_number(&params.defender_spots, situation.me.number) }
    }

    fn next(
        &mut self,
        ended: BehaviorPlan,
        report: Report,
        situation: &Situation,
        params: &RoleParams,
    ) -> BehaviorPlan {
        match (ended, report.status) {
            // Failed (ball out of view): look for it once, then back to the spot either way.
            (BehaviorPlan::HoldSpot { .. }, Status::Failure) => BehaviorPlan::FindBall,
            (_, _) => self.first(situation, params),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::role::test_support::{params, situation};

    #[test]
    fn holds_its_numbered_spot() {
        let mut s = situation(None);
        s.me.number = 3;
        let spot = BehaviorPlan::HoldSpot { spot: params().defender_spots[2] };
        assert_eq!(DefenderTable.first(&s, &params()), spot);
        assert_eq!(DefenderTable.next(spot, Report::new(Status::Success), &s, &params()), spot);
        assert_eq!(DefenderTable.next(spot, Report::new(Status::Failure), &s, &params()), BehaviorPlan::FindBall);
        assert_eq!(DefenderTable.next(BehaviorPlan::FindBall, Report::new(Status::Failure), &s, &params()), spot);
    }
}
