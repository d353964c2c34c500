//! `csbp robot --camera-tap ADDRESS`: the robot publishes the frames its camera delivers — the
//! very frames its own vision gets — on a TCP listener, for the colour calibration page
//! (`csbp vision calibration-page --attach ADDRESS`, `docs/calibration.md`).
//!
//! The tap speaks the frame stream of `docs/frame-stream.md` unchanged: a client says hello
//! (its team and robot numbers are not checked: the tap serves its own robot's camera), the
//! robot welcomes it with its camera's calibration and frame period, and the frames follow as
//! `FRAM` records. The camera thread only replaces the latest frame (`FrameFeed::publish`,
//! nothing encoded while no client is connected); the writers run as local tasks on the
//! robot's runtime, and a client slower than the camera gets the latest frame when it is ready
//! for one (the ones in between are dropped), one that stops reading is disconnected after
//! `process.frame_write_timeout_ms`. A client never holds up the camera or the vision.

use std::net::SocketAddr;
use std::rc::Rc;
use std::sync::Arc;
use std::time::Duration;

use anyhow::Context as _;

use crate::hw::camera::CameraCalibration;
use crate::net::frame_stream::feed::{serve_with, FeedLookup};
use crate::net::frame_stream::{FeedCounters, FrameFeed};

/// The running tap; its listener closes when dropped.
pub struct CameraTap {
    pub feed: Arc<FrameFeed>,
    /// Where it listens (the port the OS chose for port 0).
    pub address: SocketAddr,
    server: actix_rt::task::JoinHandle<()>,
}

impl CameraTap {
    /// Listens on `address` (within the robot's runtime) for clients of a camera with
    /// `calibration` delivering a frame every `frame_period_ms`.
    pub fn start(
        address: SocketAddr,
        calibration: CameraCalibration,
        frame_period_ms: u32,
        write_timeout: Duration,
    ) -> anyhow::Result<CameraTap> {
        let listener = std::net::TcpListener::bind(address)
            .with_context(|| format!("--camera-tap {address}: cannot listen for calibration clients"))?;
        listener.set_nonblocking(true).with_context(|| format!("--camera-tap {address}"))?;
        let bound = listener.local_addr().with_context(|| format!("--camera-tap {address}"))?;
        let listener =
            tokio::net::TcpListener::from_std(listener).with_context(|| format!("--camera-tap {address}"))?;
        let feed = FrameFeed::new(Some((calibration, frame_period_ms.max(1))));
        let served = feed.clone();
        let lookup: FeedLookup = Rc::new(move |_hello| Some(served.clone()));
        let server = actix_rt::spawn(serve_with(listener, lookup, write_timeout));
        Ok(CameraTap { feed, address: bound, server })
    }

    pub fn counters(&self) -> FeedCounters {
        self.feed.counters()
    }
}

impl Drop for CameraTap {
    fn drop(&mut self) {
        self.server.abort();
    }
}

/// The frame period (ms) of a camera taking `fps` frames per second.
pub fn frame_period_ms(fps: f64) -> u32 {
    if fps.is_finite() && fps > 0.0 {
        (1000.0 / fps).round().clamp(1.0, f64::from(u32::MAX)) as u32
    } else {
        1000
    }
}
