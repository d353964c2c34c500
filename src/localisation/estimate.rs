//! The estimate from the particles: the heaviest cluster (particles near one pose), its mean
//! and covariance, and how much weight sits on its mirror image through the centre spot — the
//! pose a colour-blind robot cannot tell from it. Candidate centres are every k-th particle
//! (at most `CANDIDATES`), so the cost stays linear in the particles.

use super::config::EstimateParams;
use super::map::MapPose;
use super::particle::Particle;
use crate::world::geometry::normalize_angle;
use crate::world::PoseCertainty;

const CANDIDATES: usize = 32;

/// The estimate in the map frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapEstimate {
    pub pose: MapPose,
    /// Covariance of (x, y, heading).
    pub covariance: [[f64; 3]; 3],
    /// Weight of the cluster (the weights sum to 1).
    pub share: f64,
    /// Weight near the mirrored pose, relative to the cluster's.
    pub mirror_share: f64,
    pub certainty: PoseCertainty,
}

fn near(a: MapPose, b: MapPose, params: &EstimateParams) -> bool {
    let (dx, dy) = (a.x - b.x, a.y - b.y);
    dx * dx + dy * dy <= params.cluster_radius * params.cluster_radius
        && normalize_angle(a.heading - b.heading).abs() <= params.cluster_heading
}

fn weight_near(particles: &[Particle], centre: MapPose, params: &EstimateParams) -> f64 {
    particles.iter().filter(|p| near(p.pose, centre, params)).map(|p| p.weight).sum()
}

/// The estimate of a weighted particle set (weights summing to 1); None for an empty set.
pub fn estimate(particles: &[Particle], params: &EstimateParams) -> Option<MapEstimate> {
    let stride = particles.len().div_ceil(CANDIDATES).max(1);
    let mut best: Option<(f64, MapPose)> = None;
    for candidate in particles.iter().step_by(stride) {
        let weight = weight_near(particles, candidate.pose, params);
        if best.map_or(true, |(w, _)| weight > w) {
            best = Some((weight, candidate.pose));
        }
    }
    let (_, centre) = best?;
    let members: Vec<&Particle> = particles.iter().filter(|p| near(p.pose, centre, params)).collect();
    let share: f64 = members.iter().map(|p| p.weight).sum();
    if share <= 0.0 {
        return None;
    }
    // Weighted mean; the heading as a mean of unit vectors.
    let (mut x, mut y, mut sin, mut cos) = (0.0, 0.0, 0.0, 0.0);
    for p in &members {
        x += p.weight * p.pose.x;
        y += p.weight * p.pose.y;
        sin += p.weight * p.pose.heading.sin();
        cos += p.weight * p.pose.heading.cos();
    }
    let pose = MapPose { x: x / share, y: y / share, heading: sin.atan2(cos) };
    let mut covariance = [[0.0; 3]; 3];
    for p in &members {
        let d = [p.pose.x - pose.x, p.pose.y - pose.y, normalize_angle(p.pose.heading - pose.heading)];
        for (i, row) in covariance.iter_mut().enumerate() {
            for (j, cell) in row.iter_mut().enumerate() {
                *cell += p.weight * d[i] * d[j] / share;
            }
        }
    }
    let mirror_share = weight_near(particles, pose.mirrored(), params) / share;
    let sigma = {
        let [[a, b, _], [_, d, _], _] = covariance;
        ((a + d) / 2.0 + ((a - d) * (a - d) / 4.0 + b * b).sqrt()).max(0.0).sqrt()
    };
    let certainty = if mirror_share >= params.ambiguity_share {
        PoseCertainty::Ambiguous
    } else if share >= params.min_cluster_share && sigma <= params.localised_sigma {
        PoseCertainty::Localised
    } else if sigma <= params.published_sigma {
        PoseCertainty::Uncertain
    } else {
        PoseCertainty::Lost
    };
    Some(MapEstimate { pose, covariance, share, mirror_share, certainty })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::localisation::config::LocalisationParams;

    fn cloud(centres: &[(MapPose, usize)]) -> Vec<Particle> {
        let total: usize = centres.iter().map(|c| c.1).sum();
        let mut particles = Vec::new();
        for &(centre, count) in centres {
            for k in 0..count {
                let offset = (k as f64 / count as f64 - 0.5) * 0.1;
                let pose = MapPose { x: centre.x + offset, y: centre.y - offset, heading: centre.heading + offset };
                particles.push(Particle { pose, weight: 1.0 / total as f64 });
            }
        }
        particles
    }

    #[test]
    fn one_tight_cluster_is_localised_and_two_mirrored_ones_are_ambiguous() {
        let params = LocalisationParams::defaults().unwrap().estimate;
        let pose = MapPose { x: 1.5, y: 0.5, heading: 0.3 };
        let one = estimate(&cloud(&[(pose, 100)]), &params).unwrap();
        assert_eq!(one.certainty, PoseCertainty::Localised);
        assert!((one.pose.x - 1.5).abs() < 0.05 && (one.pose.heading - 0.3).abs() < 0.05);
        let two = estimate(&cloud(&[(pose, 60), (pose.mirrored(), 40)]), &params).unwrap();
        assert_eq!(two.certainty, PoseCertainty::Ambiguous);
        assert!(two.mirror_share > 0.5);
    }
}
