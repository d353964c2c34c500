//! Whole matches in one process: assembling both teams with the simulator, metrics, tournaments.
pub mod metrics;
