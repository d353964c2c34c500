//! `csbp robot --camera DEV_OR_FILE`: the robot's camera on its own thread. A regular file is
//! read as a recorded frame sequence (`docs/camera-frames.md`), anything else is opened as a
//! V4L2 device with the robot's `[camera]` settings. Frames are counted and reported in the log;
//! a damaged frame or a silent camera is one warning naming the source, the frame and what was
//! expected, and the reader goes on (the device is reopened). The vision that will turn the
//! frames into percepts is not part of this reader.

use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;

use crate::clock::Clock;
use crate::hw::camera::{CameraConfig, FrameFileReader, FrameSource, HeadReadback};

/// Frames and errors so far, shared with the reader thread.
#[derive(Debug, Default)]
pub struct CameraCounters {
    pub frames: AtomicU64,
    pub errors: AtomicU64,
}

/// The running reader; stops when dropped.
pub struct CameraReader {
    stop: Arc<AtomicBool>,
    pub counters: Arc<CameraCounters>,
    /// The latest head angles the frames are stamped with.
    pub head: HeadReadback,
}

impl Drop for CameraReader {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
    }
}

/// The frame source `spec` names: a recording for a regular file, else a V4L2 device.
pub fn open_source(
    spec: &str,
    config: &CameraConfig,
    clock: Clock,
    head: HeadReadback,
) -> Result<Box<dyn FrameSource>, String> {
    if Path::new(spec).is_file() {
        return FrameFileReader::open(Path::new(spec))
            .map(|r| Box::new(r) as Box<dyn FrameSource>)
            .map_err(|e| e.to_string());
    }
    #[cfg(target_os = "linux")]
    {
        Ok(Box::new(crate::hw::camera::v4l2::V4l2Camera::new(config, Some(spec), clock, head)))
    }
    #[cfg(not(target_os = "linux"))]
    {
        let _ = (config, clock, head);
        Err(format!("camera {spec}: not a frame file, and V4L2 devices exist only on Linux"))
    }
}

/// Starts reading `spec` on a thread of its own.
pub fn start(spec: &str, config: &CameraConfig, clock: Clock) -> CameraReader {
    let stop = Arc::new(AtomicBool::new(false));
    let counters = Arc::new(CameraCounters::default());
    let head = HeadReadback::default();
    let reader = CameraReader { stop: stop.clone(), counters: counters.clone(), head: head.clone() };
    let (spec, config) = (spec.to_string(), config.clone());
    let spawned = std::thread::Builder::new().name("camera".into()).spawn(move || {
        // A V4L2 device's mapped buffers stay on this thread: it is opened here.
        let mut source = match open_source(&spec, &config, clock, head) {
            Ok(source) => source,
            Err(message) => {
                tracing::error!("{message}; the robot plays on without its camera");
                counters.errors.fetch_add(1, Ordering::Relaxed);
                return;
            }
        };
        tracing::info!(camera = %source.name(), "camera: reading frames");
        while !stop.load(Ordering::Relaxed) {
            match source.next_frame() {
                Ok(Some(frame)) => {
                    let frames = counters.frames.fetch_add(1, Ordering::Relaxed) + 1;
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
                }
                Ok(None) => {
                    tracing::info!(
                        camera = %source.name(),
                        "camera: the recording ended after {} frames ({} damaged)",
                        counters.frames.load(Ordering::Relaxed),
                        counters.errors.load(Ordering::Relaxed)
                    );
                    return;
                }
                Err(error) => {
                    counters.errors.fetch_add(1, Ordering::Relaxed);
                    tracing::warn!("{error}");
                }
            }
        }
    });
    if let Err(e) = spawned {
        tracing::error!("camera: cannot start the camera thread: {e}");
    }
    reader
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::camera::{CameraFrame, FrameFileWriter, HeadJoints, Yuv, YuyvImage};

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
        let mut source = open_source(&spec, &config(), Clock::start(), HeadReadback::default()).unwrap();
        assert_eq!(source.next_frame().unwrap(), Some(frame));
        assert_eq!(source.next_frame().unwrap(), None);
        std::fs::write(&recording, b"not frames").unwrap();
        let error = open_source(&spec, &config(), Clock::start(), HeadReadback::default()).err().unwrap();
        assert!(error.contains(&spec) && error.contains("CSBPCAM1"), "{error}");
        std::fs::remove_file(&recording).unwrap();
    }
}
