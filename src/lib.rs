//! csbp — Concurrent Scenario-Based Planning for teams of humanoid soccer robots.
//!
//! * [`actors`]: the four levels, their scenarios and the three paths (the planning stack);
//! * [`hw`]: the hardware layer (servo bus, motions, walk engine, real-time actor);
//! * [`net`]: team packets over UDP multicast, teammate proxies, GameController;
//! * [`vision`]: colour vision, camera frames to percepts;
//! * [`sim`]: the simulated KidSize world;
//! * [`world`]: the per-robot world model every level reads;
//! * [`localisation`]: self-localisation from odometry and percepts;
//! * [`config`], [`clock`], [`log`]: configuration, the one clock, the event log;
//! * [`assets`]: the `configs/` files built into the binary and the asset directory.

pub mod actor_system;
pub mod actors;
pub mod assembly;
pub mod assets;
pub mod bench;
pub mod cli;
pub mod clock;
pub mod config;
pub mod hw;
pub mod localisation;
pub mod log;
pub mod net;
pub mod process_per_robot;
pub mod replay;
pub mod report;
pub mod sim;
pub mod simulated_match;
pub mod viewer;
pub mod vision;
pub mod vocabulary;
pub mod world;
