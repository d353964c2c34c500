//! The robot's camera on its own thread, with the robot's vision: `csbp robot --camera
//! DEV_OR_FILE` (a regular file is read as a recorded frame sequence, `docs/camera-frames.md`,
//! anything else is opened as a V4L2 device with the robot's `[camera]` settings), or under
//! `csbp world` in perception mode `rendered` the world's frame stream (`docs/frame-stream.md`).
//!
//! Each frame goes through the vision on this thread; the percepts go to the robot's actix side
//! as [`CameraNews`]. A camera that fails — a damaged frame, a stream that stalls, a device that
//! vanished — is one [`CameraNews::Lost`] naming the source and what was expected (the alarm),
//! and the reader goes on; the first good frame after it is [`CameraNews::Back`].
//!
//! With `--camera-tap` each frame is also handed to the tap (`camera_tap`) before the vision
//! reads it (the latest frame replaced, never waited for); a new colour table from the table
//! watch (`table_watch`) is taken between two frames.

use std::net::SocketAddr;
use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use serde::Serialize;
use tokio::sync::mpsc::UnboundedSender;

use super::table_watch::{TableUpdate, TableWatch};
use crate::clock::Clock;
use crate::hw::camera::{CameraCalibration, CameraConfig, CameraFrame, FrameFileReader, FrameSource, HeadReadback};
use crate::net::frame_stream::{FrameFeed, StreamSettings, WorldFrameStream};
use crate::vision::Vision;
use crate::world::Percepts;

/// Where the frames come from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CameraSpec {
    /// `--camera`: a V4L2 device or a recorded frame file.
    Local(String),
    /// The frame stream of the world at this address, for this robot (team, robot).
    World { address: SocketAddr, team: u8, robot: u8 },
}

/// What the camera thread tells the robot.
#[derive(Debug, Clone, PartialEq)]
pub enum CameraNews {
    /// The vision's percepts of one frame. `restamp`: the frame's exposure is not on this
    /// robot's clock (a recording, the world's match time): it is taken as exposed on arrival.
    Seen { percepts: Percepts, restamp: bool },
    /// The camera failed (the first error after good frames): the alarm's text.
    Lost(String),
    /// Frames come again after a failure (the source's name).
    Back(String),
    /// The source has no more frames (a recording ended, a world without pixels).
    Ended(String),
    /// The vision reads with the colour table of this file from now on.
    TableReloaded(String),
    /// A changed table file was refused (the reason, naming the file); the old table stays.
    TableRefused(String),
}

/// Frames and errors so far, shared with the reader thread.
#[derive(Debug, Default)]
pub struct CameraCounters {
    pub frames: AtomicU64,
    pub errors: AtomicU64,
}

/// What the robot's report says of its camera.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct CameraReport {
    /// Frames the camera delivered.
    pub frames: u64,
    /// Frames that could not be delivered (damaged, stalled, no device).
    pub errors: u64,
    /// Frames the vision made percepts of, and those in which it saw the ball (and the robot,
    /// not lying, took it).
    pub percepts: u64,
    pub ball_sightings: u64,
    /// Camera alarms raised, and the times the frames came back after one.
    pub alarms: u64,
    pub resumed: u64,
    /// Colour tables picked up while running, and changed table files refused.
    pub table_reloads: u64,
    pub tables_refused: u64,
}

/// The running reader; stops when dropped.
pub struct CameraReader {
    stop: Arc<AtomicBool>,
    pub counters: Arc<CameraCounters>,
    /// The latest head angles the frames of a V4L2 camera are stamped with.
    pub head: HeadReadback,
}

impl Drop for CameraReader {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
    }
}

/// The robot's vision with the camera calibration it follows: the lens is made for each frame
/// size and for the latest calibration the source handed over.
pub struct CameraVision {
    vision: Vision,
    calibration: Arc<Mutex<Option<CameraCalibration>>>,
    applied: Option<(CameraCalibration, u32, u32)>,
}

impl CameraVision {
    pub fn new(vision: Vision, calibration: CameraCalibration) -> CameraVision {
        CameraVision { vision, calibration: Arc::new(Mutex::new(Some(calibration))), applied: None }
    }

    /// The calibration the vision follows now (None before a stream's first welcome).
    pub fn calibration(&self) -> Option<CameraCalibration> {
        self.calibration.lock().ok().and_then(|c| *c)
    }

