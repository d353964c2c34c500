//! Static motions (R-MOT-1/2/6/8): the motion file format, per-robot offsets, checking against
//! the body profile, and the player.
//!
//! * [`file`]: the human-editable TOML format (servo names, steps of positions with a duration);
//! * [`offsets`]: the per-robot offset file;
//! * [`check`]: a file checked against the body becomes a [`Motion`];
//! * [`library`]: the seven motions of a profile;
//! * [`player`]: playMotion — per servo and step the speed that ends the step on time.

pub mod check;
pub mod config;
pub mod edit;
pub mod error;
pub mod file;
pub mod layout;
pub mod library;
pub mod offsets;
pub mod player;

pub use check::{Motion, MotionStep};
pub use config::MotionConfig;
pub use error::MotionError;
pub use file::MotionFile;
pub use layout::{BodyLayout, ServoNames};
pub use library::MotionLibrary;
pub use offsets::Offsets;
pub use player::{MotionPlayer, PlayerProgress};
