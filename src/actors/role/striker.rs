//! Striker (R-ROLE-1, seed §4.1, fig. 4.1): get to the ball as fast as possible, bring it near
//! the opponent goal and score.

use super::machine::{RoleTable, Situation};
use super::params::RoleParams;
use super::plan::BehaviorPlan;
use crate::vocabulary::ids::RoleId;
use crate::vocabulary::status::{Detail, Report, Status};

/// The striker's transitions (fig. 4.1). Fallen → StandUp → FindBall is the machine's.
pub struct StrikerTable;

impl RoleTable for StrikerTable {
    fn id(&self) -> RoleId {
        RoleId::Striker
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
        use Status::{Failure, Success};
        match (ended, report.status, report.detail) {
            // Look for the ball from where the robot stands; walk to where it is likely.
            (P::FindBall, Success, _) => P::ApproachBall,
            (P::FindBall, _, _) => P::SearchBall,
            (P::SearchBall, Success, _) => P::ApproachBall,
            (P::SearchBall, _, _) => P::FindBall,
            // Behind the ball, facing the goal: dribble nearer or shoot.
            (P::ApproachBall, Success, _) => dribble_or_kick(situation, params),
            (P::ApproachBall, _, _) => P::FindBall,
            (P::Dribble { .. }, Success, _) => P::Kick,
            // The ball got away but is still in view: approach it again.
            (P::Dribble { .. } | P::Kick, Failure, Detail::BallTooFar) => P::ApproachBall,
            (P::Dribble { .. }, _, _) => P::FindBall,
            (P::Kick, _, _) => P::FindBall,
            // Not a striker behavior (left over from another role): start the cycle.
            (_, _, _) => P::FindBall,
        }
    }
}

/// Dribble to the shot distance when the goal is (clearly) farther; shoot otherwise, and when
/// the goal distance is unknown (R-BEH-5).
pub fn dribble_or_kick(situation: &Situation, params: &RoleParams) -> BehaviorPlan {
    match situation.goal_distance_m {
        Some(distance) if distance > params.shot_distance_m + params.dribble_margin_m => {
            BehaviorPlan::Dribble { shot_distance_m: params.shot_distance_m }
        }
        _ => BehaviorPlan::Kick,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::role::test_support::{params, situation};
    use BehaviorPlan as P;

    fn next(ended: BehaviorPlan, report: Report, goal: Option<f64>) -> BehaviorPlan {
        StrikerTable.next(ended, report, &situation(goal), &params())
    }

    #[test]
    fn the_cycle_of_figure_4_1() {
        let ok = Report::new(Status::Success);
        let failed = Report::with(Status::Failure, Detail::BallLost);
        assert_eq!(StrikerTable.first(&situation(None), &params()), P::FindBall);
        assert_eq!(next(P::FindBall, ok, None), P::ApproachBall);
        assert_eq!(next(P::FindBall, failed, None), P::SearchBall);
        assert_eq!(next(P::SearchBall, ok, None), P::ApproachBall);
        assert_eq!(next(P::SearchBall, failed, None), P::FindBall);
        assert_eq!(next(P::ApproachBall, failed, None), P::FindBall);
        assert_eq!(next(P::Dribble { shot_distance_m: 1.5 }, ok, None), P::Kick);
        assert_eq!(next(P::Dribble { shot_distance_m: 1.5 }, failed, None), P::FindBall);
        assert_eq!(next(P::Kick, ok, None), P::FindBall);
        assert_eq!(next(P::Kick, failed, None), P::FindBall);
        assert_eq!(next(P::Kick, Report::with(Status::Failure, Detail::BallTooFar), None), P::ApproachBall);
    }

    #[test]
    fn far_from_goal_it_dribbles_to_the_shot_distance_near_it_shoots() {
        let ok = Report::new(Status::Success);
        let shot = params().shot_distance_m;
        assert_eq!(next(P::ApproachBall, ok, Some(shot + 2.0)), P::Dribble { shot_distance_m: shot });
        assert_eq!(next(P::ApproachBall, ok, Some(shot)), P::Kick);
        // Just outside the shot distance (within the margin) it shoots rather than dribble.
        assert_eq!(next(P::ApproachBall, ok, Some(shot + params().dribble_margin_m * 0.5)), P::Kick);
        assert_eq!(next(P::ApproachBall, ok, None), P::Kick);
    }

    #[test]
    fn a_behavior_of_another_role_restarts_the_cycle() {
        assert_eq!(next(P::SupportSide, Report::new(Status::Success), None), P::FindBall);
        assert_eq!(next(P::Stand, Report::new(Status::Failure), None), P::FindBall);
    }
}
