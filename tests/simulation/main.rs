//! The simulated KidSize world: ball, walking, perception, referee, network, faults, stand-ups,
//! whole matches with faults and the live match loop (one test binary; each module is a former
//! `tests/<name>.rs`).
// Tests may unwrap: a failed unwrap is a failed test, with its location.
#![allow(clippy::unwrap_used, clippy::expect_used)]

// Shared helpers.
#[path = "../common/mod.rs"]
mod common;

mod fault_scenarios;
mod live_match;
mod match_metrics;
mod sim_ball;
mod sim_faults;
mod sim_idle_offsets;
mod sim_network;
mod sim_perception;
mod sim_perception_modes;
mod sim_referee;
mod sim_render;
mod sim_render_pipeline;
mod sim_render_threads;
mod sim_render_uniform_tiles;
mod sim_sensors;
mod sim_standup;
mod sim_walk_stability;
mod sim_walking;
mod sim_wings_2008;
