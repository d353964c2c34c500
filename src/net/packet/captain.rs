//! Room for the captain (R-EXT-1): the elected captain's term and its role plan for the team.
//! The captain issue fills it; its worst case is bounded by construction (a fixed array).

use serde::{Deserialize, Serialize};

use crate::vocabulary::ids::RoleId;

/// Robot numbers run 1 ..= 11 (the GameController's players array).
pub const MAX_ROBOTS: usize = 11;

/// What the captain announces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct CaptainData {
    /// The election term: a higher term wins over a lower one.
    pub term: u32,
    /// Counts the plans of this term (a new plan has a higher epoch).
    pub epoch: u16,
    /// Robot number of the captain this sender follows (or is).
    pub captain: u8,
    /// The role the captain assigned to robot `n`, at index `n - 1` (None: no role assigned).
    pub roles: [Option<RoleId>; MAX_ROBOTS],
}

impl CaptainData {
    /// The role planned for robot `number` (1 ..= 11).
    pub fn role_of(&self, number: u8) -> Option<RoleId> {
        let index = usize::from(number).checked_sub(1)?;
        self.roles.get(index).copied().flatten()
    }

    /// Sets the role of robot `number`; numbers outside 1 ..= 11 are ignored (returns false).
    pub fn set_role(&mut self, number: u8, role: Option<RoleId>) -> bool {
        match usize::from(number).checked_sub(1).and_then(|i| self.roles.get_mut(i)) {
            Some(slot) => {
                *slot = role;
                true
            }
            None => false,
        }
    }
}
