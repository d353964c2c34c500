//! Short names of scenario ids, as the page, the replay and the report show them.

use crate::vocabulary::ids::{BehaviorId, MotionId, RoleId, StrategyId};

pub fn role(id: RoleId) -> String {
    format!("{id:?}")
}

pub fn behavior(id: BehaviorId) -> String {
    format!("{id:?}")
}

pub fn motion(id: MotionId) -> String {
    match id {
        MotionId::PlayStatic(m) => format!("Play({m:?})"),
        MotionId::DynamicKick(side) => format!("DynamicKick{side:?}"),
        MotionId::OrthoDribble(side) => format!("OrthoDribble{side:?}"),
        other => format!("{other:?}"),
    }
}

pub fn strategy(id: StrategyId) -> String {
    match id {
        StrategyId::Stopped => "Stopped".into(),
        StrategyId::StrikerTwoWings { goalkeeper } => format!("StrikerTwoWings{}", keeper(goalkeeper)),
        StrategyId::StrikerWingSupporter { goalkeeper } => format!("StrikerWingSupporter{}", keeper(goalkeeper)),
        StrategyId::Naive => "Naive".into(),
        StrategyId::Static => "Static".into(),
        StrategyId::OffensiveDefensive => "OffensiveDefensive".into(),
        StrategyId::TimeToBall => "TimeToBall".into(),
    }
}

fn keeper(goalkeeper: bool) -> &'static str {
    if goalkeeper {
        "+Keeper"
    } else {
        ""
    }
}

/// The strategies the operator can switch a team to, in the order the page lists them.
pub const STRATEGY_CHOICES: [StrategyId; 8] = [
    StrategyId::StrikerTwoWings { goalkeeper: false },
    StrategyId::StrikerTwoWings { goalkeeper: true },
    StrategyId::StrikerWingSupporter { goalkeeper: false },
    StrategyId::StrikerWingSupporter { goalkeeper: true },
    StrategyId::OffensiveDefensive,
    StrategyId::TimeToBall,
    StrategyId::Naive,
    StrategyId::Static,
];

/// The configuration choice behind a strategy id, with its goalkeeper subtree (None: `Stopped`,
/// which is not a strategy).
pub fn choice_of(strategy: StrategyId) -> Option<(crate::vocabulary::robot::StrategyChoice, bool)> {
    use crate::vocabulary::robot::StrategyChoice;
    match strategy {
        StrategyId::Stopped => None,
        StrategyId::StrikerTwoWings { goalkeeper } => Some((StrategyChoice::StrikerTwoWings, goalkeeper)),
        StrategyId::StrikerWingSupporter { goalkeeper } => Some((StrategyChoice::StrikerWingSupporter, goalkeeper)),
        StrategyId::Naive => Some((StrategyChoice::Naive, false)),
        StrategyId::Static => Some((StrategyChoice::Static, false)),
        StrategyId::OffensiveDefensive => Some((StrategyChoice::OffensiveDefensive, false)),
        StrategyId::TimeToBall => Some((StrategyChoice::TimeToBall, false)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vocabulary::robot::StrategyChoice;

    /// The operator's menu offers every strategy a team can be configured with.
    #[test]
    fn the_menu_offers_every_configurable_strategy() {
        for choice in [
            StrategyChoice::StrikerTwoWings,
            StrategyChoice::StrikerWingSupporter,
            StrategyChoice::Naive,
            StrategyChoice::Static,
            StrategyChoice::OffensiveDefensive,
            StrategyChoice::TimeToBall,
        ] {
            assert!(
                STRATEGY_CHOICES.iter().any(|&s| choice_of(s).map(|(c, _)| c) == Some(choice)),
                "{choice:?} is missing from the menu"
            );
        }
    }
}
