//! Fitting the simulator's analytic camera model (`[perception.gen2009]` in
//! configs/sim/perception.toml) to the robot's own vision: seeded scenes are rendered, the
//! vision reads each frame, and its ball is compared with the truth and with where the model
//! would have put it. The model's parameters are read off the samples —
//!
//! * `ball_max_range`: the far end of the distance bins (from the robot outwards) in which the
//!   vision finds at least half as many balls as close by;
//! * `fov_edge`: the same along the image's border share (the larger image coordinate of the
//!   model's ±1 image), where the fisheye squeezes the ball to a few pixels;
//! * `ball_detection_probability`: the share of balls the vision finds inside both;
//! * `ball_noise_base` + `ball_noise_per_metre` · distance: the per-axis error of the found
//!   balls near the image centre, a line fitted through the distance bins, and
//!   `image_edge_noise` the growth towards the border on top of it;
//! * `ball_false_positive_rate`: frames with a ball the vision saw where none was.
//!
//! The ball is what the planning stack acts on first; the goals', poles' and robots' detection
//! probability and noise are not fitted here.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::clock::Timestamp;
use crate::hw::camera::HeadJoints;
use crate::sim::config::{CameraConfig, SimConfig};
use crate::sim::field::{AbsolutePose, Field};
use crate::sim::perception::{Camera, HeadAngles, Scene, Viewer};
use crate::sim::render::{CameraMotion, CameraView, Lighting, RenderScene, Renderer, SceneBall, SceneRobot};
use crate::vision::{table_file, Vision, VisionConfig};
use crate::vocabulary::robot::{Generation, TeamColour};

/// Width of a distance bin (m) and of a border-share bin.
const DISTANCE_BIN: f64 = 0.5;
const BORDER_BIN: f64 = 0.1;
/// Farthest ball the scenes place (m).
const FARTHEST: f64 = 5.0;
/// A bin counts as seeing when it finds at least this share of the near, central rate.
const HALF: f64 = 0.5;

/// One rendered scene: the ball's truth, the model's view of it, what the vision made of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallSample {
    /// Present on the field, in the model's full image (±1), not hidden by a robot.
    pub visible: bool,
    pub distance: f64,
    /// The model's border share (0 centre, 1 the lens's border).
    pub border: f64,
    /// The vision's ball minus the truth (body frame, m), when it found this ball.
    pub error: Option<(f64, f64)>,
    /// The vision saw a ball that is not there (none in the scene, or far from it).
    pub false_ball: bool,
}

/// One distance bin of the measured ball: detection rate and error.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DistanceBin {
    pub from_m: f64,
    pub to_m: f64,
    pub shown: usize,
    pub found: usize,
    pub detection_rate: f64,
    /// Root mean square of the per-axis error (m) of the found balls.
    pub error_rms_m: f64,
    /// Mean distance error (m) of the found balls.
    pub distance_error_mean_m: f64,
}

/// The fitted model and what it was fitted from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PerceptionFit {
    pub model: CameraConfig,
    pub scenes: usize,
    pub visible: usize,
    pub found: usize,
    pub false_balls: usize,
    pub by_distance: Vec<DistanceBin>,
}

/// The vision of robot 1 of the 2009 team with the shipped colour table, on `renderer`'s camera.
pub fn shipped_vision(renderer: &Renderer) -> anyhow::Result<Vision> {
    let config = VisionConfig::shipped()?;
    let table = table_file::load(&config.colour_table_file(Generation::Gen2009, 1))?;
    Ok(Vision::new(config, table, *renderer.lens(), renderer.mount()))
}

