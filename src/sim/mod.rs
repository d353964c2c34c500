//! The simulated KidSize world: field and ball, robot bodies driven through the real hardware
//! layer, perception per generation, referee, team network, faults and invariants — all on
//! virtual time, a pure function of configs and seed.
pub mod ball;
pub mod body;
pub mod config;
pub mod faults;
pub mod field;
pub mod hardware;
pub mod localisation;
pub mod network;
pub mod perception;
pub mod referee;
pub mod attachment;
pub mod invariants;
pub mod metrics;
pub mod transport;
pub mod run;
pub mod tick;
pub mod world;
pub mod engine_body;
pub mod game_controller;
pub mod headless;
