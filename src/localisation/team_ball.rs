//! The team ball: the own ball and the balls the teammates share in their team packets (field
//! frame, placed by each robot's own localisation), fused. The freshest ball anchors it; the
//! balls that agree with the anchor are averaged, each weighted by its age, so that a robot
//! localised wrongly (its ball far off) does not drag the team ball away.

use super::config::TeamBallParams;
use crate::clock::Timestamp;
use crate::world::{FieldPosition, WorldModel};

/// One ball estimate and its age (seconds).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallEstimate {
    pub position: FieldPosition,
    pub age_s: f64,
}

/// Fuses `estimates`; None when none is young enough. Ties in age go to the earlier entry
/// (the caller lists the own ball first, then teammates by number: deterministic).
pub fn fuse(estimates: &[BallEstimate], params: &TeamBallParams) -> Option<FieldPosition> {
    let fresh: Vec<&BallEstimate> =
        estimates.iter().filter(|e| e.age_s.is_finite() && e.age_s <= params.max_age_s).collect();
    let anchor = fresh.iter().copied().min_by(|a, b| a.age_s.total_cmp(&b.age_s))?;
    let (mut x, mut y, mut total) = (0.0, 0.0, 0.0);
    for estimate in fresh.iter().filter(|e| e.position.distance(anchor.position) <= params.agreement_m) {
        let weight = 1.0 / (1.0 + estimate.age_s.max(0.0) / params.age_scale_s);
        x += weight * estimate.position.x;
        y += weight * estimate.position.y;
        total += weight;
    }
    (total > 0.0).then(|| FieldPosition::new(x / total, y / total))
}

/// The ball estimates the world model holds at `now`: the own ball (`own`, this frame's or the
/// remembered one) and the live, standing teammates' shared balls.
pub fn estimates(world: &WorldModel, own: Option<BallEstimate>, now: Timestamp) -> Vec<BallEstimate> {
    let mut all: Vec<BallEstimate> = own.into_iter().collect();
    for mate in world.alive_teammates().filter(|m| !m.fallen && !m.penalised) {
        if let Some(position) = mate.ball {
            let age_s = mate.ball_age_ms as f64 / 1000.0 + now.since(mate.heard_at).as_secs_f64();
            all.push(BallEstimate { position, age_s });
        }
    }
    all
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::localisation::config::LocalisationParams;

    #[test]
    fn agreeing_balls_are_averaged_and_a_far_one_is_left_out() {
        let params = LocalisationParams::defaults().unwrap().team_ball;
        let ball = |x, y, age_s| BallEstimate { position: FieldPosition::new(x, y), age_s };
        let fused = fuse(&[ball(1.0, 0.0, 0.0), ball(1.2, 0.0, 0.0), ball(-2.0, 1.0, 0.1)], &params).unwrap();
        assert!((fused.x - 1.1).abs() < 1e-9 && fused.y.abs() < 1e-9, "{fused:?}");
        assert_eq!(fuse(&[ball(1.0, 0.0, 10.0)], &params), None);
    }
}
