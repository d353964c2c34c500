//! Wing (R-ROLE-2, seed §4.2, fig. 4.14): support the striker from the side, ready to take over
//! the attack. It takes over only when the strategy switches it to Striker; the side (left or
//! right) is negotiated by the SupportSide behavior through its ids (R-BEH-7).

use super::machine::{RoleTable, Situation};
use super::params::RoleParams;
use super::plan::BehaviorPlan;
use crate::vocabulary::ids::RoleId;
use crate::vocabulary::status::{Report, Status};

/// The wing's transitions (fig. 4.14). Fallen → StandUp → FindBall is the machine's.
pub struct WingTable;

impl RoleTable for WingTable {
    fn id(&self) -> RoleId {
        RoleId::Wing
    }

    fn first(&mut self, _: &Situation, _: &RoleParams) -> BehaviorPlan {
        BehaviorPlan::FindBall
    }

    fn next(&mut self, ended: BehaviorPlan, report: Report, _: &Situation, _: &RoleParams) -> BehaviorPlan {
        use BehaviorPlan as P;
        match (ended, report.status) {
            (P::FindBall, Status::Success) => P::SupportSide,
            (P::FindBall, _) => P::SearchBall,
            (P::SearchBall, Status::Success) => P::SupportSide,
            (P::SearchBall, _) => P::FindBall,
            // Position reached and left again (ball moved): keep supporting.
            (P::SupportSide, Status::Success) => P::SupportSide,
            // Ball lost from view.
            (P::SupportSide, _) => P::FindBall,
            (_, _) => P::FindBall,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::role::test_support::{params, situation};
    use crate::vocabulary::status::Detail;
    use BehaviorPlan as P;

    fn next(ended: BehaviorPlan, report: Report) -> BehaviorPlan {
        WingTable.next(ended, report, &situation(None), &params())
    }

    #[test]
    fn the_cycle_of_figure_4_14() {
        let ok = Report::new(Status::Success);
        let lost = Report::with(Status::Failure, Detail::BallLost);
        assert_eq!(WingTable.first(&situation(None), &params()), P::FindBall);
        assert_eq!(next(P::FindBall, ok), P::SupportSide);
        assert_eq!(next(P::FindBall, lost), P::SearchBall);
        assert_eq!(next(P::SearchBall, ok), P::SupportSide);
        assert_eq!(next(P::SearchBall, lost), P::FindBall);
        assert_eq!(next(P::SupportSide, ok), P::SupportSide);
        assert_eq!(next(P::SupportSide, lost), P::FindBall);
    }

    #[test]
    fn a_wing_never_attacks_by_itself() {
        // Whatever ends, the wing never starts ApproachBall, Dribble or Kick.
        for ended in [P::FindBall, P::SearchBall, P::SupportSide, P::Kick, P::ApproachBall] {
            for status in [Status::Success, Status::Failure] {
                let plan = next(ended, Report::new(status));
                assert!(
                    matches!(plan, P::FindBall | P::SearchBall | P::SupportSide),
                    "{ended:?} {status:?} → {plan:?}"
                );
            }
        }
    }
}
