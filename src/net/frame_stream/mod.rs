//! The frame stream: whole camera frames from `csbp world` (which renders them) to the
//! `csbp robot` processes (which run their own vision on them), over TCP on loopback beside the
//! UDP world link. Specified in `docs/frame-stream.md`.
//!
//! * [`handshake`] — the robot's hello and the world's welcome (with the camera calibration);
//! * [`feed`] — the world's side: the latest frame per robot, a writer per connection that
//!   skips frames a slow reader has no time for;
//! * [`receiver`] — the robot's side: a [`crate::hw::camera::FrameSource`] over the stream that
//!   reconnects, and names the stream in every error.

pub mod feed;
pub mod handshake;
pub mod receiver;

pub use feed::{FeedCounters, FrameFeed, FrameFeeds};
pub use handshake::{HandshakeError, Hello, Welcome, WelcomeStatus};
pub use receiver::{StreamSettings, WorldFrameStream};
