//! `csbp bench render`: milliseconds per rendered camera frame (p50/p99) for the 2009 fisheye at
//! 320×240 and 640×480 and the 2008 pinhole at 160×120, over seeded varied scenes: the viewer
//! anywhere on the field looking anywhere, the ball, up to five other robots (laid out as a
//! match can show them: no body inside another or inside a post or pole), head and body
//! turning during the exposure, lighting drawn per scene. One core (`--threads 1`, the default);
//! target ≤ 2 ms at 320×240. Each scene is rendered in turn by the renderer casting every ray
//! (no shortcut: no uniform tiles, every solid whose bounding sphere a tile's cone reaches tested
//! by every ray of the tile in the scene's order), the reference the shortcuts' saving is read
//! against.
//! The times are the rendering thread's CPU time (what one core spends, also on a loaded
//! machine), with the wall clock beside them; each scene is rendered with its label image (as
//! calibration and the tests render) and as the frame alone (what a match renders for a robot).

use std::time::Instant;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::clock::Timestamp;
use crate::hw::camera::HeadJoints;
use crate::sim::config::SimConfig;
use crate::sim::field::{AbsolutePose, AbsolutePosition, Field};
use crate::sim::render::{CameraMotion, CameraView, Lighting, RenderScene, Renderer, SceneBall, SceneRobot};
use crate::vocabulary::robot::{Generation, TeamColour};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Frames per camera (each a different scene).
    #[arg(long, default_value_t = 300)]
    pub frames: usize,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Threads each frame is rendered on (`[render] threads`); the one-core figures need 1,
    /// with more only the wall clock means anything.
    #[arg(long, default_value_t = 1)]
    pub threads: u32,
    /// Times each scene's frame alone is rendered, in that many passes over all scenes:
    /// `frame_only_best_*` are the percentiles of each scene's fastest (a shared machine only
    /// ever adds time to a frame's fixed work, and a burst of load does not last a pass; the
    /// single renders are reported as they are).
    #[arg(long, default_value_t = 1)]
    pub repeats: usize,
}

/// The 320×240 target (ms per frame).
const TARGET_320_MS: f64 = 2.0;

/// This thread's CPU time (s): what one core spent on it, whatever else the machine runs.
fn thread_cpu_seconds() -> f64 {
    let mut time = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: `time` is a live timespec the call writes; the clock id is a constant of libc.
    let result = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut time) };
    if result != 0 {
        return f64::NAN;
    }
    time.tv_sec as f64 + time.tv_nsec as f64 * 1e-9
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let rank = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[rank.min(sorted.len() - 1)]
}

/// A varied scene on the carpet and a view into it, laid out as a match can show it: the
/// viewer and up to five other robots where bodies can stand (none inside another or inside a
/// goal post or pole: the world keeps them apart), the ball clear of them all.
fn scene(rng: &mut ChaCha8Rng, sim: &SimConfig, field: &Field) -> (RenderScene, CameraView, Lighting) {
    let (half_length, half_width) = (sim.field.length / 2.0, sim.field.width / 2.0);
    let spot = |rng: &mut ChaCha8Rng| {
        AbsolutePosition::new(rng.gen_range(-half_length..half_length), rng.gen_range(-half_width..half_width))
    };
    // What stands on the carpet so far: the posts and poles, then each body placed.
    let mut taken: Vec<(AbsolutePosition, f64)> = field.round_obstacles().to_vec();
    // A free spot for something of `radius`, drawn up to `PLACING_TRIES` times (None: the field
    // is too full for it; it is left out).
    let place = |rng: &mut ChaCha8Rng, taken: &mut Vec<(AbsolutePosition, f64)>, radius: f64| {
        for _ in 0..PLACING_TRIES {
            let at = spot(rng);
            if taken.iter().all(|&(other, other_radius)| at.distance(other) >= radius + other_radius) {
                taken.push((at, radius));
                return Some(at);
            }
        }
        None
    };
    let radius = sim.physics.robot_radius;
    let viewer = place(rng, &mut taken, radius).unwrap_or_else(|| spot(rng));
    let body = AbsolutePose { position: viewer, heading: rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI) };
    let robots: Vec<SceneRobot> = (0..rng.gen_range(0..=5))
        .filter_map(|i| {
            let position = place(rng, &mut taken, radius)?;
            Some(SceneRobot { position, radius, team: if i % 2 == 0 { TeamColour::Blue } else { TeamColour::Red } })
        })
        .collect();
    let ball = place(rng, &mut taken, sim.ball.radius).map(|position| SceneBall { position, radius: sim.ball.radius });
    let head = HeadJoints { pan: rng.gen_range(-1.4..1.4), tilt: rng.gen_range(-0.1..0.9) };
    let motion = CameraMotion {
        pan_rate: rng.gen_range(-3.0..3.0),
        tilt_rate: rng.gen_range(-1.0..1.0),
        turn_rate: rng.gen_range(-1.0..1.0),
    };
    let lighting = Lighting::draw(&sim.render.lighting, rng);
    (RenderScene { ball, robots }, CameraView { body, head, motion, ..CameraView::default() }, lighting)
}

