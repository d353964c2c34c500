//! The field border (where the green begins, seen down each vertical scan line) and line
//! points (the middle of a short white run between green ones, on any scan line).

use super::config::LineParams;
use super::detections::FieldPoint;
use super::geometry::FrameGeometry;
use super::runs::{Direction, ScanRuns};
use crate::hw::camera::{ColourClass, PixelPoint};

/// The border points: per vertical line, the start of its first long green run, when the line
/// does not already start in green.
pub fn field_border(scan: &ScanRuns, geometry: &FrameGeometry, params: &LineParams) -> Vec<FieldPoint> {
    let step = scan.step.max(1);
    let mut points = Vec::new();
    for line in scan.vertical() {
        let first_green = scan.runs[line.runs.clone()].iter().find(|run| {
            run.class == ColourClass::Field && u32::from((run.end - run.start) / step + 1) >= params.border_min_samples
        });
        let Some(run) = first_green else { continue };
        if run.start == line.first {
            continue;
        }
        let image = PixelPoint { x: f64::from(line.position) + 0.5, y: f64::from(run.start) };
        if let Some(body) = geometry.ground(image, 0.0) {
            points.push(FieldPoint { image, body });
        }
    }
    points
}

/// Line points on every scan line.
pub fn line_points(scan: &ScanRuns, geometry: &FrameGeometry, params: &LineParams) -> Vec<FieldPoint> {
    let mut points = Vec::new();
    for (index, run) in scan.runs.iter().enumerate() {
        if run.class != ColourClass::White || u32::from(run.end - run.start) + 1 > params.max_line_run_px {
            continue;
        }
        let green = |after| scan.neighbour(index, after).is_some_and(|n| n.class == ColourClass::Field);
        if !(green(false) && green(true)) {
            continue;
        }
        let line = scan.line_of(run);
        let middle = (f64::from(run.start) + f64::from(run.end)) / 2.0 + 0.5;
        let position = f64::from(line.position) + 0.5;
        let image = match line.direction {
            Direction::Vertical => PixelPoint { x: position, y: middle },
            Direction::Horizontal => PixelPoint { x: middle, y: position },
        };
        if let Some(body) = geometry.ground(image, 0.0) {
            points.push(FieldPoint { image, body });
        }
    }
    points
}
