//! The real-time actor: a dedicated OS thread pinned to a core that runs the motion engine.

pub mod config;

pub use config::RealtimeConfig;
