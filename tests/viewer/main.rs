//! The live viewer and the report files: frames, the server, pushes, replays and the browser
//! end-to-end test (one test binary; each module is a former `tests/<name>.rs`).
// Tests may unwrap: a failed unwrap is a failed test, with its location.
#![allow(clippy::unwrap_used, clippy::expect_used)]

// Shared helpers.
#[path = "../browser/mod.rs"]
mod browser;

mod report_files;
mod report_page;
mod viewer_browser;
mod viewer_calibration;
mod viewer_camera;
mod viewer_frame;
mod viewer_push;
mod viewer_replay;
mod viewer_server;
