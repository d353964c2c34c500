//! `csbp bench localisation`: µs per filter update — one frame's odometry and one frame of
//! percepts — p50 and p99, for the shipped particle count and its half and double. The robot
//! walks a circle through the field; its percepts come from the simulator's camera model (goals
//! and poles with the shipped noise, misses and ranges), and the goal posts, the points on the
//! painted lines and the lines' crossings in a ±0.7 rad view, 0.3 to 2.5 m away, as the vision
//! reports them (with the same noise; up to `lines.max_points` line points are used). Baseline: the budget, 500 µs per camera
//! frame on one core. Wall time and the thread's CPU time are both reported: on a loaded machine
//! the wall time's tail is the scheduler's (the thread preempted mid-update), the CPU time's is
//! the filter's.

use std::time::Instant;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::Serialize;

use crate::clock::Timestamp;
use crate::localisation::crossing_measurement::{map_crossings, MapCrossing};
use crate::localisation::line_map::painted_points;
use crate::localisation::map::{FieldMap, MapPoint, MapPose, TeamSide};
use crate::localisation::{LocalisationParams, MonteCarloFilter};
use crate::sim::config::SimConfig;
use crate::sim::field::{AbsolutePose, Field};
use crate::sim::perception::{Camera, HeadAngles, Scene, Viewer};
use crate::world::odometry::OdometryStep;
use crate::world::percepts::{CrossingSighting, FieldMarks, GoalColour, PostSighting};
use crate::world::{BodyPosition, Percepts, Sighting};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Camera frames per particle count.
    #[arg(long, default_value_t = 3000)]
    pub frames: usize,
}

/// The budget per camera frame (µs).
pub const BUDGET_US: f64 = 500.0;

#[derive(Debug, Clone, Serialize)]
pub struct Row {
    pub particles: usize,
    pub p50_us: f64,
    pub p99_us: f64,
    /// The same, counting only the time the thread ran (CLOCK_THREAD_CPUTIME_ID).
    pub cpu_p50_us: f64,
    pub cpu_p99_us: f64,
    /// Mean position error of the estimate against the walked truth (m), a sanity check.
    pub mean_error_m: f64,
}

/// The calling thread's CPU time (µs).
fn thread_cpu_us() -> f64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime writes one timespec into the valid, exclusively borrowed `ts`.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    if rc != 0 {
        return 0.0;
    }
    ts.tv_sec as f64 * 1e6 + ts.tv_nsec as f64 / 1e3
}

fn quantile(values: &mut [f64], p: f64) -> f64 {
    values.sort_by(f64::total_cmp);
    let rank = ((p * values.len() as f64).ceil() as usize).clamp(1, values.len().max(1));
    values.get(rank - 1).copied().unwrap_or(0.0)
}

/// The posts and line points a camera at `truth` (map frame), looking along `pan`, reports.
fn posts_and_lines(
    truth: MapPose,
    pan: f64,
    map: &FieldMap,
    lines: &[MapPoint],
    crossings: &[MapCrossing],
    rng: &mut ChaCha8Rng,
) -> Percepts {
    let mut seen = |point: MapPoint, far: f64| {
        let (forward, left) = truth.to_body(point);
        let distance = forward.hypot(left);
        let sigma = 0.01 + 0.04 * distance;
        let (nx, ny): (f64, f64) = (rng.sample(StandardNormal), rng.sample(StandardNormal));
        let in_view = (left.atan2(forward) - pan).abs() < 0.7 && (0.3..=far).contains(&distance);
        in_view.then(|| BodyPosition::new(forward + sigma * nx, left + sigma * ny))
    };
    let line_points = lines.iter().filter_map(|&p| seen(p, 2.5)).collect();
    let mut posts = Vec::new();
    for colour in [GoalColour::Yellow, GoalColour::Blue] {
        for post in map.posts(colour) {
            if let Some(body) = seen(post, 6.0) {
                posts.push(PostSighting { colour, sighting: Sighting { image: Default::default(), body } });
            }
        }
    }
    let crossings =
        crossings.iter().filter_map(|c| seen(c.at, 2.5).map(|body| CrossingSighting { kind: c.kind, body })).collect();
    Percepts { marks: Box::new(FieldMarks { posts, line_points, crossings }), ..Percepts::default() }
}

