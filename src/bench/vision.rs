//! `csbp bench vision`: ms per frame of the colour vision (segmentation, blobs, every detector,
//! the percepts) on one core, at 320×240 and 640×480, p50 and p99 over varied frames.
//!
//! Budgets: 1 ms per 320×240 frame, 4 ms per 640×480 (12 fps leaves 83 ms; the 2009 ARM was
//! about 10× slower than a core of today). Baseline: classifying every pixel of the same frames
//! through the colour table and nothing else, the cost the subsampled grid avoids.

use std::hint::black_box;
use std::time::Instant;

use serde::Serialize;

use super::vision_scenes::bench_frames;
use crate::hw::camera::{CameraFrame, CameraMount, Lens, LensKind};
use crate::vision::hand_made::hand_made_table;
use crate::vision::runs::classify_at;
use crate::vision::{Vision, VisionConfig};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Frames timed per resolution (cycling through the varied scenes).
    #[arg(long, default_value_t = 3000)]
    pub iterations: u32,
}

#[derive(Debug, Serialize)]
pub struct Resolution {
    pub width: u32,
    pub height: u32,
    pub frames: u32,
    pub p50_ms: f64,
    pub p99_ms: f64,
    pub mean_ms: f64,
    pub budget_ms: f64,
    pub within_budget: bool,
    /// Pixels the vision classified per frame, as a fraction of the frame's.
    pub classified_fraction: f64,
    /// Every pixel through the colour table, nothing else (ms per frame, p50).
    pub baseline_every_pixel_ms: f64,
    /// Frames of the varied scenes in which the ball was found.
    pub ball_found_fraction: f64,
}

#[derive(Debug, Serialize)]
pub struct VisionBench {
    pub pinned_core: Option<usize>,
    pub resolutions: Vec<Resolution>,
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    let index = ((sorted.len().saturating_sub(1)) as f64 * p).round() as usize;
    sorted.get(index).copied().unwrap_or(f64::NAN)
}

fn every_pixel(vision: &Vision, frame: &CameraFrame) -> usize {
    let (width, height) = (frame.image.width() as usize, frame.image.height() as usize);
    let mut orange = 0;
    for y in 0..height {
        for x in 0..width {
            orange += usize::from(
                classify_at(&vision.table, frame.image.bytes(), width, x, y) == crate::hw::camera::ColourClass::Orange,
            );
        }
    }
    orange
}

fn measure(width: u32, height: u32, budget_ms: f64, iterations: u32) -> anyhow::Result<Resolution> {
    let lens = Lens::new(LensKind::Equidistant, width, height, 3.05)?;
    let vision = Vision::new(VisionConfig::shipped()?, hand_made_table(), lens, CameraMount { height: 0.5 });
    let frames = bench_frames(&lens, &vision.mount);
    anyhow::ensure!(!frames.is_empty(), "no bench frames");
    let mut found = 0u32;
    let mut classified = 0usize;
    for frame in &frames {
        let (percepts, detections) = vision.see(frame)?;
        found += u32::from(percepts.ball.is_some());
        classified += detections.pixels_classified;
    }
    let mut times = Vec::with_capacity(iterations as usize);
    for i in 0..iterations {
        let frame = &frames[i as usize % frames.len()];
        let started = Instant::now();
        black_box(vision.see(black_box(frame))?);
        times.push(started.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    let mut baseline = Vec::new();
    for i in 0..(iterations / 10).max(10) {
        let frame = &frames[i as usize % frames.len()];
        let started = Instant::now();
        black_box(every_pixel(&vision, black_box(frame)));
        baseline.push(started.elapsed().as_secs_f64() * 1e3);
    }
    baseline.sort_by(f64::total_cmp);
    let p99 = percentile(&times, 0.99);
    Ok(Resolution {
        width,
        height,
        frames: iterations,
        p50_ms: percentile(&times, 0.5),
        p99_ms: p99,
        mean_ms: times.iter().sum::<f64>() / times.len().max(1) as f64,
        budget_ms,
        within_budget: p99 <= budget_ms,
        classified_fraction: classified as f64 / (frames.len() as f64 * f64::from(width) * f64::from(height)),
        baseline_every_pixel_ms: percentile(&baseline, 0.5),
        ball_found_fraction: f64::from(found) / frames.len() as f64,
    })
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(args.iterations > 0, "--iterations must be at least 1");
    // One core: pin this thread to the last one, when the OS lets us.
    let pinned_core = core_affinity::get_core_ids()
        .and_then(|cores| cores.last().copied())
        .and_then(|core| core_affinity::set_for_current(core).then_some(core.id));
    let resolutions = vec![measure(320, 240, 1.0, args.iterations)?, measure(640, 480, 4.0, args.iterations)?];
    let result = VisionBench { pinned_core, resolutions };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&result)?);
    } else {
        for r in &result.resolutions {
            println!(
                "{}×{}: p50 {:.3} ms, p99 {:.3} ms per frame (budget {} ms: {}); {:.1} % of the pixels classified; \
                 baseline every pixel through the table {:.3} ms; ball found in {:.0} % of the scenes",
                r.width,
                r.height,
                r.p50_ms,
                r.p99_ms,
                r.budget_ms,
                if r.within_budget { "within" } else { "OVER" },
                r.classified_fraction * 100.0,
                r.baseline_every_pixel_ms,
                r.ball_found_fraction * 100.0
            );
        }
    }
    Ok(())
}
