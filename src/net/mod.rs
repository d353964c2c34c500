//! Network: team packets, transport, teammate proxies, GameController.
pub mod config;
pub mod auth;
pub mod packet;
pub mod transport;
pub mod team;
pub mod gamecontroller;
