//! The hardware layer: the Dynamixel codec and emulated chain, the emulator on a pty and its
//! interop with the official SDK, motions, the walk engine and the real-time actor (one test
//! binary; each module is a former `tests/<name>.rs`).
// Tests may unwrap: a failed unwrap is a failed test, with its location.
#![allow(clippy::unwrap_used, clippy::expect_used)]

// Shared helpers.
mod counting_allocator;
#[path = "../interop/emulator_process.rs"]
mod emulator_process;
mod feel;

mod hw_camera_file;
mod hw_dynamixel;
mod hw_emulator_pty;
mod hw_interop_python;
mod hw_motion;
mod hw_realtime;
mod hw_sensors;
mod hw_walk;
