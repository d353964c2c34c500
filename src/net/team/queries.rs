//! Synchronous team queries on the world model, for the strategy (R-STR-5): who runs a
//! behavior, who plays a role. The robot itself counts (its own ids are passed in); lost and
//! penalised teammates do not. Ties go to the higher robot number.

use crate::vocabulary::ids::{BehaviorId, IdSet, RoleId};
use crate::world::{TeammateState, WorldModel};

/// The robots taking part in decisions, with their ids: the robot itself (unless penalised)
/// and every teammate neither lost nor penalised, in robot-number order.
pub fn active_ids<'a>(world: &'a WorldModel, own: &'a IdSet) -> impl Iterator<Item = (u8, IdSet)> + 'a {
    let me = (!world.game.penalised).then_some((world.me.number, *own));
    let mates = world.teammates.values().filter(|t| takes_part(t)).map(|t| (t.robot, t.ids));
    me.into_iter().chain(mates)
}

/// Whether a teammate takes part in decisions.
pub fn takes_part(mate: &TeammateState) -> bool {
    !mate.lost && !mate.penalised
}

/// The highest-numbered active robot whose behavior level runs `behavior`.
pub fn who_has_behavior(world: &WorldModel, own: &IdSet, behavior: BehaviorId) -> Option<u8> {
    active_ids(world, own).filter(|(_, ids)| ids.behavior == Some(behavior)).map(|(robot, _)| robot).max()
}

/// The highest-numbered active robot whose role level runs `role`.
pub fn who_has_role(world: &WorldModel, own: &IdSet, role: RoleId) -> Option<u8> {
    active_ids(world, own).filter(|(_, ids)| ids.role == Some(role)).map(|(robot, _)| robot).max()
}

/// How many active robots (the robot itself included) run `role`.
pub fn count_role(world: &WorldModel, own: &IdSet, role: RoleId) -> usize {
    active_ids(world, own).filter(|(_, ids)| ids.role == Some(role)).count()
}
