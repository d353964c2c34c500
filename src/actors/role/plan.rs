//! The states of the role state machines: the behaviors a role can ask for, and the capability
//! that builds them.
//!
//! A role decides with [`BehaviorPlan`]s (plain data, so its decision table is a pure function
//! that tests can call without actors); a [`BehaviorLibrary`] turns a plan into the behavior
//! scenario. [`super::standard::StandardBehaviors`] builds the real behaviors of
//! `crate::actors::behavior`; tests may build scripted ones.

use std::sync::Arc;

use crate::actors::levels::Behavior;
use crate::actors::scenario::Scenario;
use crate::vocabulary::ids::BehaviorId;
use crate::world::FieldPosition;

/// A behavior a role wants running, with its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BehaviorPlan {
    FindBall,
    SearchBall,
    StandUp,
    ApproachBall,
    Dribble { shot_distance_m: f64 },
    Kick,
    SupportSide,
    SupportFront,
    GoToPosition { target: FieldPosition, heading: Option<f64> },
    DefendGoal,
    Stand,
    ChaseBall,
    HoldSpot { spot: FieldPosition },
}

impl BehaviorPlan {
    /// Whether a behavior showing `id` on the identification path is (a run of) this plan.
    /// Transparent behaviors show their internal state (R-ARCH-2): ApproachBall shows "go to
    /// ball" / "go behind ball", SupportSide its side negotiation, Dribble its sub-scenarios.
    /// The role uses this to ignore late statuses of behaviors it has already switched away from.
    pub fn shows(&self, id: BehaviorId) -> bool {
        use BehaviorId as B;
        match self {
            BehaviorPlan::FindBall => id == B::FindBall,
            // SearchBall walks with GoToPosition and may show it.
            BehaviorPlan::SearchBall => matches!(id, B::SearchBall | B::GoToPosition),
            BehaviorPlan::StandUp => id == B::StandUp,
            BehaviorPlan::ApproachBall => matches!(id, B::GoToBall | B::GoBehindBall),
            BehaviorPlan::Dribble { .. } => matches!(id, B::Dribble | B::OrthoDribble),
            BehaviorPlan::Kick => id == B::Kick,
            BehaviorPlan::SupportSide => matches!(id, B::SupportLr | B::SupportLeft | B::SupportRight),
            BehaviorPlan::SupportFront => id == B::SupportFront,
            BehaviorPlan::GoToPosition { .. } => id == B::GoToPosition,
            BehaviorPlan::DefendGoal => id == B::DefendGoal,
            BehaviorPlan::Stand => id == B::Stand,
            // The baselines may show the kick they end with.
            BehaviorPlan::ChaseBall => matches!(id, B::ChaseBall | B::Kick),
            BehaviorPlan::HoldSpot { .. } => matches!(id, B::HoldSpot | B::Kick),
        }
    }

    /// Same behavior, parameters aside (a switch between two of these keeps the running one).
    pub fn same_kind(&self, other: &BehaviorPlan) -> bool {
        std::mem::discriminant(self) == std::mem::discriminant(other)
    }
}

/// Builds behavior scenarios from plans: the real library, or a scripted one in tests.
pub trait BehaviorLibrary: Send + Sync {
    fn build(&self, plan: BehaviorPlan) -> Box<dyn Scenario<Behavior>>;
}

/// How roles and strategies hold their library.
pub type Library = Arc<dyn BehaviorLibrary>;
