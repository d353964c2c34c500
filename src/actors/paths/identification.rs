//! The identification path (R-ARCH-7/8): the id of every running scenario goes up to every
//! higher level of its robot, and out to every teammate.
//!
//! The ids and the [`IdUpdate`] message are vocabulary ([`crate::vocabulary::ids`]): the
//! network, the event log and the simulator speak them without depending on the planning
//! stack. The subscriptions that carry them upward are set up in [`crate::actors::robot`].

pub use crate::vocabulary::ids::{BehaviorId, IdSet, IdUpdate, Level, MotionId, RoleId, ScenarioId, StrategyId};
