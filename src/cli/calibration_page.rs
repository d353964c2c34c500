//! `csbp vision calibration-page`: the viewer's colour calibration page for a robot's camera.
//! The page shows the live image of the camera (`--camera`: a V4L2 device with the robot's
//! `[camera]` settings, or a recorded frame file, as `csbp robot --camera` takes it) or of the
//! simulated camera (`--rendered`: seeded scenes), or of a running robot's camera (`--attach`:
//! the camera tap of `csbp robot --camera-tap`, the frames its vision gets), the classified
//! image beside it; click or drag on the image to give the pixels' colours a class, and save
//! the table (`--table`). A running robot whose table file that is takes the saved table
//! without a restart (`docs/calibration.md`).

use std::path::PathBuf;
use std::time::{Duration, Instant};

use rand::SeedableRng;

use crate::bench::rendered_scenes::random_scene;
use crate::hw::camera::{CameraFrame, FrameSource, HeadReadback};
use crate::net::frame_stream::WorldFrameStream;
use crate::sim::config::SimConfig;
use crate::sim::render::Renderer;
use crate::viewer::calibration::Calibration;
use crate::viewer::hello::{FieldGeometry, Hello, Mode};
use crate::vision::hand_made::hand_made_table;
use crate::vision::table_file;
use crate::vocabulary::robot::Generation;

#[derive(Debug, clap::Args)]
pub struct CalibrationPageArgs {
    /// The camera: a recorded frame file, or a V4L2 device such as /dev/video0.
    #[arg(long, conflicts_with_all = ["rendered", "attach"], required_unless_present_any = ["rendered", "attach"])]
    pub camera: Option<String>,
    /// A running robot's camera instead: the address of its `csbp robot --camera-tap`, e.g.
    /// 127.0.0.1:10050 or robot1:10050. The page shows every frame the robot publishes; a
    /// robot that goes away is an error on the page, and the page reconnects when it is back.
    #[arg(long, value_name = "HOST:PORT", conflicts_with = "rendered")]
    pub attach: Option<String>,
    /// The robot whose `[camera]` settings open a V4L2 device (e.g. configs/two_wings/robot1.toml).
    #[arg(long)]
    pub robot: Option<PathBuf>,
    /// The simulated camera instead: seeded scenes of the 2009 (or 2008) profile.
    #[arg(long)]
    pub rendered: bool,
    #[arg(long, default_value_t = 2009)]
    pub generation: u16,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The colour table to edit and save (a missing file starts from the hand-made table).
    #[arg(long, value_name = "TABLE")]
    pub table: PathBuf,
    /// Port on 127.0.0.1 (0: any free port).
    #[arg(long, default_value_t = 8710)]
    pub port: u16,
    /// Frames per second taken from the camera for the page.
    #[arg(long, default_value_t = 4.0)]
    pub fps: f64,
    /// Stop after this many real seconds (default: until killed).
    #[arg(long)]
    pub seconds: Option<f64>,
}

/// Seeded scenes of the simulated camera, one after another.
struct RenderedScenes {
    renderer: Renderer,
    rng: rand_chacha::ChaCha8Rng,
    index: u64,
}

impl FrameSource for RenderedScenes {
    fn name(&self) -> &str {
        "the simulated camera"
    }

    fn next_frame(&mut self) -> Result<Option<CameraFrame>, crate::hw::camera::CameraError> {
        self.index += 1;
        match random_scene(&self.renderer, self.renderer.config(), &mut self.rng) {
            Ok(scene) => Ok(Some(scene.rendered.frame)),
            Err(e) => Err(crate::hw::camera::CameraError {
                source_name: self.name().into(),
                index: self.index - 1,
                problem: crate::hw::camera::FrameProblem::Device(e.to_string()),
            }),
        }
    }
}

/// The camera tap at `address` (a host name is looked up once, at the start).
fn attached(address: &str) -> anyhow::Result<Box<dyn FrameSource>> {
    use std::net::ToSocketAddrs;
    let resolved = address
        .to_socket_addrs()
        .map_err(|e| anyhow::anyhow!("--attach {address}: expected HOST:PORT of a robot's --camera-tap: {e}"))?
        .next()
        .ok_or_else(|| anyhow::anyhow!("--attach {address}: the name has no address"))?;
    let settings = crate::process_per_robot::config::ProcessConfig::load(None)?.frame_stream();
    let stream = WorldFrameStream::new(resolved, 0, 0, settings)
        .named(format!("tap tcp://{resolved} of a running robot"), "the robot");
    Ok(Box::new(stream))
}

