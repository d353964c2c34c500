//! The four levels (R-ARCH-3). Each is a [`crate::actors::level::LevelActor`] with exactly one
//! active scenario; these marker types say which level an actor, a scenario, a switch handle or
//! a context belongs to.

use std::fmt::Debug;

use crate::vocabulary::ids::{BehaviorId, Level, MotionId, RoleId, ScenarioId, StrategyId};

pub mod behavior;
pub mod motion;
pub mod role;
pub mod strategy;

pub use behavior::Behavior;
pub use motion::Motion;
pub use role::Role;
pub use strategy::Strategy;

/// What distinguishes one level from another.
pub trait LevelKind: 'static + Sized + Unpin {
    const LEVEL: Level;
    /// The ids of this level's scenarios.
    type Id: Copy + Eq + Debug + Send + Unpin + Into<ScenarioId> + 'static;
    /// What this level's scenarios command: the body for Motion, the level below for the rest.
    type Downlink: Clone + Unpin + 'static;
}

impl LevelKind for Motion {
    const LEVEL: Level = Level::Motion;
    type Id = MotionId;
    type Downlink = motion::BodyLink;
}
impl LevelKind for Behavior {
    const LEVEL: Level = Level::Behavior;
    type Id = BehaviorId;
    type Downlink = behavior::MotionControl;
}
impl LevelKind for Role {
    const LEVEL: Level = Level::Role;
    type Id = RoleId;
    type Downlink = role::BehaviorControl;
}
impl LevelKind for Strategy {
    const LEVEL: Level = Level::Strategy;
    type Id = StrategyId;
    type Downlink = strategy::RoleControl;
}
