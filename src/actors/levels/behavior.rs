//! The Behavior level: behaviors switch motions (switchMotion) and point the head.

use crate::actors::level::HeadCommand;
use crate::actors::paths::control::SwitchHandle;

use super::Motion;

/// Marker of the Behavior level.
pub enum Behavior {}

/// What a behavior commands: the Motion level's switch, and the head, which moves
/// independently of the walk (R-MOT-7) but still only through the Motion level.
#[derive(Clone)]
pub struct MotionControl {
    pub(crate) motion: SwitchHandle<Motion>,
}

impl MotionControl {
    pub fn switch(&self, scenario: Box<dyn crate::actors::scenario::Scenario<Motion>>) {
        self.motion.switch(scenario);
    }
    /// Head pan/tilt in radians.
    pub fn head(&self, pan: f64, tilt: f64) {
        self.motion.address().do_send(HeadCommand { pan, tilt });
    }
}