/// Draws of a free spot before a scene leaves a robot (or the ball) out.
const PLACING_TRIES: usize = 64;

/// Per frame: wall ms and this thread's CPU ms.
struct Times {
    wall: Vec<f64>,
    cpu: Vec<f64>,
}

/// (p50, p99, mean) of milliseconds.
fn summary(mut times: Vec<f64>) -> (f64, f64, f64) {
    let mean = times.iter().sum::<f64>() / times.len().max(1) as f64;
    times.sort_by(f64::total_cmp);
    (percentile(&times, 0.5), percentile(&times, 0.99), mean)
}

/// Per scene: the renderer's frame with its label image, the same by `reference`, and the
/// renderer's frame alone.
struct Measured {
    labelled: Times,
    reference: Times,
    frame_only: Times,
    /// Per scene: the least CPU ms of its frame alone over the repeats.
    frame_only_best: Vec<f64>,
    uniform_share: f64,
    wall_share: f64,
    /// Per scene: where the viewer stood and looked, and how many other robots it had.
    views: Vec<(CameraView, usize)>,
}

/// The `count` scenes whose frame alone took longest at its fastest (the frame's own cost,
/// what sets the `frame_only_best` p99; with one repeat, its single render): their
/// milliseconds, the viewer's pose and head, the other robots; slowest first.
fn slowest(measured: &Measured, count: usize) -> Vec<serde_json::Value> {
    let (times, best) = (&measured.frame_only.cpu, &measured.frame_only_best);
    let mut order: Vec<usize> = (0..best.len()).collect();
    order.sort_by(|&a, &b| best[b].total_cmp(&best[a]).then(a.cmp(&b)));
    order
        .into_iter()
        .take(count)
        .filter_map(|index| {
            let (view, robots) = measured.views.get(index)?;
            Some(serde_json::json!({
                "scene": index,
                "frame_only_ms": times.get(index)?,
                "frame_only_best_ms": best.get(index)?,
                "viewer": [view.body.position.x, view.body.position.y, view.body.heading],
                "head_pan_tilt": [view.head.pan, view.head.tilt],
                "other_robots": robots,
            }))
        })
        .collect()
}

