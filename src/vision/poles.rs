//! The two poles beside the half-way line: striped, a band of the other colour between two bands
//! of the pole's own colour (yellow–blue–yellow is the yellow pole). On the grid that is yellow
//! and blue blobs stacked on top of each other; a goal is one colour only.

use super::blobs::Blob;
use super::config::PoleParams;
use super::detections::PoleDetection;
use super::feet::{feet_of, nearest};
use super::geometry::FrameGeometry;
use super::runs::ScanRuns;
use crate::hw::camera::{ColourClass, PixelPoint};
use crate::world::percepts::GoalColour;

pub fn goal_colour(class: ColourClass) -> Option<GoalColour> {
    match class {
        ColourClass::Yellow => Some(GoalColour::Yellow),
        ColourClass::Blue => Some(GoalColour::Blue),
        _ => None,
    }
}

/// Two bands of different colours, one on top of the other.
fn stacked(a: &Blob, b: &Blob, gap: u16) -> bool {
    a.class != b.class
        && a.min_x <= b.max_x.saturating_add(gap)
        && b.min_x <= a.max_x.saturating_add(gap)
        && a.min_y <= b.max_y.saturating_add(gap)
        && b.min_y <= a.max_y.saturating_add(gap)
}

/// The poles among the yellow and blue blobs (indices into `blobs`), and the blobs they used.
pub fn detect_poles(
    scan: &ScanRuns,
    geometry: &FrameGeometry,
    blobs: &[Blob],
    candidates: &[usize],
    params: &PoleParams,
) -> (Vec<PoleDetection>, Vec<usize>) {
    let bands: Vec<usize> =
        candidates.iter().copied().filter(|&i| blobs[i].samples >= params.min_band_samples).collect();
    let gap = params.band_gap_px as u16;
    let mut group: Vec<usize> = (0..bands.len()).collect();
    for i in 0..bands.len() {
        for j in i + 1..bands.len() {
            if stacked(&blobs[bands[i]], &blobs[bands[j]], gap) {
                let (gi, gj) = (group[i], group[j]);
                for g in group.iter_mut() {
                    if *g == gj {
                        *g = gi;
                    }
                }
            }
        }
    }
    let mut poles = Vec::new();
    let mut used = Vec::new();
    let mut seen_groups: Vec<usize> = group.clone();
    seen_groups.sort_unstable();
    seen_groups.dedup();
    for g in seen_groups {
        let mut members: Vec<&Blob> = (0..bands.len()).filter(|&i| group[i] == g).map(|i| &blobs[bands[i]]).collect();
        if members.len() < 2 {
            continue;
        }
        members.sort_by_key(|blob| blob.max_y);
        let Some(bottom) = members.last() else { continue };
        let Some(colour) = goal_colour(bottom.class) else { continue };
        let Some(foot) = nearest(&feet_of(scan, geometry, &[bottom])) else { continue };
        let top = members.iter().map(|blob| blob.min_y).min().unwrap_or(bottom.min_y);
        let min_x = members.iter().map(|blob| blob.min_x).min().unwrap_or(bottom.min_x);
        let max_x = members.iter().map(|blob| blob.max_x).max().unwrap_or(bottom.max_x);
        let image = PixelPoint {
            x: (f64::from(min_x) + f64::from(max_x) + 1.0) / 2.0,
            y: (f64::from(top) + foot.image.y) / 2.0,
        };
        let confidence = if members.len() >= 3 { 1.0 } else { 0.6 };
        poles.push(PoleDetection {
            colour,
            foot: foot.image,
            image,
            height_px: foot.image.y - f64::from(top),
            body: FrameGeometry::beyond(foot.ground, params.radius),
            confidence,
        });
        used.extend((0..bands.len()).filter(|&i| group[i] == g).map(|i| bands[i]));
    }
    (poles, used)
}
