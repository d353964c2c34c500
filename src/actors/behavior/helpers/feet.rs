//! The robot's own feet (R-BEH-5/6): located in the image while the head looks down; when
//! they have not been seen for a while, constant fallback positions are used.

use crate::actors::behavior::params::KickParams;
use crate::clock::Timestamp;
use crate::world::percepts::FeetSighting;
use crate::world::{BodyPosition, WorldModel};

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Feet {
    last: Option<(FeetSighting, Timestamp)>,
}

impl Feet {
    /// (left, right) in the body frame: the last sighting if younger than `fallback_s`, else the
    /// constant positions of the kick parameters.
    pub fn update(
        &mut self,
        world: &WorldModel,
        now: Timestamp,
        fallback_s: f64,
        kick: &KickParams,
    ) -> (BodyPosition, BodyPosition) {
        if let Some(feet) = world.percepts.feet {
            self.last = Some((feet, now));
        }
        match self.last {
            Some((feet, at)) if now.since(at).as_secs_f64() <= fallback_s => (feet.left, feet.right),
            _ => (
                BodyPosition::new(kick.fallback_foot_x, kick.fallback_foot_y),
                BodyPosition::new(kick.fallback_foot_x, -kick.fallback_foot_y),
            ),
        }
    }
}
