//! The world's side of the frame stream: one [`FrameFeed`] per robot holds the robot's latest
//! frame, already encoded; every connection of that robot has a writer task that sends the
//! latest frame whenever a new one was published. A reader slower than the camera never holds
//! the world up: a frame not yet sent when the next one is published is replaced (and counted
//! as dropped), and a write that takes longer than the write timeout closes the connection
//! (the robot reconnects and starts at a frame boundary again).
//!
//! A feed is `Send + Sync`: the world publishes from its tick, a robot's camera tap
//! (`process_per_robot::camera_tap`) from its camera thread; the writers run as local tasks.

use std::collections::BTreeMap;
use std::rc::Rc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use serde::Serialize;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::watch;

use super::handshake::{HandshakeError, Hello, Welcome, WelcomeStatus, HELLO_BYTES};
use crate::hw::camera::{CameraCalibration, CameraFrame, FrameHeader};

/// How long a new connection may take to say hello.
const HELLO_TIMEOUT: Duration = Duration::from_secs(2);

/// One published frame: its sequence number and its bytes on the stream (header and pixels).
type Published = Option<Arc<(u64, Vec<u8>)>>;

/// What happened to one robot's frames.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct FeedCounters {
    /// Frames the world rendered for the robot.
    pub published: u64,
    /// Frames written to a connection of the robot.
    pub sent: u64,
    /// Frames replaced before a connection was ready for them (a slow or absent reader).
    pub dropped: u64,
    /// Connections the robot opened.
    pub connections: u64,
}

/// One robot's frames.
pub struct FrameFeed {
    sender: watch::Sender<Published>,
    /// None: the world serves no frames (perception mode `model`).
    camera: Mutex<Option<(CameraCalibration, u32)>>,
    published: AtomicU64,
    sent: AtomicU64,
    dropped: AtomicU64,
    connections: AtomicU64,
}

fn add(counter: &AtomicU64, count: u64) {
    counter.fetch_add(count, Ordering::Relaxed);
}

impl FrameFeed {
    /// A feed of frames from a camera with `calibration` taking one every `frame_period_ms`;
    /// None for a world that renders no frames.
    pub fn new(camera: Option<(CameraCalibration, u32)>) -> Arc<FrameFeed> {
        let (sender, _) = watch::channel(None);
        Arc::new(FrameFeed {
            sender,
            camera: Mutex::new(camera),
            published: AtomicU64::new(0),
            sent: AtomicU64::new(0),
            dropped: AtomicU64::new(0),
            connections: AtomicU64::new(0),
        })
    }

    /// The calibration and frame period the next connections are welcomed with (a robot's
    /// camera learns its calibration from the world's welcome, after the tap has started).
    pub fn set_camera(&self, camera: (CameraCalibration, u32)) {
        if let Ok(mut slot) = self.camera.lock() {
            *slot = Some(camera);
        }
    }

    /// The robot's camera took `frame`: it replaces any frame not yet sent. Without a
    /// connection the frame is only counted (nothing is encoded).
    pub fn publish(&self, frame: &CameraFrame) {
        let sequence = self.published.fetch_add(1, Ordering::Relaxed) + 1;
        if self.sender.receiver_count() == 0 {
            return;
        }
        let pixels = frame.image.bytes();
        let mut bytes = Vec::with_capacity(crate::hw::camera::frame_file::HEADER_BYTES + pixels.len());
        bytes.extend_from_slice(&FrameHeader::encode(frame));
        bytes.extend_from_slice(pixels);
        self.sender.send_replace(Some(Arc::new((sequence, bytes))));
    }

    pub fn counters(&self) -> FeedCounters {
        FeedCounters {
            published: self.published.load(Ordering::Relaxed),
            sent: self.sent.load(Ordering::Relaxed),
            dropped: self.dropped.load(Ordering::Relaxed),
            connections: self.connections.load(Ordering::Relaxed),
        }
    }

