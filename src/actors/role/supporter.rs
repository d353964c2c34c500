//! Supporter (R-ROLE-3, seed §4.3, fig. 4.18): go straight to the ball, then stand in front of
//! the striker and shield the ball (SupportFront); it stays there until the strategy says
//! otherwise or it falls.

use super::machine::{RoleTable, Situation};
use super::params::RoleParams;
use super::plan::BehaviorPlan;
use crate::vocabulary::ids::RoleId;
use crate::vocabulary::status::{Report, Status};

/// The supporter's transitions (fig. 4.18). Fallen → StandUp → FindBall is the machine's.
pub struct SupporterTable;

impl RoleTable for SupporterTable {
    fn id(&self) -> RoleId {
        RoleId::Supporter
    }

    fn first(&mut self, _: &Situation, _: &RoleParams) -> BehaviorPlan {
        BehaviorPlan::FindBall
    }

    fn next(
        &mut self,
        ended: BehaviorPlan,
        report: Report,
        situation: &Situation,
        params: &RoleParams,
    ) -> BehaviorPlan {
        use BehaviorPlan as P;
        match (ended, report.status) {
            (P::FindBall | P::SearchBall, Status::Success) => go_to_ball(situation, params),
            (P::FindBall, _) => P::SearchBall,
            (P::SearchBall, _) => P::FindBall,
            (P::GoToPosition { .. }, Status::Success) => P::SupportFront,
            (P::GoToPosition { .. }, _) => P::FindBall,
            // It stays in front of the striker (fig. 4.18) ...
            (P::SupportFront, Status::Success) => P::SupportFront,
            // ... unless it lost the ball.
            (P::SupportFront, _) => P::FindBall,
            (_, _) => P::FindBall,
        }
    }
}

/// "Go to ball" the 2008 way: straight to the ball's field position when it is far and known
/// (no near-ball id on the way, so the strategy does not take the supporter for the striker,
/// R-STR-5); near, or with no field position (no localisation), SupportFront positions itself.
pub fn go_to_ball(situation: &Situation, params: &RoleParams) -> BehaviorPlan {
    match (situation.ball, situation.own_pose) {
        (Some(ball), Some(pose)) if pose.position.distance(ball) > params.supporter_go_to_ball_min_m => {
            BehaviorPlan::GoToPosition { target: ball, heading: None }
        }
        _ => BehaviorPlan::SupportFront,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::role::test_support::{params, situation};
    use crate::vocabulary::status::Detail;
    use crate::world::{FieldPosition, Pose};
    use BehaviorPlan as P;

    #[test]
    fn the_cycle_of_figure_4_18() {
        let ok = Report::new(Status::Success);
        let lost = Report::with(Status::Failure, Detail::BallLost);
        let mut far = situation(None);
        far.own_pose = Some(Pose::new(-2.0, 0.0, 0.0));
        far.ball = Some(FieldPosition::new(1.0, 0.5));
        let next = |ended, report| SupporterTable.next(ended, report, &far, &params());
        let to_ball = P::GoToPosition { target: FieldPosition::new(1.0, 0.5), heading: None };
        assert_eq!(SupporterTable.first(&far, &params()), P::FindBall);
        assert_eq!(next(P::FindBall, ok), to_ball);
        assert_eq!(next(P::FindBall, lost), P::SearchBall);
        assert_eq!(next(P::SearchBall, ok), to_ball);
        assert_eq!(next(P::SearchBall, lost), P::FindBall);
        assert_eq!(next(to_ball, ok), P::SupportFront);
        assert_eq!(next(to_ball, lost), P::FindBall);
        assert_eq!(next(P::SupportFront, ok), P::SupportFront);
        assert_eq!(next(P::SupportFront, lost), P::FindBall);
    }

    #[test]
    fn near_the_ball_or_without_localisation_it_goes_to_support_front_at_once() {
        let mut near = situation(None);
        near.own_pose = Some(Pose::new(0.9, 0.3, 0.0));
        near.ball = Some(FieldPosition::new(1.0, 0.5));
        assert_eq!(go_to_ball(&near, &params()), P::SupportFront);
        let mut lost = situation(None);
        lost.ball = Some(FieldPosition::new(1.0, 0.5));
        assert_eq!(go_to_ball(&lost, &params()), P::SupportFront);
    }
}
