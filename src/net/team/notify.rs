//! Who is told that the world model changed: the robot's levels in production
//! ([`Robot::world_changed`]), anything that records changes in tests.

use crate::actors::robot::{Robot, WorldChange};

pub trait WorldChanged {
    fn world_changed(&self, change: WorldChange);
}

impl WorldChanged for Robot {
    fn world_changed(&self, change: WorldChange) {
        Robot::world_changed(self, change)
    }
}

impl<F: Fn(WorldChange)> WorldChanged for F {
    fn world_changed(&self, change: WorldChange) {
        self(change)
    }
}
