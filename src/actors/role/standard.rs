//! The real behavior library: plans become the behaviors of `crate::actors::behavior`.

use super::plan::{BehaviorLibrary, BehaviorPlan, Library};
use crate::actors::behavior::{
    ApproachBall, ChaseBall, DefendGoal, Dribble, FindBall, GoToPosition, HoldSpot, Kick, SearchBall, StandAndWatch,
    StandUp, SupportFront, SupportSide,
};
use crate::actors::levels::Behavior;
use crate::actors::scenario::Scenario;

/// Builds the behaviors of the scenario library.
#[derive(Debug, Clone, Copy, Default)]
pub struct StandardBehaviors;

impl StandardBehaviors {
    pub fn library() -> Library {
        std::sync::Arc::new(StandardBehaviors)
    }
}

impl BehaviorLibrary for StandardBehaviors {
    fn build(&self, plan: BehaviorPlan) -> Box<dyn Scenario<Behavior>> {
        match plan {
            BehaviorPlan::FindBall => Box::new(FindBall::new()),
            BehaviorPlan::SearchBall => Box::new(SearchBall::new()),
            BehaviorPlan::StandUp => Box::new(StandUp::new()),
            BehaviorPlan::ApproachBall => Box::new(ApproachBall::new()),
            BehaviorPlan::Dribble { shot_distance_m } => Box::new(Dribble::new(shot_distance_m)),
            BehaviorPlan::Kick => Box::new(Kick::new()),
            BehaviorPlan::SupportSide => Box::new(SupportSide::new()),
            BehaviorPlan::SupportFront => Box::new(SupportFront::new()),
            BehaviorPlan::GoToPosition { target, heading } => Box::new(GoToPosition::new(target, heading)),
            BehaviorPlan::DefendGoal => Box::new(DefendGoal::new()),
            BehaviorPlan::Stand => Box::new(StandAndWatch::new()),
            BehaviorPlan::ChaseBall => Box::new(ChaseBall::new()),
            BehaviorPlan::HoldSpot { spot } => Box::new(HoldSpot::new(spot)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vocabulary::ids::BehaviorId;
    use crate::world::FieldPosition;

    #[test]
    fn every_plan_builds_a_behavior_that_shows_an_id_of_that_plan() {
        let spot = FieldPosition::new(-1.0, 0.5);
        let plans = [
            BehaviorPlan::FindBall,
            BehaviorPlan::SearchBall,
            BehaviorPlan::StandUp,
            BehaviorPlan::ApproachBall,
            BehaviorPlan::Dribble { shot_distance_m: 1.5 },
            BehaviorPlan::Kick,
            BehaviorPlan::SupportSide,
            BehaviorPlan::SupportFront,
            BehaviorPlan::GoToPosition { target: spot, heading: Some(0.0) },
            BehaviorPlan::DefendGoal,
            BehaviorPlan::Stand,
            BehaviorPlan::ChaseBall,
            BehaviorPlan::HoldSpot { spot },
        ];
        for plan in plans {
            let id: BehaviorId = StandardBehaviors.build(plan).id();
            assert!(plan.shows(id), "{plan:?} shows {id:?}");
        }
    }
}
