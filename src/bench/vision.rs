//! `csbp bench vision`: ms per frame of the colour vision (segmentation, blobs, every detector,
//! the percepts) on one core, at 320×240 and 640×480, p50 and p99 over varied frames.
//!
//! Budgets: 1 ms per 320×240 frame, 4 ms per 640×480 (12 fps leaves 83 ms; the 2009 ARM was
//! about 10× slower than a core of today). Baseline: classifying every pixel of the same frames
//! through the colour table and nothing else, the cost the subsampled grid avoids.
//!
//! The frames are seeded rendered scenes (`rendered_scenes`), so the bench also reports how well
//! the ball is found: per distance bin the share of frames showing the ball in which it was
//! found, and the distance error; and the frames without a ball in which one was reported.

use std::hint::black_box;
use std::time::Instant;

use serde::Serialize;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::rendered_scenes::{random_scene, TruthScene};
use crate::hw::camera::CameraFrame;
use crate::sim::config::SimConfig;
use crate::sim::render::{Renderer, SceneObject};
use crate::vision::line_crossings::line_crossings;
use crate::vision::runs::classify_at;
use crate::vision::{table_file, Vision, VisionConfig};
use crate::vocabulary::robot::Generation;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Frames timed per resolution (cycling through the varied scenes).
    #[arg(long, default_value_t = 3000)]
    pub iterations: u32,
    /// Rendered scenes per resolution.
    #[arg(long, default_value_t = 300)]
    pub scenes: u32,
    /// Seed of the scenes.
    #[arg(long, default_value_t = 7)]
    pub seed: u64,
}

