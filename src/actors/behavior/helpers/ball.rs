//! Where the ball is (R-BEH-11, seed §4.5): direct sight when it is in view — near objects
//! need it, global values fluctuate; otherwise the own recent sighting, then the teammates'
//! shared (global) ball. And the position filter new = 0.9·measured + 0.1·old (R-BEH-6).

use crate::clock::Timestamp;
use crate::world::percepts::ImagePoint;
use crate::world::{BodyPosition, FieldPosition, WorldModel};
use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BallSource {
    /// In the current camera frame.
    Seen,
    /// The own last sighting, not older than `remember_s`.
    Remembered,
    /// A teammate's sighting, shared over the network (needs the own pose).
    Team,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallBelief {
    pub body: BodyPosition,
    pub field: Option<FieldPosition>,
    pub source: BallSource,
    /// Where it is in the image (direct sight only).
    pub image: Option<ImagePoint>,
}

/// The ball by the rule of R-BEH-11: own sight, own memory, then the teammates' ball.
pub fn ball(world: &WorldModel, now: Timestamp, params: &BallParams) -> Option<BallBelief> {
    own_ball(world, now, params).or_else(|| {
        let field = team_ball(world, now, params)?;
        let pose = world.own_pose()?;
        Some(BallBelief { body: pose.to_body(field), field: Some(field), source: BallSource::Team, image: None })
    })
}

/// The ball from the robot's own camera only (direct sight, then memory): no team data.
pub fn own_ball(world: &WorldModel, now: Timestamp, params: &BallParams) -> Option<BallBelief> {
    let pose = world.own_pose();
    if let Some(seen) = world.percepts.ball {
        // The perception side keeps the filtered own ball; it is this frame's when seen now.
        let body = match world.own_ball.seen_at {
            Some(at) if at == world.percepts.frame_time => world.own_ball.body.unwrap_or(seen.body),
            _ => seen.body,
        };
        return Some(BallBelief {
            body,
            field: pose.map(|p| p.to_field(body)),
            source: BallSource::Seen,
            image: Some(seen.image),
        });
    }
    if let Some(at) = world.own_ball.seen_at {
        if now.since(at).as_secs_f64() <= params.remember_s {
            // Localised: the remembered global position moves correctly with the robot.
            let remembered = match (pose, world.own_ball.field, world.own_ball.body) {
                (Some(p), Some(field), _) => Some((p.to_body(field), Some(field))),
                (None, _, Some(body)) => Some((body, None)),
                _ => None,
            };
            if let Some((body, field)) = remembered {
                return Some(BallBelief { body, field, source: BallSource::Remembered, image: None });
            }
        }
    }
    None
}

/// The team ball: the localisation's fusion of the own and the teammates' balls when the
/// robot's own filter runs (`WorldModel::field_objects`); otherwise the freshest ball a live
/// teammate shares (ties to the lower robot number, deterministic).
pub fn team_ball(world: &WorldModel, now: Timestamp, params: &BallParams) -> Option<FieldPosition> {
    if world.belief.is_some() {
        if let Some(fused) = world.field_objects.team_ball {
            return Some(fused);
        }
    }
    world
        .alive_teammates()
        .filter(|mate| !mate.fallen)
        .filter_map(|mate| {
            let age = mate.ball_age_ms as f64 / 1000.0 + now.since(mate.heard_at).as_secs_f64();
            mate.ball.filter(|_| age <= params.team_ball_max_age_s).map(|ball| (age, mate.robot, ball))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
        .map(|(_, _, ball)| ball)
}

/// Whether the ball was seen directly within the last `lost_s` seconds.
pub fn seen_within(world: &WorldModel, now: Timestamp, lost_s: f64) -> bool {
    world.percepts.ball.is_some() || world.own_ball.seen_at.is_some_and(|at| now.since(at).as_secs_f64() <= lost_s)
}

/// new = (1 − old_weight)·measured + old_weight·old; the first sample is taken as is.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PositionFilter {
    value: Option<BodyPosition>,
}

impl PositionFilter {
    pub fn update(&mut self, measured: BodyPosition, old_weight: f64) -> BodyPosition {
        let value = match self.value {
            None => measured,
            Some(old) => BodyPosition::new(
                (1.0 - old_weight) * measured.x + old_weight * old.x,
                (1.0 - old_weight) * measured.y + old_weight * old.y,
            ),
        };
        self.value = Some(value);
        value
    }
    pub fn value(&self) -> Option<BodyPosition> {
        self.value
    }
    pub fn reset(&mut self) {
        self.value = None;
    }
}

/// `[planning.behavior.ball]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BallParams {
    pub lost_s: f64,
    pub remember_s: f64,
    pub team_ball_max_age_s: f64,
}

impl Validate for BallParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.lost_s, 0.05, 10.0);
        crate::check_range!(v, self.remember_s, 0.0, 30.0);
        crate::check_range!(v, self.team_ball_max_age_s, 0.0, 30.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_filter_takes_the_first_sample_as_is_then_keeps_ten_percent() {
        let mut filter = PositionFilter::default();
        assert_eq!(filter.update(BodyPosition::new(1.0, 0.0), 0.1), BodyPosition::new(1.0, 0.0));
        let second = filter.update(BodyPosition::new(0.0, 1.0), 0.1);
        assert!((second.x - 0.1).abs() < 1e-12 && (second.y - 0.9).abs() < 1e-12);
    }
}
