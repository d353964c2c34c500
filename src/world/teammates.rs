//! What the network side writes: the latest state of each teammate, from its team packets.

use serde::{Deserialize, Serialize};

use super::geometry::{FieldPosition, Pose};
use crate::clock::Timestamp;
use crate::vocabulary::ids::IdSet;

/// A teammate's latest state as its packets announced it (R-ARCH-8).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TeammateState {
    pub robot: u8,
    /// The scenario ids running on its four levels.
    pub ids: IdSet,
    pub pose: Option<Pose>,
    /// Where it sees the ball (field frame), and how old that sighting was when sent.
    pub ball: Option<FieldPosition>,
    pub ball_age_ms: u32,
    pub fallen: bool,
    /// One of its sensor devices has failed: it plays on degraded (its fall detection on the
    /// sensors left), as its packets announce.
    #[serde(default)]
    pub sensor_fault: bool,
    pub penalised: bool,
    pub benched: bool,
    /// When its last valid packet arrived.
    pub heard_at: Timestamp,
    /// Silent for longer than the teammate timeout: left out of decisions.
    pub lost: bool,
}
