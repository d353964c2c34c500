//! Robots (obstacles): dark blobs, with the cyan or magenta blobs of their team markers; blobs
//! close to each other are one robot (a marker band splits the dark body in two on the grid).

use super::blobs::Blob;
use super::config::RobotParams;
use super::detections::RobotDetection;
use super::feet::{feet_of, nearest};
use super::geometry::FrameGeometry;
use super::runs::ScanRuns;
use crate::hw::camera::{ColourClass, PixelPoint};

/// Robots among the dark, cyan and magenta blobs (indices into `blobs`).
pub fn detect_robots(
    scan: &ScanRuns,
    geometry: &FrameGeometry,
    blobs: &[Blob],
    candidates: &[usize],
    params: &RobotParams,
) -> Vec<RobotDetection> {
    let margin = params.marker_margin_px as u16;
    let mut group: Vec<usize> = (0..candidates.len()).collect();
    for i in 0..candidates.len() {
        for j in i + 1..candidates.len() {
            if blobs[candidates[i]].near(&blobs[candidates[j]], margin) {
                let (gi, gj) = (group[i], group[j]);
                for g in group.iter_mut() {
                    if *g == gj {
                        *g = gi;
                    }
                }
            }
        }
    }
    let mut groups = group.clone();
    groups.sort_unstable();
    groups.dedup();
    let mut robots = Vec::new();
    for g in groups {
        let members: Vec<&Blob> =
            (0..candidates.len()).filter(|&i| group[i] == g).map(|i| &blobs[candidates[i]]).collect();
        let dark: u32 = members.iter().filter(|b| b.class == ColourClass::Dark).map(|b| b.samples).sum();
        if dark < params.min_samples {
            continue;
        }
        let (cyan, magenta) = members.iter().fold((0, 0), |(c, m), b| match b.class {
            ColourClass::Cyan => (c + b.samples, m),
            ColourClass::Magenta => (c, m + b.samples),
            _ => (c, m),
        });
        let marker = match (cyan, magenta) {
            (0, 0) => None,
            (c, m) if c >= m => Some(ColourClass::Cyan),
            _ => Some(ColourClass::Magenta),
        };
        let Some(foot) = nearest(&feet_of(scan, geometry, &members)) else { continue };
        let min_x = members.iter().map(|b| b.min_x).min().unwrap_or(0);
        let max_x = members.iter().map(|b| b.max_x).max().unwrap_or(0);
        let min_y = members.iter().map(|b| b.min_y).min().unwrap_or(0);
        let max_y = members.iter().map(|b| b.max_y).max().unwrap_or(0);
        let confidence =
            (f64::from(dark) / f64::from(params.min_samples * 4)).min(1.0) * if marker.is_some() { 1.0 } else { 0.8 };
        robots.push(RobotDetection {
            foot: foot.image,
            image: PixelPoint {
                x: (f64::from(min_x) + f64::from(max_x) + 1.0) / 2.0,
                y: (f64::from(min_y) + f64::from(max_y) + 1.0) / 2.0,
            },
            width_px: f64::from(max_x - min_x + 1),
            height_px: f64::from(max_y - min_y + 1),
            marker,
            body: FrameGeometry::beyond(foot.ground, params.radius),
            confidence,
        });
    }
    robots
}