    /// The percepts of `frame`.
    pub fn see(&mut self, frame: &CameraFrame) -> Result<Percepts, String> {
        let calibration = self.calibration.lock().ok().and_then(|c| *c);
        let (width, height) = (frame.image.width(), frame.image.height());
        if let Some(calibration) = calibration {
            if self.applied != Some((calibration, width, height)) {
                self.vision.lens = calibration.lens_for(width, height).map_err(|e| format!("camera lens: {e}"))?;
                self.vision.mount = calibration.mount;
                self.applied = Some((calibration, width, height));
            }
        }
        self.vision.see(frame).map(|(percepts, _)| percepts).map_err(|e| e.to_string())
    }
}

/// The frame source `spec` names: a recording for a regular file, else a V4L2 device. The flag
/// says whether its frames need a new time stamp (a recording's are from when it was recorded).
pub fn open_source(
    spec: &str,
    config: &CameraConfig,
    clock: Clock,
    head: HeadReadback,
) -> Result<(Box<dyn FrameSource>, bool), String> {
    if Path::new(spec).is_file() {
        return FrameFileReader::open(Path::new(spec))
            .map(|r| (Box::new(r) as Box<dyn FrameSource>, true))
            .map_err(|e| e.to_string());
    }
    #[cfg(target_os = "linux")]
    {
        Ok((Box::new(crate::hw::camera::v4l2::V4l2Camera::new(config, Some(spec), clock, head)), false))
    }
    #[cfg(not(target_os = "linux"))]
    {
        let _ = (config, clock, head);
        Err(format!("camera {spec}: not a frame file, and V4L2 devices exist only on Linux"))
    }
}

/// What the camera thread is started with.
pub struct CameraSetup {
    pub spec: CameraSpec,
    pub config: CameraConfig,
    pub clock: Clock,
    pub stream: StreamSettings,
    /// None: frames are counted, nothing is seen.
    pub vision: Option<CameraVision>,
    pub news: UnboundedSender<CameraNews>,
    /// `--camera-tap`: every frame is published here too.
    pub tap: Option<Arc<FrameFeed>>,
    /// The vision's colour table file, watched for a new table (with a vision only).
    pub table: Option<TableWatch>,
}

/// What the reading loop hands each frame to, besides the vision.
struct Outlets {
    tap: Option<(Arc<FrameFeed>, u32)>,
    tables: Option<std::sync::mpsc::Receiver<TableUpdate>>,
}

/// Starts reading on a thread of its own.
pub fn start(setup: CameraSetup) -> CameraReader {
    let stop = Arc::new(AtomicBool::new(false));
    let counters = Arc::new(CameraCounters::default());
    let head = HeadReadback::default();
    let reader = CameraReader { stop: stop.clone(), counters: counters.clone(), head: head.clone() };
    let spawned = std::thread::Builder::new().name("camera".into()).spawn(move || {
        let CameraSetup { spec, config, clock, stream, mut vision, news, tap, table } = setup;
        let period = super::camera_tap::frame_period_ms(config.fps);
        let tables = match (table, vision.is_some()) {
            (Some(watch), true) => Some(super::table_watch::start(watch, news.clone(), stop.clone())),
            _ => None,
        };
        let outlets = Outlets { tap: tap.map(|feed| (feed, period)), tables };
        // A V4L2 device's mapped buffers stay on this thread: it is opened here.
        let (source, restamp) = match spec {
            CameraSpec::Local(spec) => match open_source(&spec, &config, clock, head) {
                Ok(opened) => opened,
                Err(message) => {
                    counters.errors.fetch_add(1, Ordering::Relaxed);
                    let _ = news.send(CameraNews::Lost(format!("{message}; the robot plays on without its camera")));
                    return;
                }
            },
            CameraSpec::World { address, team, robot } => {
                let source = WorldFrameStream::new(address, team, robot, stream);
                // The world's welcome carries the calibration of the camera it renders with.
                if let Some(vision) = vision.as_mut() {
                    vision.calibration = source.calibration();
                }
                (Box::new(source) as Box<dyn FrameSource>, true)
            }
        };
        read(source, restamp, vision, outlets, &news, &counters, &stop);
    });
    if let Err(e) = spawned {
        tracing::error!("camera: cannot start the camera thread: {e}");
    }
    reader
}

