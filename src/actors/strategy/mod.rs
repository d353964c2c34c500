//! The Strategy level's scenarios (R-STR-*, seed §3.2.4, §4.4): they assign roles.
//!
//! * [`team_view`]: the team as one robot sees it; whoHasBehavior / whoHasRole (R-STR-2);
//! * [`game_gate`]: what the game state allows (Inactive, KickOffPosition, play);
//! * [`rules`]: the rule pieces and the memory the trees share;
//! * [`striker_two_wings`] (R-STR-6), [`striker_wing_supporter`] (R-STR-7): the decision trees;
//! * [`offensive_defensive`]: the offensive ↔ defensive variant (R-STR-9, seed §3.2.4);
//! * [`time_to_ball`]: the reference opponent (roles by time to reach the ball, after the
//!   published descriptions of B-Human and HULKs; not the thesis);
//! * [`naive`], [`static_defence`]: the baselines (no roles exchange, no teammates);
//! * [`team_strategy`]: the scenario that runs a tree, with the goalkeeper subtree (R-STR-8).
//!
//! Switching strategy is one call (R-STR-1): `operator.switch_strategy(strategy_for(..))`.

pub mod game_gate;
pub mod naive;
pub mod offensive_defensive;
pub mod params;
pub mod rules;
pub mod static_defence;
pub mod striker_two_wings;
pub mod striker_wing_supporter;
pub mod team_strategy;
pub mod team_view;
pub mod time_to_ball;

pub use params::StrategyParams;
pub use team_strategy::{TeamStrategy, Tree};
pub use team_view::{Player, TeamView};

use crate::actors::levels::Strategy;
use crate::actors::role::{Library, StandardBehaviors};
use crate::actors::scenario::Scenario;
use crate::vocabulary::robot::StrategyChoice;

/// The decision tree of a configured strategy choice.
pub fn tree_of(choice: StrategyChoice) -> Tree {
    match choice {
        StrategyChoice::StrikerTwoWings => Tree::StrikerTwoWings,
        StrategyChoice::StrikerWingSupporter => Tree::StrikerWingSupporter,
        StrategyChoice::Naive => Tree::Naive,
        StrategyChoice::Static => Tree::Static,
        StrategyChoice::OffensiveDefensive => Tree::OffensiveDefensive,
        StrategyChoice::TimeToBall => Tree::TimeToBall,
    }
}

/// The strategy for a configured `choice` (`team.strategy`, `team.goalkeeper_subtree`), its
/// roles running the real behaviors.
pub fn strategy_for(choice: StrategyChoice, goalkeeper_subtree: bool) -> Box<dyn Scenario<Strategy>> {
    strategy_with(choice, goalkeeper_subtree, StandardBehaviors::library())
}

/// The operator's order to bring a benched robot back (R-EXT-2) for a robot running `choice`:
/// switched to it (`operator.switch_strategy`), the running strategy of that id adopts it and
/// clears the bench (R-ARCH-5, R-ARCH-7); nothing else of the running strategy changes.
pub fn bring_back_order(choice: StrategyChoice, goalkeeper_subtree: bool) -> Box<dyn Scenario<Strategy>> {
    Box::new(TeamStrategy::new(tree_of(choice), goalkeeper_subtree, StandardBehaviors::library()).bringing_back())
}

/// The strategy for `choice` whose roles build their behaviors with `library`.
pub fn strategy_with(
    choice: StrategyChoice,
    goalkeeper_subtree: bool,
    library: Library,
) -> Box<dyn Scenario<Strategy>> {
    Box::new(TeamStrategy::new(tree_of(choice), goalkeeper_subtree, library))
}
