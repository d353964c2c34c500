//! Camera frames in the event log (`csbp sim --log-frames`, off by default): what a robot's
//! camera delivered, what its own vision found there and what its localisation believed then,
//! so a replay can show the robot's view. The image is kept small: every `subsample`-th pixel
//! of every `subsample`-th row, as an RGB PNG; the detections keep the full frame's pixels.
//!
//! Format of [`MatchEvent::CameraFrame`]: one version byte ([`FRAME_RECORD_VERSION`]) followed
//! by the bincode of [`FrameRecord`]; the event's team and robot say whose frame it is.

use serde::{Deserialize, Serialize};

use crate::assembly::sight::SeenFrame;
use crate::hw::camera::HeadJoints;
use crate::log::{Event, EventKind, MatchEvent};
use crate::viewer::cameras::LoggedShot;
use crate::viewer::frame::BeliefFrame;
use crate::viewer::picture::{camera_rgb_averaged, png};
use crate::vision::Detections;

pub const FRAME_RECORD_VERSION: u8 = 1;

/// Bits kept of each colour channel of a logged image.
pub const LOGGED_BITS: u32 = 5;

/// One logged frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameRecord {
    /// The middle of the exposure (match time).
    pub exposure_ms: u64,
    /// The camera's resolution (the detections' pixels).
    pub width: u32,
    pub height: u32,
    pub subsample: u32,
    /// The subsampled image, RGB PNG.
    pub png: Vec<u8>,
    pub head: HeadJoints,
    pub detections: Detections,
    pub belief: Option<BeliefFrame>,
}

/// What was wrong with a logged frame.
#[derive(Debug, thiserror::Error)]
pub enum FrameRecordError {
    #[error("empty camera frame record")]
    Empty,
    #[error("camera frame record version {0}, this build reads {FRAME_RECORD_VERSION}")]
    Version(u8),
    #[error("camera frame record does not decode: {0}")]
    Decode(#[from] bincode::Error),
    #[error("camera frame image: {0}")]
    Image(String),
}

/// The record of a frame the robot saw.
pub fn record(seen: &SeenFrame, subsample: u32, belief: Option<BeliefFrame>) -> Result<FrameRecord, FrameRecordError> {
    let subsample = subsample.max(1);
    let image = &seen.frame.image;
    let mut rgb = camera_rgb_averaged(image, subsample);
    let mask = 0xffu8 << (8 - LOGGED_BITS.clamp(1, 8));
    // The sensor noise lives in the low bits, where PNG's deflate finds nothing to share.
    rgb.pixels.iter_mut().for_each(|channel| *channel &= mask);
    let png = png(&rgb).map_err(|e| FrameRecordError::Image(e.to_string()))?;
    tracing::trace!(png = png.len(), "logged frame image");
    Ok(FrameRecord {
        exposure_ms: seen.frame.exposure.as_millis(),
        width: image.width(),
        height: image.height(),
        subsample,
        png,
        head: seen.frame.head,
        detections: seen.detections.clone(),
        belief,
    })
}

pub fn encode(record: &FrameRecord) -> Vec<u8> {
    let mut bytes = vec![FRAME_RECORD_VERSION];
    // Plain data into a Vec: serialising cannot fail; an empty body would fail to decode.
    let _ = bincode::serialize_into(&mut bytes, record);
    bytes
}

pub fn decode(bytes: &[u8]) -> Result<FrameRecord, FrameRecordError> {
    match bytes.split_first() {
        None => Err(FrameRecordError::Empty),
        Some((&FRAME_RECORD_VERSION, body)) => Ok(bincode::deserialize(body)?),
        Some((&other, _)) => Err(FrameRecordError::Version(other)),
    }
}

impl FrameRecord {
    /// The record, logged as event `event`, as the viewer's camera board shows it.
    pub fn shot(&self, event: usize) -> LoggedShot {
        LoggedShot {
            event,
            time_ms: self.exposure_ms,
            width: self.width,
            height: self.height,
            png: std::sync::Arc::new(self.png.clone()),
            detections: self.detections.clone(),
        }
    }
}

/// The camera frame record an event carries, if it is one.
pub fn of_event(event: &Event) -> Option<&[u8]> {
    match &event.kind {
        EventKind::Match(MatchEvent::CameraFrame(bytes)) => Some(bytes),
        _ => None,
    }
}
