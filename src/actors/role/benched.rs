//! Benched (R-EXT-2): the strategy took the robot out of play because it cannot play (e.g. its
//! camera broke in a fall); it stands still until it is brought back.

use super::inactive::StandStillTable;
use crate::vocabulary::ids::RoleId;

/// The Benched role's table: stand still, like Inactive, under its own id so teammates and the
/// operator see why the robot does not play.
pub fn benched() -> StandStillTable {
    StandStillTable { role: RoleId::Benched }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::role::machine::RoleTable;
    use crate::actors::role::plan::BehaviorPlan;
    use crate::actors::role::test_support::{params, situation};

    #[test]
    fn benched_stands_under_its_own_id() {
        let mut table = benched();
        assert_eq!(table.id(), RoleId::Benched);
        assert_eq!(table.first(&situation(None), &params()), BehaviorPlan::Stand);
    }
}
