//! What a robot's own vision last saw: the camera frame it read and the detections it found
//! there, kept in a slot others may look into (the viewer draws it, a recorder logs it). The
//! robot only moves each frame in after its vision is done with it: keeping it costs no copy and
//! changes nothing the robot does.

use std::sync::{Arc, Mutex};

use crate::hw::camera::CameraFrame;
use crate::vision::Detections;

/// One frame as the robot's vision read it.
#[derive(Debug, Clone, PartialEq)]
pub struct SeenFrame {
    pub frame: CameraFrame,
    pub detections: Detections,
}

/// The latest [`SeenFrame`] of one robot, shared between the simulation thread that writes it
/// and whoever reads it (the viewer's server thread).
#[derive(Debug, Clone, Default)]
pub struct SightSlot(Arc<Mutex<Option<Arc<SeenFrame>>>>);

impl SightSlot {
    pub fn new() -> SightSlot {
        SightSlot::default()
    }

    /// Replaces what the slot holds.
    pub fn put(&self, seen: SeenFrame) {
        if let Ok(mut slot) = self.0.lock() {
            *slot = Some(Arc::new(seen));
        }
    }

    /// The latest frame, if the robot has seen one.
    pub fn latest(&self) -> Option<Arc<SeenFrame>> {
        self.0.lock().ok().and_then(|slot| slot.clone())
    }
}