fn source(args: &CalibrationPageArgs) -> anyhow::Result<Box<dyn FrameSource>> {
    if let Some(address) = &args.attach {
        return attached(address);
    }
    if args.rendered {
        let generation = match args.generation {
            2009 => Generation::Gen2009,
            2008 => Generation::Gen2008,
            other => anyhow::bail!("--generation {other}: expected 2009 or 2008"),
        };
        let renderer = Renderer::for_profile(generation, &SimConfig::defaults()?)?;
        let rng = rand_chacha::ChaCha8Rng::seed_from_u64(args.seed);
        return Ok(Box::new(RenderedScenes { renderer, rng, index: 0 }));
    }
    let spec = args.camera.clone().unwrap_or_default();
    let camera = match &args.robot {
        Some(robot) => crate::assembly::robot_config::load_robot(robot)?.camera,
        None => {
            anyhow::ensure!(
                std::path::Path::new(&spec).is_file(),
                "--camera {spec}: a V4L2 device needs the robot's camera settings (--robot FILE)"
            );
            crate::assembly::robot_config::load_robot(&PathBuf::from("configs/two_wings/robot1.toml"))?.camera
        }
    };
    let clock = crate::clock::Clock::start();
    crate::process_per_robot::camera_reader::open_source(&spec, &camera, clock, HeadReadback::default())
        .map(|(source, _restamp)| source)
        .map_err(|e| anyhow::anyhow!("--camera {spec}: {e}"))
}

pub fn run(args: CalibrationPageArgs) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.fps.is_finite() && (0.1..=30.0).contains(&args.fps),
        "--fps {}: expected 0.1 ..= 30",
        args.fps
    );
    let table = if args.table.exists() {
        table_file::load(&args.table)?
    } else {
        println!("{}: no such table yet; starting from the hand-made table", args.table.display());
        hand_made_table()
    };
    // The V4L2 reader reads the tokio clock: a runtime of its own, real time.
    let runtime = tokio::runtime::Builder::new_current_thread().enable_time().build()?;
    let _entered = runtime.enter();
    let mut source = source(&args)?;
    let viewer = crate::viewer::serve(args.port, Hello::new(Mode::Live, FieldGeometry::from_defaults()?, Vec::new()))?;
    viewer.calibration().start(Calibration::new(source.name().to_string(), table, &args.table));
    println!("viewer: {}calibrate", viewer.url());
    use std::io::Write;
    std::io::stdout().flush()?;
    // An attached robot's camera sets the pace (every frame it publishes is read, so none wait
    // in the connection); a local camera is asked `--fps` times a second.
    let period = if args.attach.is_some() { Duration::ZERO } else { Duration::from_secs_f64(1.0 / args.fps) };
    let limit = args.seconds.filter(|s| s.is_finite() && *s >= 0.0).map(Duration::from_secs_f64);
    let started = Instant::now();
    let mut ended_reported = false;
    let mut failing = false;
    while limit.map_or(true, |l| started.elapsed() < l) {
        let asked = Instant::now();
        match source.next_frame() {
            Ok(Some(frame)) => {
                if std::mem::take(&mut failing) {
                    eprintln!("calibration page: frames from {} again", source.name());
                }
                viewer.calibration().with(|c| {
                    c.set_source_error(None);
                    c.offer(frame)
                });
            }
            // A recording that ended: its last frame stays on the page.
            Ok(None) => {
                if !ended_reported {
                    println!("{}: the recording ended; its last frame stays", source.name());
                    ended_reported = true;
                }
            }
            // The first error after frames on stderr, every one on the page; the page serves on.
            Err(error) => {
                if !std::mem::replace(&mut failing, true) {
                    eprintln!("calibration page: {error}");
                } else {
                    tracing::debug!(%error, "calibration page: frame skipped");
                }
                viewer.calibration().with(|c| c.set_source_error(Some(error.to_string())));
            }
        }
        std::thread::sleep(period.saturating_sub(asked.elapsed()));
    }
    viewer.stop();
    Ok(())
}
