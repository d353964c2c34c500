//! Line crossings as measurements: each crossing the vision found (an L, a T or an X, body
//! frame), placed on the map by a particle's pose, should lie on a crossing of the map that it
//! could be (a seen kind is a lower bound, [`CrossingKind::could_be`]). The weight is a Gaussian
//! in the distance to the nearest such crossing, its spread growing with the crossing's distance
//! from the robot, floored by the outlier weight. A crossing pins the position where a stretch
//! of line only pins one coordinate; like the lines, the crossings are symmetric through the
//! centre spot and never tell the halves apart.
//!
//! The map's crossings are named by the same rule as the vision's
//! ([`crate::world::line_crossing`]), from the painted segments of [`super::line_map`]: the four
//! field corners (L), the half-way line on the touch lines (T), each penalty area's front
//! corners (L) and its sides on the goal line (T), and the half-way line through the centre
//! circle (X).

use super::config::CrossingParams;
use super::config::MapParams;
use super::input_check::Rejections;
use super::line_map::segments;
use super::map::{MapPoint, MapPose};
use super::particle::{weigh, Particle};
use crate::world::line_crossing::{crossing, CrossingKind, CrossingRule};
use crate::world::percepts::CrossingSighting;

/// A crossing of the painted lines (map frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapCrossing {
    pub at: MapPoint,
    pub kind: CrossingKind,
}

/// Every crossing of the map's lines.
pub fn map_crossings(map: &MapParams) -> Vec<MapCrossing> {
    // The map's lines are exact: a crossing is where segments meet, to a millimetre.
    let rule = CrossingRule { end_margin: 0.001, max_gap: 0.001, max_angle_error: 0.01 };
    let lines: Vec<[(f64, f64); 2]> = segments(map).iter().map(|s| [(s.a.x, s.a.y), (s.b.x, s.b.y)]).collect();
    let mut found = Vec::new();
    for (i, first) in lines.iter().enumerate() {
        for second in &lines[i + 1..] {
            if let Some(((x, y), kind)) = crossing(*first, *second, &rule) {
                found.push(MapCrossing { at: MapPoint { x, y }, kind });
            }
        }
    }
    // The half-way line runs through the centre circle: the circle goes on, and so does the line.
    if map.centre_circle_radius > 0.0 {
        for y in [-map.centre_circle_radius, map.centre_circle_radius] {
            found.push(MapCrossing { at: MapPoint { x: 0.0, y }, kind: CrossingKind::Cross });
        }
    }
    found
}

/// The frame's crossings the filter uses: finite (others rejected and counted) and within
/// `max_distance`.
pub fn usable(seen: &[CrossingSighting], params: &CrossingParams, rejected: &mut Rejections) -> Vec<CrossingSighting> {
    if !params.enabled {
        return Vec::new();
    }
    let mut usable = Vec::with_capacity(seen.len());
    for c in seen {
        if !(c.body.x.is_finite() && c.body.y.is_finite()) {
            rejected.not_finite += 1;
        } else if c.body.x.hypot(c.body.y) <= params.max_distance {
            usable.push(*c);
        }
    }
    usable
}

/// How well `pose` puts one seen crossing on a map crossing it could be (1: on it;
/// `outlier_weight` at worst).
pub fn likelihood(pose: MapPose, seen: &CrossingSighting, map: &[MapCrossing], params: &CrossingParams) -> f64 {
    let on_map = pose.to_map(seen.body.x, seen.body.y);
    let sigma = params.noise_base + params.noise_per_metre * seen.body.x.hypot(seen.body.y);
    let nearest = map
        .iter()
        .filter(|c| seen.kind.could_be(c.kind))
        .map(|c| (c.at.x - on_map.x).powi(2) + (c.at.y - on_map.y).powi(2))
        .fold(f64::INFINITY, f64::min);
    let gauss = (-0.5 * nearest / (sigma * sigma)).exp();
    params.outlier_weight + (1.0 - params.outlier_weight) * gauss
}

/// Multiplies every particle's weight by the frame's crossings; returns the mean factor.
pub fn apply(
    particles: &mut [Particle],
    seen: &[CrossingSighting],
    map: &[MapCrossing],
    params: &CrossingParams,
) -> f64 {
    weigh(particles, |_, particle| seen.iter().map(|c| likelihood(particle.pose, c, map, params)).product())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::localisation::config::LocalisationParams;
    use crate::world::BodyPosition;

    #[test]
    fn the_map_has_its_sixteen_crossings_of_the_right_kinds() {
        let params = LocalisationParams::defaults().unwrap();
        let crossings = map_crossings(&params.map);
        let count = |kind| crossings.iter().filter(|c| c.kind == kind).count();
        assert_eq!(count(CrossingKind::Corner), 8, "field corners and penalty area fronts: {crossings:?}");
        assert_eq!(count(CrossingKind::Junction), 6, "half-way line and penalty area sides: {crossings:?}");
        assert_eq!(count(CrossingKind::Cross), 2);
        let has = |x: f64, y: f64, kind| {
            crossings.iter().any(|c| c.kind == kind && (c.at.x - x).abs() < 1e-9 && (c.at.y - y).abs() < 1e-9)
        };
        assert!(has(3.0, 2.0, CrossingKind::Corner) && has(-2.4, -1.5, CrossingKind::Corner));
        assert!(has(0.0, -2.0, CrossingKind::Junction) && has(3.0, 1.5, CrossingKind::Junction));
    }

    #[test]
    fn a_seen_crossing_fits_the_true_pose_and_only_crossings_it_could_be() {
        let params = LocalisationParams::defaults().unwrap();
        let map = map_crossings(&params.map);
        let p = &params.crossings;
        // Facing the yellow penalty area's left front corner (2.4, 1.5) from 1 m in front of it.
        let truth = MapPose { x: 1.4, y: 1.5, heading: 0.0 };
        let corner = CrossingSighting { kind: CrossingKind::Corner, body: BodyPosition::new(1.0, 0.0) };
        assert!(likelihood(truth, &corner, &map, p) > 0.99);
        assert!(likelihood(MapPose { x: 1.0, ..truth }, &corner, &map, p) < 0.5);
        // Seen as an X it cannot be that corner: nothing on the map explains it there.
        let cross = CrossingSighting { kind: CrossingKind::Cross, ..corner };
        assert!((likelihood(truth, &cross, &map, p) - p.outlier_weight).abs() < 1e-6);
        let mut particles =
            [Particle { pose: truth, weight: 1.0 }, Particle { pose: MapPose { x: 1.0, ..truth }, weight: 1.0 }];
        let mean = apply(&mut particles, &[corner], &map, p);
        assert!(particles[0].weight > 2.0 * particles[1].weight && mean > 0.0);
    }

    #[test]
    fn bad_crossings_are_rejected_and_counted() {
        let params = LocalisationParams::defaults().unwrap();
        let mut rejected = Rejections::default();
        let seen = [
            CrossingSighting { kind: CrossingKind::Corner, body: BodyPosition::new(f64::NAN, 0.0) },
            CrossingSighting { kind: CrossingKind::Corner, body: BodyPosition::new(9.0, 0.0) },
            CrossingSighting { kind: CrossingKind::Junction, body: BodyPosition::new(1.0, 0.5) },
        ];
        let kept = usable(&seen, &params.crossings, &mut rejected);
        assert_eq!(kept.len(), 1);
        assert_eq!(rejected.not_finite, 1);
    }
}
