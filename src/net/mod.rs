//! Network: team packets, transport, teammate proxies, GameController.
pub mod config;
