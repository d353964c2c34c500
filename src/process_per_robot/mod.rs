//! One process per robot: `csbp robot` runs one robot's whole stack, `csbp world`
//! the simulator in real time as a server for the robots' bodies, over the loopback world link
//! (`docs/world-protocol.md`).
//!
//! * [`robot`] — the robot process (its start-up steps in `robot_start`, its camera side in
//!   `robot_camera`);
//! * [`world_server`] — the world process;
//! * [`link`] — the world link's messages, codec and the robot's remote servo bus;
//! * [`remote_body`] — the world's side of a remote robot's body;
//! * [`report`] — the robot's JSON exit report;
//! * [`shutdown`] — SIGINT/SIGTERM;
//! * `body_console` — a real robot's body events on stdout;
//! * [`config`] — `[process]` (`configs/defaults/process.toml`);
//! * [`simulated_camera`] — the simulated camera's calibration (the frame stream's welcome);
//! * [`camera_reader`] — `--camera`: the robot's camera (V4L2 or a frame file) on its thread;
//! * [`camera_tap`] — `--camera-tap`: the robot's camera frames for the calibration page;
//! * [`table_watch`] — the robot's colour table picked up again when its file changes;

mod body_console;
pub mod camera_reader;
pub mod camera_tap;
pub mod config;
pub mod link;
pub mod remote_body;
pub mod report;
pub mod robot;
mod robot_camera;
mod robot_start;
pub mod shutdown;
pub mod simulated_camera;
pub mod table_watch;
pub mod world_server;
