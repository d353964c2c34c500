//! Benchmarks behind `csbp bench …`. Each prints numbers with the baseline they compare to.

pub mod core;
pub mod fall_pty;
pub mod hierarchy;
pub mod localisation;
pub mod match_speed;
pub mod net;
pub mod reaction;
pub mod render;
pub mod rendered_scenes;
pub mod rt;
pub mod servo;
pub mod sim_world;
pub mod vision;
