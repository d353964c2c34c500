//! Detections → the [`Percepts`] the planning stack already consumes: image points normalised to
//! ±1, body-frame positions, only detections confident enough.

use super::detections::Detections;
use super::geometry::FrameGeometry;
use crate::clock::Timestamp;
use crate::world::percepts::{CrossingSighting, FieldMarks, GoalSighting, PoleSighting, PostSighting, RobotSighting};
use crate::world::{Percepts, Sighting};

/// The percepts of one frame's detections.
pub fn to_percepts(
    detections: &Detections,
    geometry: &FrameGeometry,
    frame_time: Timestamp,
    min_confidence: f64,
) -> Percepts {
    let sighting = |image, body| Sighting { image: geometry.normalised(image), body };
    Percepts {
        frame_time,
        ball: detections.ball.filter(|b| b.confidence >= min_confidence).map(|b| sighting(b.centre, b.body)),
        goals: detections
            .goals
            .iter()
            .filter(|g| g.confidence >= min_confidence)
            .map(|g| GoalSighting { colour: g.colour, sighting: sighting(g.image, g.body) })
            .collect(),
        poles: detections
            .poles
            .iter()
            .filter(|p| p.confidence >= min_confidence)
            .map(|p| PoleSighting { colour: p.colour, sighting: sighting(p.image, p.body) })
            .collect(),
        marks: Box::new(FieldMarks {
            posts: detections
                .posts
                .iter()
                .filter(|p| p.confidence >= min_confidence)
                .map(|p| PostSighting { colour: p.colour, sighting: sighting(p.foot, p.body) })
                .collect(),
            line_points: detections.line_points.iter().map(|p| p.body).collect(),
            crossings: detections.crossings.iter().map(|c| CrossingSighting { kind: c.kind, body: c.body }).collect(),
        }),
        robots: detections
            .robots
            .iter()
            .filter(|r| r.confidence >= min_confidence)
            .map(|r| RobotSighting { sighting: sighting(r.image, r.body) })
            .collect(),
        // The own feet and the self-localisation are not colour vision's.
        feet: None,
        localisation: None,
    }
}
