//! Which part of the world model a writer changed. Who is told is decided by whoever listens
//! (the robot's planning stack tells the levels that react to it), not by the writers.

/// Which world-model change happened.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WorldChange {
    Percepts,
    Teammates,
    Game,
}

/// Who is told that the world model changed: the robot's levels in production, anything that
/// records changes in tests.
pub trait WorldChanged {
    fn world_changed(&self, change: WorldChange);
}

impl<F: Fn(WorldChange)> WorldChanged for F {
    fn world_changed(&self, change: WorldChange) {
        self(change)
    }
}