/// Milliseconds per frame for one camera: each scene rendered with its label image (what
/// calibration renders), by `reference` (the renderer casting every ray) and as the frame alone
/// (what a robot's camera delivers in a match), in turn, frame by frame, so that a busy machine
/// slows all alike; the shares of tiles the uniform-tile and wall-tile shortcuts filled.
fn measure(
    renderer: &Renderer,
    reference: &Renderer,
    sim: &SimConfig,
    frames: usize,
    seed: u64,
    repeats: usize,
) -> anyhow::Result<Measured> {
    let mut scenes = ChaCha8Rng::seed_from_u64(seed);
    let field = Field::new(&sim.field);
    let mut noise = ChaCha8Rng::seed_from_u64(seed ^ 0x9e37_79b9);
    let new_times = || Times { wall: Vec::with_capacity(frames), cpu: Vec::with_capacity(frames) };
    let (mut labelled, mut reference_times, mut frame_only) = (new_times(), new_times(), new_times());
    let mut frame_only_best = Vec::with_capacity(frames);
    // Each scene with the noise its frames draw, for the repeats.
    let mut rendered = Vec::with_capacity(frames);
    let (mut uniform, mut walls, mut tiles) = (0usize, 0usize, 0usize);
    let mut views = Vec::with_capacity(frames);
    let mut checksum = 0u64;
    for _ in 0..frames {
        let (scene, view, lighting) = scene(&mut scenes, sim, &field);
        // All draw the same noise; the stream then moves on by one frame's draws.
        let mut drawn = noise.clone();
        for (renderer, times, labels) in [
            (renderer, &mut labelled, true),
            (reference, &mut reference_times, true),
            (renderer, &mut frame_only, false),
        ] {
            let mut frame_noise = noise.clone();
            let (started, cpu_started) = (Instant::now(), thread_cpu_seconds());
            let frame = if labels {
                renderer.render(&scene, &view, &lighting, Timestamp::ZERO, &mut frame_noise)?.frame
            } else {
                renderer.render_frame(&scene, &view, &lighting, Timestamp::ZERO, &mut frame_noise)?
            };
            times.cpu.push((thread_cpu_seconds() - cpu_started) * 1e3);
            times.wall.push(started.elapsed().as_secs_f64() * 1e3);
            checksum = checksum.wrapping_add(frame.image.bytes().iter().map(|&b| u64::from(b)).sum::<u64>());
            drawn = frame_noise;
        }
        frame_only_best.push(frame_only.cpu.last().copied().unwrap_or(f64::INFINITY));
        let shortcuts = renderer.tile_shortcuts(&scene, &view)?;
        (uniform, walls, tiles) = (uniform + shortcuts.plain, walls + shortcuts.wall, tiles + shortcuts.tiles);
        views.push((view, scene.robots.len()));
        rendered.push((scene, view, lighting, noise));
        noise = drawn;
    }
    // The repeats are further passes over all scenes, not renders of one scene in a row: a
    // burst of the machine's own load (it lasts longer than a few frames) then cannot fall on
    // every render of one scene, and each scene's fastest is its frame's own cost.
    for _ in 1..repeats {
        for ((scene, view, lighting, noise), best) in rendered.iter().zip(frame_only_best.iter_mut()) {
            let mut frame_noise = noise.clone();
            let cpu_started = thread_cpu_seconds();
            renderer.render_frame(scene, view, lighting, Timestamp::ZERO, &mut frame_noise)?;
            *best = best.min((thread_cpu_seconds() - cpu_started) * 1e3);
        }
    }
    std::hint::black_box(checksum);
    Ok(Measured {
        labelled,
        reference: reference_times,
        frame_only,
        frame_only_best,
        uniform_share: uniform as f64 / tiles.max(1) as f64,
        wall_share: walls as f64 / tiles.max(1) as f64,
        views,
    })
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let mut sim = SimConfig::defaults()?;
    anyhow::ensure!((1..=64).contains(&args.threads), "--threads {}: expected 1 to 64", args.threads);
    anyhow::ensure!((1..=20).contains(&args.repeats), "--repeats {}: expected 1 to 20", args.repeats);
    sim.render.threads = args.threads;
    let cameras = [
        ("gen2009_320x240", Generation::Gen2009, 320, 240),
        ("gen2009_640x480", Generation::Gen2009, 640, 480),
        ("gen2008_160x120", Generation::Gen2008, 160, 120),
    ];
    let mut results = serde_json::Map::new();
    let mut lines = Vec::new();
    for (name, generation, width, height) in cameras {
        let renderer = Renderer::with_resolution(generation, &sim, width, height)?;
        // One untimed frame first: page in the ray table.
        let reference = renderer.clone().casting_every_ray();
        measure(&renderer, &reference, &sim, 1, args.seed, 1)?;
        let measured = measure(&renderer, &reference, &sim, args.frames.max(1), args.seed, args.repeats)?;
        let slowest_frames = slowest(&measured, 3);
        let Measured { labelled, reference, frame_only, frame_only_best, uniform_share, wall_share, .. } = measured;
        let (p50, p99, mean) = summary(labelled.cpu);
        let (wall_p50, wall_p99, _) = summary(labelled.wall);
        let (every_p50, every_p99, every_mean) = summary(reference.cpu);
        let (frame_p50, frame_p99, frame_mean) = summary(frame_only.cpu);
        let (best_p50, best_p99, best_mean) = summary(frame_only_best);
        let ratio = mean / every_mean.max(1e-9);
        results.insert(
            name.to_string(),
            serde_json::json!({
                "p50_ms": p50, "p99_ms": p99, "mean_ms": mean,
                "wall_p50_ms": wall_p50, "wall_p99_ms": wall_p99,
                "frame_only_p50_ms": frame_p50, "frame_only_p99_ms": frame_p99, "frame_only_mean_ms": frame_mean,
                "frame_only_best_p50_ms": best_p50, "frame_only_best_p99_ms": best_p99,
                "frame_only_best_mean_ms": best_mean,
                "every_ray_p50_ms": every_p50, "every_ray_p99_ms": every_p99, "every_ray_mean_ms": every_mean,
                "mean_ratio_to_every_ray": ratio, "uniform_tile_share": uniform_share, "wall_tile_share": wall_share,
                "slowest_frames": slowest_frames,
            }),
        );
        lines.push(format!(
            "{name}: p50 {p50:.3} ms, p99 {p99:.3} ms, mean {mean:.3} ms of CPU per frame with its label image \
             (wall clock p50 {wall_p50:.3}, p99 {wall_p99:.3} ms); the frame alone p50 {frame_p50:.3}, \
             p99 {frame_p99:.3}, mean {frame_mean:.3} ms; casting every ray p50 {every_p50:.3}, \
             p99 {every_p99:.3}, mean {every_mean:.3} ms: {ratio:.2}x ({:.0} % of tiles uniform, {:.1} % wholly \
             on a wall)",
            uniform_share * 100.0,
            wall_share * 100.0
        ));
        if args.repeats > 1 {
            lines.push(format!(
                "{name}: the frame alone, each scene's fastest of {} renders: p50 {best_p50:.3}, p99 {best_p99:.3}, \
                 mean {best_mean:.3} ms",
                args.repeats
            ));
        }
    }
    if args.json {
        let json = serde_json::json!({
            "benchmark": "render",
            "frames_per_camera": args.frames,
            "seed": args.seed,
            "render_threads": args.threads,
            "repeats": args.repeats,
            "cameras": results,
            "target_320x240_ms": TARGET_320_MS,
            "times": "p50/p99/mean are the rendering thread's CPU time (one core) for a frame with its label image (as calibration renders), frame_only_* for the frame alone (as a robot's camera delivers it in a match), wall_* the wall clock; frame_only_best_* over each scene's fastest of `repeats` renders of the frame alone (the same as frame_only_* with one)",
            "slowest": "slowest_frames: the three scenes whose frame alone took longest at its fastest of the repeats (what sets the frame_only_best p99 of 300 frames; frame_only_ms is its first render): the viewer (x, y m, heading rad), its head pan and tilt (rad) and how many other robots the scene holds",
            "reference": "every_ray_*: the same scenes in turn, frame by frame, on the renderer casting every ray (no shortcut: no uniform tiles, every solid whose bounding sphere a tile reaches tested by each of its rays)",
            "baseline": "12 fps leaves 83 ms per frame; target <= 2 ms per 320x240 frame on one core",
        });
        println!("{json}");
    } else {
        for line in lines {
            println!("render {line}");
        }
        println!("(target <= {TARGET_320_MS} ms per 320x240 frame on one core; 12 fps leaves 83 ms)");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every scene is one a match can show: no body inside another or inside a post or pole,
    /// the ball clear of them all — and the scenes still hold the ball and up to five robots.
    #[test]
    fn the_scenes_keep_bodies_apart_as_the_world_does() {
        let sim = SimConfig::defaults().unwrap();
        let field = Field::new(&sim.field);
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let radius = sim.physics.robot_radius;
        let (mut most_robots, mut balls) = (0, 0);
        for index in 0..300 {
            let (scene, view, _) = scene(&mut rng, &sim, &field);
            let mut things = vec![(view.body.position, radius)];
            things.extend(scene.robots.iter().map(|robot| (robot.position, robot.radius)));
            most_robots = most_robots.max(scene.robots.len());
            if let Some(ball) = scene.ball {
                things.push((ball.position, ball.radius));
                balls += 1;
            }
            let obstacles = field.round_obstacles();
            for (k, &(at, size)) in things.iter().enumerate() {
                for &(other, other_size) in things.iter().skip(k + 1).chain(obstacles.iter()) {
                    let gap = at.distance(other) - size - other_size;
                    assert!(gap >= 0.0, "scene {index}: {at:?} and {other:?} overlap by {} m", -gap);
                }
            }
        }
        assert_eq!(most_robots, 5);
        assert!(balls >= 290, "{balls} of 300 scenes have the ball");
    }
}
