//! The Role level: a role is a state machine over behaviors (switchBehavior).

use crate::actors::paths::control::SwitchHandle;
use crate::actors::scenario::Scenario;

use super::Behavior;

/// Marker of the Role level.
pub enum Role {}

/// What a role commands: the Behavior level's switch.
#[derive(Clone)]
pub struct BehaviorControl {
    pub(crate) behavior: SwitchHandle<Behavior>,
}

impl BehaviorControl {
    pub fn switch(&self, scenario: Box<dyn Scenario<Behavior>>) {
        self.behavior.switch(scenario);
    }
}
