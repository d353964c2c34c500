//! What the measurement update uses of a camera frame: the landmarks seen, by kind and colour,
//! at their body-frame positions. Taken from [`Percepts`] after the input check.

use crate::world::percepts::GoalColour;

/// The landmark kinds the percepts carry.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LandmarkKind {
    /// A goal, seen at the centre of its mouth.
    Goal,
    /// A pole beside the half-way line.
    Pole,
    /// A goal post on its own: one of the two posts of its colour.
    Post,
}

/// One landmark seen in a frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    pub kind: LandmarkKind,
    /// Its colour; None when the colours are not trusted (either landmark of the kind).
    pub colour: Option<GoalColour>,
    /// Body-frame position, metres.
    pub forward: f64,
    pub left: f64,
}

impl Observation {
    pub fn distance(&self) -> f64 {
        self.forward.hypot(self.left)
    }
}