/// The camera thread's loop: frames through the vision, failures as one alarm until frames
/// come back.
fn read(
    mut source: Box<dyn FrameSource>,
    restamp: bool,
    mut vision: Option<CameraVision>,
    outlets: Outlets,
    news: &UnboundedSender<CameraNews>,
    counters: &CameraCounters,
    stop: &AtomicBool,
) {
    tracing::info!(camera = %source.name(), "camera: reading frames");
    let mut failing = false;
    let mut tapped_calibration = None;
    while !stop.load(Ordering::Relaxed) {
        if let (Some(tables), Some(vision)) = (&outlets.tables, vision.as_mut()) {
            while let Ok((table, file)) = tables.try_recv() {
                vision.vision.table = table;
                let _ = news.send(CameraNews::TableReloaded(file));
            }
        }
        match source.next_frame() {
            Ok(Some(frame)) => {
                if let Some((tap, period)) = &outlets.tap {
                    let calibration = vision.as_ref().and_then(CameraVision::calibration);
                    if let Some(calibration) = calibration.filter(|c| tapped_calibration != Some(*c)) {
                        tap.set_camera((calibration, *period));
                        tapped_calibration = Some(calibration);
                    }
                    tap.publish(&frame);
                }
                let frames = counters.frames.fetch_add(1, Ordering::Relaxed) + 1;
                if failing {
                    failing = false;
                    let _ = news.send(CameraNews::Back(source.name().to_string()));
                }
                if frames == 1 || frames % 100 == 0 {
                    tracing::info!(
                        camera = %source.name(),
                        "camera: {frames} frames, the last {}×{} exposed at {:.3} s, head pan {:.3} tilt {:.3}",
                        frame.image.width(),
                        frame.image.height(),
                        frame.exposure.as_secs_f64(),
                        frame.head.pan,
                        frame.head.tilt
                    );
                }
                let Some(vision) = vision.as_mut() else { continue };
                match vision.see(&frame) {
                    Ok(percepts) => {
                        let _ = news.send(CameraNews::Seen { percepts, restamp });
                    }
                    Err(error) => tracing::warn!(camera = %source.name(), "camera frame not read: {error}"),
                }
            }
            Ok(None) => {
                let _ = news.send(CameraNews::Ended(format!(
                    "camera {}: no more frames after {} ({} damaged)",
                    source.name(),
                    counters.frames.load(Ordering::Relaxed),
                    counters.errors.load(Ordering::Relaxed)
                )));
                return;
            }
            Err(error) => {
                counters.errors.fetch_add(1, Ordering::Relaxed);
                if failing {
                    tracing::debug!("{error}");
                } else {
                    failing = true;
                    let _ = news.send(CameraNews::Lost(error.to_string()));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::camera::{FrameFileWriter, HeadJoints, Yuv, YuyvImage};

    fn config() -> CameraConfig {
        crate::config::default_layers().unwrap().section("camera").unwrap()
    }

    #[test]
    fn a_file_is_read_as_a_recording_and_a_foreign_file_is_refused_by_name() {
        let directory = std::env::temp_dir();
        let recording = directory.join(format!("csbp-camera-reader-{}.frames", std::process::id()));
        let mut writer = FrameFileWriter::create(&recording).unwrap();
        let image = YuyvImage::filled(4, 2, Yuv { y: 1, u: 2, v: 3 }).unwrap();
        let frame = CameraFrame { exposure: crate::clock::Timestamp::ZERO, image, head: HeadJoints::default() };
        writer.write_frame(&frame).unwrap();
        writer.flush().unwrap();
        drop(writer);
        let spec = recording.display().to_string();
        let (mut source, restamp) = open_source(&spec, &config(), Clock::start(), HeadReadback::default()).unwrap();
        assert!(restamp, "a recording's times are not the robot's");
        assert_eq!(source.next_frame().unwrap(), Some(frame));
        assert_eq!(source.next_frame().unwrap(), None);
        std::fs::write(&recording, b"not frames").unwrap();
        let error = open_source(&spec, &config(), Clock::start(), HeadReadback::default()).err().unwrap();
        assert!(error.contains(&spec) && error.contains("CSBPCAM1"), "{error}");
        std::fs::remove_file(&recording).unwrap();
    }

    /// A rendered frame of the 2009 camera with the ball 1 m straight ahead.
    fn ball_ahead() -> CameraFrame {
        use crate::sim::field::AbsolutePose;
        use crate::sim::render::{CameraView, Lighting, RenderScene, Renderer, SceneBall};
        use rand::SeedableRng;
        let sim = crate::sim::config::SimConfig::defaults().unwrap();
        let renderer = Renderer::for_profile(crate::vocabulary::robot::Generation::Gen2009, &sim).unwrap();
        let body = AbsolutePose::new(-1.0, 0.0, 0.0);
        let scene = RenderScene {
            ball: Some(SceneBall { position: body.body_to_absolute(1.0, 0.0), radius: 0.04 }),
            robots: vec![],
        };
        let view = CameraView { body, head: HeadJoints { pan: 0.0, tilt: 0.4 }, ..CameraView::default() };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        renderer.render(&scene, &view, &Lighting::NEUTRAL, crate::clock::Timestamp::ZERO, &mut rng).unwrap().frame
    }

    #[test]
    fn a_recording_goes_through_the_vision_and_a_damaged_frame_is_one_alarm_cleared_by_the_next() {
        use crate::hw::camera::frame_file::FILE_MAGIC;
        use crate::hw::camera::FrameHeader;
        let frame = ball_ahead();
        let pixels = frame.image.bytes();
        let mut bytes = FILE_MAGIC.to_vec();
        bytes.extend_from_slice(&FrameHeader::encode(&frame));
        bytes.extend_from_slice(pixels);
        // A frame ten bytes short of its size.
        let mut short = FrameHeader::encode(&frame);
        short[40..44].copy_from_slice(&(pixels.len() as u32 - 10).to_le_bytes());
        bytes.extend_from_slice(&short);
        bytes.extend_from_slice(&pixels[10..]);
        bytes.extend_from_slice(&FrameHeader::encode(&frame));
        bytes.extend_from_slice(pixels);
        let recording = std::env::temp_dir().join(format!("csbp-camera-vision-{}.frames", std::process::id()));
        std::fs::write(&recording, bytes).unwrap();

        let identity = crate::vocabulary::robot::RobotIdentity {
            number: 1,
            team_number: 12,
            generation: crate::vocabulary::robot::Generation::Gen2009,
            goal_keeper: false,
        };
        let calibration = crate::process_per_robot::simulated_camera::shipped_calibration(identity.generation).unwrap();
        let lens = calibration.lens_for(frame.image.width(), frame.image.height()).unwrap();
        let vision = crate::assembly::robot_vision::load_vision(identity, lens, calibration.mount, None).unwrap();
        let (news, mut inbox) = tokio::sync::mpsc::unbounded_channel();
        let process = crate::process_per_robot::config::ProcessConfig::load(None).unwrap();
        let reader = start(CameraSetup {
            spec: CameraSpec::Local(recording.display().to_string()),
            config: config(),
            clock: Clock::start(),
            stream: process.frame_stream(),
            vision: Some(CameraVision::new(vision, calibration)),
            news,
            tap: None,
            table: None,
        });
        let mut told = Vec::new();
        while let Some(item) = inbox.blocking_recv() {
            let ended = matches!(item, CameraNews::Ended(_));
            told.push(item);
            if ended {
                break;
            }
        }
        drop(reader);
        std::fs::remove_file(&recording).unwrap();
        let ball = |item: &CameraNews| match item {
            CameraNews::Seen { percepts, restamp: true } => percepts.ball.map(|b| b.body.x.hypot(b.body.y)),
            _ => None,
        };
        assert_eq!(told.len(), 5, "seen, lost, back, seen, ended: {told:?}");
        for item in [&told[0], &told[3]] {
            let distance = ball(item).unwrap_or_else(|| panic!("the ball from the pixels: {item:?}"));
            assert!((distance - 1.0).abs() < 0.1, "1 m ahead, seen at {distance}");
        }
        let CameraNews::Lost(alarm) = &told[1] else { panic!("the damaged frame is the alarm: {told:?}") };
        assert!(alarm.contains(&recording.display().to_string()) && alarm.contains("wrong size"), "{alarm}");
        assert!(matches!(told[2], CameraNews::Back(_)), "{told:?}");
    }
}
