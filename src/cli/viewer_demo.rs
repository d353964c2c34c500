//! `csbp viewer-demo` (hidden): the live viewer fed by the small demo match
//! ([`crate::viewer::demo`]) instead of the simulator — for trying the page and for the
//! browser test until `csbp sim --viewer` drives it. Prints `viewer: <url>` once listening.

use std::io::Write;
use std::time::{Duration, Instant};

use crate::viewer::demo::DemoMatch;
use crate::viewer::frame::CameraView;
use crate::viewer::hello::{team_colour, FieldGeometry, Hello, Mode, TeamInfo};
use crate::viewer::{serve, Pacer, SimSpeed};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Port on 127.0.0.1 (0: any free port).
    #[arg(long, default_value_t = 8700)]
    pub port: u16,
    /// Seed of the demo match.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Frames per second sent to the page.
    #[arg(long, default_value_t = 30)]
    pub fps: u32,
    /// Stop after this many real seconds (default: run until killed).
    #[arg(long)]
    pub seconds: Option<f64>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    if !(1..=120).contains(&args.fps) {
        anyhow::bail!("--fps must be within 1..=120, got {}", args.fps);
    }
    let config = crate::sim::config::SimConfig::defaults().map_err(|e| anyhow::anyhow!("{e}"))?;
    let camera = CameraView {
        pan: 0.0,
        fov: config.perception.gen2009.fov_horizontal,
        range: config.perception.gen2009.ball_max_range,
    };
    let teams = [1u8, 2]
        .iter()
        .enumerate()
        .map(|(i, &team)| TeamInfo { team, name: format!("team {team}"), colour: team_colour(i).into() })
        .collect();
    let field = FieldGeometry::new(&config.field, config.ball.radius, config.physics.robot_radius);
    let mut viewer = serve(args.port, Hello::new(Mode::Live, field, teams))?;
    println!("viewer: {}", viewer.url());
    std::io::stdout().flush()?;

    let period = Duration::from_secs_f64(1.0 / f64::from(args.fps));
    let mut demo = DemoMatch::new(args.seed, camera);
    let mut pacer = Pacer::new(SimSpeed::RealTime, period.as_millis().max(1) as u64);
    let start = Instant::now();
    let mut last = start;
    while args.seconds.map_or(true, |s| start.elapsed().as_secs_f64() < s) {
        while let Ok(command) = viewer.commands.try_recv() {
            tracing::info!("viewer command: {command:?}");
            if !pacer.apply(&command) {
                demo.apply(&command);
            }
        }
        let now = Instant::now();
        demo.advance(pacer.advance(now - last));
        last = now;
        demo.speed = pacer.speed;
        viewer.send_frame(demo.frame());
        std::thread::sleep(period.saturating_sub(now.elapsed()));
    }
    viewer.stop();
    Ok(())
}