/// How well the ball was found at one range of distances.
#[derive(Debug, Serialize)]
pub struct DistanceBin {
    pub from_m: f64,
    pub to_m: f64,
    /// Frames showing at least 2 pixels of the ball, and those in which it was found.
    pub shown: u32,
    pub found: u32,
    pub detection_rate: f64,
    /// |found distance − true distance| (m): mean and 90th percentile; bearing error (rad) mean.
    pub distance_error_mean_m: f64,
    pub distance_error_p90_m: f64,
    pub bearing_error_mean_rad: f64,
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
    /// Of the frame's time: the line crossings from its line points (ms per frame, p50), on
    /// the same frames.
    pub crossings_p50_ms: f64,
    pub ball_by_distance: Vec<DistanceBin>,
    /// Frames without the ball in view in which a ball was reported.
    pub frames_without_ball: u32,
    pub false_balls: u32,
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

const BINS: [(f64, f64); 4] = [(0.2, 0.6), (0.6, 1.5), (1.5, 3.0), (3.0, 4.6)];

fn ball_quality(vision: &Vision, scenes: &[TruthScene]) -> anyhow::Result<(Vec<DistanceBin>, u32, u32)> {
    let mut errors: Vec<Vec<(f64, f64)>> = vec![Vec::new(); BINS.len()];
    let mut shown = [0u32; BINS.len()];
    let (mut without, mut false_balls) = (0, 0);
    for scene in scenes {
        let (percepts, _) = vision.see(&scene.rendered.frame)?;
        let visible = scene.rendered.labels.count(SceneObject::Ball) >= 2;
        match (scene.ball_body, visible) {
            (Some((x, y)), true) => {
                let distance = x.hypot(y);
                let Some(bin) = BINS.iter().position(|(a, b)| distance >= *a && distance < *b) else { continue };
                shown[bin] += 1;
                if let Some(ball) = percepts.ball {
                    let d = (ball.body.x.hypot(ball.body.y) - distance).abs();
                    let b = crate::world::geometry::normalize_angle(ball.body.y.atan2(ball.body.x) - y.atan2(x)).abs();
                    errors[bin].push((d, b));
                }
            }
            _ => {
                without += 1;
                false_balls += u32::from(percepts.ball.is_some());
            }
        }
    }
    let bins = BINS
        .iter()
        .zip(errors.iter_mut().zip(shown))
        .map(|(&(from_m, to_m), (errors, shown))| {
            let found = errors.len() as u32;
            let mean = |f: &dyn Fn(&(f64, f64)) -> f64| errors.iter().map(f).sum::<f64>() / errors.len().max(1) as f64;
            let (distance_error_mean_m, bearing_error_mean_rad) = (mean(&|e| e.0), mean(&|e| e.1));
            let mut distances: Vec<f64> = errors.iter().map(|e| e.0).collect();
            distances.sort_by(f64::total_cmp);
            DistanceBin {
                from_m,
                to_m,
                shown,
                found,
                detection_rate: f64::from(found) / f64::from(shown.max(1)),
                distance_error_mean_m,
                distance_error_p90_m: percentile(&distances, 0.9),
                bearing_error_mean_rad,
            }
        })
        .collect();
    Ok((bins, without, false_balls))
}

fn measure(width: u32, height: u32, budget_ms: f64, args: &Args) -> anyhow::Result<Resolution> {
    let sim = SimConfig::defaults()?;
    let renderer = Renderer::with_resolution(Generation::Gen2009, &sim, width, height)?;
    let config = VisionConfig::shipped()?;
    let table = table_file::load(&config.colour_table_file(Generation::Gen2009, 1))?;
    let vision = Vision::new(config, table, *renderer.lens(), renderer.mount());
    let mut rng = ChaCha8Rng::seed_from_u64(args.seed);
    let scenes = (0..args.scenes.max(1))
        .map(|_| random_scene(&renderer, renderer.config(), &mut rng))
        .collect::<Result<Vec<_>, _>>()?;
    let frames: Vec<&CameraFrame> = scenes.iter().map(|s| &s.rendered.frame).collect();
    let mut classified = 0usize;
    let mut line_points = Vec::with_capacity(frames.len());
    for frame in &frames {
        let detections = vision.detect(frame)?;
        classified += detections.pixels_classified;
        line_points.push(detections.line_points);
    }
    let iterations = args.iterations;
    let mut times = Vec::with_capacity(iterations as usize);
    for i in 0..iterations {
        let frame = frames[i as usize % frames.len()];
        let started = Instant::now();
        black_box(vision.see(black_box(frame))?);
        times.push(started.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    let mut baseline = Vec::new();
    for i in 0..(iterations / 10).max(10) {
        let frame = frames[i as usize % frames.len()];
        let started = Instant::now();
        black_box(every_pixel(&vision, black_box(frame)));
        baseline.push(started.elapsed().as_secs_f64() * 1e3);
    }
    baseline.sort_by(f64::total_cmp);
    let mut crossings = Vec::new();
    for i in 0..iterations {
        let points = &line_points[i as usize % line_points.len()];
        let started = Instant::now();
        black_box(line_crossings(black_box(points), &vision.config.crossings));
        crossings.push(started.elapsed().as_secs_f64() * 1e3);
    }
    crossings.sort_by(f64::total_cmp);
    let p99 = percentile(&times, 0.99);
    let (ball_by_distance, frames_without_ball, false_balls) = ball_quality(&vision, &scenes)?;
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
        crossings_p50_ms: percentile(&crossings, 0.5),
        ball_by_distance,
        frames_without_ball,
        false_balls,
    })
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(args.iterations > 0, "--iterations must be at least 1");
    // One core: pin this thread to the last one, when the OS lets us.
    let pinned_core = core_affinity::get_core_ids()
        .and_then(|cores| cores.last().copied())
        .and_then(|core| core_affinity::set_for_current(core).then_some(core.id));
    let resolutions = vec![measure(320, 240, 1.0, &args)?, measure(640, 480, 4.0, &args)?];
    let result = VisionBench { pinned_core, resolutions };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&result)?);
    } else {
        for r in &result.resolutions {
            println!(
                "{}×{}: p50 {:.3} ms, p99 {:.3} ms per frame (budget {} ms: {}); {:.1} % of the pixels classified; \
                 baseline every pixel through the table {:.3} ms; of the frame, line crossings p50 {:.3} ms; \
                 balls reported in {} of {} frames without one",
                r.width,
                r.height,
                r.p50_ms,
                r.p99_ms,
                r.budget_ms,
                if r.within_budget { "within" } else { "OVER" },
                r.classified_fraction * 100.0,
                r.baseline_every_pixel_ms,
                r.crossings_p50_ms,
                r.false_balls,
                r.frames_without_ball
            );
            for bin in &r.ball_by_distance {
                println!(
                    "  ball {:.1}–{:.1} m: found in {}/{} ({:.0} %), distance error mean {:.3} m, p90 {:.3} m, bearing error mean {:.3} rad",
                    bin.from_m,
                    bin.to_m,
                    bin.found,
                    bin.shown,
                    bin.detection_rate * 100.0,
                    bin.distance_error_mean_m,
                    bin.distance_error_p90_m,
                    bin.bearing_error_mean_rad
                );
            }
        }
    }
    Ok(())
}