fn run_one(params: &LocalisationParams, sim: &SimConfig, frames: usize) -> Row {
    let field = Field::new(&sim.field);
    let camera = Camera::new(&sim.perception.gen2009);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut filter = MonteCarloFilter::new(params, 11);
    let map = FieldMap::new(&params.map);
    let lines = painted_points(&params.map, 0.1);
    let crossings = map_crossings(&params.map);
    let start = MapPose { x: -1.0, y: 0.0, heading: 0.0 };
    filter.reset_to(&[crate::localisation::filter::Hypothesis { pose: start, share: 1.0 }], 0.1, 0.1);
    let side = TeamSide { opponent_goal: GoalColour::Yellow };
    // A circle of radius 1.2 m around the centre at 0.15 m/s, 12 frames per second.
    let (radius, speed, fps) = (1.2, 0.15, sim.perception.gen2009.fps);
    let step = OdometryStep { forward: speed / fps, left: 0.0, turn: speed / fps / radius };
    let mut truth = AbsolutePose::new(0.0, -radius, 0.0);
    let mut times = Vec::with_capacity(frames);
    let mut cpu = Vec::with_capacity(frames);
    let mut error_sum = 0.0;
    for k in 0..frames {
        let (sin, cos) = truth.heading.sin_cos();
        truth = AbsolutePose::new(
            truth.position.x + cos * step.forward,
            truth.position.y + sin * step.forward,
            truth.heading + step.turn,
        );
        let pan = (k as f64 * 0.05).sin();
        let viewer = Viewer { pose: truth, head: HeadAngles { pan, tilt: 0.3 }, feet: None };
        let scene = Scene { field: &field, ball: None, ball_radius: sim.ball.radius, robots: &[] };
        let mut percepts = camera.frame(Timestamp::from_millis(k as u64 * 83), &viewer, &scene, &mut rng);
        let at = MapPose { x: truth.position.x, y: truth.position.y, heading: truth.heading };
        let extra = posts_and_lines(at, pan, &map, &lines, &crossings, &mut rng);
        percepts.marks = extra.marks;
        let started = Instant::now();
        let cpu_started = thread_cpu_us();
        filter.odometry(step);
        let estimate = filter.frame(&percepts);
        cpu.push(thread_cpu_us() - cpu_started);
        times.push(started.elapsed().as_secs_f64() * 1e6);
        if let Some(e) = estimate {
            let pose = side.pose_to_team(e.pose);
            error_sum += (pose.position.x - truth.position.x).hypot(pose.position.y - truth.position.y);
        }
    }
    Row {
        particles: params.particles,
        p50_us: quantile(&mut times.clone(), 0.5),
        p99_us: quantile(&mut times, 0.99),
        cpu_p50_us: quantile(&mut cpu.clone(), 0.5),
        cpu_p99_us: quantile(&mut cpu, 0.99),
        mean_error_m: error_sum / frames.max(1) as f64,
    }
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let params = LocalisationParams::defaults()?;
    let sim = SimConfig::defaults()?;
    let shipped = params.particles;
    let rows: Vec<Row> = [shipped / 2, shipped, shipped * 2]
        .into_iter()
        .map(|particles| run_one(&LocalisationParams { particles, ..params.clone() }, &sim, args.frames.max(10)))
        .collect();
    if args.json {
        let json = serde_json::json!({ "shipped_particles": shipped, "budget_us": BUDGET_US, "rows": rows });
        println!("{}", serde_json::to_string_pretty(&json)?);
        return Ok(());
    }
    println!(
        "localisation update (odometry + one frame of percepts), {} frames each; budget {BUDGET_US} µs",
        args.frames
    );
    for row in &rows {
        let mark = if row.particles == shipped { " (shipped)" } else { "" };
        println!(
            "  {:5} particles{mark}: wall p50 {:7.1} µs, p99 {:7.1} µs; thread CPU p50 {:7.1} µs, p99 {:7.1} µs ({:.0} % of the budget); mean error {:.3} m",
            row.particles,
            row.p50_us,
            row.p99_us,
            row.cpu_p50_us,
            row.cpu_p99_us,
            100.0 * row.cpu_p99_us / BUDGET_US,
            row.mean_error_m
        );
    }
    Ok(())
}
