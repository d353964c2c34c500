//! Whole matches in one process: assembling both teams with the simulator, metrics, tournaments.
pub mod metrics;
pub mod play;
pub mod summary;
pub mod setup;
pub mod tournament;
