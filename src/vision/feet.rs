//! Where a blob meets the field: the lower ends of its vertical runs that have green (or a white
//! line) right below them. An upright object's nearest such point on the floor is its foot.

use super::blobs::Blob;
use super::geometry::FrameGeometry;
use super::runs::{Direction, ScanRuns};
use crate::hw::camera::{ColourClass, PixelPoint};
use crate::world::BodyPosition;

/// One point where a blob meets the field, in the image and on the floor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Foot {
    pub image: PixelPoint,
    pub ground: BodyPosition,
}

impl Foot {
    pub fn distance(&self) -> f64 {
        self.ground.x.hypot(self.ground.y)
    }

    pub fn bearing(&self) -> f64 {
        self.ground.y.atan2(self.ground.x)
    }
}

/// Every foot point of the blobs in `blobs` (several blobs of one object), ordered by column.
pub fn feet_of(scan: &ScanRuns, geometry: &FrameGeometry, blobs: &[&Blob]) -> Vec<Foot> {
    let mut feet = Vec::new();
    for blob in blobs {
        for &index in &blob.runs {
            let run = scan.runs[index];
            let line = scan.line_of(&run);
            if line.direction != Direction::Vertical {
                continue;
            }
            let Some(below) = scan.neighbour(index, true) else { continue };
            if !matches!(below.class, ColourClass::Field | ColourClass::White) {
                continue;
            }
            let image = PixelPoint {
                x: f64::from(line.position) + 0.5,
                y: (f64::from(run.end) + f64::from(below.start)) / 2.0 + 0.5,
            };
            if let Some(ground) = geometry.ground(image, 0.0) {
                feet.push(Foot { image, ground });
            }
        }
    }
    feet.sort_by(|a, b| a.image.x.total_cmp(&b.image.x).then(a.image.y.total_cmp(&b.image.y)));
    feet
}

/// The nearest of `feet` on the floor.
pub fn nearest(feet: &[Foot]) -> Option<Foot> {
    feet.iter().copied().min_by(|a, b| a.distance().total_cmp(&b.distance()))
}
