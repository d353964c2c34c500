//! The simulated KidSize world: field and ball, robot bodies driven through the real hardware
//! layer, perception per generation, referee, team network, faults and invariants — all on
//! virtual time, a pure function of configs and seed.
//!
//! Playing a match with planning stacks (see `crate::simulated_match::play`):
//!
//! 1. `World::new(SimConfig, seed, home: TeamInfo, away: TeamInfo, clock, log, &faults)`;
//! 2. per robot `world.add_robot(team_index, identity, Box::new(EngineBody::shipped(gen)?),
//!    start_pose_in_team_frame)` → `RobotHandles { index, body_port, packet_sink }`; build the
//!    stack with `body_port` (a `BodyPort`) and `packet_sink` (a `net::transport::PacketSink`);
//! 3. `world.attach(index, Box::new(StackAttachment { .. }))` (or any `RobotAttachment`);
//! 4. `sim::run::run(Rc<RefCell<World>>, limit).await` on `sim_runtime::paused_system()` →
//!    `MatchResult`.
//!
//! Headless (bodies only): `headless::Headless::walking(..)` or `World::run_for(seconds)`.
pub mod attachment;
pub mod ball;
pub mod body;
pub mod camera_profile;
pub mod config;
pub mod engine_body;
pub mod faults;
pub mod field;
pub mod game_controller;
pub mod hardware;
pub mod headless;
pub mod invariants;
pub mod localisation;
pub mod metrics;
pub mod network;
pub mod perception;
pub mod perception_mode;
pub mod referee;
pub mod render;
pub mod run;
pub mod scripted_body;
pub mod sensors;
pub mod servo_readback;
pub mod tick;
pub mod transport;
pub mod world;
