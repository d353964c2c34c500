//! The control path (R-ARCH-5): switches go down, one level at a time.
//!
//! The rule "only level X+1 may switch level X; only the operator switches the strategy" is
//! enforced by the types:
//!
//! * the only way to switch a level is a [`SwitchHandle`] for it, and a handle cannot be made
//!   outside this crate;
//! * [`crate::actors::robot::Robot::spawn`] gives the handle of each level to the level above
//!   (inside the scenario context of that level, see [`crate::actors::scenario::Ctx`]) and the
//!   strategy's handle to the operator only, as an [`OperatorHandle`];
//! * a handle for level `L` only takes scenarios of level `L`.
//!
//! A role scenario therefore cannot switch the motion level — this does not compile:
//!
//! ```compile_fail
//! use csbp::actors::levels::{Motion, Role};
//! use csbp::actors::scenario::Ctx;
//! fn role_tries_to_walk(ctx: &mut Ctx<Role>, walk: Box<dyn csbp::actors::scenario::Scenario<Motion>>) {
//!     ctx.below().switch(walk); // a Role context holds the Behavior switch only
//! }
//! ```
//!
//! and nobody can forge a handle for a level:
//!
//! ```compile_fail
//! use csbp::actors::levels::Motion;
//! use csbp::actors::paths::control::SwitchHandle;
//! let forged: SwitchHandle<Motion> = SwitchHandle { level: todo!() };
//! ```
//!
//! while the level above can switch the level below:
//!
//! ```
//! use csbp::actors::levels::{Behavior, Role};
//! use csbp::actors::scenario::{Ctx, Scenario};
//! fn role_switches_behavior(ctx: &mut Ctx<Role>, find_ball: Box<dyn Scenario<Behavior>>) {
//!     ctx.below().switch(find_ball);
//! }
//! ```

use actix::{Addr, Message};

use crate::actors::level::LevelActor;
use crate::actors::levels::{LevelKind, Strategy};
use crate::actors::scenario::Scenario;

/// Switch message: stop the running scenario of level `L` and start `scenario` — or, if it has
/// the id of the running one, keep the running one (R-ARCH-7).
pub struct Switch<L: LevelKind> {
    pub(crate) scenario: Option<Box<dyn Scenario<L>>>,
}

impl<L: LevelKind> Message for Switch<L> {
    type Result = ();
}

/// The right to switch level `L`. Held by level `L + 1` (or by the operator for the strategy).
pub struct SwitchHandle<L: LevelKind> {
    level: Addr<LevelActor<L>>,
}

impl<L: LevelKind> Clone for SwitchHandle<L> {
    fn clone(&self) -> Self {
        SwitchHandle { level: self.level.clone() }
    }
}

impl<L: LevelKind> SwitchHandle<L> {
    pub(crate) fn new(level: Addr<LevelActor<L>>) -> Self {
        SwitchHandle { level }
    }

    /// switchMotion / switchBehavior / switchRole / switchStrategy.
    pub fn switch(&self, scenario: Box<dyn Scenario<L>>) {
        self.level.do_send(Switch { scenario: Some(scenario) });
    }

    /// Stops the running scenario and leaves the level without one.
    pub fn stop(&self) {
        self.level.do_send(Switch { scenario: None });
    }

    pub(crate) fn address(&self) -> &Addr<LevelActor<L>> {
        &self.level
    }
}

/// The operator's (user interface's) control of a robot: it alone switches the strategy.
#[derive(Clone)]
pub struct OperatorHandle {
    strategy: SwitchHandle<Strategy>,
}

impl OperatorHandle {
    pub(crate) fn new(strategy: SwitchHandle<Strategy>) -> Self {
        OperatorHandle { strategy }
    }

    /// switchStrategy (R-ARCH-5): start, stop or change the strategy at any time.
    pub fn switch_strategy(&self, scenario: Box<dyn Scenario<Strategy>>) {
        self.strategy.switch(scenario);
    }

    pub fn stop(&self) {
        self.strategy.stop();
    }
}
