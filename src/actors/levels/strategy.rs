//! The Strategy level: assigns roles (switchRole); switched only by the operator.

use crate::actors::paths::control::SwitchHandle;
use crate::actors::scenario::Scenario;

use super::Role;

/// Marker of the Strategy level.
pub enum Strategy {}

/// What a strategy commands: the Role level's switch.
#[derive(Clone)]
pub struct RoleControl {
    pub(crate) role: SwitchHandle<Role>,
}

impl RoleControl {
    pub fn switch(&self, scenario: Box<dyn Scenario<Role>>) {
        self.role.switch(scenario);
    }
}
