//! The camera as a capability: something that delivers frames one after another — a V4L2
//! device, a recorded frame file, the simulator. A damaged frame is one error naming the source,
//! the frame's index and what was expected; the source itself goes on with the next frame.

use std::sync::{Arc, Mutex};

use super::frame::{CameraFrame, HeadJoints};

/// What went wrong with one frame.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrameProblem {
    #[error("truncated: expected {expected} bytes, got {got}")]
    Truncated { expected: usize, got: usize },
    #[error("wrong size: {width}×{height} YUYV needs {expected} bytes, the frame has {got}")]
    WrongSize { width: u32, height: u32, expected: usize, got: usize },
    #[error("unsupported pixel format {found:?}, expected \"YUYV\"")]
    UnsupportedFormat { found: String },
    #[error("not a frame header at byte {offset} (expected the marker \"FRAM\"); skipped {skipped} bytes to the next")]
    NoHeader { offset: u64, skipped: u64 },
    #[error("bad header: {0}")]
    BadHeader(String),
    #[error("no frame for {waited_ms} ms (expected one every {period_ms} ms){}", if *reopening { "; reopening" } else { "" })]
    Stalled { waited_ms: u64, period_ms: u64, reopening: bool },
    #[error("{0}")]
    Device(String),
}

/// One frame that could not be delivered.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("camera {source_name}: frame {index}: {problem}")]
pub struct CameraError {
    /// The device or file.
    pub source_name: String,
    /// The frame's index in the source's sequence (0 first).
    pub index: u64,
    pub problem: FrameProblem,
}

/// A sequence of camera frames.
pub trait FrameSource {
    /// The device or file, for messages.
    fn name(&self) -> &str;

    /// The next frame: `Ok(None)` when a recording has ended; an error for a frame that could
    /// not be read, after which the next call tries the next one (or reopens the device).
    fn next_frame(&mut self) -> Result<Option<CameraFrame>, CameraError>;
}

/// Where the head pointed at a frame's exposure. On a robot the engine's cycle reports write
/// the latest read-back head angles here and the camera stamps each frame with them.
#[derive(Debug, Clone, Default)]
pub struct HeadReadback(Arc<Mutex<HeadJoints>>);

impl HeadReadback {
    pub fn set(&self, head: HeadJoints) {
        if let Ok(mut latest) = self.0.lock() {
            *latest = head;
        }
    }

    /// The latest angles (straight ahead before the first report).
    pub fn latest(&self) -> HeadJoints {
        self.0.lock().map(|latest| *latest).unwrap_or_default()
    }
}
