//! One frame through the vision: scan-line segmentation on the grid, blobs, the detectors, and
//! the percepts the planning stack reads.

use super::ball::detect_ball;
use super::blobs::{find_blobs, is_object_class};
use super::colour_table::ColourTable;
use super::config::VisionConfig;
use super::detections::Detections;
use super::field_lines::{field_border, line_points};
use super::geometry::FrameGeometry;
use super::goals::detect_goals;
use super::line_crossings::line_crossings;
use super::percepts::to_percepts;
use super::poles::detect_poles;
use super::robots::detect_robots;
use super::runs::ScanRuns;
use crate::hw::camera::{CameraFrame, CameraMount, ColourClass, Lens};
use crate::world::Percepts;

/// A frame the vision cannot read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VisionError {
    #[error("camera frame of {actual_width}×{actual_height}, the lens is calibrated for {width}×{height}")]
    WrongSize { width: u32, height: u32, actual_width: u32, actual_height: u32 },
}

/// The vision of one robot: its configuration, colour table, lens and camera mount.
#[derive(Debug, Clone)]
pub struct Vision {
    pub config: VisionConfig,
    pub table: ColourTable,
    pub lens: Lens,
    pub mount: CameraMount,
}

impl Vision {
    pub fn new(config: VisionConfig, table: ColourTable, lens: Lens, mount: CameraMount) -> Vision {
        Vision { config, table, lens, mount }
    }

    /// The camera geometry of a frame.
    pub fn geometry(&self, frame: &CameraFrame) -> FrameGeometry {
        FrameGeometry { lens: self.lens, mount: self.mount, head: frame.head }
    }

    /// The percepts of one frame, with the detections they came from.
    pub fn see(&self, frame: &CameraFrame) -> Result<(Percepts, Detections), VisionError> {
        let detections = self.detect(frame)?;
        let geometry = self.geometry(frame);
        let percepts = to_percepts(&detections, &geometry, frame.exposure, self.config.confidence.min_percept);
        Ok((percepts, detections))
    }

    /// Everything the vision finds in one frame.
    pub fn detect(&self, frame: &CameraFrame) -> Result<Detections, VisionError> {
        let image = &frame.image;
        if image.width() != self.lens.width() || image.height() != self.lens.height() {
            return Err(VisionError::WrongSize {
                width: self.lens.width(),
                height: self.lens.height(),
                actual_width: image.width(),
                actual_height: image.height(),
            });
        }
        let geometry = self.geometry(frame);
        let scan = ScanRuns::scan(image, &self.table, &geometry, &self.config);
        let blobs = find_blobs(&scan);
        let of = |classes: &[ColourClass]| -> Vec<usize> {
            (0..blobs.len()).filter(|&i| classes.contains(&blobs[i].class)).collect()
        };
        let mut detections = Detections { pixels_classified: scan.samples, ..Detections::default() };
        for index in of(&[ColourClass::Orange]) {
            let (ball, classified) = detect_ball(image, &self.table, &geometry, &blobs[index], &self.config.ball);
            detections.pixels_classified += classified;
            if let Some(ball) = ball {
                if detections.ball.as_ref().map_or(true, |best| ball.confidence > best.confidence) {
                    detections.ball = Some(ball);
                }
            }
        }
        let coloured = of(&[ColourClass::Yellow, ColourClass::Blue]);
        let (poles, used) = detect_poles(&scan, &geometry, &blobs, &coloured, &self.config.poles);
        detections.poles = poles;
        let goal_blobs: Vec<usize> = coloured.into_iter().filter(|i| !used.contains(i)).collect();
        let (posts, goals) = detect_goals(&scan, &geometry, &blobs, &goal_blobs, &self.config.goals);
        detections.posts = posts;
        detections.goals = goals;
        let robot_blobs = of(&[ColourClass::Dark, ColourClass::Cyan, ColourClass::Magenta]);
        detections.robots = detect_robots(&scan, &geometry, &blobs, &robot_blobs, &self.config.robots);
        detections.field_border = field_border(&scan, &geometry, &self.config.lines);
        detections.line_points = line_points(&scan, &geometry, &self.config.lines);
        detections.crossings = line_crossings(&detections.line_points, &self.config.crossings);
        debug_assert!(blobs.iter().all(|b| is_object_class(b.class)));
        Ok(detections)
    }
}
