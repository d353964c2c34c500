//! Self-localisation: where the robot is on the field, from what it senses — the walk's
//! odometry and the camera's goals, poles, goal posts (the coloured goals break the field's
//! symmetry), points on the painted lines and the lines' crossings —
//! and what the rules of the game say (GameController states, penalties, falls, pick-ups).
//! Monte-Carlo localisation with sensor resetting; its inputs are the world model's
//! [`crate::world::Percepts`] and [`crate::world::BodySensors`], whoever produces them (the
//! simulator's camera model or a vision on camera images).
//!
//! * [`config`]: `[localisation]`, every tunable;
//! * [`map`]: the landmarks in the filter's map frame, and the team frame it publishes in;
//!   [`line_map`]: the painted lines and the distance to them;
//! * [`observation`], [`input_check`]: the percepts the filter uses, checked and counted;
//! * [`particle`], [`motion_update`], [`measurement_update`] (run four particles at a time by
//!   [`measurement_blocks`], `measurement_avx2`), [`post_measurement`],
//!   [`line_measurement`], [`crossing_measurement`], [`resampling`],
//!   [`sensor_reset`], [`estimate`]: the filter's parts; [`filter`]: the filter;
//! * [`game_knowledge`]: resets from the game state and the body;
//! * [`heading_trig`]: the sine and cosine of a run of equal headings taken once;
//! * [`team_ball`]: the own and the teammates' balls fused;
//! * [`localiser`]: all of it as the robot's perception side runs it.

pub mod config;
pub mod crossing_measurement;
pub mod estimate;
pub mod filter;
pub mod game_knowledge;
pub mod heading_trig;
pub mod input_check;
pub mod line_map;
pub mod line_measurement;
pub mod localiser;
pub mod map;
#[cfg(target_arch = "x86_64")]
mod measurement_avx2;
pub mod measurement_blocks;
pub mod measurement_update;
pub mod motion_update;
pub mod observation;
pub mod particle;
pub mod post_measurement;
pub mod resampling;
pub mod sensor_reset;
pub mod team_ball;

pub use config::LocalisationParams;
pub use filter::MonteCarloFilter;
pub use localiser::{Localised, Localiser};
