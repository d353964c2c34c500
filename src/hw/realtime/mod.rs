//! The real-time actor (spec §1, "a dedicated real-time actor"): a dedicated OS thread pinned to a core, SCHED_FIFO
//! where the OS permits it, running the [`crate::hw::engine::MotionEngine`] in an
//! absolute-deadline loop at `hardware.loop_rate_hz` (100 Hz by default; 200 Hz works).
//!
//! In virtual-time simulation the same engine is stepped by the simulator instead; only the
//! driver differs.

pub mod body;
pub mod config;
pub mod thread;
pub mod timing;
pub mod wake;

pub use body::{BodyHardware, BusHardware, EmulatedHardware, RealtimeBody, RealtimeOptions, RealtimeStats};
pub use config::RealtimeConfig;
