//! One process per robot: `csbp world` and `csbp robot` processes over loopback, the world link
//! in lockstep, and the live viewer on processes (one test binary; each module is a former
//! `tests/<name>.rs`).
// Tests may unwrap: a failed unwrap is a failed test, with its location.
#![allow(clippy::unwrap_used, clippy::expect_used)]

// Shared helpers.
#[path = "../browser/mod.rs"]
mod browser;
mod children;
#[path = "../interop/emulator_process.rs"]
mod emulator_process;
mod ports;

mod assets_anywhere;
mod camera_tap;
mod closed_pipe;
mod process_camera;
mod process_match;
mod process_standup;
mod robot_offsets;
mod robot_scripted_fall;
mod robot_self_check;
mod robot_startup_error;
mod viewer_processes;
