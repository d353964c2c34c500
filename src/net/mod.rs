//! Network: team packets, transport, teammate proxies, GameController.
pub mod auth;
pub mod config;
pub mod frame_stream;
pub mod game_controller;
pub mod packet;
pub mod team;
pub mod transport;
