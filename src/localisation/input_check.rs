//! The filter's inputs checked before they touch a particle: a sighting with a NaN or an
//! impossible distance, and an odometry step larger than a walk can make in a frame, are
//! rejected and counted, so that one bad reading never poisons the belief.

use serde::Serialize;

use super::config::LocalisationParams;
use super::map::FieldMap;
use super::observation::{LandmarkKind, Observation};
use crate::world::odometry::OdometryStep;
use crate::world::percepts::GoalColour;
use crate::world::{BodyPosition, Percepts};

/// What was rejected so far.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct Rejections {
    /// Sightings with a coordinate that is not a finite number.
    pub not_finite: u64,
    /// Sightings nearer than the camera can see or farther than the carpet allows.
    pub out_of_field: u64,
    /// Odometry steps beyond the walk's reach in one frame (or not finite).
    pub odometry_jumps: u64,
}

impl Rejections {
    pub fn total(&self) -> u64 {
        self.not_finite + self.out_of_field + self.odometry_jumps
    }
}

/// The frame's landmark observations that pass the check.
pub fn observations(
    percepts: &Percepts,
    params: &LocalisationParams,
    map: &FieldMap,
    rejected: &mut Rejections,
) -> Vec<Observation> {
    let m = &params.measurement;
    let largest = m.max_distance.min(map.largest_distance() + 1.0);
    let mut accepted = Vec::with_capacity(percepts.goals.len() + percepts.poles.len() + percepts.marks.posts.len());
    let mut check = |kind: LandmarkKind, colour: GoalColour, body: BodyPosition| {
        if !(body.x.is_finite() && body.y.is_finite()) {
            rejected.not_finite += 1;
            return;
        }
        let distance = body.x.hypot(body.y);
        if distance < m.min_distance || distance > largest {
            rejected.out_of_field += 1;
            return;
        }
        let colour = m.goal_colours.then_some(colour);
        accepted.push(Observation { kind, colour, forward: body.x, left: body.y });
    };
    for goal in &percepts.goals {
        check(LandmarkKind::Goal, goal.colour, goal.sighting.body);
    }
    for pole in &percepts.poles {
        check(LandmarkKind::Pole, pole.colour, pole.sighting.body);
    }
    if m.use_posts {
        for post in &percepts.marks.posts {
            check(LandmarkKind::Post, post.colour, post.sighting.body);
        }
    }
    accepted
}

/// The odometry step if it is one a walk can make in a frame.
pub fn odometry(step: OdometryStep, params: &LocalisationParams, rejected: &mut Rejections) -> Option<OdometryStep> {
    let o = &params.motion;
    let finite = step.forward.is_finite() && step.left.is_finite() && step.turn.is_finite();
    if !finite || step.forward.hypot(step.left) > o.max_translation || step.turn.abs() > o.max_rotation {
        rejected.odometry_jumps += 1;
        return None;
    }
    Some(step)
}
