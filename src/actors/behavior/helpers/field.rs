//! The field as the behaviors know it (spec §1): the team frame has +x towards the opponent
//! goal; the goals' centres are on the x axis.

use crate::world::{BodyPosition, FieldPosition, WorldModel};

pub const HALF_LENGTH: f64 = 3.0;
pub const HALF_WIDTH: f64 = 2.0;
pub const GOAL_HALF_WIDTH: f64 = 0.75;
pub const OPPONENT_GOAL: FieldPosition = FieldPosition::new(HALF_LENGTH, 0.0);
pub const OWN_GOAL: FieldPosition = FieldPosition::new(-HALF_LENGTH, 0.0);
pub const CENTRE: FieldPosition = FieldPosition::new(0.0, 0.0);

/// The opponent goal in the body frame: from the own pose when localised (R-BEH-11: fixed
/// objects are always known globally), else from a sighting of the opponent goal's colour.
pub fn opponent_goal(world: &WorldModel) -> Option<BodyPosition> {
    match world.own_pose() {
        Some(pose) => Some(pose.to_body(OPPONENT_GOAL)),
        None => goal_sighting(world, true),
    }
}

/// The own goal in the body frame (pose, else sighting).
pub fn own_goal(world: &WorldModel) -> Option<BodyPosition> {
    match world.own_pose() {
        Some(pose) => Some(pose.to_body(OWN_GOAL)),
        None => goal_sighting(world, false),
    }
}

/// A goal seen in the current frame: the opponent's (`opponent`) or the own one.
pub fn goal_sighting(world: &WorldModel, opponent: bool) -> Option<BodyPosition> {
    let colour = if opponent { world.game.opponent_goal } else { world.game.opponent_goal.other() };
    world.percepts.goals.iter().find(|g| g.colour == colour).map(|g| g.sighting.body)
}

/// Robots in view (any team): the obstacles of the motor schema.
pub fn obstacles(world: &WorldModel) -> Vec<BodyPosition> {
    world.percepts.robots.iter().map(|r| r.sighting.body).collect()
}