/// Renders `scenes` seeded scenes for the 2009 camera and has `vision` read them.
pub fn sample(sim: &SimConfig, vision: &Vision, scenes: usize, seed: u64) -> anyhow::Result<Vec<BallSample>> {
    let renderer = Renderer::for_profile(Generation::Gen2009, sim)?;
    let field = Field::new(&sim.field);
    // The model's geometry over its whole image: the fit finds where the vision stops seeing.
    let camera = Camera::new(&CameraConfig { fov_edge: 1.0, ..sim.perception.gen2009.clone() });
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (ball_radius, robot_radius) = (sim.ball.radius, sim.physics.robot_radius);
    let mut samples = Vec::with_capacity(scenes);
    for _ in 0..scenes {
        let body = AbsolutePose::new(
            rng.gen_range(-2.8..2.8),
            rng.gen_range(-1.9..1.9),
            rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI),
        );
        let head = HeadJoints { pan: rng.gen_range(-1.2..1.2), tilt: rng.gen_range(0.0..0.8) };
        let distance: f64 = rng.gen_range(0.2..FARTHEST);
        // Beyond the lens's half opening angle too: the fit finds the edge.
        let bearing = head.pan + rng.gen_range(-1.75..1.75);
        let present = rng.gen::<f64>() < 0.92;
        let ball_at = body.body_to_absolute(distance * bearing.cos(), distance * bearing.sin());
        let on_carpet = ball_at.x.abs() < 3.6 && ball_at.y.abs() < 2.6;
        let ball = (present && on_carpet).then_some(SceneBall { position: ball_at, radius: ball_radius });
        let mut robots = Vec::new();
        for index in 0..rng.gen_range(0..=2) {
            let (d, b): (f64, f64) = (rng.gen_range(0.5..3.0), head.pan + rng.gen_range(-1.5..1.5));
            let position = body.body_to_absolute(d * b.cos(), d * b.sin());
            let team = if index % 2 == 0 { TeamColour::Blue } else { TeamColour::Red };
            if ball.map_or(true, |ball| ball.position.distance(position) > 0.25) {
                robots.push(SceneRobot { position, radius: robot_radius, team });
            }
        }
        let motion = if rng.gen::<f64>() < 0.2 {
            CameraMotion { pan_rate: rng.gen_range(-3.0..3.0), tilt_rate: 0.0, turn_rate: 0.0 }
        } else {
            CameraMotion::default()
        };
        let lighting = Lighting::draw(&sim.render.lighting, &mut rng);
        let view = CameraView { body, head, motion };
        let scene = RenderScene { ball, robots };
        let frame = renderer.render_frame(&scene, &view, &lighting, Timestamp::ZERO, &mut rng)?;
        let (percepts, _) = vision.see(&frame)?;
        let seen = percepts.ball.map(|b| (b.body.x, b.body.y));

        let blockers: Vec<_> = scene.robots.iter().map(|r| (r.position, r.radius)).collect();
        let model_scene = Scene { field: &field, ball: ball.map(|b| b.position), ball_radius, robots: &blockers };
        let viewer = Viewer { pose: body, head: HeadAngles { pan: head.pan, tilt: head.tilt }, feet: None };
        let truth = ball.map(|b| body.absolute_to_body(b.position));
        let (visible, border) = match ball {
            Some(b) => {
                let model = camera.ball_view(&viewer, &model_scene, b.position);
                let border = model.image.map_or(f64::INFINITY, Camera::border_share);
                (model.image.is_some() && !model.occluded && model.distance >= camera.config.min_range, border)
            }
            None => (false, f64::INFINITY),
        };
        let error = match (seen, truth) {
            (Some(s), Some(t)) => {
                let error = (s.0 - t.0, s.1 - t.1);
                // A ball found within this of the truth is this ball; farther, another thing.
                (error.0.hypot(error.1) <= 0.2 + 0.25 * distance).then_some(error)
            }
            _ => None,
        };
        samples.push(BallSample { visible, distance, border, error, false_ball: seen.is_some() && error.is_none() });
    }
    Ok(samples)
}

/// Rate of `found` among `shown`, 0 for none shown.
fn rate(found: usize, shown: usize) -> f64 {
    if shown == 0 {
        0.0
    } else {
        found as f64 / shown as f64
    }
}

