//! Whole matches in one process: assembling both teams with the simulator, metrics, tournaments.
pub mod frame_log;
pub mod live;
pub mod localisation_calibration;
pub mod localisation_errors;
pub mod match_args;
pub mod metrics;
pub mod object_calibration;
pub mod perception_calibration;
pub mod perception_scenes;
pub mod play;
pub mod setup;
pub mod summary;
pub mod tournament;
