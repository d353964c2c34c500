//! The world's side of the frame stream: one [`FrameFeed`] per robot holds the robot's latest
//! frame, already encoded; every connection of that robot has a writer task that sends the
//! latest frame whenever a new one was published. A reader slower than the camera never holds
//! the world up: a frame not yet sent when the next one is published is replaced (and counted
//! as dropped), and a write that takes longer than the write timeout closes the connection
//! (the robot reconnects and starts at a frame boundary again).

use std::cell::Cell;
use std::collections::BTreeMap;
use std::rc::Rc;
use std::sync::Arc;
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
    camera: Option<(CameraCalibration, u32)>,
    published: Cell<u64>,
    sent: Cell<u64>,
    dropped: Cell<u64>,
    connections: Cell<u64>,
}

impl FrameFeed {
    /// A feed of frames from a camera with `calibration` taking one every `frame_period_ms`;
    /// None for a world that renders no frames.
    pub fn new(camera: Option<(CameraCalibration, u32)>) -> Rc<FrameFeed> {
        let (sender, _) = watch::channel(None);
        Rc::new(FrameFeed {
            sender,
            camera,
            published: Cell::new(0),
            sent: Cell::new(0),
            dropped: Cell::new(0),
            connections: Cell::new(0),
        })
    }

    /// The robot's camera took `frame`: it replaces any frame not yet sent.
    pub fn publish(&self, frame: &CameraFrame) {
        let sequence = self.published.get() + 1;
        self.published.set(sequence);
        let pixels = frame.image.bytes();
        let mut bytes = Vec::with_capacity(crate::hw::camera::frame_file::HEADER_BYTES + pixels.len());
        bytes.extend_from_slice(&FrameHeader::encode(frame));
        bytes.extend_from_slice(pixels);
        self.sender.send_replace(Some(Arc::new((sequence, bytes))));
    }

    pub fn counters(&self) -> FeedCounters {
        FeedCounters {
            published: self.published.get(),
            sent: self.sent.get(),
            dropped: self.dropped.get(),
            connections: self.connections.get(),
        }
    }

    fn welcome(&self) -> Welcome {
        match self.camera {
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
pub type FrameFeeds = Rc<BTreeMap<(u8, u8), Rc<FrameFeed>>>;

/// Accepts robot connections on `listener` until the task is dropped; each gets its own
/// writer task (on the current thread's local task set).
pub async fn serve(listener: TcpListener, feeds: FrameFeeds, write_timeout: Duration) {
    loop {
        match listener.accept().await {
            Ok((stream, from)) => {
                let feeds = feeds.clone();
                tokio::task::spawn_local(async move {
                    if let Err(reason) = connection(stream, &feeds, write_timeout).await {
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
async fn connection(mut stream: TcpStream, feeds: &FrameFeeds, write_timeout: Duration) -> Result<(), String> {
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
    let Some(feed) = feeds.get(&(hello.team, hello.robot)).cloned() else {
        let _ = stream.write_all(&Welcome::refusal(WelcomeStatus::UnknownRobot).encode()).await;
        return Err(format!("{who} is not in this match"));
    };
    let welcome = feed.welcome();
    stream.write_all(&welcome.encode()).await.map_err(|e| format!("{who}: welcome not sent: {e}"))?;
    if welcome.status != WelcomeStatus::Frames {
        return Ok(());
    }
    feed.connections.set(feed.connections.get() + 1);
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
            feed.dropped.set(feed.dropped.get() + sequence.saturating_sub(last + 1));
        }
        last_sent = Some(*sequence);
        match tokio::time::timeout(write_timeout, stream.write_all(bytes)).await {
            Ok(Ok(())) => feed.sent.set(feed.sent.get() + 1),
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