/// The end of the run of bins from the first outwards whose detection rate is at least half
/// `reference`; `bins` are (upper edge, shown, found).
fn seeing_edge(bins: &[(f64, usize, usize)], reference: f64) -> f64 {
    let mut edge = bins.first().map_or(0.0, |b| b.0);
    for &(upper, shown, found) in bins {
        // A bin with too few samples to tell continues the run.
        if shown >= 5 && rate(found, shown) < HALF * reference {
            break;
        }
        edge = upper;
    }
    edge
}

/// Mean of the per-axis squared error of a found ball.
fn squared(error: (f64, f64)) -> f64 {
    (error.0 * error.0 + error.1 * error.1) / 2.0
}

/// Fits the model to `samples`, keeping the rest of `shipped` (rate, lens, other ranges).
pub fn fit(samples: &[BallSample], shipped: &CameraConfig) -> PerceptionFit {
    let visible: Vec<&BallSample> = samples.iter().filter(|s| s.visible).collect();
    let count = |filter: &dyn Fn(&BallSample) -> bool| {
        let shown = visible.iter().filter(|s| filter(s)).count();
        let found = visible.iter().filter(|s| filter(s) && s.error.is_some()).count();
        (shown, found)
    };
    let (near_shown, near_found) = count(&|s| s.distance <= 2.0 && s.border <= 0.5);
    let reference = rate(near_found, near_shown);
    let distance_bins = (FARTHEST / DISTANCE_BIN).ceil() as usize;
    let range_bins: Vec<(f64, usize, usize)> = (0..distance_bins)
        .map(|k| {
            let (from, to) = (k as f64 * DISTANCE_BIN, (k + 1) as f64 * DISTANCE_BIN);
            let (shown, found) = count(&|s| s.distance >= from && s.distance < to && s.border <= 0.6);
            (to, shown, found)
        })
        .collect();
    let ball_max_range = seeing_edge(&range_bins, reference).max(shipped.min_range);
    let border_bins: Vec<(f64, usize, usize)> = (0..(1.0 / BORDER_BIN).round() as usize)
        .map(|k| {
            let (from, to) = (k as f64 * BORDER_BIN, (k + 1) as f64 * BORDER_BIN);
            let (shown, found) =
                count(&|s| s.border >= from && s.border < to + 1e-9 && s.distance <= ball_max_range.min(3.0));
            (to, shown, found)
        })
        .collect();
    let fov_edge = seeing_edge(&border_bins, reference).clamp(0.1, 1.0);
    let inside = |s: &BallSample| s.distance <= ball_max_range && s.border <= fov_edge;
    let (shown, found) = count(&inside);
    let detection_probability = rate(found, shown);

    // The noise near the image centre: a line through the distance bins' RMS errors.
    let errors: Vec<(f64, f64, f64)> = visible
        .iter()
        .filter(|s| inside(s))
        .filter_map(|s| s.error.map(|e| (s.distance, s.border, squared(e))))
        .collect();
    let (mut sw, mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for k in 0..distance_bins {
        let (from, to) = (k as f64 * DISTANCE_BIN, (k + 1) as f64 * DISTANCE_BIN);
        let bin: Vec<&(f64, f64, f64)> = errors.iter().filter(|e| e.0 >= from && e.0 < to && e.1 <= 0.5).collect();
        if bin.len() < 3 {
            continue;
        }
        let w = bin.len() as f64;
        let x = bin.iter().map(|e| e.0).sum::<f64>() / w;
        let y = (bin.iter().map(|e| e.2).sum::<f64>() / w).sqrt();
        (sw, sx, sy, sxx, sxy) = (sw + w, sx + w * x, sy + w * y, sxx + w * x * x, sxy + w * x * y);
    }
    let denominator = sw * sxx - sx * sx;
    let (noise_base, noise_per_metre) = if sw > 0.0 && denominator.abs() > 1e-12 {
        let slope = ((sw * sxy - sx * sy) / denominator).max(0.0);
        (((sy - slope * sx) / sw).max(0.0), slope)
    } else {
        (shipped.ball_noise_base, shipped.ball_noise_per_metre)
    };
    // Towards the border: (1 + k·b²) fitted through the border bins' error ratios.
    let (mut num, mut den) = (0.0, 0.0);
    for k in 0..(1.0 / BORDER_BIN).round() as usize {
        let (from, to) = (k as f64 * BORDER_BIN, (k + 1) as f64 * BORDER_BIN);
        let ratios: Vec<f64> = errors
            .iter()
            .filter(|e| e.1 >= from && e.1 < to)
            .map(|e| e.2 / (noise_base + noise_per_metre * e.0).max(1e-4).powi(2))
            .collect();
        if ratios.len() < 3 {
            continue;
        }
        let w = ratios.len() as f64;
        let b = (from + to) / 2.0;
        let excess = (ratios.iter().sum::<f64>() / w).sqrt() - 1.0;
        num += w * b * b * excess;
        den += w * b.powi(4);
    }
    let image_edge_noise = if den > 0.0 { (num / den).clamp(0.0, 10.0) } else { 0.0 };
    let false_balls = samples.iter().filter(|s| s.false_ball).count();
    let model = CameraConfig {
        ball_max_range,
        fov_edge,
        ball_detection_probability: detection_probability,
        ball_noise_base: noise_base,
        ball_noise_per_metre: noise_per_metre,
        image_edge_noise,
        ball_false_positive_rate: rate(false_balls, samples.len()),
        ..shipped.clone()
    };
    PerceptionFit {
        model,
        scenes: samples.len(),
        visible: visible.len(),
        found: visible.iter().filter(|s| s.error.is_some()).count(),
        false_balls,
        by_distance: by_distance(&visible),
    }
}

/// Detection rate and errors by distance, over the model's whole image.
fn by_distance(visible: &[&BallSample]) -> Vec<DistanceBin> {
    (0..(FARTHEST / DISTANCE_BIN).ceil() as usize)
        .map(|k| {
            let (from, to) = (k as f64 * DISTANCE_BIN, (k + 1) as f64 * DISTANCE_BIN);
            let bin: Vec<&&BallSample> = visible.iter().filter(|s| s.distance >= from && s.distance < to).collect();
            let errors: Vec<(f64, f64)> = bin.iter().filter_map(|s| s.error).collect();
            let n = errors.len().max(1) as f64;
            // The found ball's distance minus the truth's, with the truth on the x axis of its bin.
            let distance_errors: f64 =
                bin.iter().filter_map(|s| s.error.map(|e| ((s.distance + e.0).hypot(e.1) - s.distance).abs())).sum();
            DistanceBin {
                from_m: from,
                to_m: to,
                shown: bin.len(),
                found: errors.len(),
                detection_rate: rate(errors.len(), bin.len()),
                error_rms_m: (errors.iter().map(|&e| squared(e)).sum::<f64>() / n).sqrt(),
                distance_error_mean_m: distance_errors / n,
            }
        })
        .collect()
}

/// The fitted values as the lines of `[perception.gen2009]` they replace.
pub fn as_toml(model: &CameraConfig) -> String {
    format!(
        "ball_max_range = {:.2}\nball_noise_base = {:.4}\nball_noise_per_metre = {:.4}\nball_detection_probability = {:.3}\nfov_edge = {:.2}\nimage_edge_noise = {:.3}\nball_false_positive_rate = {:.4}\n",
        model.ball_max_range,
        model.ball_noise_base,
        model.ball_noise_per_metre,
        model.ball_detection_probability,
        model.fov_edge,
        model.image_edge_noise,
        model.ball_false_positive_rate
    )
}
