//! Field-line points as measurements: each point the vision found on a painted line, placed on
//! the map by a particle's pose, should lie on a line. The weight is a Gaussian in its distance
//! to the nearest line, with a spread growing with the point's distance from the robot, floored
//! by the outlier weight. The lines are symmetric through the centre spot, so they never tell
//! the halves apart; they hold the pose between sightings of goals and poles, and in front of
//! them most of the time.

use super::config::LineParams;
use super::heading_trig::ParticleTrig;
use super::input_check::Rejections;
use super::line_map::LineMap;
use super::map::{MapPoint, MapPose};
use super::particle::{weigh, Particle};
use crate::world::BodyPosition;

/// A line point in the body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinePoint {
    pub forward: f64,
    pub left: f64,
}

/// The frame's line points the filter uses: finite (others rejected and counted), within
/// `max_distance`, at most `max_points` taken evenly from the vision's order.
pub fn points(seen: &[BodyPosition], params: &LineParams, rejected: &mut Rejections) -> Vec<LinePoint> {
    if !params.enabled {
        return Vec::new();
    }
    let mut usable = Vec::with_capacity(seen.len());
    for p in seen {
        if !(p.x.is_finite() && p.y.is_finite()) {
            rejected.not_finite += 1;
        } else if p.x.hypot(p.y) <= params.max_distance {
            usable.push(LinePoint { forward: p.x, left: p.y });
        }
    }
    if usable.len() <= params.max_points {
        return usable;
    }
    let stride = usable.len() as f64 / params.max_points as f64;
    (0..params.max_points).map(|k| usable[(k as f64 * stride) as usize]).collect()
}

/// How well `pose` puts one line point on a line (1: on it; `outlier_weight` at worst).
pub fn likelihood(pose: MapPose, point: &LinePoint, lines: &LineMap, params: &LineParams) -> f64 {
    let on_map = pose.to_map(point.forward, point.left);
    let gauss = match lines.distance(on_map) {
        Some(distance) => {
            let sigma = params.noise_base + params.noise_per_metre * point.forward.hypot(point.left);
            (-0.5 * (distance / sigma).powi(2)).exp()
        }
        None => 0.0,
    };
    params.outlier_weight + (1.0 - params.outlier_weight) * gauss
}

/// Multiplies every particle's weight by the frame's line points; returns the mean factor. The
/// same as [`likelihood`] per point, with each point's spread and each particle's turn
/// computed once.
pub fn apply(
    particles: &mut [Particle],
    points: &[LinePoint],
    lines: &LineMap,
    params: &LineParams,
    trig: &mut ParticleTrig,
) -> f64 {
    let spread: Vec<f64> = points
        .iter()
        .map(|p| {
            let sigma = params.noise_base + params.noise_per_metre * p.forward.hypot(p.left);
            0.5 / (sigma * sigma)
        })
        .collect();
    let floor = params.outlier_weight;
    weigh(particles, |index, particle| {
        let pose = particle.pose;
        let (sin, cos) = trig.sin_cos(index, pose.heading);
        let mut factor = 1.0;
        for (point, &k) in points.iter().zip(&spread) {
            let on_map = MapPoint {
                x: pose.x + cos * point.forward - sin * point.left,
                y: pose.y + sin * point.forward + cos * point.left,
            };
            let gauss = lines.distance(on_map).map_or(0.0, |d| (-k * d * d).exp());
            factor *= floor + (1.0 - floor) * gauss;
        }
        factor
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::localisation::config::LocalisationParams;

    #[test]
    fn points_on_the_lines_fit_the_true_pose_better_than_a_shifted_one() {
        let params = LocalisationParams::defaults().unwrap();
        let lines = LineMap::new(&params.map, &params.lines);
        // Standing on the centre spot facing yellow: the half-way line runs through the robot.
        let truth = MapPose { x: 0.0, y: 0.0, heading: 0.0 };
        let seen: Vec<LinePoint> = [0.6, 1.0, 1.5]
            .iter()
            .flat_map(|&left| [LinePoint { forward: 0.0, left }, LinePoint { forward: 0.6, left: 0.0 }])
            .collect();
        let fit = |pose| seen.iter().map(|p| likelihood(pose, p, &lines, &params.lines)).product::<f64>();
        assert!(fit(truth) > 0.9, "{}", fit(truth));
        assert!(fit(MapPose { x: 0.3, ..truth }) < 0.1 * fit(truth));
        let shifted = MapPose { x: 0.2, y: -0.1, heading: 0.3 };
        let mut particles = [Particle { pose: shifted, weight: 1.0 }];
        apply(&mut particles, &seen, &lines, &params.lines, &mut ParticleTrig::default());
        assert!((particles[0].weight - fit(shifted)).abs() < 1e-12, "apply and likelihood agree");
    }
}
