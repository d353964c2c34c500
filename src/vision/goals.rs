//! Goal posts and goals: a yellow or blue blob that meets the field. The goal's posts are its
//! outermost feet (by bearing); a post is only reported where the blob does not run out of the
//! image, and a goal only when both posts are seen about a goal width apart.

use super::blobs::Blob;
use super::config::GoalParams;
use super::detections::{GoalDetection, PostDetection};
use super::feet::{feet_of, nearest, Foot};
use super::geometry::FrameGeometry;
use super::poles::goal_colour;
use super::runs::ScanRuns;
use crate::hw::camera::PixelPoint;
use crate::world::percepts::GoalColour;
use crate::world::BodyPosition;

/// The foot of a post at one side: the nearest foot among those within a few columns of the
/// outermost one (the back of the goal also meets the field, further away).
fn post_foot(feet: &[Foot], outermost: &Foot, columns: f64) -> Option<Foot> {
    let close: Vec<Foot> = feet.iter().copied().filter(|f| (f.image.x - outermost.image.x).abs() <= columns).collect();
    nearest(&close)
}

fn post(colour: GoalColour, foot: Foot, blob: &Blob, params: &GoalParams) -> PostDetection {
    PostDetection {
        colour,
        foot: foot.image,
        height_px: foot.image.y - f64::from(blob.min_y),
        body: FrameGeometry::beyond(foot.ground, params.post_radius),
        confidence: 0.8,
    }
}

/// Posts and goals of the yellow and blue blobs that are not poles.
pub fn detect_goals(
    scan: &ScanRuns,
    geometry: &FrameGeometry,
    blobs: &[Blob],
    candidates: &[usize],
    params: &GoalParams,
) -> (Vec<PostDetection>, Vec<GoalDetection>) {
    let (mut posts, mut goals) = (Vec::new(), Vec::new());
    let width = geometry.lens.width();
    let near_border = f64::from(scan.column_spacing) * 1.5;
    for &index in candidates {
        let blob = &blobs[index];
        let Some(colour) = goal_colour(blob.class) else { continue };
        if blob.samples < params.min_samples {
            continue;
        }
        let feet = feet_of(scan, geometry, &[blob]);
        if feet.is_empty() {
            continue;
        }
        let by_bearing = |a: &&Foot, b: &&Foot| a.bearing().total_cmp(&b.bearing());
        let (Some(leftmost), Some(rightmost)) = (feet.iter().max_by(by_bearing), feet.iter().min_by(by_bearing)) else {
            continue;
        };
        let columns = f64::from(scan.column_spacing) * 2.5;
        let left_cut = f64::from(blob.min_x) < near_border;
        let right_cut = f64::from(blob.max_x) + 1.0 > f64::from(width) - near_border;
        let left =
            (!left_cut).then(|| post_foot(&feet, leftmost, columns)).flatten().map(|f| post(colour, f, blob, params));
        let right =
            (!right_cut).then(|| post_foot(&feet, rightmost, columns)).flatten().map(|f| post(colour, f, blob, params));
        let thin = f64::from(blob.width()) <= columns * 2.0;
        match (left, right) {
            (Some(l), Some(r)) if !thin => {
                let apart = (l.body.x - r.body.x).hypot(l.body.y - r.body.y);
                let error = (apart - params.goal_width).abs() / params.goal_width;
                if error <= params.width_tolerance {
                    let confidence = (1.0 - error / params.width_tolerance).clamp(0.3, 1.0);
                    let (cx, cy) = blob.centre();
                    goals.push(GoalDetection {
                        colour,
                        image: PixelPoint { x: cx, y: cy },
                        width_px: f64::from(blob.width()),
                        left: l,
                        right: r,
                        body: BodyPosition { x: (l.body.x + r.body.x) / 2.0, y: (l.body.y + r.body.y) / 2.0 },
                        confidence,
                    });
                }
                posts.push(l);
                posts.push(r);
            }
            // A thin blob is one post (the other out of view or hidden).
            (Some(l), _) => posts.push(l),
            (None, Some(r)) => posts.push(r),
            (None, None) => {}
        }
    }
    (posts, goals)
}