    fn welcome(&self) -> Welcome {
        let camera = self.camera.lock().ok().and_then(|camera| *camera);
        match camera {
            Some((calibration, frame_period_ms)) => Welcome {
                version: super::handshake::VERSION,
                status: WelcomeStatus::Frames,
                calibration,
                frame_period_ms,
            },
            None => Welcome::refusal(WelcomeStatus::NoFrames),
        }
    }
}

/// The feeds of every robot, by (team number, robot number).
pub type FrameFeeds = Rc<BTreeMap<(u8, u8), Arc<FrameFeed>>>;

/// The feed a hello asks for (None: no such robot here).
pub type FeedLookup = Rc<dyn Fn(Hello) -> Option<Arc<FrameFeed>>>;

/// Accepts robot connections on `listener` until the task is dropped; each gets its own
/// writer task (on the current thread's local task set).
pub async fn serve(listener: TcpListener, feeds: FrameFeeds, write_timeout: Duration) {
    let lookup: FeedLookup = Rc::new(move |hello: Hello| feeds.get(&(hello.team, hello.robot)).cloned());
    serve_with(listener, lookup, write_timeout).await
}

/// Accepts connections on `listener` and serves each the feed `lookup` gives for its hello.
pub async fn serve_with(listener: TcpListener, lookup: FeedLookup, write_timeout: Duration) {
    loop {
        match listener.accept().await {
            Ok((stream, from)) => {
                let lookup = lookup.clone();
                tokio::task::spawn_local(async move {
                    if let Err(reason) = connection(stream, &lookup, write_timeout).await {
                        tracing::info!(%from, "frame stream closed: {reason}");
                    }
                });
            }
            Err(error) => {
                tracing::warn!(%error, "frame stream: accept failed");
                tokio::time::sleep(Duration::from_millis(50)).await;
            }
        }
    }
}

/// One robot's connection: hello, welcome, then its frames until it goes away or falls behind.
async fn connection(mut stream: TcpStream, lookup: &FeedLookup, write_timeout: Duration) -> Result<(), String> {
    let _ = stream.set_nodelay(true);
    let mut hello = [0u8; HELLO_BYTES];
    match tokio::time::timeout(HELLO_TIMEOUT, stream.read_exact(&mut hello)).await {
        Ok(Ok(_)) => {}
        Ok(Err(error)) => return Err(format!("no hello: {error}")),
        Err(_) => return Err(format!("no hello within {} s", HELLO_TIMEOUT.as_secs())),
    }
    let hello = match Hello::decode(&hello) {
        Ok(hello) => hello,
        Err(error) => {
            if let HandshakeError::Version(_) = error {
                let _ = stream.write_all(&Welcome::refusal(WelcomeStatus::VersionRefused).encode()).await;
            }
            return Err(format!("hello refused: {error}"));
        }
    };
    let who = format!("robot {} of team {}", hello.robot, hello.team);
    let Some(feed) = lookup(hello) else {
        let _ = stream.write_all(&Welcome::refusal(WelcomeStatus::UnknownRobot).encode()).await;
        return Err(format!("{who} is not in this match"));
    };
    let welcome = feed.welcome();
    stream.write_all(&welcome.encode()).await.map_err(|e| format!("{who}: welcome not sent: {e}"))?;
    if welcome.status != WelcomeStatus::Frames {
        return Ok(());
    }
    add(&feed.connections, 1);
    tracing::info!("frame stream: {who} connected");
    let mut latest = feed.sender.subscribe();
    let mut last_sent: Option<u64> = None;
    loop {
        if latest.changed().await.is_err() {
            return Ok(());
        }
        let Some(published) = latest.borrow_and_update().clone() else { continue };
        let (sequence, bytes) = (&published.0, &published.1);
        if let Some(last) = last_sent {
            add(&feed.dropped, sequence.saturating_sub(last + 1));
        }
        last_sent = Some(*sequence);
        match tokio::time::timeout(write_timeout, stream.write_all(bytes)).await {
            Ok(Ok(())) => add(&feed.sent, 1),
            Ok(Err(error)) => return Err(format!("{who}: {error}")),
            Err(_) => {
                return Err(format!(
                    "{who} took longer than {} ms to take one frame: the connection is closed",
                    write_timeout.as_millis()
                ))
            }
        }
    }
}
